#pragma once
/// \file
/// KdTree: an exact KD-tree built one point at a time, for any AxisDecomposableDistance (weighted
/// Euclidean metrics with or without wrapped angle axes); models NearestNeighbors.
///
/// How it is built, and why:
/// - Leaves are buckets of up to `bucket_size` points that hold a copy of the coordinates, so a
///   leaf scan reads contiguous memory however the ids are scattered. The inserted points are also
///   kept contiguously in id order, for `point(id)`.
/// - An insert walks to one leaf and appends. A full bucket splits at the median of its points on
///   the axis of widest weighted spread, by rank rather than by value, so equal coordinates (grids)
///   and duplicate points still split evenly.
/// - Sorted input, such as roadmap milestones arriving in grid order, would still grow one flank
///   of the tree without bound. Partial rebuilding keeps it balanced (weight balance as in
///   Overmars, "The Design of Dynamic Data Structures", 1983; the scapegoat trees of Galperin and
///   Rivest, SODA 1993): after an insert, the highest subtree on the insertion path whose larger
///   child holds more than 3/4 of its points is rebuilt with median splits. A subtree of m points
///   is rebuilt only after Omega(m) inserts into it, so inserts cost O(log^2 n) amortised and the
///   depth stays O(log n); the whole tree is never rebuilt per insert.
/// - Pruning is exact. A node records, on its split axis, the largest coordinate of its low child
///   and the smallest of its high child; a query tracks the interval of every axis down the tree
///   and bounds a subtree by the sum of metric.squared_axis_gap over the axes. The root cell is
///   the bounding box of the points, so queries far outside the data prune well. On a wrapped axis,
///   squared_axis_gap goes the short way round the circle, so a query at theta = -pi + e reaches
///   points at theta = pi - e (nanoflann 1.4.3's SO2 adaptor measures to the split value instead,
///   which is not a lower bound; see docs/nearest_neighbors.md). Coordinates on a wrapped axis are
///   mapped into [axis_lower, axis_upper] for the tree; `point(id)` returns them as inserted.
/// - Results are ordered by (distance, id), distance = sqrt(squared_distance), exactly as the
///   NearestNeighbors concept asks. Squared distances only filter, against a bound a few ulps
///   above the square of the current k-th distance; the survivors are compared by distance and
///   id. So two points with different squares but one rounded distance are still ordered by id,
///   and `within` keeps exactly the points whose distance is <= r.
/// - Removal is lazy: a flag checked only for points that would enter a result. Removed points
///   leave the tree when their subtree is rebuilt, and the whole tree is rebuilt once removed
///   points outnumber live ones.
/// - Region queries (DIRT's selection): every point may carry a reach r_id (set_reach, 0 by
///   default), and `containing(q)` returns the points whose ball of radius r_id holds q. Each node
///   keeps the largest reach below it, updated on every set_reach (up the parent links), so a
///   subtree is pruned when q is farther from its cell than that: the cost follows the number of
///   regions near q, not a global largest radius. (Querying within the largest radius of all and
///   filtering grows linearly with the tree once any region was large.)
/// - Queries are const and allocate nothing: their state lives on the stack (recursion depth is
///   the tree depth) and results go to a caller-provided vector, so concurrent queries are safe.
///
/// Requires: Point is a fixed-size vector with `p[i]` (e.g. Eigen::Matrix<double, N, 1>) and
/// finite coordinates, and metric.distance(a, b) == sqrt(metric.squared_distance(a, b)). Ids are
/// 32-bit internally: at most 2^32 - 1 inserts between clears.
///
/// Where things are: this header has the public class and the search that every query runs;
/// rogue/nn/kd_tree_base.hpp the storage and all that changes it (insert, removal, reaches,
/// builds and rebuilds); rogue/nn/kd_tree_collectors.hpp what each query keeps (the result
/// order, squared_bound and one collector per query).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/nearest_neighbors.hpp"
#include "rogue/nn/kd_tree_base.hpp"
#include "rogue/nn/kd_tree_collectors.hpp"

namespace rogue {

/// Exact incremental KD-tree with lazy removal; see the file comment for the design.
template <class Point, class Metric>
requires AxisDecomposableDistance<Metric, Point>
class KdTree : private detail::KdTreeBase<Point, Metric> {
  using Base = detail::KdTreeBase<Point, Metric>;

 public:
  /// Number of axes (Metric::dimension).
  using Base::dimension;
  /// Points per leaf bucket (24: the measurement is at its definition in KdTreeBase).
  using Base::bucket_size;

  /// An empty tree under the metric m.
  explicit KdTree(Metric m = Metric()) : Base(std::move(m)) {}

  // The members that change the tree, and the accessors, are KdTreeBase's; each is named here
  // with its signature, since a using-declaration shows none.

  /// `std::size_t insert(const Point& p)`: adds p; returns its id (0, 1, 2, ... in insertion
  /// order).
  using Base::insert;
  /// `void remove(std::size_t id)`: hides id from queries; removing twice, or an id never issued,
  /// is a no-op.
  using Base::remove;
  /// `void clear()`: removes everything; the next insert returns id 0. Keeps the allocated storage.
  using Base::clear;
  /// `void reserve(std::size_t n)`: reserves storage for n points.
  using Base::reserve;

  /// `std::size_t size() const`: number of points not removed.
  using Base::size;
  /// `bool empty() const`: size() == 0.
  using Base::empty;
  /// `const Point& point(std::size_t id) const`: the point inserted under id (removed ones too),
  /// as inserted. Requires id < number of inserts.
  using Base::point;
  /// `const Metric& metric() const`.
  using Base::metric;
  /// `std::size_t depth() const`: number of nodes on the longest root-to-leaf path (0 when
  /// empty), a diagnostic for balance.
  using Base::depth;

  /// The closest live point to q, ties by smallest id; nullopt when empty.
  std::optional<Neighbor> nearest(const Point& q) const {
    if (live_ == 0) return std::nullopt;
    detail::NearestCollector<Node> c{removed_.data()};
    run(q, c);
    return Neighbor{c.best_id, c.best_distance};
  }

  /// Replaces out with the min(k, size()) closest live points, ascending by (distance, id).
  /// Allocates only when out's capacity is below min(k, size()).
  void k_nearest(const Point& q, std::size_t k, std::vector<Neighbor>& out) const {
    out.clear();
    if (live_ == 0 || k == 0) return;
    detail::KNearestCollector<Node> c{removed_.data(), &out, std::min(k, live_)};
    run(q, c);
    std::sort_heap(out.begin(), out.end(), detail::neighbor_before);
  }

  /// `void set_reach(std::size_t id, double r)`: sets the reach (region radius, r >= 0) of point
  /// id; see containing(). O(depth).
  using Base::set_reach;
  /// `double reach(std::size_t id) const`: the reach of point id, 0 until set.
  using Base::reach;

  /// Replaces out with every live point p_id with distance(q, p_id) <= reach(id): the regions
  /// that hold q. In no particular order.
  void containing(const Point& q, std::vector<Neighbor>& out) const {
    out.clear();
    if (live_ == 0) return;
    detail::ReachCollector<Node> c{removed_.data(), reach_.data(), &out};
    run(q, c);
  }

  /// Replaces out with every live point at distance <= radius (a true distance, not squared), in
  /// no particular order.
  void within(const Point& q, double radius, std::vector<Neighbor>& out) const {
    out.clear();
    if (live_ == 0) return;
    detail::RadiusCollector<Node> c{removed_.data(), &out, radius, detail::squared_bound(radius)};
    run(q, c);
  }

 private:
  using Base::box_hi_, Base::box_lo_, Base::leaves_, Base::live_, Base::metric_, Base::nodes_,
      Base::axes_, Base::reach_, Base::removed_, Base::root_;
  using Base::D;
  using Base::goes_high, Base::normalized;
  using typename Base::Leaf;
  using typename Base::Node;

  // Per-query state: the query point and, per axis, the interval of the current cell and the
  // squared gap from the query to it.
  struct Query {
    Point point;
    std::array<double, D> lo, hi, gap;
  };

  template <class Collector>
  void run(const Point& p, Collector& c) const {
    // The root cell is the bounding box of everything inserted, not the axis ranges: a query far
    // outside the data (common while a roadmap or tree is still growing) then gets a non-zero
    // bound on every subtree instead of only on the low sides of the splits.
    Query q{normalized(p), box_lo_, box_hi_, {}};
    double bound = 0.0;
    for (std::size_t j = 0; j < D; ++j) {
      const int a = static_cast<int>(j);
      q.gap[j] = metric_.squared_axis_gap(a, q.point[a], box_lo_[j] - axes_.pad[j],
                                          box_hi_[j] + axes_.pad[j]);
      bound += q.gap[j];
    }
    if (bound <= c.subtree_limit(nodes_[root_])) search(root_, q, c, bound);
  }

  // Visits the subtree at u, whose cell is q.lo/q.hi with squared bound `bound` = sum of q.gap.
  // The nearer child is visited by recursion and the farther one by looping, which halves the
  // calls; q is restored on exit.
  template <class Collector>
  void search(std::uint32_t u, Query& q, Collector& c, double bound) const {
    const auto saved_lo = q.lo, saved_hi = q.hi, saved_gap = q.gap;
    for (;;) {
      const Node& n = nodes_[u];
      if (n.axis < 0) {
        scan(leaves_[n.child[0]], q, c);
        break;
      }
      const int a = n.axis;
      const auto ai = static_cast<std::size_t>(a);
      const double v = q.point[a];
      const double lo = q.lo[ai], hi = q.hi[ai], gap = q.gap[ai], pad = axes_.pad[ai];
      // Inside a child's interval the gap is zero on any axis, wrapped or not; only the other
      // child needs the metric.
      const double gap_low = v >= lo && v <= n.low_max
                                 ? 0.0
                                 : metric_.squared_axis_gap(a, v, lo - pad, n.low_max + pad);
      const double gap_high = v >= n.high_min && v <= hi
                                  ? 0.0
                                  : metric_.squared_axis_gap(a, v, n.high_min - pad, hi + pad);
      const bool high_first = gap_high < gap_low || (gap_high == gap_low && goes_high(n, v));
      // Moves q into one child's cell and returns that cell's bound. The bound is summed afresh
      // in axis order, as squared_distance sums its terms: each gap term is at most the matching
      // distance term, so the rounded sums keep that order and no tie is pruned. An unchanged
      // gap leaves the same terms, hence the same sum.
      auto enter = [&](bool high) {
        const double child_gap = high ? gap_high : gap_low;
        q.lo[ai] = high ? n.high_min : lo;
        q.hi[ai] = high ? hi : n.low_max;
        q.gap[ai] = child_gap;
        if (child_gap == gap) return bound;
        double b = 0.0;
        for (std::size_t i = 0; i < D; ++i) b += q.gap[i];
        return b;
      };
      const std::uint32_t near = n.child[high_first ? 1 : 0], far = n.child[high_first ? 0 : 1];
      const double near_bound = enter(high_first);
      if (near_bound <= c.subtree_limit(nodes_[near])) search(near, q, c, near_bound);
      const double far_bound = enter(!high_first);  // the recursion restored q
      if (far_bound > c.subtree_limit(nodes_[far])) break;
      u = far;
      bound = far_bound;
    }
    q.lo = saved_lo;
    q.hi = saved_hi;
    q.gap = saved_gap;
  }

  template <class Collector>
  void scan(const Leaf& leaf, const Query& q, Collector& c) const {
    for (std::uint32_t i = 0; i < leaf.count; ++i) {
      const double sq = metric_.squared_distance(q.point, leaf.points[i]);
      if (sq <= c.limit) c.offer(sq, leaf.ids[i]);
    }
  }
};

}  // namespace rogue
