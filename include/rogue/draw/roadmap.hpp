#pragma once
/// \file
/// Top views of a Roadmap with Gaps: its edges, and for a query its milestones coloured by the
/// wavefront and the successor path from the start.

#include <algorithm>
#include <array>
#include <boost/graph/adjacency_list.hpp>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "rogue/draw/svg.hpp"
#include "rogue/roadmap/query.hpp"

namespace rogue {

/// Draws the roadmap's edges (axes 0 and 1 of its configurations) and, when `query` is given,
/// the milestones coloured by its wavefront (blue near the goal, red far, grey where the goal is
/// unreachable) and the successor path from the start. `headings`: axis 2 is a heading, shown
/// as an offset of each milestone's dot.
template <class Config, class Metric>
void draw_roadmap(SvgCanvas& canvas, const Roadmap<Config, Metric>& roadmap,
                  const RoadmapQuery<Config, Metric>* query, bool headings = true) {
  std::vector<std::array<double, 4>> segs;
  const auto& g = roadmap.graph();
  for (auto [e, end] = boost::edges(g); e != end; ++e) {
    const auto& a = roadmap.milestone(boost::source(*e, g));
    const auto& b = roadmap.milestone(boost::target(*e, g));
    segs.push_back({a[0], a[1], b[0], b[1]});
  }
  canvas.segments(segs, "stroke:#999;stroke-width:0.3;stroke-opacity:0.25");
  if (!query) return;
  const Wavefront& w = query->wavefront;
  double worst = 0;
  for (double c : w.cost_to_go)
    if (std::isfinite(c)) worst = std::max(worst, c);
  for (std::size_t v = 0; v < roadmap.num_milestones(); ++v) {
    const auto& q = roadmap.milestone(v);
    const double c = w.cost_to_go[v];
    char style[96];
    if (!std::isfinite(c)) {
      std::snprintf(style, sizeof style, "fill:#bbbbbb");
    } else {
      const double t = worst > 0 ? c / worst : 0;
      std::snprintf(style, sizeof style, "fill:rgb(%d,%d,%d)", static_cast<int>(40 + 200 * t),
                    static_cast<int>(90 + 40 * (1 - t)), static_cast<int>(230 - 200 * t));
    }
    double dx = 0.0, dy = 0.0;
    if constexpr (Config::RowsAtCompileTime >= 3)
      if (headings) {
        dx = 0.12 * std::cos(q[2]);
        dy = 0.12 * std::sin(q[2]);
      }
    canvas.circle(q[0] + dx, q[1] + dy, 0.06, style);
  }
  std::vector<std::pair<double, double>> path;
  for (const std::size_t v : wavefront_path(w, query->start.vertex)) {
    const auto& q = query->milestone(v);
    path.emplace_back(q[0], q[1]);
  }
  canvas.polyline(path, "stroke:#9467bd;stroke-width:2;stroke-dasharray:6,4");
}

}  // namespace rogue
