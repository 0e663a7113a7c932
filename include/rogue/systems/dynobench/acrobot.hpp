#pragma once
/// \file
/// Dynobench's acrobot `acrobot_v0` (quimortiz/dynobench: models/acrobot_v0.yaml,
/// include/dynobench/acrobot.hpp, src/acrobot.cpp), re-implemented from its equations.
///
/// Two links hang from a fixed pivot at the origin; the torque acts at the elbow only. State
/// (q1, q2, q1', q2'): the first link's angle from straight down (counter-clockwise), the second's
/// relative to the first, and their rates; control: the elbow torque u, N m. The equations are
/// the classic manipulator form (Spong; Tedrake's Underactuated Robotics), with I1, I2 the links'
/// inertias about their own pivots and lc1, lc2 the distances from the pivots to their centres of
/// mass. With h = m2 l1 lc2:
///
///   M = [[I1 + I2 + m2 l1^2 + 2 h cos q2,  I2 + h cos q2],
///        [I2 + h cos q2,                    I2          ]]
///   M q'' = [ h sin q2 (2 q1' q2' + q2'^2) - g (m1 lc1 + m2 l1) sin q1 - g m2 lc2 sin(q1 + q2),
///            -h sin q2 q1'^2 - g m2 lc2 sin(q1 + q2) + u ]
///
/// solved in closed form (det M = I2 (I1 + m2 l1^2) - (h cos q2)^2 > 0). One step is explicit
/// Euler, then q1 and q2 wrapped to [-pi, pi) (Dynobench's state space R^2 x SO(2)^2). No
/// clamping: |q1'|, |q2'| <= max_angular_vel are constraints (state_in_bounds), |u| <= max_torque
/// the control box.
///
/// Dynobench's reader takes no `dt` for the acrobot: its step is always 0.01 s.
///
/// Collision shapes, as Dynobench places them: each link is a box as long as the link and 0.1 m
/// wide, along the link, CENTRED AT THE LINK'S CENTRE OF MASS (lc1, lc2 from its pivot; the
/// middle of the link only because the shipped model has lc = l / 2): link 1 at
/// lc1 (sin q1, -cos q1), link 2 at the elbow l1 (sin q1, -cos q1) plus lc2 (sin(q1 + q2),
/// -cos(q1 + q2)), headings q1 - pi/2 and q1 + q2 - pi/2.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rogue/base/angles.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/environment/geometry.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/dynobench/planar_shapes.hpp"

namespace rogue {

/// The parameters of models/acrobot_v0.yaml (the defaults are that file's values; Dynobench's C++
/// defaults have I1 = I2 = 1/3 exactly where the file has 0.33333).
struct AcrobotParams {
  std::string name = "acrobot_v0";
  double l1 = 1.0;               ///< first link's length, m
  double l2 = 1.0;               ///< second link's length, m
  double lc1 = 0.5;              ///< pivot to the first link's centre of mass, m
  double lc2 = 0.5;              ///< elbow to the second link's centre of mass, m
  double m1 = 1.0;               ///< kg
  double m2 = 1.0;               ///< kg
  double I1 = 0.33333;           ///< first link's inertia about the pivot, kg m^2
  double I2 = 0.33333;           ///< second link's inertia about the elbow, kg m^2
  double gravity = 9.81;         ///< g, m/s^2: Dynobench's constant, not a key of its model file
  double max_angular_vel = 8.0;  ///< |q1'|, |q2'| bound, rad/s
  /// Dynobench's lower_bound_time heuristic only, rad/s^2.
  double max_angular_acc = 10.0;
  double max_torque = 10.0;  ///< |u| bound, N m
  /// Width of both links' collision boxes, m. Dynobench hard-codes it (no key).
  double link_width = 0.1;
  /// Dynobench's distance: q1, q2, the velocity vector (see AcrobotDistance).
  std::array<double, 3> distance_weights{0.5, 0.5, 0.2};
  double time_step = 0.01;  ///< s (Dynobench's fixed acrobot step)

  /// Throws std::invalid_argument naming the first bad parameter.
  void validate() const {
    auto positive = [&](double v, const std::string& what) {
      checked(v, kPositive, name + ": " + what);
    };
    auto non_negative = [&](double v, const std::string& what) {
      checked(v, kNonNegative, name + ": " + what);
    };
    positive(l1, "l1");
    positive(l2, "l2");
    non_negative(lc1, "lc1");
    non_negative(lc2, "lc2");
    positive(m1, "m1");
    positive(m2, "m2");
    positive(I1, "I1");
    positive(I2, "I2");
    non_negative(gravity, "gravity");
    positive(max_angular_vel, "max_angular_vel");
    positive(max_angular_acc, "max_angular_acc");
    positive(max_torque, "max_torque");
    positive(link_width, "link_width");
    for (std::size_t i = 0; i < distance_weights.size(); ++i)
      non_negative(distance_weights[i], "distance_weights[" + std::to_string(i) + "]");
    positive(time_step, "time_step");
    // A link's inertia about its pivot is at least m lc^2 (parallel axes). That keeps the mass
    // matrix positive definite everywhere: det M = I2 I1 + m2 l1^2 (I2 - m2 lc2^2 cos^2 q2)
    // >= I1 I2 > 0. Dynobench checks nothing; smaller values are a typo (inertia about the
    // centre of mass, say) that would make the step divide by (nearly) zero.
    if (!(I1 >= m1 * lc1 * lc1) || !(I2 >= m2 * lc2 * lc2))
      throw std::invalid_argument(name +
                                  ": I1 >= m1 lc1^2 and I2 >= m2 lc2^2 (inertias about the "
                                  "pivots) expected, got I1 = " +
                                  detail::format_double(I1) +
                                  ", I2 = " + detail::format_double(I2));
  }
};

/// Dynobench's acrobot state distance (Model_acrobot::distance): w0 |q1 - q1'| + w1 |q2 - q2'|
/// (angles the shortest way round) + w2 |(q1', q2') - (q1', q2')'|, the last a Euclidean norm.
class AcrobotDistance {
 public:
  using State = Eigen::Vector4d;
  AcrobotDistance() = default;
  /// Throws std::invalid_argument for a negative or non-finite weight.
  explicit AcrobotDistance(const std::array<double, 3>& weights) : w_(weights) {
    for (double w : w_) checked(w, kNonNegative, "AcrobotDistance: weight");
  }
  double distance(const State& a, const State& b) const {
    const double d1 = a[2] - b[2], d2 = a[3] - b[3];
    return w_[0] * std::abs(angle_difference(a[0], b[0])) +
           w_[1] * std::abs(angle_difference(a[1], b[1])) + w_[2] * std::sqrt(d1 * d1 + d2 * d2);
  }
  const std::array<double, 3>& weights() const { return w_; }

 private:
  std::array<double, 3> w_{0.5, 0.5, 0.2};
};

static_assert(Distance<AcrobotDistance, AcrobotDistance::State>);

class Acrobot {
 public:
  using State = Eigen::Vector4d;                ///< q1, q2, q1', q2'
  using Control = Eigen::Matrix<double, 1, 1>;  ///< elbow torque, N m
  using Config = Eigen::Vector2d;               ///< q1, q2

  explicit Acrobot(AcrobotParams p = {}) : p_(std::move(p)) { p_.validate(); }

  const AcrobotParams& params() const { return p_; }
  std::string_view name() const { return p_.name; }
  /// Every parameter, for roadmap fingerprints and reports.
  std::string describe() const {
    char b[400];
    std::snprintf(b, sizeof b,
                  "%s l1=%g l2=%g lc1=%g lc2=%g m1=%g m2=%g I1=%g I2=%g g=%g max_w=%g "
                  "max_angular_acc=%g max_torque=%g link_width=%g weights=%g,%g,%g dt=%g",
                  p_.name.c_str(), p_.l1, p_.l2, p_.lc1, p_.lc2, p_.m1, p_.m2, p_.I1, p_.I2,
                  p_.gravity, p_.max_angular_vel, p_.max_angular_acc, p_.max_torque, p_.link_width,
                  p_.distance_weights[0], p_.distance_weights[1], p_.distance_weights[2],
                  p_.time_step);
    return b;
  }
  double time_step() const { return p_.time_step; }

  /// The time derivative of the state (Dynobench's calcV; see the file comment).
  State derivative(const State& x, const Control& u) const {
    const double g = p_.gravity, l1 = p_.l1, lc1 = p_.lc1, lc2 = p_.lc2, m1 = p_.m1, m2 = p_.m2;
    const double q1 = x[0], q2 = x[1], w1 = x[2], w2 = x[3];
    const double h = m2 * l1 * lc2;
    const double s1 = std::sin(q1), s2 = std::sin(q2), c2 = std::cos(q2), s12 = std::sin(q1 + q2);
    const double m11 = p_.I1 + p_.I2 + m2 * l1 * l1 + 2.0 * h * c2;
    const double m12 = p_.I2 + h * c2;
    const double m22 = p_.I2;
    // Coriolis, centrifugal and gravity terms moved to the right-hand side, plus the torque.
    const double gravity2 = g * m2 * lc2 * s12;
    const double rhs1 =
        h * s2 * (2.0 * w1 * w2 + w2 * w2) - g * (m1 * lc1 + m2 * l1) * s1 - gravity2;
    const double rhs2 = -h * s2 * w1 * w1 - gravity2 + u[0];
    const double det = m22 * (p_.I1 + m2 * l1 * l1) - h * h * c2 * c2;  // m11 m22 - m12^2
    State v;
    v << w1, w2, (m22 * rhs1 - m12 * rhs2) / det, (m11 * rhs2 - m12 * rhs1) / det;
    return v;
  }

  /// Explicit Euler, both joint angles wrapped (see the file comment).
  State step(const State& x, const Control& u, double dt) const {
    State n = x + derivative(x, u) * dt;
    n[0] = wrap_angle(n[0]);
    n[1] = wrap_angle(n[1]);
    return n;
  }

  /// How far x is outside Dynobench's x_lb / x_ub, the joint rates' bounds (0 inside; NaN for a
  /// NaN rate): Dynobench's x_bound_distance. The angles are free, and Dynobench gives the
  /// acrobot no position bounds (it ignores the world's rectangle).
  double state_bound_violation(const State& x) const {
    return detail::largest_excess(
        {std::abs(x[2]) - p_.max_angular_vel, std::abs(x[3]) - p_.max_angular_vel});
  }
  /// Within the joint-rate bounds up to 1e-9 (rounding only).
  bool state_in_bounds(const State& x) const { return state_bound_violation(x) <= 1e-9; }

  /// Both joint angles wrap.
  static constexpr std::array<int, 2> angle_components() { return {0, 1}; }
  Config to_config(const State& x) const { return Config(x[0], x[1]); }
  /// At rest.
  State from_config(const Config& q) const {
    return State(wrap_angle(q[0]), wrap_angle(q[1]), 0.0, 0.0);
  }

  Control sample_control(Rng& rng) const {
    return Control(rng.uniform(-p_.max_torque, p_.max_torque));
  }
  bool control_in_bounds(const Control& u) const {
    constexpr double tol = 1e-9;
    return std::isfinite(u[0]) && std::abs(u[0]) <= p_.max_torque + tol;
  }
  Control clamp_control(const Control& u) const {
    return Control(std::clamp(u[0], -p_.max_torque, p_.max_torque));
  }
  /// The configuration q with joint rates uniform within their bounds.
  State sample_state(const Config& q, Rng& rng) const {
    State x = from_config(q);
    x[2] = rng.uniform(-p_.max_angular_vel, p_.max_angular_vel);
    x[3] = rng.uniform(-p_.max_angular_vel, p_.max_angular_vel);
    return x;
  }

  /// rad/s in the config metric (both joints, unit weights): |q1'|, |q2'| <= max_angular_vel in
  /// every admissible state.
  double max_speed() const { return std::sqrt(2.0) * p_.max_angular_vel; }

  /// Tree metric: the shipped distance weights as a weighted Euclidean norm.
  WeightedMetric<4> state_metric() const {
    return WeightedMetric<4>({0.5, 0.5, 0.2, 0.2}, {true, true, false, false});
  }
  /// The torus of joint angles, radians (both wrapped, unit weights).
  WeightedMetric<2> config_metric() const { return WeightedMetric<2>({1.0, 1.0}, {true, true}); }
  /// Dynobench's own distance with this model's weights.
  AcrobotDistance dynobench_distance() const { return AcrobotDistance(p_.distance_weights); }

  /// The elbow's position, m (the pivot is the origin).
  Eigen::Vector2d elbow(const State& x) const {
    return p_.l1 * Eigen::Vector2d(std::sin(x[0]), -std::cos(x[0]));
  }
  /// The second link's free end, m.
  Eigen::Vector2d tip(const State& x) const {
    return elbow(x) + p_.l2 * Eigen::Vector2d(std::sin(x[0] + x[1]), -std::cos(x[0] + x[1]));
  }

  /// [0] link 1, [1] link 2: boxes along the links, centred at their centres of mass (see the
  /// file comment).
  std::array<PlacedShape, 2> collision_shapes(const State& x) const {
    const double a1 = x[0], a12 = x[0] + x[1];
    const Eigen::Vector2d c1 = p_.lc1 * Eigen::Vector2d(std::sin(a1), -std::cos(a1));
    const Eigen::Vector2d c2 = elbow(x) + p_.lc2 * Eigen::Vector2d(std::sin(a12), -std::cos(a12));
    constexpr double quarter = std::numbers::pi / 2;
    return {{{Footprint::rectangle(p_.l1, p_.link_width), Pose2{c1.x(), c1.y(), a1 - quarter}},
             {Footprint::rectangle(p_.l2, p_.link_width), Pose2{c2.x(), c2.y(), a12 - quarter}}}};
  }

  static constexpr std::array<Component, 4> state_components() {
    return {{{"q1", "rad"}, {"q2", "rad"}, {"q1_rate", "rad/s"}, {"q2_rate", "rad/s"}}};
  }
  static constexpr std::array<Component, 1> control_components() { return {{{"torque", "N m"}}}; }

 private:
  AcrobotParams p_;
};

static_assert(System<Acrobot>);

}  // namespace rogue
