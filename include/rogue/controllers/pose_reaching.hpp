#pragma once
/// \file
/// Analytic pose-reaching controller for the second-order Unicycle and the Car.
///
/// Two layers:
/// 1. The polar-coordinate law (Astolfi; Siegwart & Nourbakhsh): with rho the distance to the goal
///    position, alpha the bearing of the goal from the heading and beta the goal heading relative
///    to the line to the goal, v = k_rho rho and omega = k_alpha alpha + k_beta beta. It is locally
///    exponentially stable for k_rho > 0, k_beta < 0, k_alpha - k_rho > 0. With `allow_reverse`, a
///    goal behind the robot is approached backwards (the same law on the reversed heading).
/// 2. Velocity tracking: both systems are second order (their controls are accelerations), and the
///    rollout HOLDS each control for a whole control period. So the acceleration is the one that
///    reaches the commanded velocity exactly at the end of the period, then projected onto the
///    admissible set with the system's clamp_control: a held control never drives a velocity past
///    its target, and the result is always within bounds.
///
/// Refinements the plain law needs under held controls and bounded accelerations (each tuned, see
/// PoseReachingParams): the law is evaluated at the pose predicted `lookahead` ahead; a robot
/// keeps its direction of travel within a hysteresis band; near the goal position the law fades
/// into turning to the goal heading; the velocity command saturates by one common factor (path
/// curvature kept); the car slows while its steering catches up.
///
/// Measured (test "pose_reaching: success rates for random goals 1 to 5 m away" in
/// tests/test_pose_reaching.cpp, run with -s to print): rollouts from rest at the origin toward
/// 1000 goals at distance U(1, 5) m, bearing and heading uniform, empty world, reached = inside
/// eps = 0.5 in se2_metric(1.0, 0.5), each system's default preset, tracking_period equal to the
/// control period.
///
///   system (preset)            period   T_max 10 s   T_max 20 s
///   treaded                    1 s      77.7%        98.9%
///   treaded                    0.5 s    80.4%        99.9%
///   unicycle2                  1 s      67.3%       100.0%
///   unicycle2                  0.5 s    65.8%       100.0%
///   car                        1 s      77.7%        98.1%
///   car                        0.5 s    74.6%        98.8%
///   car, goal ahead (< 90 deg) 1 s      90.3%        97.8%
///   car, goal behind           1 s      64.1%        97.3%
///   car with reverse on        1 s      55.0%        82.2%   (goals behind: 17.3%, 65.1%)
///
/// T_max = 10 s is tight by physics, not only by the law: the treaded vehicle needs 3.5 s to reach
/// 0.7 m/s and about 8 s for 4.5 m in a straight line; unicycle2 (0.5 m/s) about 10 s. Nearly all
/// the failures at 20 s are close goals (1 to 2 m) with a heading across the line to them, around
/// which the robot orbits: its turn rate builds up faster than the 1 s hold lets it brake. Without
/// the lookahead the treaded vehicle reaches 40% / 68% (10 s / 20 s), and without the car's
/// steering slowdown the car 73% / 95%.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <concepts>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "rogue/base/angles.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/systems/car.hpp"
#include "rogue/systems/unicycle.hpp"

namespace rogue {

/// Gains and options of PoseReaching. A default-constructed value is the unicycle preset; use
/// `car()` for the Car (PoseReaching picks the right preset when given no parameters). The
/// defaults were tuned for the paper's setting (eps = 0.5 in se2_metric(1.0, 0.5), control period
/// 1 s, start at rest); the file comment says what they achieve.
struct PoseReachingParams {
  double k_rho = 0.7;         ///< speed per metre of distance, 1/s (> 0)
  double k_alpha = 3.0;       ///< turn rate per radian of bearing, 1/s (> k_rho)
  double k_beta = -0.7;       ///< turn rate per radian of goal heading off the line, 1/s (< 0)
  bool allow_reverse = true;  ///< approach a goal behind the robot backwards
  /// Bearing margin, rad, by which a robot already moving one way keeps going that way: without
  /// it a goal near abeam flips the direction at every query, and the robot only brakes.
  double reverse_hysteresis = 0.8;
  /// Time over which the acceleration controls reach the commanded velocities, s. Set it to the
  /// rollout's control period: a shorter one overshoots under a held control, a longer one lags.
  double tracking_period = 1.0;
  /// The law is evaluated at the pose predicted this far ahead, s, at the current velocities.
  /// The velocities lag their commands by about a tracking period; looking ahead damps the
  /// resulting overshoot (treaded, 1 s period: 78% of the goals reached in 10 s instead of 40%).
  double lookahead = 0.5;
  /// Within this distance of the goal position, m, the law fades into turning toward the goal
  /// heading: the line to the goal is ill-defined there.
  double blend_radius = 0.1;
  /// Car only: the commanded speed is divided by 1 + steering_slowdown * |phi_cmd - phi| (rad).
  /// The steering angle moves at a bounded rate, so a fast car overshoots every turn and can
  /// circle a nearby goal for ever; slowing while the wheels catch up prevents that.
  double steering_slowdown = 1.5;

  /// The unicycle preset (both the treaded and the unicycle2 vehicles): the defaults.
  static PoseReachingParams unicycle() { return {}; }
  /// The car preset: forwards only (reversing at 0.2 m/s is slower than looping round: 17%
  /// instead of 64% of the goals behind reached in 10 s) and a little faster on approach.
  static PoseReachingParams car() {
    PoseReachingParams p;
    p.k_rho = 1.0;
    p.allow_reverse = false;
    return p;
  }

  /// Throws std::invalid_argument naming the first parameter out of range
  /// ("PoseReachingParams.k_rho: expected a number > 0, got 0").
  void validate() const {
    auto check = [](double v, const NumberRule& rule, const char* field) {
      checked(v, rule, std::string("PoseReachingParams.") + field);
    };
    check(k_rho, kPositive, "k_rho");
    check(k_beta, {.max = 0, .max_exclusive = true}, "k_beta");
    check(k_alpha, {.min = k_rho, .min_exclusive = true}, "k_alpha (> k_rho)");
    check(reverse_hysteresis, {.min = 0, .max = std::numbers::pi / 2, .max_exclusive = true},
          "reverse_hysteresis");
    check(tracking_period, kPositive, "tracking_period");
    check(lookahead, kNonNegative, "lookahead");
    check(blend_radius, kNonNegative, "blend_radius");
    check(steering_slowdown, kNonNegative, "steering_slowdown");
  }
};

/// The preset PoseReaching uses for a system when given no parameters.
inline PoseReachingParams default_pose_reaching_params(const Unicycle&) {
  return PoseReachingParams::unicycle();
}
/// \copydoc default_pose_reaching_params(const Unicycle&)
inline PoseReachingParams default_pose_reaching_params(const Car&) {
  return PoseReachingParams::car();
}

/// The goal seen from a pose in polar coordinates (angles in [-pi, pi)).
struct PolarError {
  double rho = 0.0;    ///< distance to the goal position
  double alpha = 0.0;  ///< bearing of the goal position from the (possibly reversed) heading
  double beta = 0.0;   ///< goal heading relative to the line to the goal
};

/// A velocity command (forward speed, turn rate), before saturation.
struct VelocityCommand {
  double v = 0.0;
  double omega = 0.0;
};

/// Polar error of goal pose q from pose (x, y, theta); `reverse` measures both angles for a
/// robot that drives backwards (heading and goal heading turned by pi).
inline PolarError polar_error(double x, double y, double theta, const Eigen::Vector3d& q,
                              bool reverse, double blend_radius) {
  const double flip = reverse ? std::numbers::pi : 0.0;
  const double heading = wrap_angle(theta + flip);
  const double goal_heading = wrap_angle(q[2] + flip);
  PolarError e;
  e.rho = std::hypot(q[0] - x, q[1] - y);
  const double heading_error = angle_difference(goal_heading, heading);
  if (e.rho < 1e-9) {  // no line to the goal: turn to its heading
    e.alpha = heading_error;
    return e;
  }
  const double line = std::atan2(q[1] - y, q[0] - x);
  e.alpha = angle_difference(line, heading);
  e.beta = angle_difference(goal_heading, line);
  if (e.rho < blend_radius) {
    // Near the goal position the line to it swings with every centimetre, and the beta term
    // (whose sign is only right at a distance) fights the heading: fade both into the plain
    // heading error, which k_alpha then turns out.
    const double w = e.rho / blend_radius;
    e.alpha = w * e.alpha + (1.0 - w) * heading_error;
    e.beta *= w;
  }
  return e;
}

/// The polar law at pose (x, y, theta) moving at forward speed v toward goal q, direction chosen
/// (forward, or backward when allowed and the goal is behind, with hysteresis on the current
/// direction of travel).
inline VelocityCommand polar_law(double x, double y, double theta, double v,
                                 const Eigen::Vector3d& q, const PoseReachingParams& p) {
  bool reverse = false;
  if (p.allow_reverse) {
    const PolarError fwd = polar_error(x, y, theta, q, false, p.blend_radius);
    // Keep the current direction of travel unless the goal is clearly on the other side.
    const double limit_fwd = std::numbers::pi / 2 + (v > 1e-6 ? p.reverse_hysteresis : 0.0) -
                             (v < -1e-6 ? p.reverse_hysteresis : 0.0);
    reverse = std::abs(fwd.alpha) > limit_fwd;
  }
  const PolarError e = polar_error(x, y, theta, q, reverse, p.blend_radius);
  const double sign = reverse ? -1.0 : 1.0;
  return {sign * p.k_rho * e.rho, p.k_alpha * e.alpha + p.k_beta * e.beta};
}

/// Pose-reaching feedback law for Unicycle (both presets) and Car; models rogue::Controller.
/// Stateless apart from its gains and a copy of the system (for its bounds), so copies are
/// independent and can run on separate threads.
template <class S>
requires std::same_as<S, Unicycle> || std::same_as<S, Car>
class PoseReaching {
 public:
  using System = S;
  using State = typename S::State;
  using Control = typename S::Control;
  using Config = typename S::Config;

  /// With the system's preset (default_pose_reaching_params).
  explicit PoseReaching(S system) : PoseReaching(system, default_pose_reaching_params(system)) {}
  /// With explicit parameters; throws std::invalid_argument if they are out of range.
  PoseReaching(S system, PoseReachingParams p) : system_(std::move(system)), p_(p) {
    p_.validate();
  }

  /// The control toward goal configuration q from state x; always within the system's bounds.
  Control control(const State& x, const Config& q) const {
    if constexpr (std::same_as<S, Unicycle>)
      return unicycle_control(x, q);
    else
      return car_control(x, q);
  }

  /// Short name for reports.
  static constexpr std::string_view name() { return "pose_reaching"; }
  /// Name and every parameter, for fingerprints: equal strings mean equal behaviour on the same
  /// system.
  std::string describe() const {
    std::string s(name());
    auto add = [&s](const char* key, double v) {
      char buf[32];
      const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
      s += ' ';
      s += key;
      s += '=';
      s.append(buf, res.ptr);
    };
    add("k_rho", p_.k_rho);
    add("k_alpha", p_.k_alpha);
    add("k_beta", p_.k_beta);
    s += p_.allow_reverse ? " reverse=1" : " reverse=0";
    add("hysteresis", p_.reverse_hysteresis);
    add("tracking_period", p_.tracking_period);
    add("lookahead", p_.lookahead);
    add("blend_radius", p_.blend_radius);
    if constexpr (std::same_as<S, Car>) add("steering_slowdown", p_.steering_slowdown);
    return s;
  }

  const PoseReachingParams& params() const { return p_; }
  const S& system() const { return system_; }

 private:
  Control unicycle_control(const State& x, const Config& q) const {
    const auto& sp = system_.params();
    const auto pose = predict(x[0], x[1], x[2], x[3], x[4]);
    VelocityCommand c = polar_law(pose[0], pose[1], pose[2], x[3], q, p_);
    // Saturate by one common factor, which keeps the commanded path curvature omega / v.
    double scale = 1.0;
    if (sp.limits == UnicycleParams::LimitModel::body) {
      if (std::abs(c.v) > sp.max_speed) scale = std::min(scale, sp.max_speed / std::abs(c.v));
      if (std::abs(c.omega) > sp.max_turn_rate)
        scale = std::min(scale, sp.max_turn_rate / std::abs(c.omega));
    } else {
      // Wheel speeds v -+ omega b/2 within +-max_wheel_speed: |v| + |omega| b/2 <= max.
      const double wheel = std::abs(c.v) + 0.5 * sp.track_width * std::abs(c.omega);
      if (wheel > sp.max_wheel_speed) scale = sp.max_wheel_speed / wheel;
    }
    c.v *= scale;
    c.omega *= scale;
    const double T = p_.tracking_period;
    return system_.clamp_control(Control((c.v - x[3]) / T, (c.omega - x[4]) / T));
  }

  Control car_control(const State& x, const Config& q) const {
    const auto& cp = system_.params();
    const auto pose = predict(x[0], x[1], x[2], x[4], x[4] * std::tan(x[3]) / cp.wheelbase);
    const VelocityCommand c = polar_law(pose[0], pose[1], pose[2], x[4], q, p_);
    // Curvature the law asks for, omega / v, as a steering angle: tan(phi) = L omega / v. The
    // law's own speed is the reference (not the current one), so a car at rest still steers
    // before it moves; atan2 gives +-pi/2 as v -> 0, which the steering bound then limits.
    double phi_cmd = 0.0;
    if (c.omega != 0.0) {
      const double ratio = std::atan2(cp.wheelbase * std::abs(c.omega), std::abs(c.v));
      phi_cmd = (c.omega > 0) == (c.v >= 0) ? ratio : -ratio;
    }
    phi_cmd = std::clamp(phi_cmd, -cp.max_steering, cp.max_steering);
    // Speed saturates alone: the steering bound, not the speed, limits the car's turn rate.
    const double slowed = c.v / (1.0 + p_.steering_slowdown * std::abs(phi_cmd - x[3]));
    const double v_cmd = std::clamp(slowed, cp.min_speed, cp.max_speed);
    const double T = p_.tracking_period;
    return system_.clamp_control(Control((phi_cmd - x[3]) / T, (v_cmd - x[4]) / T));
  }

  /// Pose after `lookahead` seconds at constant speed v and turn rate w (a circular arc).
  Eigen::Vector3d predict(double x, double y, double theta, double v, double w) const {
    const double t = p_.lookahead;
    const double dtheta = w * t;
    // Chord of the arc; sinc-like form stays exact as w -> 0.
    const double chord = std::abs(dtheta) < 1e-9 ? v * t : 2.0 * v / w * std::sin(0.5 * dtheta);
    const double mid = theta + 0.5 * dtheta;
    return {x + chord * std::cos(mid), y + chord * std::sin(mid), wrap_angle(theta + dtheta)};
  }

  S system_;
  PoseReachingParams p_;
};

static_assert(Controller<PoseReaching<Unicycle>, Unicycle>);
static_assert(Controller<PoseReaching<Car>, Car>);

}  // namespace rogue
