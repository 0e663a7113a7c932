#pragma once
/// \file
/// A 3-D world (a bounding box and axis-aligned obstacle boxes), the sphere that is a flying
/// robot's collision shape, and the validity checker that plugs both into the planners.
///
/// As Dynobench's 3-D problems describe them (quimortiz/dynobench, `envs/quadrotor_v0/*.yaml`:
/// `environment: {min, max, obstacles: [{type: box, center, size}]}`, read by its
/// Problem::read_from_yaml and placed as FCL boxes by load_env, src/motions.cpp) and as its
/// Model_quad3d shapes its robot (src/quadrotor.cpp: an fcl::Sphere of radius `size[0]` at the
/// position).
///
/// Contact rule (as geometry.hpp's planar one): shapes are closed sets, so a sphere that touches a
/// box overlaps it.
///
/// The bounds, by default, bound each shape's centre, not the whole shape: Dynobench's planners
/// make the world's min and max the bounds of the position state (Model_robot::set_position_lb
/// and _ub; its checker, check_trajectory, sets none) and collide the shape with the obstacles
/// only, never with the border. Its problems rely on that: quadrotor_v0/empty_0_easy and
/// empty_1_easy start at z = 1 with a 0.25 m sphere in a world whose floor is z = 0.8.
/// `BoundsRule::whole_shape` asks for the whole sphere inside instead.
///
/// Few boxes (Dynobench's 3-D problems have at most four), so every query scans them all: no
/// broad phase.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <ranges>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rogue/base/finite.hpp"
#include "rogue/concepts/validity.hpp"

namespace rogue {

/// An axis-aligned box. `size` is the full extent along x, y and z (as in Dynobench), not half.
struct Box3 {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();

  Eigen::Vector3d lo() const { return center - 0.5 * size; }
  Eigen::Vector3d hi() const { return center + 0.5 * size; }
};

/// A placed sphere (a robot's collision shape at one state).
struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// The Euclidean distance from p to the closed box (0 when p is inside or on it).
inline double distance_to_box(const Eigen::Vector3d& p, const Box3& box) {
  const Eigen::Vector3d nearest = p.cwiseMax(box.lo()).cwiseMin(box.hi());
  return (p - nearest).norm();
}

/// Exact test: does the closed sphere overlap the closed box? (Touching counts.)
inline bool overlaps(const Sphere& sphere, const Box3& box) {
  const Eigen::Vector3d nearest = sphere.center.cwiseMax(box.lo()).cwiseMin(box.hi());
  return (sphere.center - nearest).squaredNorm() <= sphere.radius * sphere.radius;
}

/// The world box [min, max] and its obstacles (which may stick out of it). Immutable, so const
/// access from many threads needs no locks.
class BoxWorld3d {
 public:
  /// A world with no room: no point is inside it. Exists so that aggregates can hold a world.
  BoxWorld3d() = default;

  /// Throws std::invalid_argument unless the bounds are finite with min < max on every axis and
  /// every box has a finite centre and a finite positive size.
  BoxWorld3d(const Eigen::Vector3d& min, const Eigen::Vector3d& max, std::vector<Box3> boxes)
      : min_(min), max_(max), boxes_(std::move(boxes)) {
    if (!min_.allFinite() || !max_.allFinite() || !(min_.array() < max_.array()).all())
      throw std::invalid_argument("BoxWorld3d: bounds must be finite with min < max on every axis");
    for (std::size_t k = 0; k < boxes_.size(); ++k) {
      const Box3& b = boxes_[k];
      if (!b.center.allFinite() || !b.size.allFinite() || !(b.size.array() > 0.0).all())
        throw std::invalid_argument("BoxWorld3d: box " + std::to_string(k) +
                                    " must have a finite centre and a finite positive size");
    }
  }

  const Eigen::Vector3d& min() const { return min_; }
  const Eigen::Vector3d& max() const { return max_; }
  const std::vector<Box3>& boxes() const { return boxes_; }

  /// p lies in the closed world box. False for a NaN point.
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min_.array()).all() && (p.array() <= max_.array()).all();
  }
  /// The whole sphere lies in the closed world box.
  bool contains(const Sphere& s) const {
    return (s.center.array() - s.radius >= min_.array()).all() &&
           (s.center.array() + s.radius <= max_.array()).all();
  }
  /// The sphere overlaps some obstacle (bounds are not considered).
  bool collides(const Sphere& s) const {
    for (const Box3& b : boxes_)
      if (overlaps(s, b)) return true;
    return false;
  }
  /// The lowest index of a box the sphere overlaps, if any. For diagnostics.
  std::optional<std::size_t> first_collision(const Sphere& s) const {
    for (std::size_t k = 0; k < boxes_.size(); ++k)
      if (overlaps(s, boxes_[k])) return k;
    return std::nullopt;
  }
  /// The distance from the sphere's surface to the nearest obstacle: negative when the sphere
  /// reaches into one (down to -radius when its centre is inside), +inf without obstacles.
  /// Dynobench's checker accepts a penetration below its col_tol, 0.01 m.
  double clearance(const Sphere& s) const {
    double d = std::numeric_limits<double>::infinity();
    for (const Box3& b : boxes_) d = std::min(d, distance_to_box(s.center, b));
    return d - s.radius;
  }

 private:
  // Default: min above max, so contains() is false for every point.
  Eigen::Vector3d min_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_ = Eigen::Vector3d::Constant(-1.0);
  std::vector<Box3> boxes_;
};

/// What the world's bounds bound (see the file comment).
enum class BoundsRule {
  shape_centre,  ///< each shape's centre within [min, max] (Dynobench's position bounds)
  whole_shape,   ///< each whole shape within [min, max]
};

/// A system whose collision shapes at a state are spheres: `s.collision_shapes(x)` returns a
/// range of Sphere.
template <class S>
concept SphereShapedSystem = requires(const S& s, const typename S::State& x) {
  requires std::ranges::range<decltype(s.collision_shapes(x))>;
  requires std::convertible_to<std::ranges::range_reference_t<decltype(s.collision_shapes(x))>,
                               Sphere>;
};

/// The ValidityChecker (and MotionValidityChecker) for a sphere-shaped system in a BoxWorld3d: a
/// state is valid when all its entries are finite, its shapes meet the bounds rule and no shape
/// overlaps an obstacle. Copies share the (immutable) world.
///
/// `is_valid_motion(a, b)` moves each sphere's centre linearly from a to b. Why it is
/// conservative: cut the motion into k pieces, each of length at most d / k where d is the
/// longest centre displacement; every point of a piece lies within d / (2k) of one of its ends,
/// so checking the k + 1 ends with every radius grown by d / (2k) covers the whole sweep. k is the
/// smallest that keeps the growth at most `sweep_resolution` (2 cm unless set).
template <SphereShapedSystem S>
class BoxWorld3dValidity {
 public:
  using System = S;
  using State = typename S::State;

  /// Throws std::invalid_argument when `world` is null.
  BoxWorld3dValidity(std::shared_ptr<const BoxWorld3d> world, S system,
                     BoundsRule bounds = BoundsRule::shape_centre)
      : world_(std::move(world)), system_(std::move(system)), bounds_(bounds) {
    if (!world_) throw std::invalid_argument("BoxWorld3dValidity: world must not be null");
  }
  /// Takes the world by value and shares it between copies from then on.
  BoxWorld3dValidity(BoxWorld3d world, S system, BoundsRule bounds = BoundsRule::shape_centre)
      : BoxWorld3dValidity(std::make_shared<const BoxWorld3d>(std::move(world)), std::move(system),
                           bounds) {}

  bool is_valid(const State& x) const {
    if (!all_finite(x)) return false;
    for (const Sphere& s : system_.collision_shapes(x))
      if (!sphere_free(s, 0.0)) return false;
    return true;
  }

  /// The motion from a to b, sphere centres interpolated linearly, stays free (class comment).
  bool is_valid_motion(const State& a, const State& b) const {
    if (!all_finite(a) || !all_finite(b)) return false;
    // Held by value: a system that returns a std::array (Quad3d) costs no allocation here.
    const auto from = system_.collision_shapes(a);
    const auto to = system_.collision_shapes(b);
    if (std::ranges::distance(from) != std::ranges::distance(to))
      return false;  // not one body moving: nothing to sweep
    double d = 0.0;
    for (auto f = std::ranges::begin(from), t = std::ranges::begin(to); f != std::ranges::end(from);
         ++f, ++t)
      d = std::max(d, (Sphere(*t).center - Sphere(*f).center).norm());
    if (d == 0.0) return is_valid(b);
    const double pieces = std::ceil(d / (2.0 * sweep_resolution_));
    if (!(pieces < 1e6)) return false;  // a jump this long is not a motion between two steps
    const int k = std::max(1, static_cast<int>(pieces));
    const double growth = d / (2.0 * k);
    for (int j = 0; j <= k; ++j) {
      const double s = static_cast<double>(j) / k;
      for (auto f = std::ranges::begin(from), t = std::ranges::begin(to);
           f != std::ranges::end(from); ++f, ++t) {
        const Sphere sf(*f), st(*t);
        const Sphere between{sf.center + s * (st.center - sf.center),
                             sf.radius + s * (st.radius - sf.radius)};
        if (!sphere_free(between, growth)) return false;
      }
    }
    return true;
  }

  /// The largest radius growth is_valid_motion uses, m (> 0).
  void set_sweep_resolution(double metres) {
    if (!(metres > 0) || !std::isfinite(metres))
      throw std::invalid_argument("BoxWorld3dValidity: sweep resolution must be finite and > 0");
    sweep_resolution_ = metres;
  }
  double sweep_resolution() const { return sweep_resolution_; }

  const BoxWorld3d& world() const { return *world_; }
  const std::shared_ptr<const BoxWorld3d>& shared_world() const { return world_; }
  const S& system() const { return system_; }
  BoundsRule bounds_rule() const { return bounds_; }

 private:
  bool sphere_free(const Sphere& s, double growth) const {
    const Sphere grown{s.center, s.radius + growth};
    // The centre rule needs no growth: the swept centres lie on the segment between checked
    // centres, and the world box is convex.
    const bool inside =
        bounds_ == BoundsRule::shape_centre ? world_->contains(s.center) : world_->contains(grown);
    return inside && !world_->collides(grown);
  }

  std::shared_ptr<const BoxWorld3d> world_;
  S system_;
  BoundsRule bounds_;
  double sweep_resolution_ = 0.02;
};

namespace detail {
/// The least a SphereShapedSystem needs: one sphere at the state's point.
struct OneSphereArchetype {
  using State = Eigen::Vector3d;
  std::array<Sphere, 1> collision_shapes(const State& x) const { return {Sphere{x, 0.1}}; }
};
}  // namespace detail

static_assert(
    MotionValidityChecker<BoxWorld3dValidity<detail::OneSphereArchetype>, Eigen::Vector3d>);

}  // namespace rogue
