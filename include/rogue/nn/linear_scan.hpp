#pragma once
/// \file
/// LinearScan: the brute-force NearestNeighbors, O(n) per query.
///
/// It is the oracle the KD-tree is tested against, so it is written to be obviously right rather
/// than fast: every query looks at every live point and orders results by (distance, id), exactly
/// as the NearestNeighbors concept specifies. It needs only a Distance, so it also serves metrics
/// that a KD-tree cannot prune on.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/nearest_neighbors.hpp"

namespace rogue {

/// Brute-force nearest neighbours over any Distance; models NearestNeighbors<LinearScan, Point>.
template <class Point, class Metric>
requires Distance<Metric, Point>
class LinearScan {
 public:
  /// An empty set under `metric`.
  explicit LinearScan(Metric metric = Metric()) : metric_(std::move(metric)) {}

  /// Adds p; returns its id (0, 1, 2, ... in insertion order).
  std::size_t insert(const Point& p) {
    points_.push_back(p);
    removed_.push_back(0);
    reach_.push_back(0.0);
    ++live_;
    return points_.size() - 1;
  }
  /// Hides id from queries; removing twice, or an id never issued, is a no-op.
  void remove(std::size_t id) {
    if (id >= removed_.size() || removed_[id] != 0) return;
    removed_[id] = 1;
    --live_;
  }
  /// Removes everything; the next insert returns id 0.
  void clear() {
    points_.clear();
    removed_.clear();
    reach_.clear();
    live_ = 0;
  }
  /// Reserves storage for n points.
  void reserve(std::size_t n) {
    points_.reserve(n);
    removed_.reserve(n);
    reach_.reserve(n);
  }

  /// Number of points not removed.
  std::size_t size() const { return live_; }
  bool empty() const { return live_ == 0; }
  /// The point inserted under id (removed ones too). Requires id < number of inserts.
  const Point& point(std::size_t id) const {
    assert(id < points_.size());
    return points_[id];
  }
  const Metric& metric() const { return metric_; }

  /// The closest live point to q, ties by smallest id; nullopt when empty.
  std::optional<Neighbor> nearest(const Point& q) const {
    std::optional<Neighbor> best;
    for (std::size_t id = 0; id < points_.size(); ++id) {
      if (removed_[id] != 0) continue;
      const double d = metric_.distance(q, points_[id]);
      // Ids are visited in increasing order, so a strict comparison keeps the smallest id on ties.
      if (!best || d < best->distance) best = Neighbor{id, d};
    }
    return best;
  }

  /// Replaces out with the min(k, size()) closest live points, ascending by (distance, id).
  void k_nearest(const Point& q, std::size_t k, std::vector<Neighbor>& out) const {
    all_live(q, out);
    const std::size_t m = std::min(k, out.size());
    std::partial_sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(m), out.end(), before);
    out.resize(m);
  }

  /// Replaces out with every live point at distance <= radius (a true distance), in no order.
  void within(const Point& q, double radius, std::vector<Neighbor>& out) const {
    out.clear();
    for (std::size_t id = 0; id < points_.size(); ++id) {
      if (removed_[id] != 0) continue;
      const double d = metric_.distance(q, points_[id]);
      if (d <= radius) out.push_back(Neighbor{id, d});
    }
  }

  /// Sets the reach (region radius) of point id; see containing().
  void set_reach(std::size_t id, double r) {
    assert(id < reach_.size() && r >= 0.0);
    reach_[id] = r;
  }
  double reach(std::size_t id) const { return reach_[id]; }
  /// Replaces out with every live point whose reach holds q (distance <= reach), in no order.
  void containing(const Point& q, std::vector<Neighbor>& out) const {
    out.clear();
    for (std::size_t id = 0; id < points_.size(); ++id) {
      if (removed_[id] != 0) continue;
      const double d = metric_.distance(q, points_[id]);
      if (d <= reach_[id]) out.push_back(Neighbor{id, d});
    }
  }

 private:
  struct Before {
    bool operator()(const Neighbor& a, const Neighbor& b) const {
      return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
    }
  };
  static constexpr Before before{};
  void all_live(const Point& q, std::vector<Neighbor>& out) const {
    out.clear();
    for (std::size_t id = 0; id < points_.size(); ++id)
      if (removed_[id] == 0) out.push_back(Neighbor{id, metric_.distance(q, points_[id])});
  }

  Metric metric_;
  std::vector<Point> points_;
  std::vector<std::uint8_t> removed_;  // bytes, not vector<bool>: no bit twiddling in the scan
  std::vector<double> reach_;
  std::size_t live_ = 0;
};

}  // namespace rogue
