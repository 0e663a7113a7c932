#pragma once
/// \file
/// The NearestNeighbors role: an incrementally built set of points with nearest, k-nearest and
/// radius queries under a Distance, and removal.
///
/// Notation: `n` a NearestNeighbors over Point, `p` a Point, `r` a radius (a true distance, not
/// squared), `out` a std::vector<Neighbor>.
///
/// Valid expressions and semantics:
/// - `n.insert(p)` -> std::size_t: adds p and returns its id; ids are 0, 1, 2, ... in insertion
///   order, never reused (until `clear()`).
/// - `n.remove(id)`: the point no longer appears in query results; removing twice is a no-op.
/// - `n.clear()`: removes everything and restarts ids at 0.
/// - `n.size()` -> number of points not removed.
/// - `n.point(id)` -> the point inserted under id (removed ones too).
/// - `n.nearest(p)` -> std::optional<Neighbor>: the closest live point, nullopt when empty. Ties
///   are broken by the smallest id, so results do not depend on the structure's layout.
/// - `n.k_nearest(p, k, out)`: replaces out with the min(k, size) closest, ascending by distance
///   (ties by id).
/// - `n.within(p, r, out)`: replaces out with every live point at distance <= r, in no particular
///   order.
/// Complexity: a KD-tree answers in O(log n) expected time for low dimension; the linear scan in
/// O(n) and serves as the oracle in tests.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <cstddef>
#include <optional>
#include <vector>

namespace rogue {

/// A query result: the id returned by insert and its distance to the query point.
struct Neighbor {
  std::size_t id;
  double distance;
  friend bool operator==(const Neighbor&, const Neighbor&) = default;
};

template <class N, class Point>
concept NearestNeighbors = requires(N& n, const N& cn, const Point& p, double r, std::size_t id,
                                    std::size_t k, std::vector<Neighbor>& out) {
  { n.insert(p) } -> std::same_as<std::size_t>;
  n.remove(id);
  n.clear();
  { cn.size() } -> std::convertible_to<std::size_t>;
  { cn.point(id) } -> std::convertible_to<const Point&>;
  { cn.nearest(p) } -> std::same_as<std::optional<Neighbor>>;
  cn.k_nearest(p, k, out);
  cn.within(p, r, out);
};

/// NearestNeighbors whose points also carry a region radius ("reach"), with the query for the
/// regions that hold a point: what DIRT's selection and dominance updates ask.
template <class N, class Point>
concept RegionNearestNeighbors = NearestNeighbors<N, Point> &&
    requires(N& n, const N& cn, const Point& p, double r, std::size_t id,
             std::vector<Neighbor>& out) {
  n.set_reach(id, r);
  { cn.reach(id) } -> std::convertible_to<double>;
  cn.containing(p, out);
};

/// A nearest-neighbour strategy: the tag the planners' `nearest<...>` option takes, naming the
/// structure `NN<Point, Metric>` for the points and metric a planner has (nigh-style tags).
template <template <class, class> class NN>
struct nearest_strategy {
  template <class Point, class Metric>
  using type = NN<Point, Metric>;
};

}  // namespace rogue
