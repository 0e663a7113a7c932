#pragma once
/// \file
/// Top-view pictures of planar problems: obstacles, the tree, the plan and the robot's footprint.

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
  return c;
}

/// A state's top-view pose (x, y, heading). Our planar systems' states start with it; systems
/// whose states do not overload it in their own namespace (found by argument-dependent lookup).
template <class S, class State>
std::array<double, 3> top_view_pose(const S&, const State& x) {
  return {x[0], x[1], x[2]};
}

/// Tree edges drawn as straight segments from parent to child position (the true edge is curved).
template <class S, class Nodes>
void draw_tree(SvgCanvas& c, const S& system, const Nodes& nodes, const std::string& style) {
  std::vector<std::array<double, 4>> segs;
  segs.reserve(nodes.size());
  for (const auto& n : nodes)
    if (n.parent >= 0 && !n.deleted) {
      const auto p = top_view_pose(system, nodes[static_cast<std::size_t>(n.parent)].state);
      const auto q = top_view_pose(system, n.state);
      segs.push_back({p[0], p[1], q[0], q[1]});
    }
  c.segments(segs, style);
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
                     const std::string& line_style, const std::string& body_style, int every = 20) {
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
}

inline void draw_query(SvgCanvas& c, double sx, double sy, double gx, double gy, double radius) {
  c.circle(gx, gy, radius, "fill:#2ca02c;fill-opacity:0.25;stroke:#2ca02c;stroke-width:2");
  c.circle(sx, sy, 0.15, "fill:#1f77b4");
}

}  // namespace rogue
