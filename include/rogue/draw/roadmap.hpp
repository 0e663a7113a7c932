#pragma once
/// \file
/// Top views of a Roadmap with Gaps: its edges, and for a query its milestones coloured by the
/// wavefront and the successor path from the start.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "rogue/draw/svg.hpp"
#include "rogue/roadmap/query.hpp"

namespace rogue {

/// Draws the roadmap's edges (axes 0 and 1 of its configurations; a pair connected both ways
/// once; at most `max_edges` of them (0: all), evenly thinned, the legend saying how many are
/// shown) and, when `query` is given, the milestones coloured by its wavefront (blue near the goal,
/// red far, grey where the goal is unreachable) and the successor path from the start. `headings`:
/// axis 2 is a heading, shown as an offset of each milestone's dot.
template <PlanningRoadmap Map, class Config = typename Map::ConfigType,
          class Metric = typename Map::MetricType>
void draw_roadmap(SvgCanvas& canvas, const Map& roadmap,
                  const RoadmapQuery<Config, Metric, Map>* query, bool headings = true,
                  std::size_t max_edges = 3000) {
  std::vector<std::array<double, 4>> segs;
  std::unordered_set<std::uint64_t> pairs;
  for (std::uint64_t u = 0; u < roadmap.num_milestones(); ++u)
    for (std::size_t j = 0, d = roadmap.out_degree(u); j < d; ++j) {
      const std::uint64_t v = roadmap.out_edge(u, j).target;
      if (!pairs.insert(std::min(u, v) << 32 | std::max(u, v)).second) continue;
      const auto& a = roadmap.milestone(u);
      const auto& b = roadmap.milestone(v);
      segs.push_back({a[0], a[1], b[0], b[1]});
    }
  const std::size_t all = segs.size();
  if (max_edges > 0 && all > max_edges) {
    std::vector<std::array<double, 4>> kept;
    kept.reserve(max_edges);
    for (std::size_t k = 0; k < max_edges; ++k) kept.push_back(segs[k * all / max_edges]);
    segs.swap(kept);
  }
  const std::string edge_style = "stroke:#999;stroke-width:0.3;stroke-opacity:0.35";
  canvas.segments(segs, edge_style);
  if (!segs.empty())
    canvas.legend(LegendGlyph::line, edge_style,
                  segs.size() == all ? "roadmap edge (" + std::to_string(all) + ")"
                                     : "roadmap edge (" + std::to_string(segs.size()) + " of " +
                                           std::to_string(all) + " shown)");
  if (!query) return;
  const Wavefront& w = query->wavefront.settle_all();  // every milestone is drawn
  double worst = 0;
  for (double c : w.cost_to_go)
    if (std::isfinite(c)) worst = std::max(worst, c);
  // Milestones in kBins colours (and grey), each colour one path: small files, fast to render.
  constexpr int kBins = 12;
  auto colour = [](double t) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "rgb(%d,%d,%d)", static_cast<int>(40 + 200 * t),
                  static_cast<int>(90 + 40 * (1 - t)), static_cast<int>(230 - 200 * t));
    return std::string(buf);
  };
  std::array<std::vector<std::pair<double, double>>, kBins + 1> bins;  // the last: unreachable
  for (std::size_t v = 0; v < roadmap.num_milestones(); ++v) {
    const auto& q = roadmap.milestone(v);
    const double c = w.cost_to_go[v];
    double dx = 0.0, dy = 0.0;
    if constexpr (Config::RowsAtCompileTime >= 3)
      if (headings) {
        dx = 0.12 * std::cos(q[2]);
        dy = 0.12 * std::sin(q[2]);
      }
    const int bin =
        !std::isfinite(c)
            ? kBins
            : std::min(kBins - 1, static_cast<int>(kBins * (worst > 0 ? c / worst : 0)));
    bins[static_cast<std::size_t>(bin)].emplace_back(q[0] + dx, q[1] + dy);
  }
  for (int b = 0; b < kBins; ++b)
    canvas.dots(bins[static_cast<std::size_t>(b)], 0.06, colour((b + 0.5) / kBins));
  canvas.dots(bins[kBins], 0.06, "#bbbbbb");
  char far[64];
  std::snprintf(far, sizeof far, "milestone, %.0f s to the goal", worst);
  canvas.legend(LegendGlyph::dot, "fill:" + colour(0), "milestone near the goal (wavefront)");
  canvas.legend(LegendGlyph::dot, "fill:" + colour(1), far);
  if (!bins[kBins].empty())
    canvas.legend(LegendGlyph::dot, "fill:#bbbbbb", "milestone, goal unreachable");
  std::vector<std::pair<double, double>> path;
  for (const std::size_t v : wavefront_path(w, query->start.vertex)) {
    const auto& q = query->milestone(v);
    path.emplace_back(q[0], q[1]);
  }
  const std::string path_style = "stroke:#9467bd;stroke-width:2;stroke-dasharray:6,4";
  canvas.polyline(path, path_style);
  if (path.size() > 1) canvas.legend(LegendGlyph::line, path_style, "successor path (wavefront)");
}

}  // namespace rogue
