#pragma once
/// \file
/// A planar world (a bounding rectangle plus axis-aligned obstacle boxes) and the validity checker
/// that plugs it into the planners.
///
/// Why the care about speed: the propagator asks `is_free` at every integration step (0.1 s), so a
/// roadmap build or a benchmark run asks it millions of times. Each query places the footprint once
/// (one sin/cos), rejects by the world bounds, then tests only the boxes whose bounding box meets
/// the footprint's tight bounding box, which rejects almost every box with four comparisons before
/// the exact test. Worlds with many boxes add a uniform grid broad phase so that the cost of a
/// query depends on the boxes near the pose, not on how many there are (bench_collision: from 10
/// to 10^6 boxes at constant density).
///
/// A PlanarWorld is immutable after construction (the broad phase is built once), so const access
/// from many threads needs no locks. PlanarValidity shares one world between its copies.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rogue/base/finite.hpp"
#include "rogue/environment/geometry.hpp"

namespace rogue {

/// The world rectangle [min, max] and the obstacle boxes inside it (boxes may also stick out).
/// A pose is free when the whole footprint is inside the rectangle and overlaps no box; see
/// geometry.hpp for the contact rule (touching a box is a collision, touching the border is not).
class PlanarWorld {
 public:
  /// Worlds with at least this many boxes use the grid broad phase; fewer are scanned linearly,
  /// which is faster for a handful of boxes.
  static constexpr std::size_t grid_threshold = 24;

  /// A world with no room: every pose is outside it. Exists so that aggregates can hold a world.
  PlanarWorld() : PlanarWorld(Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), {}, false) {}

  /// Throws std::invalid_argument unless min < max on both axes, all numbers are finite and every
  /// box has a positive size.
  PlanarWorld(const Eigen::Vector2d& min, const Eigen::Vector2d& max, std::vector<Box> boxes)
      : PlanarWorld(min, max, std::move(boxes), true) {}

  const Eigen::Vector2d& min() const { return min_; }
  const Eigen::Vector2d& max() const { return max_; }
  const std::vector<Box>& boxes() const { return boxes_; }
  /// Whether queries go through the grid broad phase (boxes().size() >= grid_threshold).
  bool uses_grid() const { return !cell_start_.empty(); }

  /// The whole footprint at `pose` lies inside the world rectangle.
  bool in_bounds(const Footprint& footprint, const Pose2& pose) const {
    return detail::PlacedFootprint(footprint, pose).inside(min_.x(), min_.y(), max_.x(), max_.y());
  }

  /// Inside the bounds and overlapping no box. The hot path of every planner.
  bool is_free(const Footprint& footprint, const Pose2& pose) const {
    const detail::PlacedFootprint f(footprint, pose);
    if (!f.inside(min_.x(), min_.y(), max_.x(), max_.y())) return false;
    // Without a grid every box is in unsorted_; with one, only the boxes too large for it.
    for (const Aabb& b : unsorted_)
      if (f.overlaps(b.lx, b.ly, b.hx, b.hy)) return false;
    if (!uses_grid()) return true;
    const int i0 = cell_x(f.x - f.ex), i1 = cell_x(f.x + f.ex);
    const int j0 = cell_y(f.y - f.ey), j1 = cell_y(f.y + f.ey);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const std::size_t cell = cell_of(i, j);
        for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
          const Aabb& b = cell_items_[k];
          // A box spanning several visited cells is tested once: in the first visited cell it
          // covers (the lowest column and row of the overlap of the two cell ranges).
          if (i != std::max(i0, b.i0) || j != std::max(j0, b.j0)) continue;
          if (f.overlaps(b.lx, b.ly, b.hx, b.hy)) return false;
        }
      }
    }
    return true;
  }

  /// The lowest index of a box the footprint overlaps, if any (bounds are not considered). For
  /// diagnostics: a plain scan, not meant for the hot path.
  std::optional<std::size_t> first_collision(const Footprint& footprint, const Pose2& pose) const {
    const detail::PlacedFootprint f(footprint, pose);
    for (std::size_t k = 0; k < boxes_.size(); ++k) {
      const Eigen::Vector2d lo = boxes_[k].lo(), hi = boxes_[k].hi();
      if (f.overlaps(lo.x(), lo.y(), hi.x(), hi.y())) return k;
    }
    return std::nullopt;
  }

 private:
  // A box as its corners, with the first grid column and row it covers (grid worlds only).
  struct Aabb {
    double lx, ly, hx, hy;
    int i0, j0;
  };

  PlanarWorld(const Eigen::Vector2d& min, const Eigen::Vector2d& max, std::vector<Box> boxes,
              bool validate)
      : min_(min), max_(max), boxes_(std::move(boxes)) {
    if (validate) {
      if (!min_.allFinite() || !max_.allFinite() || !(min_.x() < max_.x()) ||
          !(min_.y() < max_.y()))
        throw std::invalid_argument(
            "PlanarWorld: bounds must be finite with min < max on both axes");
      for (std::size_t k = 0; k < boxes_.size(); ++k) {
        const Box& b = boxes_[k];
        if (!b.center.allFinite() || !b.size.allFinite() || !(b.size.x() > 0.0) ||
            !(b.size.y() > 0.0))
          throw std::invalid_argument("PlanarWorld: box " + std::to_string(k) +
                                      " must have a finite centre and a finite positive size");
      }
    }
    if (boxes_.size() >= grid_threshold) {
      build_grid();
    } else {
      for (const Box& b : boxes_) unsorted_.push_back(corners(b));
    }
  }

  static Aabb corners(const Box& b) {
    const Eigen::Vector2d lo = b.lo(), hi = b.hi();
    return {lo.x(), lo.y(), hi.x(), hi.y(), 0, 0};
  }

  // Cells are roughly square with about one box per cell on average, so a footprint of a box's
  // size visits a few cells holding a few boxes whatever the number of boxes; at most kMaxCells
  // of them (16 MB of offsets). Each cell holds copies of its boxes' corners, contiguous, so a
  // query reads one or two cache lines per cell rather than one per box. A box that would cover
  // more than kMaxCellsPerBox cells (a wall across much of the world) is kept apart in unsorted_
  // and tested by every query instead: copied into each of its cells, a few such boxes would
  // outweigh all the others.
  static constexpr std::size_t kMaxCells = std::size_t{1} << 22;
  static constexpr std::size_t kMaxCellsPerBox = 256;

  void build_grid() {
    const double w = max_.x() - min_.x(), h = max_.y() - min_.y();
    const double n = static_cast<double>(std::min(boxes_.size(), kMaxCells));
    const double side = std::sqrt(w * h / n);
    const double fx = std::clamp(std::ceil(w / side), 1.0, n);
    const double fy = std::clamp(std::ceil(h / side), 1.0, std::floor(kMaxCells / fx));
    nx_ = static_cast<int>(fx);
    ny_ = static_cast<int>(fy);
    inv_cell_w_ = nx_ / w;
    inv_cell_h_ = ny_ / h;
    const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);

    // Counting sort into a compressed row layout: cell c holds items [start[c], start[c + 1]).
    struct Cover {
      Aabb box;
      int i1, j1;
      bool large;
    };
    std::vector<Cover> cover;
    cover.reserve(boxes_.size());
    std::vector<std::uint64_t> count(cells + 1, 0);
    for (const Box& box : boxes_) {
      Aabb b = corners(box);
      b.i0 = cell_x(b.lx);
      b.j0 = cell_y(b.ly);
      const int i1 = cell_x(b.hx), j1 = cell_y(b.hy);
      const bool large =
          static_cast<std::size_t>(i1 - b.i0 + 1) * static_cast<std::size_t>(j1 - b.j0 + 1) >
          kMaxCellsPerBox;
      cover.push_back({b, i1, j1, large});
      if (large) {
        unsorted_.push_back(b);
        continue;
      }
      for (int j = b.j0; j <= j1; ++j)
        for (int i = b.i0; i <= i1; ++i) ++count[cell_of(i, j) + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
    if (count[cells] > std::numeric_limits<std::uint32_t>::max())
      throw std::length_error("PlanarWorld: too many boxes for the grid broad phase");
    cell_start_.assign(count.begin(), count.end());
    cell_items_.resize(count[cells]);
    std::vector<std::uint32_t> next(cell_start_.begin(), cell_start_.end() - 1);
    for (const Cover& c : cover) {
      if (c.large) continue;
      for (int j = c.box.j0; j <= c.j1; ++j)
        for (int i = c.box.i0; i <= c.i1; ++i) cell_items_[next[cell_of(i, j)]++] = c.box;
    }
  }

  std::size_t cell_of(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(i);
  }

  // Monotone in v and clamped to the grid: every box and query goes through the same map, which is
  // what makes the "first visited cell" deduplication exact. Clamped before the cast, so a box far
  // outside the world cannot overflow the int.
  static int cell_index(double v, double origin, double inv_cell, int cells) {
    const double t = std::floor((v - origin) * inv_cell);
    if (!(t > 0.0)) return 0;
    return t >= cells - 1 ? cells - 1 : static_cast<int>(t);
  }
  int cell_x(double v) const { return cell_index(v, min_.x(), inv_cell_w_, nx_); }
  int cell_y(double v) const { return cell_index(v, min_.y(), inv_cell_h_, ny_); }

  Eigen::Vector2d min_, max_;
  std::vector<Box> boxes_;
  std::vector<Aabb> unsorted_;  // every box without a grid; the boxes too large for it with one
  int nx_ = 0, ny_ = 0;
  double inv_cell_w_ = 0.0, inv_cell_h_ = 0.0;
  std::vector<std::uint32_t> cell_start_;  // empty when the world does not use the grid
  std::vector<Aabb> cell_items_;           // each cell's boxes, cell after cell
};

/// The ValidityChecker for a system moving in a PlanarWorld: a state is valid when all its
/// coordinates are finite and its footprint, placed at `system.to_config(x)` = (x, y, heading), is
/// free. Copies share the (immutable) world, so copying is cheap and each thread may use its own
/// copy without locks.
///
/// It is also a MotionValidityChecker (for SweptPropagator): `is_valid_motion(a, b)` checks the
/// footprint swept while the pose moves linearly from a's to b's (heading the short way round).
/// Why it is conservative: a footprint point at most R = bounding_radius() from the centre moves
/// at most d = |p_b - p_a| + R |theta_b - theta_a| along that motion, so cutting it into k pieces
/// and checking the k + 1 poses with the footprint inflated by d / (2k) covers every point of
/// every piece (each lies within d / (2k) of one of its piece's ends). k is the smallest that
/// keeps the inflation at most `sweep_resolution` (2 cm unless set): smaller is tighter and
/// slower.
template <class S>
requires requires(const S& s, const typename S::State& x) {
  { s.to_config(x) } -> std::convertible_to<Eigen::Vector3d>;
}
class PlanarValidity {
 public:
  using System = S;
  using State = typename S::State;

  /// Throws std::invalid_argument when `world` is null.
  PlanarValidity(std::shared_ptr<const PlanarWorld> world, Footprint footprint, S system)
      : world_(std::move(world)), footprint_(footprint), system_(std::move(system)) {
    if (!world_) throw std::invalid_argument("PlanarValidity: world must not be null");
  }
  /// Takes the world by value and shares it between copies from then on.
  PlanarValidity(PlanarWorld world, Footprint footprint, S system)
      : PlanarValidity(std::make_shared<const PlanarWorld>(std::move(world)), footprint,
                       std::move(system)) {}

  bool is_valid(const State& x) const {
    if (!all_finite(x)) return false;
    const Eigen::Vector3d q = system_.to_config(x);
    return world_->is_free(footprint_, Pose2{q[0], q[1], q[2]});
  }

  /// The motion from a to b, poses interpolated linearly, stays free (see the class comment).
  bool is_valid_motion(const State& a, const State& b) const {
    if (!all_finite(a) || !all_finite(b)) return false;
    const Eigen::Vector3d qa = system_.to_config(a), qb = system_.to_config(b);
    const double turn = std::remainder(qb[2] - qa[2], 2.0 * std::numbers::pi);
    const double d =
        std::hypot(qb[0] - qa[0], qb[1] - qa[1]) + footprint_.bounding_radius() * std::abs(turn);
    if (d == 0.0) return world_->is_free(footprint_, Pose2{qb[0], qb[1], qb[2]});
    const double pieces = std::ceil(d / (2.0 * sweep_resolution_));
    if (!(pieces < 1e6)) return false;  // a jump this long is not a motion between two steps
    const int k = std::max(1, static_cast<int>(pieces));
    const Footprint grown = footprint_.inflated(d / (2.0 * k));
    for (int i = 0; i <= k; ++i) {
      const double t = static_cast<double>(i) / k;
      const Pose2 p{qa[0] + t * (qb[0] - qa[0]), qa[1] + t * (qb[1] - qa[1]), qa[2] + t * turn};
      if (!world_->is_free(grown, p)) return false;
    }
    return true;
  }

  /// The largest inflation is_valid_motion uses, m (> 0).
  void set_sweep_resolution(double metres) {
    if (!(metres > 0) || !std::isfinite(metres))
      throw std::invalid_argument("PlanarValidity: sweep resolution must be finite and > 0");
    sweep_resolution_ = metres;
  }
  double sweep_resolution() const { return sweep_resolution_; }

  const PlanarWorld& world() const { return *world_; }
  const std::shared_ptr<const PlanarWorld>& shared_world() const { return world_; }
  const Footprint& footprint() const { return footprint_; }
  const S& system() const { return system_; }

 private:
  std::shared_ptr<const PlanarWorld> world_;
  Footprint footprint_;
  S system_;
  double sweep_resolution_ = 0.02;
};

}  // namespace rogue
