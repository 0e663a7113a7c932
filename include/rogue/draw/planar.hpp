#pragma once
/// \file
/// Top-view pictures of planar problems: obstacles, the tree, the plan and the robot's footprint.
/// Each drawing function also puts what it drew into the canvas's legend (`label`; empty: none).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "rogue/draw/svg.hpp"
#include "rogue/environment/planar_world.hpp"

namespace rogue {

inline SvgCanvas world_canvas(const PlanarWorld& world, double pixels_per_metre = 36.0) {
  SvgCanvas c(world.min().x(), world.min().y(), world.max().x(), world.max().y(), pixels_per_metre);
  const auto mid = 0.5 * (world.min() + world.max());
  const auto size = world.max() - world.min();
  c.box(mid.x(), mid.y(), size.x(), size.y(), "fill:none;stroke:#333;stroke-width:2");
  for (const auto& b : world.boxes())
    c.box(b.center.x(), b.center.y(), b.size.x(), b.size.y(), "fill:#8c8c8c;stroke:none");
  if (!world.boxes().empty()) c.legend(LegendGlyph::area, "fill:#8c8c8c", "obstacle");
  return c;
}

/// A state's top-view pose (x, y, heading). Our planar systems' states start with it; systems
/// whose states do not overload it in their own namespace (found by argument-dependent lookup).
template <class S, class State>
std::array<double, 3> top_view_pose(const S&, const State& x) {
  return {x[0], x[1], x[2]};
}

/// Tree edges drawn as straight segments from parent to child position (the true edge is curved),
/// branch by branch as one path. At most `max_edges` (0: all): the first grown, which form a
/// subtree since a parent is always older than its child; the legend says how many are shown.
template <class S, class Nodes>
void draw_tree(SvgCanvas& c, const S& system, const Nodes& nodes, const std::string& style,
               const std::string& label = "tree", std::size_t max_edges = 10000) {
  auto live_edge = [&](std::size_t i) { return nodes[i].parent >= 0 && !nodes[i].deleted; };
  std::size_t all = 0, n = nodes.size();  // nodes [n, size) are left out
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (live_edge(i) && ++all > max_edges && max_edges > 0 && n == nodes.size()) n = i;
  // Children lists in compressed form (first child index per node), then a depth-first walk:
  // the first child continues its parent's chain, every other child starts a chain at the parent.
  std::vector<std::size_t> start(n + 1, 0), child;
  for (std::size_t i = 0; i < n; ++i)
    if (live_edge(i)) ++start[static_cast<std::size_t>(nodes[i].parent) + 1];
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  child.resize(start[n]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (live_edge(i)) child[fill[static_cast<std::size_t>(nodes[i].parent)]++] = i;
  auto at = [&](std::size_t i) {
    const auto p = top_view_pose(system, nodes[i].state);
    return std::pair<double, double>{p[0], p[1]};
  };
  std::vector<std::vector<std::pair<double, double>>> chains;
  std::vector<std::pair<std::size_t, std::size_t>> todo;  // (parent, child) that start a chain
  for (std::size_t i = 0; i < n; ++i) {
    if (nodes[i].deleted) continue;
    if (nodes[i].parent < 0)
      for (std::size_t k = start[i]; k < start[i + 1]; ++k) todo.emplace_back(i, child[k]);
    else if (nodes[static_cast<std::size_t>(nodes[i].parent)].deleted)  // the walk never gets here
      todo.emplace_back(static_cast<std::size_t>(nodes[i].parent), i);
  }
  std::size_t drawn = 0;
  while (!todo.empty()) {
    auto [from, v] = todo.back();
    todo.pop_back();
    std::vector<std::pair<double, double>> chain{at(from), at(v)};
    ++drawn;
    while (start[v] < start[v + 1]) {
      for (std::size_t k = start[v] + 1; k < start[v + 1]; ++k) todo.emplace_back(v, child[k]);
      v = child[start[v]];
      chain.push_back(at(v));
      ++drawn;
    }
    chains.push_back(std::move(chain));
  }
  c.polylines(chains, style);
  if (label.empty()) return;
  c.legend(LegendGlyph::line, style,
           label + ": " +
               (drawn == all ? std::to_string(all) + " edges"
                             : std::to_string(drawn) + " of " + std::to_string(all) +
                                   " edges (the first grown)") +
               ", straight");
}

inline void draw_footprint(SvgCanvas& c, const Footprint& fp, double x, double y, double th,
                           const std::string& style) {
  if (fp.is_disc()) {
    c.circle(x, y, fp.radius(), style);
    return;
  }
  const double hl = fp.length() / 2, hw = fp.width() / 2, co = std::cos(th), si = std::sin(th);
  std::vector<std::pair<double, double>> pts;
  for (const auto& [a, b] : {std::pair{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}})
    pts.emplace_back(x + co * a - si * b, y + si * a + co * b);
  c.polygon(pts, style);
}

/// The plan's trajectory, with the footprint every `every` states.
template <class S, class Trajectory>
void draw_trajectory(SvgCanvas& c, const S& system, const Trajectory& traj, const Footprint& fp,
                     const std::string& line_style, const std::string& body_style, int every = 20,
                     const std::string& label = "plan") {
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < traj.size(); ++i) {
    const auto p = top_view_pose(system, traj[i]);
    pts.emplace_back(p[0], p[1]);
    if (every > 0 && i % static_cast<std::size_t>(every) == 0)
      draw_footprint(c, fp, p[0], p[1], p[2], body_style);
  }
  if (!traj.empty()) {
    const auto p = top_view_pose(system, traj.back());
    draw_footprint(c, fp, p[0], p[1], p[2], body_style);
  }
  c.polyline(pts, line_style);
  if (label.empty() || traj.empty()) return;
  c.legend(LegendGlyph::line, line_style, label);
  if (every > 0)
    c.legend(LegendGlyph::area, body_style,
             "footprint, every " + std::to_string(every) + " steps and at the end");
}

inline void draw_query(SvgCanvas& c, double sx, double sy, double gx, double gy, double radius) {
  const std::string goal = "fill:#2ca02c;fill-opacity:0.25;stroke:#2ca02c;stroke-width:2";
  c.circle(gx, gy, radius, goal);
  c.circle(sx, sy, 0.15, "fill:#1f77b4");
  c.legend(LegendGlyph::dot, "fill:#1f77b4", "start");
  c.legend(LegendGlyph::dot, goal, "goal region");
}

}  // namespace rogue
