#pragma once
/// \file
/// KdTreeBase: the storage of a KdTree and everything that changes it: insert, lazy removal,
/// reaches, the median-split build and the partial rebuilds that keep the tree balanced. KdTree
/// (rogue/nn/kd_tree.hpp, which documents the public members and the design) derives from it and
/// adds the const queries. Internal: use KdTree.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "rogue/concepts/distance.hpp"
#include "rogue/nn/axis_wrap.hpp"

namespace rogue {
namespace detail {

/// Storage, insertion, removal and (re)building of KdTree<Point, Metric>.
template <class Point, class Metric>
requires AxisDecomposableDistance<Metric, Point>
class KdTreeBase {
 protected:
  static constexpr int dimension = Metric::dimension;
  // Scanning a contiguous bucket is cheaper than descending: measured with 3-D and 5-D points, 24
  // beat 8, 12 and 16 on nearest and radius queries by 10-30%, and 32 was no better while holding
  // more half-empty leaves.
  static constexpr std::size_t bucket_size = 24;

  explicit KdTreeBase(Metric metric) : metric_(std::move(metric)), axes_(metric_) {}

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
      root_ = take_slot(nodes_, free_nodes_);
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

  void reserve(std::size_t n) {
    points_.reserve(n);
    removed_.reserve(n);
    reach_.reserve(n);
    leaf_of_.reserve(n);
    nodes_.reserve(4 * n / bucket_size + 1);
  }

  std::size_t size() const { return live_; }
  bool empty() const { return live_ == 0; }
  const Point& point(std::size_t id) const {
    assert(id < points_.size());
    return points_[id];
  }
  const Metric& metric() const { return metric_; }
  std::size_t depth() const { return root_ == none ? 0 : subtree_depth(root_); }

  // Keeps Node::max_reach exact: raising a reach walks up while it raises the maximum; lowering
  // the largest reach of a leaf recomputes the leaf and walks up while the maximum changes.
  void set_reach(std::size_t id, double r) {
    assert(id < reach_.size() && r >= 0.0);
    const double old = reach_[id];
    reach_[id] = r;
    // A removed point may have left the tree in a rebuild, and then its leaf_of_ is stale.
    if (removed_[id] != 0) return;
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

  Point normalized(const Point& p) const { return axes_.normalized(p); }

  // The index of a free slot of pool (nodes_ or leaves_): the last one freed, else a new one.
  template <class Pool>
  static std::uint32_t take_slot(Pool& pool, std::vector<std::uint32_t>& free) {
    if (!free.empty()) {
      const std::uint32_t i = free.back();
      free.pop_back();
      return i;
    }
    pool.emplace_back();
    return static_cast<std::uint32_t>(pool.size() - 1);
  }

  // Makes node u a leaf holding scratch_[first, last), at most bucket_size entries.
  void make_leaf(std::uint32_t u, std::size_t first, std::size_t last) {
    const std::uint32_t l = take_slot(leaves_, free_leaves_);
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
      const double spread = (mx[j] - mn[j]) * (mx[j] - mn[j]) * axes_.scale[j];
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
    const std::uint32_t low = take_slot(nodes_, free_nodes_);
    const std::uint32_t high = take_slot(nodes_, free_nodes_);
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

  std::size_t subtree_depth(std::uint32_t u) const {
    const Node& n = nodes_[u];
    if (n.axis < 0) return 1;
    return 1 + std::max(subtree_depth(n.child[0]), subtree_depth(n.child[1]));
  }

  Metric metric_;
  AxisWrap<Metric> axes_;  // wrapped axes' ranges, padding and the axes' squared weights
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

}  // namespace detail
}  // namespace rogue
