#pragma once
/// \file
/// FlatKdTree: a static, exact KD-tree kept in three flat arrays, so that it can be stored in a
/// file and searched where it lies (the nearest-milestone index of a mapped roadmap,
/// roadmap/mapped_roadmap.hpp). build_flat_kd_tree makes the arrays; FlatKdTree is a view of them.
///
/// Why not KdTree: KdTree is built one point at a time and keeps nodes, leaves and free lists in
/// growing containers; building it over a roadmap's milestones costs about as much as a small
/// query (benchmarks/bench_roadmap_file.cpp: ~50 ms at 10^5 points, ~0.6 s at 10^6), and its
/// layout depends on the order of the inserts. A FlatKdTree is built once, when its roadmap is
/// saved, and costs nothing to open but a check.
///
/// Layout: the points are split by rank at the median of the axis of widest weighted spread
/// (as KdTree's rebuilds), `levels` times, so that every leaf holds at most bucket_size points and
/// the tree is complete: node u's children are 2u + 1 and 2u + 2 (heap order), and a node's points
/// are a range of the leaf order, [first, last) with its children split at first + count / 2, so
/// no index is stored. The arrays:
/// - `ids`: n u32, the points' ids in leaf order (within a leaf ascending);
/// - `points`: n x D f64, the points in leaf order, wrapped axes mapped into their range
///   (AxisWrap, as KdTree stores them, so both compute the same squared distances);
/// - `boxes`: (2^(levels + 1) - 1) x 2D f64, per node its points' bounding box, lower corner then
///   upper corner (mapped coordinates).
/// A query bounds a subtree by the squared gap from the query to its box, summed in axis order as
/// squared_distance sums its terms, and filters leaves' points against a bound a few ulps above
/// the best squared distance (squared_bound), so the answer is exactly the point of smallest
/// (distance, id), distance = sqrt(squared_distance): KdTree's answer, bit for bit.
///
/// `problem(point_at)` checks arrays that came from a file against the points they index: the
/// level count, every id within range and used once, every stored point equal to its point
/// mapped, every box holding its points and its children's boxes. O(n D + nodes D).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/nearest_neighbors.hpp"
#include "rogue/nn/axis_wrap.hpp"
#include "rogue/nn/kd_tree_collectors.hpp"

namespace rogue {

/// The arrays of a FlatKdTree (see the file comment), as build_flat_kd_tree makes them.
struct FlatKdArrays {
  std::uint32_t levels = 0;
  std::vector<std::uint32_t> ids;
  std::vector<double> points;
  std::vector<double> boxes;
};

namespace detail {

inline constexpr std::size_t flat_kd_bucket = 24;  ///< as KdTree's buckets (measured there)

/// The fewest levels of halving that leave at most flat_kd_bucket points in a leaf.
inline std::uint32_t flat_kd_levels(std::size_t n) {
  std::uint32_t levels = 0;
  while (levels < 40 && ((n + (std::size_t{1} << levels) - 1) >> levels) > flat_kd_bucket) ++levels;
  return levels;
}
inline std::size_t flat_kd_nodes(std::uint32_t levels) {
  return (std::size_t{2} << levels) - 1;
}

}  // namespace detail

/// The FlatKdTree arrays over points 0..n-1 (point_at(i) -> the point i, a fixed-size vector)
/// under `metric`. O(n log n).
template <class Metric, class PointAt>
FlatKdArrays build_flat_kd_tree(std::size_t n, PointAt point_at, const Metric& metric) {
  constexpr auto D = static_cast<std::size_t>(Metric::dimension);
  using Point = std::decay_t<decltype(point_at(std::size_t{0}))>;
  const detail::AxisWrap<Metric> axes(metric);
  struct Entry {
    Point point;
    std::uint32_t id;
  };
  std::vector<Entry> e;
  e.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    e.push_back({axes.normalized(Point(point_at(i))), static_cast<std::uint32_t>(i)});
  FlatKdArrays a;
  a.levels = detail::flat_kd_levels(n);
  a.boxes.assign(detail::flat_kd_nodes(a.levels) * 2 * D, 0.0);
  auto build = [&](auto& self, std::size_t u, std::uint32_t level, std::size_t first,
                   std::size_t last) -> void {
    double* lo = a.boxes.data() + 2 * D * u;
    double* hi = lo + D;
    std::fill(lo, lo + D, std::numeric_limits<double>::infinity());
    std::fill(hi, hi + D, -std::numeric_limits<double>::infinity());
    for (std::size_t i = first; i < last; ++i)
      for (std::size_t j = 0; j < D; ++j) {
        lo[j] = std::min(lo[j], e[i].point[static_cast<int>(j)]);
        hi[j] = std::max(hi[j], e[i].point[static_cast<int>(j)]);
      }
    const auto begin = e.begin() + static_cast<std::ptrdiff_t>(first);
    const auto end = e.begin() + static_cast<std::ptrdiff_t>(last);
    if (level == a.levels) {  // a leaf: its points by id, so that the bytes are the same anywhere
      std::sort(begin, end, [](const Entry& x, const Entry& y) { return x.id < y.id; });
      return;
    }
    int axis = 0;
    double widest = -1.0;
    for (std::size_t j = 0; j < D; ++j)
      if (const double s = (hi[j] - lo[j]) * (hi[j] - lo[j]) * axes.scale[j]; s > widest) {
        widest = s;
        axis = static_cast<int>(j);
      }
    const std::size_t mid = first + (last - first) / 2;
    std::nth_element(begin, e.begin() + static_cast<std::ptrdiff_t>(mid), end,
                     [axis](const Entry& x, const Entry& y) {
                       return x.point[axis] < y.point[axis] ||
                              (x.point[axis] == y.point[axis] && x.id < y.id);
                     });
    self(self, 2 * u + 1, level + 1, first, mid);
    self(self, 2 * u + 2, level + 1, mid, last);
  };
  build(build, 0, 0, 0, n);
  a.ids.reserve(n);
  a.points.reserve(n * D);
  for (const Entry& x : e) {
    a.ids.push_back(x.id);
    for (std::size_t j = 0; j < D; ++j) a.points.push_back(x.point[static_cast<int>(j)]);
  }
  return a;
}

/// A static exact KD-tree over arrays held elsewhere (see the file comment); a view, cheap to
/// copy. nearest() models NearestNeighbors' nearest().
template <class Point, class Metric>
requires AxisDecomposableDistance<Metric, Point>
class FlatKdTree {
  static constexpr auto D = static_cast<std::size_t>(Metric::dimension);

 public:
  FlatKdTree() = default;
  /// Over `n` points: `ids` and `points` as stored, `boxes` for `levels` levels.
  FlatKdTree(Metric metric, std::size_t n, std::uint32_t levels, const std::uint32_t* ids,
             const double* points, const double* boxes)
      : metric_(std::move(metric)),
        axes_(metric_),
        n_(n),
        levels_(levels),
        ids_(ids),
        points_(points),
        boxes_(boxes) {}
  /// Over arrays that outlive it.
  FlatKdTree(Metric metric, std::size_t n, const FlatKdArrays& a)
      : FlatKdTree(std::move(metric), n, a.levels, a.ids.data(), a.points.data(), a.boxes.data()) {}

  std::size_t size() const { return n_; }
  const Metric& metric() const { return metric_; }

  /// The point closest to q, ties by smallest id; nullopt when there is none.
  std::optional<Neighbor> nearest(const Point& q) const {
    if (n_ == 0) return std::nullopt;
    Best c;
    const Point p = axes_.normalized(q);
    search(p, 0, 0, 0, n_, c);
    return Neighbor{c.id, c.distance};
  }

  /// Empty when the arrays are what build_flat_kd_tree makes of point_at(0..n-1) (up to the
  /// order of equal-coordinate splits), else the first problem found.
  template <class PointAt>
  std::string problem(PointAt point_at) const {
    if (levels_ != detail::flat_kd_levels(n_))
      return "the nearest-milestone index has " + std::to_string(levels_) + " levels, expected " +
             std::to_string(detail::flat_kd_levels(n_)) + " for " + std::to_string(n_) +
             " milestones";
    std::vector<bool> seen(n_, false);
    for (std::size_t k = 0; k < n_; ++k) {
      const std::uint32_t id = ids_[k];
      if (id >= n_ || seen[id])
        return "the nearest-milestone index's entry " + std::to_string(k) + " names milestone " +
               std::to_string(id) + (id >= n_ ? ", which does not exist" : " a second time");
      seen[id] = true;
      const Point p = axes_.normalized(Point(point_at(id)));
      for (std::size_t j = 0; j < D; ++j)
        if (std::bit_cast<std::uint64_t>(points_[D * k + j]) !=
            std::bit_cast<std::uint64_t>(double(p[static_cast<int>(j)])))
          return "the nearest-milestone index's entry " + std::to_string(k) + " is not milestone " +
                 std::to_string(id) + " (axis " + std::to_string(j) + ")";
    }
    std::string found;
    auto check = [&](auto& self, std::size_t u, std::uint32_t level, std::size_t first,
                     std::size_t last) -> void {
      const double* lo = boxes_ + 2 * D * u;
      const double* hi = lo + D;
      auto holds = [&](const double* lo2, const double* hi2) {
        for (std::size_t j = 0; j < D; ++j)
          if (!(lo[j] <= lo2[j] && hi2[j] <= hi[j])) return false;
        return true;
      };
      if (level == levels_) {
        for (std::size_t k = first; k < last && found.empty(); ++k)
          if (!holds(points_ + D * k, points_ + D * k))
            found = "the nearest-milestone index's box " + std::to_string(u) +
                    " does not hold its entry " + std::to_string(k);
        return;
      }
      const std::size_t mid = first + (last - first) / 2;
      for (const std::size_t c : {2 * u + 1, 2 * u + 2})
        if (found.empty() && !holds(boxes_ + 2 * D * c, boxes_ + 2 * D * c + D))
          found = "the nearest-milestone index's box " + std::to_string(u) +
                  " does not hold its child " + std::to_string(c);
      if (found.empty()) self(self, 2 * u + 1, level + 1, first, mid);
      if (found.empty()) self(self, 2 * u + 2, level + 1, mid, last);
    };
    check(check, 0, 0, 0, n_);
    return found;
  }

 private:
  // The best point so far; `limit` filters candidates and subtrees without excluding a tie (as
  // KdTree's NearestCollector).
  struct Best {
    double limit = std::numeric_limits<double>::infinity();
    double distance = std::numeric_limits<double>::infinity();
    std::size_t id = std::numeric_limits<std::size_t>::max();
    void offer(double sq, std::uint32_t candidate) {
      const double d = std::sqrt(sq);
      if (d < distance || (d == distance && candidate < id)) {
        distance = d;
        id = candidate;
        limit = detail::squared_bound(d);
      }
    }
  };

  // The squared gap from p to node u's box, in axis order (a lower bound on every point's term).
  double bound(const Point& p, std::size_t u) const {
    const double* lo = boxes_ + 2 * D * u;
    double b = 0.0;
    for (std::size_t j = 0; j < D; ++j) {
      const int a = static_cast<int>(j);
      b += metric_.squared_axis_gap(a, p[a], lo[j] - axes_.pad[j], lo[D + j] + axes_.pad[j]);
    }
    return b;
  }
  void search(const Point& p, std::size_t u, std::uint32_t level, std::size_t first,
              std::size_t last, Best& c) const {
    if (level == levels_) {
      for (std::size_t k = first; k < last; ++k) {
        Point x;
        for (std::size_t j = 0; j < D; ++j) x[static_cast<int>(j)] = points_[D * k + j];
        const double sq = metric_.squared_distance(p, x);
        if (sq <= c.limit) c.offer(sq, ids_[k]);
      }
      return;
    }
    const std::size_t mid = first + (last - first) / 2;
    const double low = bound(p, 2 * u + 1), high = bound(p, 2 * u + 2);
    if (high < low) {
      if (high <= c.limit) search(p, 2 * u + 2, level + 1, mid, last, c);
      if (low <= c.limit) search(p, 2 * u + 1, level + 1, first, mid, c);
    } else {
      if (low <= c.limit) search(p, 2 * u + 1, level + 1, first, mid, c);
      if (high <= c.limit) search(p, 2 * u + 2, level + 1, mid, last, c);
    }
  }

  Metric metric_{};
  detail::AxisWrap<Metric> axes_{metric_};
  std::size_t n_ = 0;
  std::uint32_t levels_ = 0;
  const std::uint32_t* ids_ = nullptr;
  const double* points_ = nullptr;
  const double* boxes_ = nullptr;
};

}  // namespace rogue
