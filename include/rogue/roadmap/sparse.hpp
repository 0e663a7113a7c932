#pragma once
/// \file
/// Sparse roadmaps: a built roadmap thinned to a spanner whose cost-to-go stays within a stated
/// factor of the dense one's.
///
/// sparsify_roadmap(dense, stretch) looks at the edges in increasing duration (ties by source,
/// then target) and keeps an edge u -> v only when the edges kept so far have no path from u to v
/// of at most stretch x its duration (a Dijkstra from u bounded by that length). Why the bound
/// holds: a dropped edge has, when it is dropped, a kept path at most stretch times as long, and
/// kept edges are never removed; so every path of the dense roadmap has a sparse one at most
/// stretch times as long, and the wavefront's cost-to-go of every milestone (toward any goal)
/// is at least the dense one's and at most stretch times it. Milestones are all kept.
///
/// Cost: one bounded Dijkstra per edge; the bound is local (an edge lasts at most T_max), so each
/// search settles the milestones within stretch x T_max of travel, over the sparse edges.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/graph/compressed_sparse_row_graph.hpp>

#include "rogue/base/finite.hpp"
#include "rogue/roadmap/roadmap.hpp"

namespace rogue {

/// The spanner of `dense` described above, with the same milestones, fingerprint (plus
/// `sparse_stretch`) and build statistics (its edge count aside). Throws std::invalid_argument
/// for a stretch that is not finite and >= 1.
template <class Config, class Metric>
Roadmap<Config, Metric> sparsify_roadmap(const Roadmap<Config, Metric>& dense, double stretch) {
  checked(stretch, {.min = 1.0}, "sparsify_roadmap: stretch");
  const std::size_t n = dense.num_milestones();
  const auto& g = dense.graph();
  std::vector<RoadmapEdge> edges;
  edges.reserve(dense.num_edges());
  for (std::size_t u = 0; u < n; ++u)
    for (auto [e, end] = boost::out_edges(u, g); e != end; ++e)
      edges.push_back({u, boost::target(*e, g), g[*e].duration});
  std::sort(edges.begin(), edges.end(), [](const RoadmapEdge& a, const RoadmapEdge& b) {
    if (a.duration != b.duration) return a.duration < b.duration;
    return a.source != b.source ? a.source < b.source : a.target < b.target;
  });

  struct Out {
    std::size_t target;
    double duration;
  };
  std::vector<std::vector<Out>> kept(n);
  // Bounded Dijkstra from u: dist is valid where seen[v] == search (no clearing between searches).
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> seen(n, 0);
  std::uint32_t search = 0;
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  auto has_path_within = [&](std::size_t from, std::size_t to, double limit) {
    ++search;
    heap = {};
    dist[from] = 0.0;
    seen[from] = search;
    heap.push({0.0, from});
    while (!heap.empty()) {
      const auto [d, v] = heap.top();
      heap.pop();
      if (d > dist[v]) continue;  // a stale entry
      if (v == to) return true;
      for (const Out& o : kept[v]) {
        const double nd = d + o.duration;
        if (nd > limit) continue;
        if (seen[o.target] != search || nd < dist[o.target]) {
          seen[o.target] = search;
          dist[o.target] = nd;
          heap.push({nd, o.target});
        }
      }
    }
    return false;
  };
  for (const RoadmapEdge& e : edges)
    if (!has_path_within(e.source, e.target, stretch * e.duration))
      kept[e.source].push_back({e.target, e.duration});
  // Each source's out-edges in target order, as the builder makes them.
  std::vector<RoadmapEdge> keep;
  for (std::size_t u = 0; u < n; ++u) {
    std::sort(kept[u].begin(), kept[u].end(),
              [](const Out& a, const Out& b) { return a.target < b.target; });
    for (const Out& o : kept[u]) keep.push_back({u, o.target, o.duration});
  }

  Roadmap<Config, Metric> sparse(dense.metric());
  for (std::size_t v = 0; v < n; ++v) sparse.add_milestone(dense.milestone(v));
  sparse.add_edges(keep);
  sparse.stats() = dense.stats();
  sparse.stats().edges = sparse.num_edges();
  sparse.fingerprint() = dense.fingerprint();
  sparse.fingerprint().set("sparse_stretch", stretch);
  return sparse;
}

}  // namespace rogue
