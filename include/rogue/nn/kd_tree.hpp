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

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "rogue/concepts/distance.hpp"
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

}  // namespace detail

/// Exact incremental KD-tree with lazy removal; see the file comment for the design.
template <class Point, class Metric>
requires AxisDecomposableDistance<Metric, Point>
class KdTree {
 public:
  /// Number of axes (Metric::dimension).
  static constexpr int dimension = Metric::dimension;
  /// Points per leaf bucket. Scanning a contiguous bucket is cheaper than descending: measured
  /// with 3-D and 5-D points, 24 beat 8, 12 and 16 on nearest and radius queries by 10-30%, and 32
  /// was no better while holding more half-empty leaves.
  static constexpr std::size_t bucket_size = 24;

  /// An empty tree under `metric`.
  explicit KdTree(Metric metric = Metric()) : metric_(std::move(metric)) {
    for (int a = 0; a < dimension; ++a) {
      const auto i = static_cast<std::size_t>(a);
      lower_[i] = metric_.axis_lower(a);
      upper_[i] = metric_.axis_upper(a);
      wrapped_[i] = std::isfinite(lower_[i]) && std::isfinite(upper_[i]);
      // Wrapped-axis gaps pass through a wrap-around whose rounding (a few ulps of the period) is
      // not monotone; widening the interval by far more than that keeps the bound a lower bound.
      pad_[i] = wrapped_[i] ? (upper_[i] - lower_[i]) * 1e-10 : 0.0;
      // Squared weight of the axis, probed through the metric: it ranks axes for splitting
      // (a zero-weight axis is never split on) and affects nothing else.
      scale_[i] = metric_.squared_axis_gap(a, 0.0, 1.0, 1.0);
    }
  }

  /// Adds p; returns its id (0, 1, 2, ... in insertion order).
  std::size_t insert(const Point& p) {
    if (points_.size() >= none) throw std::length_error("KdTree: more than 2^32 - 1 points");
    const auto id = static_cast<std::uint32_t>(points_.size());
    points_.push_back(p);
    removed_.push_back(0);
    reach_.push_back(0.0);
    leaf_of_.push_back(none);
    ++live_;
    const Point c = normalized(p);
    for (std::size_t j = 0; j < D; ++j) {
      box_lo_[j] = std::min(box_lo_[j], c[static_cast<int>(j)]);
      box_hi_[j] = std::max(box_hi_[j], c[static_cast<int>(j)]);
    }
    if (root_ == none) {
      root_ = new_node();
      nodes_[root_].parent = none;
      make_leaf(root_, 0, 0);
    }
    path_.clear();
    std::uint32_t u = root_;
    while (nodes_[u].axis >= 0) {
      path_.push_back(u);
      Node& n = nodes_[u];
      ++n.count;
      const double v = c[n.axis];
      if (goes_high(n, v)) {
        n.high_min = std::min(n.high_min, v);
        u = n.child[1];
      } else {
        n.low_max = std::max(n.low_max, v);
        u = n.child[0];
      }
    }
    Node& leaf_node = nodes_[u];
    ++leaf_node.count;
    Leaf& leaf = leaves_[leaf_node.child[0]];
    if (leaf.count < bucket_size) {
      leaf.points[leaf.count] = c;
      leaf.ids[leaf.count] = id;
      ++leaf.count;
      leaf_of_[id] = u;
    } else {
      scratch_.clear();
      for (std::uint32_t i = 0; i < leaf.count; ++i)
        scratch_.push_back(Entry{leaf.points[i], leaf.ids[i]});
      scratch_.push_back(Entry{c, id});
      free_leaves_.push_back(leaf_node.child[0]);
      build(u, 0, scratch_.size());
    }
    rebalance();
    return id;
  }

  /// Hides id from queries; removing twice, or an id never issued, is a no-op.
  void remove(std::size_t id) {
    if (id >= removed_.size() || removed_[id] != 0) return;
    set_reach(id, 0.0);  // a removed point holds no region: its subtree can prune again
    removed_[id] = 1;
    --live_;
    ++removed_in_tree_;
    if (removed_in_tree_ > live_ && removed_in_tree_ >= bucket_size) {
      path_.assign(1, root_);
      rebuild(0);
    }
  }

  /// Removes everything; the next insert returns id 0. Keeps the allocated storage.
  void clear() {
    points_.clear();
    removed_.clear();
    reach_.clear();
    leaf_of_.clear();
    nodes_.clear();
    leaves_.clear();
    free_nodes_.clear();
    free_leaves_.clear();
    root_ = none;
    box_lo_.fill(std::numeric_limits<double>::infinity());
    box_hi_.fill(-std::numeric_limits<double>::infinity());
    live_ = 0;
    removed_in_tree_ = 0;
  }

  /// Reserves storage for n points.
  void reserve(std::size_t n) {
    points_.reserve(n);
    removed_.reserve(n);
    reach_.reserve(n);
    leaf_of_.reserve(n);
    nodes_.reserve(4 * n / bucket_size + 1);
  }

  /// Number of points not removed.
  std::size_t size() const { return live_; }
  bool empty() const { return live_ == 0; }
  /// The point inserted under id (removed ones too), as inserted. Requires id < number of inserts.
  const Point& point(std::size_t id) const {
    assert(id < points_.size());
    return points_[id];
  }
  const Metric& metric() const { return metric_; }
  /// Number of nodes on the longest root-to-leaf path (0 when empty): a diagnostic for balance.
  std::size_t depth() const { return root_ == none ? 0 : depth(root_); }

  /// The closest live point to q, ties by smallest id; nullopt when empty.
  std::optional<Neighbor> nearest(const Point& q) const {
    if (live_ == 0) return std::nullopt;
    NearestCollector c{removed_.data()};
    run(q, c);
    return Neighbor{c.best_id, c.best_distance};
  }

  /// Replaces out with the min(k, size()) closest live points, ascending by (distance, id).
  /// Allocates only when out's capacity is below min(k, size()).
  void k_nearest(const Point& q, std::size_t k, std::vector<Neighbor>& out) const {
    out.clear();
    if (live_ == 0 || k == 0) return;
    KNearestCollector c{removed_.data(), &out, std::min(k, live_)};
    run(q, c);
    std::sort_heap(out.begin(), out.end(), before);
  }

  /// Sets the reach (region radius, >= 0) of point id; see containing(). O(depth).
  void set_reach(std::size_t id, double r) {
    assert(id < reach_.size() && r >= 0.0);
    const double old = reach_[id];
    reach_[id] = r;
    std::uint32_t u = leaf_of_[id];
    if (r >= old) {
      for (; u != none && nodes_[u].max_reach < r; u = nodes_[u].parent) nodes_[u].max_reach = r;
      return;
    }
    if (old < nodes_[u].max_reach) return;  // not the largest in its leaf: nothing changes
    const Leaf& leaf = leaves_[nodes_[u].child[0]];
    double m = 0.0;
    for (std::uint32_t i = 0; i < leaf.count; ++i) m = std::max(m, reach_[leaf.ids[i]]);
    nodes_[u].max_reach = m;
    for (u = nodes_[u].parent; u != none; u = nodes_[u].parent) {
      const double mu =
          std::max(nodes_[nodes_[u].child[0]].max_reach, nodes_[nodes_[u].child[1]].max_reach);
      if (mu == nodes_[u].max_reach) break;
      nodes_[u].max_reach = mu;
    }
  }
  double reach(std::size_t id) const { return reach_[id]; }

  /// Replaces out with every live point p_id with distance(q, p_id) <= reach(id): the regions
  /// that hold q. In no particular order.
  void containing(const Point& q, std::vector<Neighbor>& out) const {
    out.clear();
    if (live_ == 0) return;
    ReachCollector c{removed_.data(), reach_.data(), &out};
    run(q, c);
  }

  /// Replaces out with every live point at distance <= radius (a true distance, not squared), in
  /// no particular order.
  void within(const Point& q, double radius, std::vector<Neighbor>& out) const {
    out.clear();
    if (live_ == 0) return;
    RadiusCollector c{removed_.data(), &out, radius, detail::squared_bound(radius)};
    run(q, c);
  }

 private:
  static constexpr auto D = static_cast<std::size_t>(dimension);
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  // A subtree smaller than this is left unbalanced: its depth is bounded anyway, and rebuilding
  // it would cost more than the few extra levels.
  static constexpr std::uint32_t min_rebuild_count = 4 * bucket_size;

  struct Node {
    double low_max = 0.0;   // internal: largest split-axis coordinate in the low child
    double high_min = 0.0;  // internal: smallest split-axis coordinate in the high child
    std::array<std::uint32_t, 2> child{none, none};  // internal: nodes; leaf: child[0] is a Leaf
    std::uint32_t count = 0;  // points stored below, removed ones included until a rebuild
    int axis = -1;            // split axis; -1 for a leaf
    std::uint32_t parent = none;
    double max_reach = 0.0;  // largest reach of a point below (exact after every set_reach)
  };
  struct Leaf {
    std::array<Point, bucket_size> points;  // mapped into the axis ranges
    std::array<std::uint32_t, bucket_size> ids;
    std::uint32_t count = 0;
  };
  struct Entry {
    Point point;
    std::uint32_t id;
  };
  // Per-query state: the query point and, per axis, the interval of the current cell and the
  // squared gap from the query to it.
  struct Query {
    Point point;
    std::array<double, D> lo, hi, gap;
  };

  // The (distance, id) order of results, as a function object so that the heap code inlines it.
  struct Before {
    bool operator()(const Neighbor& a, const Neighbor& b) const {
      return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
    }
  };
  static constexpr Before before{};

  // Collectors own `limit`, the squared distance a candidate or a subtree bound must not exceed:
  // squared_bound of the distance a result must not exceed, so it never excludes a tie.
  // Every collector bounds subtrees by subtree_limit(node); all but ReachCollector use `limit`.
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
        limit = detail::squared_bound(d);
      }
    }
  };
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
        std::push_heap(heap.begin(), heap.end(), before);
        if (heap.size() == k) limit = detail::squared_bound(heap.front().distance);
        return;
      }
      if (!before(n, heap.front())) return;
      // Replace the worst by sifting n down from the root: one pass where pop_heap and
      // push_heap would take two.
      std::size_t i = 0;
      for (;;) {
        std::size_t child = 2 * i + 1;
        if (child >= k) break;
        if (child + 1 < k && before(heap[child], heap[child + 1])) ++child;
        if (!before(n, heap[child])) break;
        heap[i] = heap[child];
        i = child;
      }
      heap[i] = n;
      limit = detail::squared_bound(heap.front().distance);
    }
  };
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
  // The points whose reach holds the query: a subtree can hold one only when the query is within
  // the subtree's largest reach of its cell.
  struct ReachCollector {
    const std::uint8_t* removed;
    const double* reach;
    std::vector<Neighbor>* out;
    double limit = std::numeric_limits<double>::infinity();  // leaves: every point is tested
    double subtree_limit(const Node& n) const { return detail::squared_bound(n.max_reach); }
    void offer(double sq, std::uint32_t id) {
      const double d = std::sqrt(sq);
      if (d <= reach[id] && removed[id] == 0) out->push_back(Neighbor{id, d});
    }
  };

  // The side of n a coordinate v belongs to: the child whose interval is nearer (high on a tie
  // at a shared boundary, low on an equidistant gap).
  static bool goes_high(const Node& n, double v) {
    return v >= n.high_min || (v > n.low_max && v - n.low_max > n.high_min - v);
  }

  static std::array<double, D> filled(double v) {
    std::array<double, D> a;
    a.fill(v);
    return a;
  }

  Point normalized(const Point& p) const {
    Point c = p;
    for (std::size_t i = 0; i < D; ++i) {
      if (!wrapped_[i]) continue;
      double v = c[static_cast<int>(i)];
      if (v >= lower_[i] && v <= upper_[i]) continue;  // the common case, left bit-exact
      const double period = upper_[i] - lower_[i];
      v = std::fmod(v - lower_[i], period);
      if (v < 0.0) v += period;
      c[static_cast<int>(i)] = std::min(lower_[i] + v, upper_[i]);
    }
    return c;
  }

  template <class Collector>
  void run(const Point& p, Collector& c) const {
    // The root cell is the bounding box of everything inserted, not the axis ranges: a query far
    // outside the data (common while a roadmap or tree is still growing) then gets a non-zero
    // bound on every subtree instead of only on the low sides of the splits.
    Query q{normalized(p), box_lo_, box_hi_, {}};
    double bound = 0.0;
    for (std::size_t j = 0; j < D; ++j) {
      const int a = static_cast<int>(j);
      q.gap[j] =
          metric_.squared_axis_gap(a, q.point[a], box_lo_[j] - pad_[j], box_hi_[j] + pad_[j]);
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
      const double lo = q.lo[ai], hi = q.hi[ai], gap = q.gap[ai], pad = pad_[ai];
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

  std::uint32_t new_node() {
    if (!free_nodes_.empty()) {
      const std::uint32_t u = free_nodes_.back();
      free_nodes_.pop_back();
      return u;
    }
    nodes_.emplace_back();
    return static_cast<std::uint32_t>(nodes_.size() - 1);
  }
  std::uint32_t new_leaf() {
    if (!free_leaves_.empty()) {
      const std::uint32_t l = free_leaves_.back();
      free_leaves_.pop_back();
      return l;
    }
    leaves_.emplace_back();
    return static_cast<std::uint32_t>(leaves_.size() - 1);
  }

  // Makes node u a leaf holding scratch_[first, last), at most bucket_size entries.
  void make_leaf(std::uint32_t u, std::size_t first, std::size_t last) {
    const std::uint32_t l = new_leaf();
    Leaf& leaf = leaves_[l];
    leaf.count = static_cast<std::uint32_t>(last - first);
    for (std::size_t i = first; i < last; ++i) {
      leaf.points[i - first] = scratch_[i].point;
      leaf.ids[i - first] = scratch_[i].id;
    }
    Node& n = nodes_[u];
    const std::uint32_t parent = n.parent;
    n = Node{};
    n.parent = parent;
    n.child[0] = l;
    n.count = leaf.count;
    for (std::uint32_t i = 0; i < leaf.count; ++i) {
      leaf_of_[leaf.ids[i]] = u;
      n.max_reach = std::max(n.max_reach, reach_[leaf.ids[i]]);
    }
  }

  // Makes node u a balanced subtree over scratch_[first, last): median splits by rank on the axis
  // of widest weighted spread.
  void build(std::uint32_t u, std::size_t first, std::size_t last) {
    const std::size_t count = last - first;
    if (count <= bucket_size) {
      make_leaf(u, first, last);
      return;
    }
    std::array<double, D> mn, mx;
    mn.fill(std::numeric_limits<double>::infinity());
    mx.fill(-std::numeric_limits<double>::infinity());
    for (std::size_t i = first; i < last; ++i)
      for (std::size_t j = 0; j < D; ++j) {
        const double v = scratch_[i].point[static_cast<int>(j)];
        mn[j] = std::min(mn[j], v);
        mx[j] = std::max(mx[j], v);
      }
    int axis = 0;
    double widest = -1.0;
    for (std::size_t j = 0; j < D; ++j) {
      const double spread = (mx[j] - mn[j]) * (mx[j] - mn[j]) * scale_[j];
      if (spread > widest) {
        widest = spread;
        axis = static_cast<int>(j);
      }
    }
    const std::size_t mid = first + count / 2;
    const auto base = scratch_.begin();
    std::nth_element(
        base + static_cast<std::ptrdiff_t>(first), base + static_cast<std::ptrdiff_t>(mid),
        base + static_cast<std::ptrdiff_t>(last),
        [axis](const Entry& x, const Entry& y) { return x.point[axis] < y.point[axis]; });
    double low_max = -std::numeric_limits<double>::infinity();
    for (std::size_t i = first; i < mid; ++i) low_max = std::max(low_max, scratch_[i].point[axis]);
    const std::uint32_t low = new_node();
    const std::uint32_t high = new_node();
    Node& n = nodes_[u];
    n.low_max = low_max;
    n.high_min = scratch_[mid].point[axis];
    n.child = {low, high};
    n.count = static_cast<std::uint32_t>(count);
    n.axis = axis;
    nodes_[low].parent = u;
    nodes_[high].parent = u;
    build(low, first, mid);
    build(high, mid, last);
    nodes_[u].max_reach = std::max(nodes_[low].max_reach, nodes_[high].max_reach);
  }

  // Rebuilds the highest node on path_ (the last insertion path) whose larger child holds more
  // than 3/4 of its points.
  void rebalance() {
    for (std::size_t i = 0; i < path_.size(); ++i) {
      const Node& n = nodes_[path_[i]];
      if (n.count < min_rebuild_count) return;  // counts only shrink further down
      const std::uint32_t larger = std::max(nodes_[n.child[0]].count, nodes_[n.child[1]].count);
      if (std::uint64_t{larger} * 4 > std::uint64_t{n.count} * 3) {
        rebuild(i);
        return;
      }
    }
  }

  // Rebuilds the subtree at path_[i] from its live points; path_[0, i) are its ancestors.
  void rebuild(std::size_t i) {
    const std::uint32_t u = path_[i];
    scratch_.clear();
    gather(u);
    const std::uint32_t dropped = nodes_[u].count - static_cast<std::uint32_t>(scratch_.size());
    for (std::size_t j = 0; j < i; ++j) nodes_[path_[j]].count -= dropped;
    removed_in_tree_ -= dropped;
    build(u, 0, scratch_.size());
  }

  // Moves the live points below u into scratch_ and frees every node and leaf below u (u stays).
  void gather(std::uint32_t u) {
    const Node& n = nodes_[u];
    if (n.axis < 0) {
      const Leaf& leaf = leaves_[n.child[0]];
      for (std::uint32_t k = 0; k < leaf.count; ++k)
        if (removed_[leaf.ids[k]] == 0) scratch_.push_back(Entry{leaf.points[k], leaf.ids[k]});
      free_leaves_.push_back(n.child[0]);
      return;
    }
    for (const std::uint32_t c : n.child) {
      gather(c);
      free_nodes_.push_back(c);
    }
  }

  std::size_t depth(std::uint32_t u) const {
    const Node& n = nodes_[u];
    if (n.axis < 0) return 1;
    return 1 + std::max(depth(n.child[0]), depth(n.child[1]));
  }

  Metric metric_;
  std::array<double, D> lower_{}, upper_{}, pad_{}, scale_{};
  std::array<bool, D> wrapped_{};
  // Bounding box of every point inserted since the last clear (removals do not shrink it).
  std::array<double, D> box_lo_ = filled(std::numeric_limits<double>::infinity());
  std::array<double, D> box_hi_ = filled(-std::numeric_limits<double>::infinity());

  std::vector<Point> points_;           // as inserted, by id
  std::vector<std::uint8_t> removed_;   // by id
  std::vector<double> reach_;           // by id: region radius for containing()
  std::vector<std::uint32_t> leaf_of_;  // by id: the leaf node holding it
  std::vector<Node> nodes_;
  // A deque, not a vector: growing it never copies the (large) leaves, and each page is touched
  // once; with a doubling vector, first-touch page faults were most of the insertion time.
  std::deque<Leaf> leaves_;
  std::vector<std::uint32_t> free_nodes_, free_leaves_;
  std::uint32_t root_ = none;
  std::size_t live_ = 0;
  std::size_t removed_in_tree_ = 0;  // removed points still stored in leaves

  // Insert-time scratch, kept to avoid allocating per insert.
  std::vector<std::uint32_t> path_;
  std::vector<Entry> scratch_;
};

}  // namespace rogue
