#pragma once
/// \file
/// Dynobench's planar rotor `quad2d_v0` (quimortiz/dynobench: models/quad2d_v0.yaml,
/// include/dynobench/planar_rotor.hpp, src/planar_rotor.cpp), re-implemented from its equations.
///
/// State (x, z, yaw, vx, vz, w): position in the vertical plane (z up; Dynobench calls it y), the
/// body's tilt and their rates. Controls (u1, u2): the two motor forces in units of the hover
/// force per motor, f_i = u_i m g / 2, so u = (1, 1) holds a level rotor still. With F = f1 + f2:
///
///   vx' = -F sin(yaw) / m,   vz' = F cos(yaw) / m - g,   w' = l (f1 - f2) / I
///
/// (optionally minus linear drag k_lin v / m and k_ang w / I, off in the shipped model).
/// One step is explicit Euler, x_{k+1} = x_k + dt f(x_k, u_k), then yaw wrapped to [-pi, pi)
/// (Dynobench's state space R^5 x SO(2) does so in its integrate). No clamping: the velocity
/// bounds |vx|, |vz| <= max_vel, |w| <= max_angular_vel are constraints (state_in_bounds), and
/// u_i in [0, max_f] is the control box.
///
/// The collision shape is one box of the model's size (0.6 x 0.2 m), centred at (x, z), its
/// length along the body's axis (rotated by yaw).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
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
#include "rogue/systems/body.hpp"
#include "rogue/systems/dynobench/planar_shapes.hpp"

namespace rogue {

/// The parameters of models/quad2d_v0.yaml (the defaults are that file's values; Dynobench's C++
/// defaults differ in max_acc, max_angular_acc (25) and the size (0.5 x 0.25), which the file
/// overrides).
struct Quad2dParams {
  std::string name = "quad2d_v0";
  double mass = 0.034;      ///< m, kg (a Crazyflie-like rotor)
  double inertia = 1e-4;    ///< I, kg m^2
  double arm_length = 0.1;  ///< l, m: the motors' lever arm about the centre
  /// g, m/s^2. Dynobench's constant, not a key of its model file.
  double gravity = 9.81;
  /// max_f: each motor force is in [0, max_thrust], in units of the hover force m g / 2.
  double max_thrust = 1.3;
  double max_vel = 4.0;          ///< |vx|, |vz| bound, m/s (each, not the norm)
  double max_angular_vel = 8.0;  ///< |w| bound, rad/s
  /// Dynobench's lower_bound_time heuristics only (m/s^2 and rad/s^2); the dynamics ignore them.
  double max_acc = 20.0;
  double max_angular_acc = 20.0;
  bool drag = false;             ///< drag_against_vel
  double k_drag_linear = 1e-4;   ///< N s/m, with drag only
  double k_drag_angular = 1e-4;  ///< N m s/rad, with drag only
  double body_length = 0.6;      ///< collision box along the body's axis, m (size[0])
  double body_width = 0.2;       ///< collision box across it, m (size[1])
  /// Dynobench's distance: position, yaw, velocity, yaw rate (see Quad2dDistance).
  std::array<double, 4> distance_weights{1.0, 0.5, 0.2, 0.2};
  double time_step = 0.01;  ///< dt, s

  /// Throws std::invalid_argument naming the first bad parameter.
  void validate() const {
    auto positive = [&](double v, const char* what) { checked(v, kPositive, name + ": " + what); };
    auto non_negative = [&](double v, const char* what) {
      checked(v, kNonNegative, name + ": " + what);
    };
    positive(mass, "mass");
    positive(inertia, "inertia");
    positive(arm_length, "arm_length");
    non_negative(gravity, "gravity");
    positive(max_thrust, "max_thrust");
    positive(max_vel, "max_vel");
    positive(max_angular_vel, "max_angular_vel");
    positive(max_acc, "max_acc");
    positive(max_angular_acc, "max_angular_acc");
    non_negative(k_drag_linear, "k_drag_linear");
    non_negative(k_drag_angular, "k_drag_angular");
    positive(body_length, "body_length");
    positive(body_width, "body_width");
    for (std::size_t i = 0; i < distance_weights.size(); ++i)
      non_negative(distance_weights[i], ("distance_weights[" + std::to_string(i) + "]").c_str());
    positive(time_step, "time_step");
  }
};

/// Dynobench's quad2d state distance (Model_quad2d::distance): the weighted sum
/// w0 |p - p'| + w1 |yaw - yaw'| (shortest way round) + w2 |v - v'| + w3 |w - w'|, p and v the
/// 2-D position and velocity. Its goal test (0.03) and its checker's dynamics jump (0.01) use it.
class Quad2dDistance {
 public:
  using State = Eigen::Matrix<double, 6, 1>;
  Quad2dDistance() = default;
  /// Throws std::invalid_argument for a negative or non-finite weight.
  explicit Quad2dDistance(const std::array<double, 4>& weights) : w_(weights) {
    for (double w : w_) checked(w, kNonNegative, "Quad2dDistance: weight");
  }
  double distance(const State& a, const State& b) const {
    const double dx = a[0] - b[0], dz = a[1] - b[1], dvx = a[3] - b[3], dvz = a[4] - b[4];
    return w_[0] * std::sqrt(dx * dx + dz * dz) + w_[1] * std::abs(angle_difference(a[2], b[2])) +
           w_[2] * std::sqrt(dvx * dvx + dvz * dvz) + w_[3] * std::abs(a[5] - b[5]);
  }
  const std::array<double, 4>& weights() const { return w_; }

 private:
  std::array<double, 4> w_{1.0, 0.5, 0.2, 0.2};
};

static_assert(Distance<Quad2dDistance, Quad2dDistance::State>);

class Quad2d {
 public:
  using State = Eigen::Matrix<double, 6, 1>;  ///< x, z, yaw, vx, vz, w
  using Control = Eigen::Vector2d;            ///< u1, u2 (units of the hover force m g / 2)
  using Config = Eigen::Vector3d;             ///< x, z, yaw

  explicit Quad2d(Quad2dParams p = {}) : p_(std::move(p)) { p_.validate(); }

  const Quad2dParams& params() const { return p_; }
  std::string_view name() const { return p_.name; }
  /// Every parameter, for roadmap fingerprints and reports.
  std::string describe() const {
    char b[400];
    std::snprintf(b, sizeof b,
                  "%s m=%g I=%g l=%g g=%g max_f=%g max_vel=%g max_w=%g max_acc=%g "
                  "max_angular_acc=%g drag=%s k_lin=%g k_ang=%g body=%gx%g weights=%g,%g,%g,%g "
                  "dt=%g",
                  p_.name.c_str(), p_.mass, p_.inertia, p_.arm_length, p_.gravity, p_.max_thrust,
                  p_.max_vel, p_.max_angular_vel, p_.max_acc, p_.max_angular_acc,
                  p_.drag ? "on" : "off", p_.k_drag_linear, p_.k_drag_angular, p_.body_length,
                  p_.body_width, p_.distance_weights[0], p_.distance_weights[1],
                  p_.distance_weights[2], p_.distance_weights[3], p_.time_step);
    return b;
  }
  double time_step() const { return p_.time_step; }
  /// The force of one motor at u_i = 1, N: half the weight.
  double hover_force() const { return p_.mass * p_.gravity / 2; }

  /// The time derivative of the state (Dynobench's calcV).
  State derivative(const State& x, const Control& u) const {
    const double hover = hover_force();
    const double f1 = hover * u[0], f2 = hover * u[1];
    const double inv_mass = 1.0 / p_.mass, inv_inertia = 1.0 / p_.inertia;
    double ax = -inv_mass * (f1 + f2) * std::sin(x[2]);
    double az = inv_mass * (f1 + f2) * std::cos(x[2]) - p_.gravity;
    double alpha = p_.arm_length * inv_inertia * (f1 - f2);
    if (p_.drag) {
      ax -= inv_mass * p_.k_drag_linear * x[3];
      az -= inv_mass * p_.k_drag_linear * x[4];
      alpha -= inv_inertia * p_.k_drag_angular * x[5];
    }
    State v;
    v << x[3], x[4], x[5], ax, az, alpha;
    return v;
  }

  /// Explicit Euler, yaw wrapped (see the file comment).
  State step(const State& x, const Control& u, double dt) const {
    State n = x + derivative(x, u) * dt;
    n[2] = wrap_angle(n[2]);
    return n;
  }

  /// How far x is outside Dynobench's x_lb / x_ub for the velocities (0 inside; NaN for a NaN
  /// velocity): the largest excess over the entries, what Dynobench's checker calls
  /// x_bound_distance (it adds the world's rectangle for (x, z); the yaw is free).
  double state_bound_violation(const State& x) const {
    return detail::largest_excess({std::abs(x[3]) - p_.max_vel, std::abs(x[4]) - p_.max_vel,
                                   std::abs(x[5]) - p_.max_angular_vel});
  }
  /// Within the velocity bounds up to 1e-9 (rounding only).
  bool state_in_bounds(const State& x) const { return state_bound_violation(x) <= 1e-9; }

  /// The yaw (state component 2) is an angle: differences of states wrap there.
  static constexpr std::array<int, 1> angle_components() { return {2}; }
  Config to_config(const State& x) const { return Config(x[0], x[1], x[2]); }
  /// At rest (not hovering: a state, not an equilibrium).
  State from_config(const Config& q) const {
    State x;
    x << q[0], q[1], wrap_angle(q[2]), 0.0, 0.0, 0.0;
    return x;
  }

  Control sample_control(Rng& rng) const {
    // Drawn one statement at a time, the second first: in one call's arguments the order of the
    // draws is unspecified (g++ drew them last to first, which every seeded result was made with).
    const double f2 = rng.uniform(0.0, p_.max_thrust);
    const double f1 = rng.uniform(0.0, p_.max_thrust);
    return Control(f1, f2);
  }
  bool control_in_bounds(const Control& u) const {
    constexpr double tol = 1e-9;
    return std::isfinite(u[0]) && std::isfinite(u[1]) && u[0] >= -tol && u[1] >= -tol &&
           u[0] <= p_.max_thrust + tol && u[1] <= p_.max_thrust + tol;
  }
  Control clamp_control(const Control& u) const {
    return Control(std::clamp(u[0], 0.0, p_.max_thrust), std::clamp(u[1], 0.0, p_.max_thrust));
  }
  /// The configuration q with velocities uniform within their bounds.
  State sample_state(const Config& q, Rng& rng) const {
    State x = from_config(q);
    x[3] = rng.uniform(-p_.max_vel, p_.max_vel);
    x[4] = rng.uniform(-p_.max_vel, p_.max_vel);
    x[5] = rng.uniform(-p_.max_angular_vel, p_.max_angular_vel);
    return x;
  }

  /// m/s: |vx|, |vz| <= max_vel bound the speed by sqrt(2) max_vel in every admissible state,
  /// and an Euler step moves the position by dt times the speed before it.
  double max_speed() const { return std::sqrt(2.0) * p_.max_vel; }

  /// Tree metric: the shipped distance weights as a weighted Euclidean norm (position 1, yaw
  /// 0.5 m/rad, velocities and yaw rate 0.2 s).
  WeightedMetric<6> state_metric() const {
    return WeightedMetric<6>({1.0, 1.0, 0.5, 0.2, 0.2, 0.2},
                             {false, false, true, false, false, false});
  }
  /// SE(2) over (x, z, yaw), 0.5 m per radian as Dynobench weighs the yaw.
  WeightedMetric<3> config_metric() const { return se2_metric(1.0, 0.5); }
  /// Dynobench's own distance with this model's weights.
  Quad2dDistance dynobench_distance() const { return Quad2dDistance(p_.distance_weights); }

  /// The body box at (x, z, yaw).
  Footprint body() const { return Footprint::rectangle(p_.body_length, p_.body_width); }
  std::array<PlacedShape, 1> collision_shapes(const State& x) const {
    return {{{body(), Pose2{x[0], x[1], x[2]}}}};
  }

  static constexpr std::array<Component, 6> state_components() {
    return {{{"x", "m"},
             {"z", "m"},
             {"yaw", "rad"},
             {"vx", "m/s"},
             {"vz", "m/s"},
             {"yaw_rate", "rad/s"}}};
  }
  static constexpr std::array<Component, 2> control_components() {
    return {{{"f1", "m*g/2"}, {"f2", "m*g/2"}}};
  }

 private:
  Quad2dParams p_;
};

static_assert(System<Quad2d>);

}  // namespace rogue
