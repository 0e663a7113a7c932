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
///    fraction of the largest thrust, but never below lateral_reserve of the largest thrust (or
///    what it asks, if less): a robot falling at full thrust still brakes its horizontal speed
///    (costing 2% of the vertical thrust at 0.2), instead of drifting into a wall.
/// 3. Tilt reference: the yaw that points the body axis along f. Collective thrust: f projected on
///    the CURRENT body axis, not below 0: upside down the rotor turns before it pushes, instead of
///    driving itself into the ground.
///    More than 90 degrees from level, the attitude comes first (the recovery, see below): the
///    reference is level, reached the way round that is sooner.
/// 4. Tilt rate reference, braking-limited as the velocities (detail::approach_speed on the tilt
///    error, gain k_att) and within rate_fraction of max_angular_vel (velocity_guard of it while
///    recovering); the differential thrust reaches it in rate_time_constant, and is cut so that
///    the next rate is within velocity_guard of the bound.
/// 5. Mixing with the torque first: the collective is moved into what both motors' bounds leave.
///    Last, if the next velocity (explicit Euler: v + dt a, known exactly) would leave
///    velocity_guard times its bound, the collective within that range that keeps it inside best
///    is taken.
///
/// The recovery (Quad2dRecoveryParams), from an attitude more than 90 degrees from level: the
/// rotor falls until its body axis points above the horizon, so the fall is what to minimise.
/// - The flip turns at velocity_guard of max_angular_vel, the way round that levels sooner given
///   the current rate; when both ways take about as long (within flip_tie: upside down at rest),
///   the way whose thrust, once the axis is above the horizon, pushes toward the horizontal
///   command (turning with w > 0 from upside down points the axis at +x on the way).
/// - While falling with the axis above the horizon and the tilt still more than
///   full_thrust_error from its reference, the collective is the largest: its vertical part
///   brakes the fall, its horizontal part goes the way the flip was chosen for.
/// Upside down at rest (Dynobench's recoveries), this loses 2.8 m of height where the
/// previous law (level first the short way round, collective f projected, no lateral reserve)
/// lost 3.0 m or more and left the world of quad2d_recovery_wo_obs at its floor (z = -2);
/// iDb-A*'s reference solution loses 2.5 m.
///
/// Measured (tests/test_quad2d_recovery.cpp, run with -s to print; 200 seeded starts, starts and
/// goals uniform in [0, 5]^2 m, 10 s, within 0.03 of the target in Dynobench's distance), with
/// the recovery and without it (Quad2dRecoveryParams::off(): the law before it):
///   starts at rest, level:                          200/200 (mean 2.4 s)   200/200 (2.7 s)
///   at rest, any tilt:                              200/200 (3.1 s)        200/200 (3.5 s)
///   any tilt, |v| <= 1 m/s, |w| <= 4 rad/s:         200/200 (3.2 s)        198/200 (3.7 s)
///   any tilt, |v| <= 2 m/s, |w| <= 8 rad/s:         192/200 (3.3 s)        186/200 (3.8 s)
/// the misses leave the velocity bound: upside down and already falling at over 1 m/s, the
/// flip's free fall alone reaches 4 m/s. No control outside [0, max_f] in any of them.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rogue/base/angles.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/controllers/rotor_cascade.hpp"
#include "rogue/systems/dynobench/quad2d.hpp"

namespace rogue {

/// The recovery's and the lateral reserve's knobs (see the file comment); the defaults were
/// chosen by measurement (tests/test_quad2d_recovery.cpp).
struct Quad2dRecoveryParams {
  /// The horizontal thrust command keeps at least this fraction of the largest total thrust when
  /// the vertical one asks for all of it, in [0, 1); 0: the vertical part takes everything.
  double lateral_reserve = 0.2;
  /// s: the two ways round to level whose times differ by less than this are a tie, decided by
  /// the horizontal command; 0: always the sooner way.
  double flip_tie = 0.01;
  /// rad: falling with the body axis above the horizon and the tilt further than this from its
  /// reference, the collective is the largest; infinity: never (the projection of f always).
  double full_thrust_error = 0.6;
  /// The flip turns at velocity_guard of the rate bound (false: rate_fraction, as any turn).
  bool fast_flip = true;
  /// Flip the way round that levels sooner (false: the shorter angle, ignoring the rate).
  bool sooner_way = true;

  /// The law without the recovery and the reserve: what Quad2dReaching was before them.
  static Quad2dRecoveryParams off() {
    return {.lateral_reserve = 0.0,
            .flip_tie = 0.0,
            .full_thrust_error = std::numeric_limits<double>::infinity(),
            .fast_flip = false,
            .sooner_way = false};
  }
  std::string describe() const {
    return "lateral_reserve=" + detail::format_double(lateral_reserve) +
           " flip_tie=" + detail::format_double(flip_tie) +
           " full_thrust_error=" + detail::format_double(full_thrust_error) +
           " fast_flip=" + (fast_flip ? "1" : "0") + " sooner_way=" + (sooner_way ? "1" : "0");
  }
  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const {
    checked(lateral_reserve, {.min = 0, .max = 1, .max_exclusive = true},
            "Quad2dRecoveryParams.lateral_reserve");
    checked(flip_tie, kNonNegative, "Quad2dRecoveryParams.flip_tie");
    if (!(full_thrust_error >= 0))
      throw std::invalid_argument("Quad2dRecoveryParams.full_thrust_error: expected >= 0, got " +
                                  detail::format_double(full_thrust_error));
  }
};

/// The cascade of the file comment for Quad2d; models rogue::Controller.
class Quad2dReaching {
 public:
  using System = Quad2d;
  using State = Quad2d::State;
  using Control = Quad2d::Control;
  using Config = Quad2d::Config;

  /// Throws std::invalid_argument for bad parameters or a model that cannot hover (max_f <= 1).
  explicit Quad2dReaching(Quad2d system, RotorCascadeParams p = {}, Quad2dRecoveryParams r = {})
      : system_(std::move(system)), p_(p), r_(r) {
    p_.validate();
    r_.validate();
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
    const double fx_wanted = fx;  // before any cap: the flip's tie-break reads its sign
    double fz = m * (p_.k_velocity * (vz_ref - x[4]) + g);
    const double f_cap = p_.thrust_fraction * max_total;
    // The vertical part may use the full thrust (braking a fall matters more than going sideways)
    // but what the lateral reserve keeps; the horizontal part what f_cap leaves, or the reserve.
    const double reserve = std::min(std::abs(fx), r_.lateral_reserve * max_total);
    fz = std::clamp(fz, p_.min_lift_fraction * m * g,
                    std::sqrt(max_total * max_total - reserve * reserve));
    const double fx_cap =
        std::min(std::max(reserve, std::sqrt(std::max(0.0, f_cap * f_cap - fz * fz))),
                 fz * std::tan(p_.max_tilt));
    fx = std::clamp(fx, -fx_cap, fx_cap);

    // 3. Tilt error and collective along the current body axis (-sin yaw, cos yaw).
    const double yaw = x[2];
    const double torque_per_force = sp.arm_length / sp.inertia;  // angular acc. per N of f1 - f2
    const double motor_max = sp.max_thrust * hover;
    const double alpha_brake = p_.brake_fraction * torque_per_force * motor_max;  // rad/s^2
    // More than 90 degrees from level, level first: a tilt reference on the far side would make
    // the short way round pass through upside down.
    const bool recovering = std::abs(yaw) > std::numbers::pi / 2;
    const double w_limit =
        (recovering && r_.fast_flip ? p_.velocity_guard : p_.rate_fraction) * sp.max_angular_vel;
    const double tilt_error = recovering ? flip_error(yaw, x[5], fx_wanted, w_limit, alpha_brake)
                                         : angle_difference(std::atan2(-fx, fz), yaw);
    double collective = std::max(0.0, -fx * std::sin(yaw) + fz * std::cos(yaw));
    if (std::cos(yaw) > 0 && x[4] < 0 && std::abs(tilt_error) > r_.full_thrust_error)
      collective = max_total;

    // 4. Rate reference and differential thrust f1 - f2 (N).
    const double w_ref = detail::approach_speed(tilt_error, p_.k_attitude, alpha_brake, w_limit);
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
  std::string describe() const {
    return std::string(name()) + " " + p_.describe() + " " + r_.describe();
  }
  const RotorCascadeParams& params() const { return p_; }
  const Quad2dRecoveryParams& recovery() const { return r_; }
  const Quad2d& system() const { return system_; }

 private:
  /// The signed rotation to level from `yaw` (|yaw| > pi / 2) at rate w: the way round that is
  /// sooner at `w_limit` once a rate against it is braked at `alpha`; a tie (within flip_tie) goes
  /// the way whose thrust will push along the horizontal command's sign (w > 0 from upside down
  /// points the body axis at +x before level).
  double flip_error(double yaw, double w, double fx_wanted, double w_limit, double alpha) const {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    if (!r_.sooner_way) return angle_difference(0.0, yaw);
    const double up = yaw < 0 ? -yaw : two_pi - yaw;     // turning with w > 0
    const double down = yaw > 0 ? -yaw : -two_pi - yaw;  // turning with w < 0
    auto time = [&](double rotation) {
      const double against = rotation > 0 ? -w : w;  // the rate to brake first, if > 0
      return std::abs(rotation) / w_limit + std::max(0.0, against) / alpha;
    };
    const double t_up = time(up), t_down = time(down);
    if (std::abs(t_up - t_down) <= r_.flip_tie) return fx_wanted >= 0 ? up : down;
    return t_up < t_down ? up : down;
  }

  Quad2d system_;
  RotorCascadeParams p_;
  Quad2dRecoveryParams r_;
};

static_assert(Controller<Quad2dReaching, Quad2d>);

}  // namespace rogue
