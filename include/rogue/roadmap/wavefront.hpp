#pragma once
/// \file
/// The wavefront of RoGuE-Tree: cost-to-go to a goal milestone over edge durations, and each
/// milestone's successor toward it.
///
/// compute_wavefront runs Dijkstra's algorithm backward from the goal: it settles milestones in
/// order of cost-to-go and relaxes the in-edges of each, so that W(goal) = 0 and
/// W(v) = min over edges v -> u of duration(v, u) + W(u). successor(v) is the out-neighbour u that
/// attains W(v), exactly: the W(v) stored is the double duration + W(u) computed for that u. It is
/// none (-1) where W is infinite (the goal is unreachable from v) and at the goal itself.
///
/// Why our own binary-heap Dijkstra rather than boost::dijkstra_shortest_paths on
/// boost::make_reverse_graph: the query's start and goal live in a QueryGraph overlay, not in the
/// Boost graph, and one search must see both. A lazy-deletion binary heap over roadmap in-edges
/// plus overlay in-edges does that with one code path for the plain and the overlaid case; the
/// search stops when the heap is empty (no visitor throws to exit early). O((V + E) log V).
/// Equal keys are settled in vertex order, so the result does not depend on the heap's layout.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <boost/graph/compressed_sparse_row_graph.hpp>

#include "rogue/roadmap/roadmap.hpp"

namespace rogue {

/// Cost-to-go and successors toward one goal, indexed by milestone (roadmap milestones first,
/// then overlay milestones when computed over an overlay).
struct Wavefront {
  /// The successor of a milestone that has none.
  static constexpr std::int64_t none = -1;

  std::size_t goal = 0;
  /// Seconds to the goal along roadmap edges; +infinity where the goal is unreachable.
  std::vector<double> cost_to_go;
  /// The out-neighbour attaining cost_to_go, or none (unreachable, and the goal itself).
  std::vector<std::int64_t> successor;
  /// The search's work, counted so that tests can check its O((V + E) log V) bound without a
  /// clock: edges relaxed (each in-edge of a settled milestone once, so at most E plus the
  /// overlay's) and heap insertions (at most one per relaxation that lowered a cost, plus one).
  std::size_t relaxations = 0;
  std::size_t heap_pushes = 0;

  std::size_t size() const { return cost_to_go.size(); }
  bool reachable(std::size_t v) const {
    return cost_to_go[v] != std::numeric_limits<double>::infinity();
  }
  /// successor[v] as an id; nullopt for none.
  std::optional<std::size_t> successor_of(std::size_t v) const {
    if (successor[v] == none) return std::nullopt;
    return static_cast<std::size_t>(successor[v]);
  }
};

namespace detail {

template <class Config, class Metric>
Wavefront backward_dijkstra(const Roadmap<Config, Metric>& roadmap,
                            const QueryGraph<Config>* overlay, std::size_t goal) {
  const std::size_t base = roadmap.num_milestones();
  const std::size_t n = overlay ? overlay->num_vertices() : base;
  if (overlay && overlay->base_milestones() != base)
    throw std::invalid_argument("compute_wavefront: the overlay was made for a roadmap of " +
                                std::to_string(overlay->base_milestones()) +
                                " milestones, this one has " + std::to_string(base));
  if (goal >= n)
    throw std::out_of_range("compute_wavefront: goal " + std::to_string(goal) + " but there are " +
                            std::to_string(n) + " milestones");
  constexpr double inf = std::numeric_limits<double>::infinity();
  Wavefront w;
  w.goal = goal;
  w.cost_to_go.assign(n, inf);
  w.successor.assign(n, Wavefront::none);
  std::vector<std::uint8_t> settled(n, 0);

  // Overlay in-edges grouped by target, in insertion order within a target.
  struct In {
    std::size_t target, source;
    double duration;
  };
  std::vector<In> overlay_in;
  if (overlay) {
    for (const auto& e : overlay->edges()) overlay_in.push_back(In{e.target, e.source, e.duration});
    std::stable_sort(overlay_in.begin(), overlay_in.end(),
                     [](const In& a, const In& b) { return a.target < b.target; });
  }

  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  w.cost_to_go[goal] = 0.0;
  heap.emplace(0.0, goal);
  w.heap_pushes = 1;
  const auto& g = roadmap.graph();
  auto relax = [&](std::size_t from, std::size_t to, double duration, double cost_to) {
    ++w.relaxations;
    const double c = duration + cost_to;
    if (c < w.cost_to_go[from]) {
      w.cost_to_go[from] = c;
      w.successor[from] = static_cast<std::int64_t>(to);
      heap.emplace(c, from);
      ++w.heap_pushes;
    }
  };
  while (!heap.empty()) {
    const auto [c, u] = heap.top();
    heap.pop();
    if (settled[u] || c != w.cost_to_go[u]) continue;  // a stale entry
    settled[u] = 1;
    if (u < base)
      for (auto [e, end] = boost::in_edges(u, g); e != end; ++e)
        relax(boost::source(*e, g), u, g[*e].duration, c);
    if (!overlay_in.empty()) {
      auto it = std::lower_bound(overlay_in.begin(), overlay_in.end(), u,
                                 [](const In& a, std::size_t t) { return a.target < t; });
      for (; it != overlay_in.end() && it->target == u; ++it) relax(it->source, u, it->duration, c);
    }
  }
  return w;
}

}  // namespace detail

/// The wavefront toward roadmap milestone `goal`. Throws std::out_of_range for a goal that is not
/// a milestone.
template <class Config, class Metric>
Wavefront compute_wavefront(const Roadmap<Config, Metric>& roadmap, std::size_t goal) {
  return detail::backward_dijkstra<Config, Metric>(roadmap, nullptr, goal);
}

/// The wavefront over roadmap + overlay toward `goal` (a roadmap or overlay milestone, typically
/// the vertex connect_goal returned); indexed by roadmap then overlay ids.
template <class Config, class Metric>
Wavefront compute_wavefront(const Roadmap<Config, Metric>& roadmap,
                            const QueryGraph<Config>& overlay, std::size_t goal) {
  return detail::backward_dijkstra(roadmap, &overlay, goal);
}

/// The milestones from v to the goal along successors (v first, the goal last); empty when the
/// goal is unreachable from v.
inline std::vector<std::size_t> wavefront_path(const Wavefront& w, std::size_t v) {
  std::vector<std::size_t> path;
  if (!w.reachable(v)) return path;
  path.push_back(v);
  while (const auto s = w.successor_of(path.back())) path.push_back(*s);
  return path;
}

}  // namespace rogue
