#pragma once
/// \file
/// Analytic goal-reaching controller for Dynobench's planar rotor quad2d_v0
/// (systems/dynobench/quad2d.hpp): a cascade position -> velocity -> thrust vector -> tilt ->
/// tilt rate -> differential thrust (see controllers/rotor_cascade.hpp for why a cascade).
///
/// What "reaching q = (x, z, yaw)" means: the rotor comes to rest hovering at (x, z), LEVEL. A
/// resting rotor must hold its weight with thrust along its axis, so yaw = 0 is the only attitude
/// in which it can stay; the goal's yaw is ignored (every Dynobench quad2d goal has yaw 0). The
/// target state is (x, z, 0, 0, 0, 0), and Dynobench's goal test is its distance to that.
///
/// One decision, per control step (the law is designed to be re-evaluated every dt; holding its
/// control for longer is not what it was tuned for):
/// 1. Velocity reference per axis, detail::approach_speed: proportional to the position error,
///    capped by the speed from which the robot brakes in time (vertically, descending brakes with
///    the thrust's excess over the weight only: 0.3 g in the shipped model) and by a fraction of
///    max_vel. Far goals thus stay in the linear region of the inner loops.
/// 2. Thrust vector f = m (k_v (v_ref - v) + g z), its vertical part at least a fraction of the
///    weight (commanded tilt below 90 degrees), its horizontal part cut first when it exceeds a
///    fraction of the largest thrust.
/// 3. Tilt reference: the yaw that points the body axis along f. Collective thrust: f projected on
///    the CURRENT body axis, not below 0: upside down the rotor turns before it pushes, instead of
///    driving itself into the ground.
/// 4. Tilt rate reference, braking-limited as the velocities (detail::approach_speed on the tilt
///    error, gain k_att) and within rate_fraction of max_angular_vel; the differential thrust
///    reaches it in rate_time_constant, and is cut so that the next rate is within velocity_guard
///    of the bound.
/// 5. Mixing with the torque first: the collective is moved into what both motors' bounds leave.
///    Last, if the next velocity (explicit Euler: v + dt a, known exactly) would leave
///    velocity_guard times its bound, the collective within that range that keeps it inside best
///    is taken.
///
/// Measured (tests/test_dynobench_controllers.cpp, run with -s to print; 50 seeded starts at
/// rest, starts and goals uniform in [0, 5]^2 m, 10 s): starts level, 50/50 within 0.1 and 0.03
/// of the target in Dynobench's distance (mean 2.6 s, worst 4.1 s); starts at a tilt uniform in
/// [-pi, pi), 50/50 and 50/50 (mean 3.4 s, worst 5.8 s). Dynobench's seven quad2d problems'
/// start and goal (empty world): all reached, the upside-down recoveries in 5.2 and 5.4 s. No
/// control outside [0, max_f], no state outside the velocity bounds, in any of them.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "rogue/base/angles.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/controllers/rotor_cascade.hpp"
#include "rogue/systems/dynobench/quad2d.hpp"

namespace rogue {

/// The cascade of the file comment for Quad2d; models rogue::Controller.
class Quad2dReaching {
 public:
  using System = Quad2d;
  using State = Quad2d::State;
  using Control = Quad2d::Control;
  using Config = Quad2d::Config;

  /// Throws std::invalid_argument for bad parameters or a model that cannot hover (max_f <= 1).
  explicit Quad2dReaching(Quad2d system, RotorCascadeParams p = {})
      : system_(std::move(system)), p_(p) {
    p_.validate();
    const auto& sp = system_.params();
    if (!(sp.max_thrust > 1.0))
      throw std::invalid_argument(std::string(system_.name()) +
                                  ": Quad2dReaching needs max_f > 1 (thrust above the weight)");
    if (sp.drag)
      throw std::invalid_argument(std::string(system_.name()) +
                                  ": Quad2dReaching models no drag (the shipped model has none)");
    if (!(p_.rate_time_constant >= system_.time_step()))
      throw std::invalid_argument(
          "RotorCascadeParams.rate_time_constant: expected at least the system's step");
  }

  /// The target state of goal q: hovering level at (q_x, q_z) (see the file comment).
  State target(const Config& q) const {
    State t = State::Zero();
    t[0] = q[0];
    t[1] = q[1];
    return t;
  }

  Control control(const State& x, const Config& q) const {
    const auto& sp = system_.params();
    const double g = sp.gravity, m = sp.mass, dt = system_.time_step();
    const double hover = system_.hover_force();            // one motor at u = 1, N
    const double max_total = 2.0 * sp.max_thrust * hover;  // both motors at max_f, N
    const double excess = (sp.max_thrust - 1.0) * g;       // largest upward acceleration when level
    const double horizontal = std::sqrt(sp.max_thrust * sp.max_thrust - 1.0) * g;

    // 1. Velocity reference.
    const double v_limit = p_.speed_fraction * sp.max_vel;
    const double ex = q[0] - x[0], ez = q[1] - x[1];
    const double vx_ref =
        detail::approach_speed(ex, p_.k_position, p_.brake_fraction * horizontal, v_limit);
    // Rising, the robot brakes by falling (g); descending, by the thrust's excess.
    const double vz_ref = detail::approach_speed(
        ez, p_.k_position, p_.brake_fraction * (ez > 0 ? g : excess), v_limit);

    // 2. Thrust vector, N.
    double fx = m * p_.k_velocity * (vx_ref - x[3]);
    double fz = m * (p_.k_velocity * (vz_ref - x[4]) + g);
    const double f_cap = p_.thrust_fraction * max_total;
    // The vertical part may use the full thrust (braking a fall matters more than going sideways);
    // the horizontal part only what f_cap leaves.
    fz = std::clamp(fz, p_.min_lift_fraction * m * g, max_total);
    const double fx_cap =
        std::min(std::sqrt(std::max(0.0, f_cap * f_cap - fz * fz)), fz * std::tan(p_.max_tilt));
    fx = std::clamp(fx, -fx_cap, fx_cap);

    // 3. Tilt reference and collective along the current body axis (-sin yaw, cos yaw).
    const double yaw = x[2];
    // More than 90 degrees from level, level first: a tilt reference on the far side would make
    // the short way round pass through upside down.
    const double yaw_ref = std::abs(yaw) > std::numbers::pi / 2 ? 0.0 : std::atan2(-fx, fz);
    double collective = std::max(0.0, -fx * std::sin(yaw) + fz * std::cos(yaw));

    // 4. Rate reference and differential thrust f1 - f2 (N).
    const double w_limit = p_.rate_fraction * sp.max_angular_vel;
    const double torque_per_force = sp.arm_length / sp.inertia;  // angular acc. per N of f1 - f2
    const double motor_max = sp.max_thrust * hover;
    const double w_ref =
        detail::approach_speed(angle_difference(yaw_ref, yaw), p_.k_attitude,
                               p_.brake_fraction * torque_per_force * motor_max, w_limit);
    double differential = (w_ref - x[5]) / p_.rate_time_constant / torque_per_force;
    // The next rate within velocity_guard of its bound, whatever the rate command did.
    const double w_max = p_.velocity_guard * sp.max_angular_vel;
    differential = std::clamp(differential, (-w_max - x[5]) / (dt * torque_per_force),
                              (w_max - x[5]) / (dt * torque_per_force));

    // 5. Mixing, torque first: |f1 - f2| <= max per motor, then the collective in what is left.
    differential = std::clamp(differential, -motor_max, motor_max);
    const double lo = std::abs(differential), hi = max_total - std::abs(differential);
    collective = std::clamp(collective, lo, hi);
    // Next velocity, affine in the collective F: v + dt (F b / m - g z).
    const Eigen::Vector2d v_free(x[3], x[4] - dt * g);
    const Eigen::Vector2d axis_step = Eigen::Vector2d(-std::sin(yaw), std::cos(yaw)) * (dt / m);
    collective = detail::guarded_collective<2>(v_free, axis_step, p_.velocity_guard * sp.max_vel,
                                               collective, lo, hi);
    return system_.clamp_control(Control((collective + differential) / (2.0 * hover),
                                         (collective - differential) / (2.0 * hover)));
  }

  static constexpr std::string_view name() { return "quad2d_reaching"; }
  /// Name and every parameter, for fingerprints.
  std::string describe() const { return std::string(name()) + " " + p_.describe(); }
  const RotorCascadeParams& params() const { return p_; }
  const Quad2d& system() const { return system_; }

 private:
  Quad2d system_;
  RotorCascadeParams p_;
};

static_assert(Controller<Quad2dReaching, Quad2d>);

}  // namespace rogue
