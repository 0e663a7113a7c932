#pragma once
/// \file
/// What a KdTree query keeps: the (distance, id) order of results, the squared bound that filters
/// candidates, and one collector per query (nearest, k-nearest, radius, containing). Internal to
/// rogue/nn/kd_tree.hpp, which includes it; the design is in that file's comment.
///
/// A collector is offered every candidate that passes `limit` and bounds each subtree by
/// `subtree_limit(node)`. They are templates over the tree's node type, which only
/// ReachCollector reads (its `max_reach`).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "rogue/concepts/nearest_neighbors.hpp"

namespace rogue {
namespace detail {

/// A bound a few ulps above d * d on every s with sqrt(s) <= d (sqrt correctly rounded), or -1
/// when d is negative or NaN. Filtering squared distances with it never loses a point whose
/// rounded distance is <= d; the few extra that pass are settled by comparing the distance
/// itself. (d * d alone is not such a bound: sqrt rounds several neighbouring squares to d.)
inline double squared_bound(double d) {
  if (!(d >= 0.0)) return -1.0;
  // sqrt(s) <= d implies s <= (d + ulp(d) / 2)^2 <= d^2 (1 + 2^-51) for normal d; the relative
  // term covers that and the rounding of d * d, the absolute one the subnormal range.
  const double s = d * d;
  return s + s * 0x1p-50 + 2 * std::numeric_limits<double>::denorm_min();
}

/// The (distance, id) order of results, as a function object so that the heap code inlines it.
struct NeighborBefore {
  bool operator()(const Neighbor& a, const Neighbor& b) const {
    return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
  }
};
inline constexpr NeighborBefore neighbor_before{};

// Collectors own `limit`, the squared distance a candidate or a subtree bound must not exceed:
// squared_bound of the distance a result must not exceed, so it never excludes a tie.
// Every collector bounds subtrees by subtree_limit(node); all but ReachCollector use `limit`.

/// The closest live point, ties by smallest id.
template <class Node>
struct NearestCollector {
  const std::uint8_t* removed;
  double subtree_limit(const Node&) const { return limit; }
  double limit = std::numeric_limits<double>::infinity();
  double best_distance = std::numeric_limits<double>::infinity();
  std::size_t best_id = std::numeric_limits<std::size_t>::max();
  void offer(double sq, std::uint32_t id) {
    if (removed[id] != 0) return;
    const double d = std::sqrt(sq);
    if (d < best_distance || (d == best_distance && id < best_id)) {
      best_distance = d;
      best_id = id;
      limit = squared_bound(d);
    }
  }
};

/// The k closest live points, kept in *out as a max-heap in (distance, id) order; k >= 1.
template <class Node>
struct KNearestCollector {
  const std::uint8_t* removed;
  double subtree_limit(const Node&) const { return limit; }
  std::vector<Neighbor>* out;  // a max-heap in (distance, id) order while collecting
  std::size_t k;
  double limit = std::numeric_limits<double>::infinity();
  void offer(double sq, std::uint32_t id) {
    if (removed[id] != 0) return;
    const Neighbor n{id, std::sqrt(sq)};
    std::vector<Neighbor>& heap = *out;
    if (heap.size() < k) {
      heap.push_back(n);
      std::push_heap(heap.begin(), heap.end(), neighbor_before);
      if (heap.size() == k) limit = squared_bound(heap.front().distance);
      return;
    }
    if (!neighbor_before(n, heap.front())) return;
    // Replace the worst by sifting n down from the root: one pass where pop_heap and
    // push_heap would take two.
    std::size_t i = 0;
    for (;;) {
      std::size_t child = 2 * i + 1;
      if (child >= k) break;
      if (child + 1 < k && neighbor_before(heap[child], heap[child + 1])) ++child;
      if (!neighbor_before(n, heap[child])) break;
      heap[i] = heap[child];
      i = child;
    }
    heap[i] = n;
    limit = squared_bound(heap.front().distance);
  }
};

/// Every live point at distance <= radius; `limit` is squared_bound(radius).
template <class Node>
struct RadiusCollector {
  const std::uint8_t* removed;
  double subtree_limit(const Node&) const { return limit; }
  std::vector<Neighbor>* out;
  double radius;
  double limit;
  void offer(double sq, std::uint32_t id) {
    const double d = std::sqrt(sq);
    if (d <= radius && removed[id] == 0) out->push_back(Neighbor{id, d});
  }
};

/// The points whose reach holds the query: a subtree can hold one only when the query is within
/// the subtree's largest reach (Node::max_reach) of its cell.
template <class Node>
struct ReachCollector {
  const std::uint8_t* removed;
  const double* reach;
  std::vector<Neighbor>* out;
  double limit = std::numeric_limits<double>::infinity();  // leaves: every point is tested
  double subtree_limit(const Node& n) const { return squared_bound(n.max_reach); }
  void offer(double sq, std::uint32_t id) {
    const double d = std::sqrt(sq);
    if (d <= reach[id] && removed[id] == 0) out->push_back(Neighbor{id, d});
  }
};

}  // namespace detail
}  // namespace rogue
