#pragma once
/// \file
/// Dynobench's first-order unicycle (models unicycle1_v0, unicycle1_v1, unicycle1_v2): state
/// (x, y, heading), controls the forward speed v and the turn rate omega themselves. Follows
/// quimortiz/dynobench include/dynobench/unicycle1.hpp and src/unicycle1.cpp (Model_unicycle1),
/// with Model_robot::step and RnSOn::integrate (src/robot_models_base.cpp):
///
///   x+ = x + (cos(theta) v) dt,  y+ = y + (sin(theta) v) dt,  theta+ = wrap(theta + omega dt)
///
/// explicit Euler, the heading wrapped to [-pi, pi) after every step, controls never clamped.
/// The three models differ only in their control box (models/unicycle1_v*.yaml):
///
///   model          v, m/s          omega, rad/s
///   unicycle1_v0   [-0.5, 0.5]     [-0.5, 0.5]
///   unicycle1_v1   [0.25, 0.5]     [-0.5, 0.5]    never stops, never reverses
///   unicycle1_v2   [0.25, 0.5]     [-0.25, 0.5]   and turns right at half the rate
///
/// The state has no bounds of its own (Dynobench's x_lb / x_ub are +-sqrt(DBL_MAX) but for the
/// position, which it sets from the environment's min / max: the world's job here). The body is
/// one box of `size` (0.5 x 0.25 m) centred at (x, y), turned by the heading. Dynobench's state
/// distance (Unicycle1Distance) is w0 |p - p'| + w1 |heading - heading'|, a sum, not a norm.
///
/// Config = State: a first-order vehicle has no velocity to set to zero, so M and M^-1 are the
/// identity (from_config wraps the heading), and a milestone is a state.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "rogue/base/angles.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/environment/geometry.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/dynobench/planar_shapes.hpp"

namespace rogue {

/// Parameters of Unicycle1; the defaults are models/unicycle1_v0.yaml.
struct Unicycle1Params {
  std::string name = "unicycle1_v0";  ///< the Dynobench model name, reported by name()
  double min_vel = -0.5;              ///< lower bound of v, m/s
  double max_vel = 0.5;               ///< upper bound of v, m/s
  double min_angular_vel = -0.5;      ///< lower bound of omega, rad/s
  double max_angular_vel = 0.5;       ///< upper bound of omega, rad/s
  double body_length = 0.5;           ///< box along the heading, m (Dynobench size[0])
  double body_width = 0.25;           ///< box across the heading, m (Dynobench size[1])
  double time_step = 0.1;             ///< dt, s
  std::array<double, 2> distance_weights{1.0, 0.5};  ///< position, heading (Dynobench's distance)

  /// models/unicycle1_v0.yaml: v and omega in [-0.5, 0.5].
  static Unicycle1Params v0() { return {}; }
  /// models/unicycle1_v1.yaml: v in [0.25, 0.5] (a minimum forward speed), omega in [-0.5, 0.5].
  static Unicycle1Params v1() {
    Unicycle1Params p;
    p.name = "unicycle1_v1";
    p.min_vel = 0.25;
    return p;
  }
  /// models/unicycle1_v2.yaml: v in [0.25, 0.5], omega in [-0.25, 0.5] (turns right slower).
  static Unicycle1Params v2() {
    Unicycle1Params p = v1();
    p.name = "unicycle1_v2";
    p.min_angular_vel = -0.25;
    return p;
  }

  /// Throws std::invalid_argument naming the first bad field: bounds finite with min < max and
  /// max_vel > 0 (the vehicle can move forward), sizes and step > 0, weights >= 0.
  void validate() const {
    auto positive = [&](double v, const char* what) { checked(v, kPositive, name + ": " + what); };
    auto finite = [&](double v, const char* what) { checked(v, kFinite, name + ": " + what); };
    finite(min_vel, "min_vel");
    positive(max_vel, "max_vel");
    finite(min_angular_vel, "min_angular_vel");
    finite(max_angular_vel, "max_angular_vel");
    if (!(min_vel < max_vel)) throw std::invalid_argument(name + ": min_vel must be < max_vel");
    if (!(min_angular_vel < max_angular_vel))
      throw std::invalid_argument(name + ": min_angular_vel must be < max_angular_vel");
    positive(body_length, "body_length");
    positive(body_width, "body_width");
    positive(time_step, "time_step");
    checked(distance_weights[0], kNonNegative, name + ": distance_weights[0]");
    checked(distance_weights[1], kNonNegative, name + ": distance_weights[1]");
  }
};

/// Dynobench's distance between two unicycle1 states (Model_unicycle1::distance):
/// w0 |(x, y) - (x', y')| + w1 |heading - heading'| (the shorter way round). Its goal test
/// (< 0.03) and its checker's start and dynamics-jump tests use it. Models rogue::Distance.
class Unicycle1Distance {
 public:
  Unicycle1Distance() = default;
  /// Throws std::invalid_argument for a negative or non-finite weight.
  explicit Unicycle1Distance(const std::array<double, 2>& weights) : w_(weights) {
    for (double w : w_)
      if (!(w >= 0) || !std::isfinite(w))
        throw std::invalid_argument("Unicycle1Distance: weights must be finite and >= 0");
  }
  double distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    return w_[0] * std::hypot(a[0] - b[0], a[1] - b[1]) +
           w_[1] * std::abs(angle_difference(a[2], b[2]));
  }
  const std::array<double, 2>& weights() const { return w_; }

 private:
  std::array<double, 2> w_{1.0, 0.5};
};

static_assert(Distance<Unicycle1Distance, Eigen::Vector3d>);

class Unicycle1 {
 public:
  using State = Eigen::Vector3d;    ///< x, y, heading
  using Control = Eigen::Vector2d;  ///< v, omega
  using Config = Eigen::Vector3d;   ///< x, y, heading (the state itself)

  explicit Unicycle1(Unicycle1Params p = Unicycle1Params::v0()) : p_(std::move(p)) {
    p_.validate();
  }

  const Unicycle1Params& params() const { return p_; }
  std::string_view name() const { return p_.name; }
  /// Every parameter that changes the motion or the footprint, for fingerprints and reports.
  std::string describe() const {
    char b[256];
    std::snprintf(b, sizeof b, "%s v=[%g,%g] omega=[%g,%g] body=%gx%g dt=%g", p_.name.c_str(),
                  p_.min_vel, p_.max_vel, p_.min_angular_vel, p_.max_angular_vel, p_.body_length,
                  p_.body_width, p_.time_step);
    return b;
  }
  double time_step() const { return p_.time_step; }

  /// One explicit Euler step, in Dynobench's order: the velocity (cos(theta) v, sin(theta) v,
  /// omega), times dt, added to x, then the heading wrapped. u is used as given (no clamping).
  State step(const State& x, const Control& u, double dt) const {
    const double c = std::cos(x[2]), s = std::sin(x[2]);
    State n;
    n[0] = x[0] + (c * u[0]) * dt;
    n[1] = x[1] + (s * u[0]) * dt;
    n[2] = wrap_angle(x[2] + u[1] * dt);
    return n;
  }

  /// The heading (state component 2) is an angle.
  static constexpr std::array<int, 1> angle_components() { return {2}; }
  Config to_config(const State& x) const { return x; }
  State from_config(const Config& q) const { return State(q[0], q[1], wrap_angle(q[2])); }
  /// No velocities to draw: the state at q.
  State sample_state(const Config& q, Rng&) const { return from_config(q); }

  /// No state bounds besides the position's, which the world checks (see the file comment).
  bool state_in_bounds(const State& x) const { return x.allFinite(); }

  Control sample_control(Rng& rng) const {
    // Drawn one statement at a time, the second first: in one call's arguments the order of the
    // draws is unspecified (g++ drew them last to first, which every seeded result was made with).
    const double w = rng.uniform(p_.min_angular_vel, p_.max_angular_vel);
    const double v = rng.uniform(p_.min_vel, p_.max_vel);
    return Control(v, w);
  }
  bool control_in_bounds(const Control& u) const {
    constexpr double tol = 1e-9;  // rounding only
    return std::isfinite(u[0]) && std::isfinite(u[1]) && u[0] >= p_.min_vel - tol &&
           u[0] <= p_.max_vel + tol && u[1] >= p_.min_angular_vel - tol &&
           u[1] <= p_.max_angular_vel + tol;
  }
  /// The nearest control in the box (componentwise).
  Control clamp_control(const Control& u) const {
    return Control(std::clamp(u[0], p_.min_vel, p_.max_vel),
                   std::clamp(u[1], p_.min_angular_vel, p_.max_angular_vel));
  }
  /// Componentwise bounds of the control box (v, omega).
  Control control_lower() const { return Control(p_.min_vel, p_.min_angular_vel); }
  Control control_upper() const { return Control(p_.max_vel, p_.max_angular_vel); }

  /// Largest |v|, m/s: the position never moves faster.
  double max_speed() const { return std::max(std::abs(p_.min_vel), std::abs(p_.max_vel)); }
  /// Largest |omega|, rad/s.
  double max_turn_rate() const {
    return std::max(std::abs(p_.min_angular_vel), std::abs(p_.max_angular_vel));
  }
  /// The farthest the position moves within t seconds: the speed is a control, so every step
  /// may move max_speed() dt; steps are counted up (a t between two steps gets the longer bound).
  double max_travel_from_rest(double t) const {
    if (!(t > 0)) return 0.0;
    return max_speed() * p_.time_step * std::ceil(t / p_.time_step - 1e-9);
  }

  /// Tree metric: position in m, heading weighted 0.5 m per radian (Dynobench's weights, as a
  /// Euclidean norm).
  WeightedMetric<3> state_metric() const {
    return WeightedMetric<3>({1.0, 1.0, 0.5}, {false, false, true});
  }
  /// Default configuration metric: SE(2), 0.5 m per radian of heading.
  WeightedMetric<3> config_metric() const { return se2_metric(1.0, 0.5); }
  /// Dynobench's own distance with the model's weights.
  Unicycle1Distance dynobench_distance() const { return Unicycle1Distance(p_.distance_weights); }

  static constexpr std::array<Component, 3> state_components() {
    return {{{"x", "m"}, {"y", "m"}, {"heading", "rad"}}};
  }
  static constexpr std::array<Component, 2> control_components() {
    return {{{"v", "m/s"}, {"omega", "rad/s"}}};
  }

  /// Dynobench's collision geometry for a unicycle1 state (Model_robot's default
  /// transformation_collision_geometries): one box of the model's size, centred at (x, y) and
  /// turned by the heading.
  std::array<PlacedShape, 1> collision_shapes(const State& x) const {
    return {
        {{Footprint::rectangle(p_.body_length, p_.body_width), Pose2{x[0], x[1], x[2]}, "body"}}};
  }

 private:
  Unicycle1Params p_;
};

static_assert(System<Unicycle1>);

}  // namespace rogue
