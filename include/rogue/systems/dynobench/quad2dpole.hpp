#pragma once
/// \file
/// Dynobench's planar rotor with a pole, `quad2dpole_v0` (quimortiz/dynobench:
/// models/quad2dpole_v0.yaml, include/dynobench/planar_rotor_pole.hpp, src/planar_rotor_pole.cpp
/// and the sympy-generated src/quadpole_acceleration_auto.h), re-implemented from the physics.
///
/// A planar rotor (mass m, inertia I, arm l) carries a point mass m_p at the end of a massless rod
/// of length r hinged at its centre. State (x, z, yaw, q, vx, vz, w, vq): the rotor's position
/// (z up), its tilt, the pole's angle q relative to the body (q = 0 hangs straight down when
/// yaw = 0; q = pi stands up), and their rates. Controls (u1, u2): motor forces in units of
/// m g / 2, the hover force of the rotor ALONE (holding the pole as well takes
/// u_i = (m + m_p) / m). With f_i = u_i m g / 2, F = f1 + f2, the pole's absolute angle
/// phi = yaw + q, its direction e = (sin phi, -cos phi) and the rod's tension
///
///   T = m_p (F cos q + m r (w + vq)^2) / (m + m_p)
///
/// (what keeps the mass at distance r: project both accelerations on e), the rotor moves by
///
///   vx' = (-F sin(yaw) + T sin(phi)) / m,   vz' = (F cos(yaw) - T cos(phi)) / m - g,
///   w' = l (f1 - f2) / I,                   vq' = -F sin(q) / (m r) - w'
///
/// (the mass feels only the tension and gravity, so the rod turns by the thrust's component
/// across it). These are the closed forms of Dynobench's generated expressions (same values to
/// rounding). One step is explicit Euler, then yaw and q wrapped to [-pi, pi) (Dynobench's state
/// space R^6 x SO(2)^2). No clamping: |yaw| <= yaw_max, |vx|, |vz| <= max_vel and |w|, |vq| <=
/// max_angular_vel are constraints (state_in_bounds); u_i in [0, max_f] is the control box.
/// Dynobench reads drag_against_vel for this model but its dynamics have no drag.
///
/// Collision shapes, as Dynobench places them: the body box (size, 0.5 x 0.25 m: the shipped
/// file has no `size` and Dynobench's default applies) at (x, z, yaw), and the pole, a box r long
/// and 0.1 m wide centred half way along the rod, at (x + r/2 sin phi, z - r/2 cos phi), its
/// length along the rod (heading phi - pi/2).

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

/// The parameters of models/quad2dpole_v0.yaml (defaults: that file's values, and Dynobench's
/// C++ defaults for what the file leaves out: max_acc, max_angular_acc, size).
///
/// The body's size is `body_size`, not body_length / body_width, on purpose: footprint_of
/// (systems/body.hpp) would otherwise offer the body box alone as this robot's footprint and a
/// planar validity check built from it would ignore the pole.
struct Quad2dPoleParams {
  std::string name = "quad2dpole_v0";
  double mass = 2.5;         ///< m, kg (the rotor)
  double pole_mass = 0.25;   ///< m_p, kg (the point mass at the pole's end)
  double inertia = 1.2;      ///< I, kg m^2 (the rotor)
  double arm_length = 0.25;  ///< l, m
  double pole_length = 1.0;  ///< r, m
  /// g, m/s^2. Dynobench's constant, not a key of its model file.
  double gravity = 9.81;
  /// max_f: each motor force is in [0, max_thrust], in units of m g / 2 (rotor only).
  double max_thrust = 3.0;
  double max_vel = 3.0;          ///< |vx|, |vz| bound, m/s
  double max_angular_vel = 5.0;  ///< |w| and |vq| bound, rad/s
  double max_yaw = 1.570796;     ///< yaw_max: |yaw| bound, rad (the file's pi / 2, 7 digits)
  /// Dynobench's lower_bound_time heuristics only; not in the shipped file (C++ default 25).
  double max_acc = 25.0;
  double max_angular_acc = 25.0;
  std::array<double, 2> body_size{0.5, 0.25};  ///< size: body box length, width, m
  /// Width of the pole's collision box, m. Dynobench hard-codes it (no key).
  double pole_width = 0.1;
  /// Dynobench's distance: position, yaw, pole angle, velocity, yaw rate, pole rate.
  std::array<double, 6> distance_weights{1.0, 0.5, 0.5, 0.2, 0.2, 0.2};
  double time_step = 0.01;  ///< dt, s

  /// Throws std::invalid_argument naming the first bad parameter.
  void validate() const {
    auto positive = [&](double v, const std::string& what) {
      checked(v, kPositive, name + ": " + what);
    };
    auto non_negative = [&](double v, const std::string& what) {
      checked(v, kNonNegative, name + ": " + what);
    };
    positive(mass, "mass");
    non_negative(pole_mass, "pole_mass");
    positive(inertia, "inertia");
    positive(arm_length, "arm_length");
    positive(pole_length, "pole_length");
    non_negative(gravity, "gravity");
    positive(max_thrust, "max_thrust");
    positive(max_vel, "max_vel");
    positive(max_angular_vel, "max_angular_vel");
    positive(max_yaw, "max_yaw");
    positive(max_acc, "max_acc");
    positive(max_angular_acc, "max_angular_acc");
    positive(body_size[0], "body_size[0]");
    positive(body_size[1], "body_size[1]");
    positive(pole_width, "pole_width");
    for (std::size_t i = 0; i < distance_weights.size(); ++i)
      non_negative(distance_weights[i], "distance_weights[" + std::to_string(i) + "]");
    positive(time_step, "time_step");
  }
};

/// Dynobench's quad2dpole state distance (Model_quad2dpole::distance): the weighted sum
/// w0 |p - p'| + w1 |yaw - yaw'| + w2 |q - q'| (angles the shortest way round) + w3 |v - v'| +
/// w4 |w - w'| + w5 |vq - vq'|, p and v the 2-D position and velocity.
class Quad2dPoleDistance {
 public:
  using State = Eigen::Matrix<double, 8, 1>;
  Quad2dPoleDistance() = default;
  /// Throws std::invalid_argument for a negative or non-finite weight.
  explicit Quad2dPoleDistance(const std::array<double, 6>& weights) : w_(weights) {
    for (double w : w_) checked(w, kNonNegative, "Quad2dPoleDistance: weight");
  }
  double distance(const State& a, const State& b) const {
    const double dx = a[0] - b[0], dz = a[1] - b[1], dvx = a[4] - b[4], dvz = a[5] - b[5];
    return w_[0] * std::sqrt(dx * dx + dz * dz) + w_[1] * std::abs(angle_difference(a[2], b[2])) +
           w_[2] * std::abs(angle_difference(a[3], b[3])) +
           w_[3] * std::sqrt(dvx * dvx + dvz * dvz) + w_[4] * std::abs(a[6] - b[6]) +
           w_[5] * std::abs(a[7] - b[7]);
  }
  const std::array<double, 6>& weights() const { return w_; }

 private:
  std::array<double, 6> w_{1.0, 0.5, 0.5, 0.2, 0.2, 0.2};
};

static_assert(Distance<Quad2dPoleDistance, Quad2dPoleDistance::State>);

class Quad2dPole {
 public:
  using State = Eigen::Matrix<double, 8, 1>;  ///< x, z, yaw, q, vx, vz, w, vq
  using Control = Eigen::Vector2d;            ///< u1, u2 (units of m g / 2)
  using Config = Eigen::Vector4d;             ///< x, z, yaw, q

  explicit Quad2dPole(Quad2dPoleParams p = {}) : p_(std::move(p)) { p_.validate(); }

  const Quad2dPoleParams& params() const { return p_; }
  std::string_view name() const { return p_.name; }
  /// Every parameter, for roadmap fingerprints and reports.
  std::string describe() const {
    char b[480];
    std::snprintf(b, sizeof b,
                  "%s m=%g m_p=%g I=%g l=%g r=%g g=%g max_f=%g max_vel=%g max_w=%g yaw_max=%g "
                  "max_acc=%g max_angular_acc=%g body=%gx%g pole_width=%g "
                  "weights=%g,%g,%g,%g,%g,%g dt=%g",
                  p_.name.c_str(), p_.mass, p_.pole_mass, p_.inertia, p_.arm_length, p_.pole_length,
                  p_.gravity, p_.max_thrust, p_.max_vel, p_.max_angular_vel, p_.max_yaw, p_.max_acc,
                  p_.max_angular_acc, p_.body_size[0], p_.body_size[1], p_.pole_width,
                  p_.distance_weights[0], p_.distance_weights[1], p_.distance_weights[2],
                  p_.distance_weights[3], p_.distance_weights[4], p_.distance_weights[5],
                  p_.time_step);
    return b;
  }
  double time_step() const { return p_.time_step; }
  /// The force of one motor at u_i = 1, N: half the rotor's weight (the pole's not included).
  double hover_force() const { return p_.mass * p_.gravity / 2; }

  /// The time derivative of the state (Dynobench's calcV; see the file comment).
  State derivative(const State& x, const Control& u) const {
    const double m = p_.mass, mp = p_.pole_mass, r = p_.pole_length;
    const double hover = hover_force();
    const double f1 = hover * u[0], f2 = hover * u[1], thrust = f1 + f2;
    const double yaw = x[2], q = x[3], phi = yaw + q;
    const double pole_rate = x[6] + x[7];  // d phi / dt
    const double tension = mp * (thrust * std::cos(q) + m * r * pole_rate * pole_rate) / (m + mp);
    const double sin_phi = std::sin(phi), cos_phi = std::cos(phi);
    const double ax = (-thrust * std::sin(yaw) + tension * sin_phi) / m;
    const double az = (thrust * std::cos(yaw) - tension * cos_phi) / m - p_.gravity;
    const double alpha = p_.arm_length * (f1 - f2) / p_.inertia;
    const double pole_acc = -thrust * std::sin(q) / (m * r) - alpha;
    State v;
    v << x[4], x[5], x[6], x[7], ax, az, alpha, pole_acc;
    return v;
  }

  /// Explicit Euler, yaw and q wrapped (see the file comment).
  State step(const State& x, const Control& u, double dt) const {
    State n = x + derivative(x, u) * dt;
    n[2] = wrap_angle(n[2]);
    n[3] = wrap_angle(n[3]);
    return n;
  }

  /// How far x is outside Dynobench's x_lb / x_ub for the yaw and the velocities (0 inside; NaN
  /// for a NaN entry): the largest excess, Dynobench's x_bound_distance (which adds the world's
  /// rectangle for (x, z); the pole angle is free).
  double state_bound_violation(const State& x) const {
    return detail::largest_excess({std::abs(x[2]) - p_.max_yaw, std::abs(x[4]) - p_.max_vel,
                                   std::abs(x[5]) - p_.max_vel, std::abs(x[6]) - p_.max_angular_vel,
                                   std::abs(x[7]) - p_.max_angular_vel});
  }
  /// Within the yaw and velocity bounds up to 1e-9 (rounding only).
  bool state_in_bounds(const State& x) const { return state_bound_violation(x) <= 1e-9; }

  /// The yaw and the pole angle are angles: differences of states wrap there.
  static constexpr std::array<int, 2> angle_components() { return {2, 3}; }
  Config to_config(const State& x) const { return Config(x[0], x[1], x[2], x[3]); }
  /// At rest.
  State from_config(const Config& q) const {
    State x = State::Zero();
    x << q[0], q[1], wrap_angle(q[2]), wrap_angle(q[3]), 0.0, 0.0, 0.0, 0.0;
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
  /// The configuration q with velocities uniform within their bounds (the yaw is q's, even
  /// outside yaw_max).
  State sample_state(const Config& q, Rng& rng) const {
    State x = from_config(q);
    x[4] = rng.uniform(-p_.max_vel, p_.max_vel);
    x[5] = rng.uniform(-p_.max_vel, p_.max_vel);
    x[6] = rng.uniform(-p_.max_angular_vel, p_.max_angular_vel);
    x[7] = rng.uniform(-p_.max_angular_vel, p_.max_angular_vel);
    return x;
  }

  /// m/s of the rotor's centre: |vx|, |vz| <= max_vel in every admissible state.
  double max_speed() const { return std::sqrt(2.0) * p_.max_vel; }

  /// Tree metric: the shipped distance weights as a weighted Euclidean norm.
  WeightedMetric<8> state_metric() const {
    return WeightedMetric<8>({1.0, 1.0, 0.5, 0.5, 0.2, 0.2, 0.2, 0.2},
                             {false, false, true, true, false, false, false, false});
  }
  /// (x, z, yaw, q): position in m, each angle 0.5 m per radian, as Dynobench weighs them.
  WeightedMetric<4> config_metric() const {
    return WeightedMetric<4>({1.0, 1.0, 0.5, 0.5}, {false, false, true, true});
  }
  /// Dynobench's own distance with this model's weights.
  Quad2dPoleDistance dynobench_distance() const { return Quad2dPoleDistance(p_.distance_weights); }

  /// [0] the body box at (x, z, yaw), [1] the pole's box along the rod (see the file comment).
  std::array<PlacedShape, 2> collision_shapes(const State& x) const {
    const double phi = x[2] + x[3], half = 0.5 * p_.pole_length;
    return {{{Footprint::rectangle(p_.body_size[0], p_.body_size[1]), Pose2{x[0], x[1], x[2]}},
             {Footprint::rectangle(p_.pole_length, p_.pole_width),
              Pose2{x[0] + half * std::sin(phi), x[1] - half * std::cos(phi),
                    phi - std::numbers::pi / 2}}}};
  }

  static constexpr std::array<Component, 8> state_components() {
    return {{{"x", "m"},
             {"z", "m"},
             {"yaw", "rad"},
             {"pole_angle", "rad"},
             {"vx", "m/s"},
             {"vz", "m/s"},
             {"yaw_rate", "rad/s"},
             {"pole_rate", "rad/s"}}};
  }
  static constexpr std::array<Component, 2> control_components() {
    return {{{"f1", "m*g/2"}, {"f2", "m*g/2"}}};
  }

 private:
  Quad2dPoleParams p_;
};

static_assert(System<Quad2dPole>);

}  // namespace rogue
