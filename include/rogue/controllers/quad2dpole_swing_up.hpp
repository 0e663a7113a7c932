#pragma once
/// \file
/// Goal-reaching controller for Dynobench's planar rotor with a pole, quad2dpole_v0
/// (systems/dynobench/quad2dpole.hpp), that swings the pole up: goals with the pole down go to
/// Quad2dPoleLqr (controllers/quad2dpole_lqr.hpp) as they are; goals with the pole up (q's pole
/// angle nearer pi) are reached by energy pumping, a coast, a brake onto the top, a balance law
/// about the top and, at the end, the LQR about up.
///
/// Why it can work at all: the pole's angle q relative to the body obeys exactly
///   q'' = -k sin q - w',   k = F / (m r) (F the total thrust),   w' = l (f1 - f2) / I,
/// so thrust is the pole's "gravity" (zero thrust: the pole turns at a constant rate relative to
/// the body) and a body rotation drives it directly. Reaching the top from hanging at hover
/// thrust would take 2 sqrt(k) = 6.6 rad/s at the bottom, above the 5 rad/s bound, so the pole
/// must cross the middle with little thrust, which costs height: the law keeps a climb in
/// reserve for it.
///
/// The phases, chosen from the state alone (a RoGuE leg may start anywhere):
/// - **Balance** (|pole error + vq / inner_rate| < capture): a cascade about the top. An inner
///   loop holds the relative pole error e = q - pi at a reference by the body's rotation
///   (w' = k sin e + stiffness (e - e_ref) + damping vq, exact in e); the reference
///   e_ref = asin(a / k) gives the pole's absolute angle the acceleration a that a PD law asks
///   toward a lean that moves the rotor to the goal (the rotor accelerates along the lean); the
///   thrust holds the height. Below `lqr_basin` of the up LQR's cost-to-go e'Pe (position error
///   clamped as the LQR clamps it), the LQR itself finishes.
/// - **Brake** (the pole rising and kappa = vq^2 / (2 (1 + cos q)) >= brake_fraction k_hover, or
///   within `brake_angle` of the top): thrust k = kappa, the constant k that brings the pole to
///   rest exactly at the top, corrected for the body's levelling torque.
/// - **Coast** (rising, not yet braking, and the fall until the brake keeps |vz| within the
///   bound): thrust `coast_sum`, the pole keeping its rate.
/// - **Pump** (otherwise): toward an energy 0.5 pump_speed^2 (in the pole's relative frame at
///   hover thrust): more thrust while the pole falls toward the bottom, less while it rises,
///   the body turned against the pole's rate, the thrust capped so that the pole crosses the
///   bottom below `speed_limit`, and a climb of `vz_reserve` built once the energy is near.
/// Every motor force is then clamped to [0, max_f], the torque's share first.
///
/// Measured (closed loop with the system's step, 20 s, a run that leaves a state bound fails;
/// the first start exact, the others' angles and rates perturbed by up to 0.05 rad and
/// 0.1 rad/s; tests/test_quad2dpole_control.cpp asserts a part of it): hanging at rest to
/// upright 0.6 m away, 20/20 reached within Dynobench's 0.03, mean 12.1 s: the balance phase
/// begins after 4.4 s on average, the rest is the return from the pump's drift (2.4 m on
/// average); upright starts, the goal 0.6 m away: 20/20, mean 3.4 s. pump_speed 4.5 instead of
/// 4.7: 16/20 from hanging; the balance's pole_rate 3.5 or position_rate 1.2 instead of 3 and
/// 0.8: 16/20 and 15/20 from upright (its cascade oscillates).
/// What it does NOT do well: the pump drifts sideways (metres) and takes several swings, where
/// Dynobench's reference solutions swing up in one swing within 3 s; the top's basin is small
/// (the motors' torque, at most 0.52 k, catches a lean of about 0.2 rad at rest).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "rogue/base/angles.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/controllers/lqr.hpp"
#include "rogue/controllers/quad2dpole_lqr.hpp"
#include "rogue/systems/dynobench/quad2dpole.hpp"

namespace rogue {

/// Gains of Quad2dPoleSwingUp (sums and differences of the two motors in their units, m g / 2;
/// rates of the PD loops as natural frequencies, rad/s).
struct Quad2dPoleSwingUpParams {
  double pump_speed = 4.7;      ///< rad/s: the pump's energy target, as a speed at the bottom
  double energy_scale = 2.0;    ///< the energy error (rad^2/s^2) at which the pump saturates
  double speed_limit = 4.8;     ///< rad/s: the pole crosses the bottom below this
  double pump_thrust = 1.0;     ///< the pump's thrust swing about hover (motor sum)
  double pump_torque = 3.0;     ///< rad/s^2: the pump's body rotation against the pole's rate
  double pump_rate = 1.0;       ///< rad/s: ... saturating at this pole rate
  double kick = 0.5;            ///< rad/s: below this pole rate the pump takes it as +-kick
  double pump_yaw_kp = 6.0;     ///< 1/s^2: the pump's yaw stiffness toward its lean
  double pump_yaw_kd = 3.0;     ///< 1/s: ... and damping
  double pump_vx_gain = 0.15;   ///< rad s/m: the pump's lean against the rotor's speed
  double pump_x_gain = 0.1;     ///< rad/m: ... and against its distance to the goal
  double pump_yaw_max = 0.4;    ///< rad: the pump's lean at most
  double vz_gain = 1.0;         ///< motor sum per m/s of climb-rate error in the pump
  double z_gain = 1.0;          ///< 1/s: the pump's climb rate toward the goal's height
  double vz_reserve = 2.0;      ///< m/s: the climb built before the coast
  double coast_sum = 0.3;       ///< the coast's motor sum (a little, to level the body)
  double vz_margin = 0.3;       ///< m/s: the coast keeps |vz| this far inside its bound
  double brake_time = 0.4;      ///< s: the brake's duration, for the coast's climb check
  double brake_fraction = 1.0;  ///< the brake starts at kappa >= this times k at hover
  double brake_angle = 1.0;     ///< rad: within this of the top a rising pole always brakes
  double yaw_kp = 10.0;         ///< 1/s^2: the body's levelling in coast and brake
  double yaw_kd = 5.0;          ///< 1/s
  double capture = 0.25;        ///< rad: the balance law's region (see the file comment)
  double inner_rate = 10.0;     ///< rad/s: the balance's relative-pole loop
  double pole_rate = 3.0;       ///< rad/s: the balance's absolute-pole loop
  double position_rate = 0.8;   ///< rad/s: the balance's position loop
  double height_rate = 2.0;     ///< rad/s: the balance's height loop
  double lean_max = 0.25;       ///< rad: the balance's lean at most
  double lqr_basin = 300.0;     ///< the up LQR finishes below this cost-to-go
  Quad2dPoleLqrParams lqr{};    ///< the LQR's weights (both gains)

  /// Every parameter, "pump_speed=4.7 ...", for fingerprints.
  std::string describe() const {
    std::string s;
    auto add = [&s](const char* key, double v) {
      s += (s.empty() ? "" : " ") + std::string(key) + "=" + detail::format_double(v);
    };
    for (const auto& [key, v] : fields()) add(key, v);
    return s + " lqr: " + lqr.describe();
  }

  /// Throws std::invalid_argument naming the first parameter out of range (all must be > 0).
  void validate() const {
    for (const auto& [key, v] : fields())
      checked(v, kPositive, std::string("Quad2dPoleSwingUpParams.") + key);
    lqr.validate();
  }

 private:
  struct Field {
    const char* key;
    double value;
  };
  std::array<Field, 29> fields() const {
    return {{{"pump_speed", pump_speed},
             {"energy_scale", energy_scale},
             {"speed_limit", speed_limit},
             {"pump_thrust", pump_thrust},
             {"pump_torque", pump_torque},
             {"pump_rate", pump_rate},
             {"kick", kick},
             {"pump_yaw_kp", pump_yaw_kp},
             {"pump_yaw_kd", pump_yaw_kd},
             {"pump_vx_gain", pump_vx_gain},
             {"pump_x_gain", pump_x_gain},
             {"pump_yaw_max", pump_yaw_max},
             {"vz_gain", vz_gain},
             {"z_gain", z_gain},
             {"vz_reserve", vz_reserve},
             {"coast_sum", coast_sum},
             {"vz_margin", vz_margin},
             {"brake_time", brake_time},
             {"brake_fraction", brake_fraction},
             {"brake_angle", brake_angle},
             {"yaw_kp", yaw_kp},
             {"yaw_kd", yaw_kd},
             {"capture", capture},
             {"inner_rate", inner_rate},
             {"pole_rate", pole_rate},
             {"position_rate", position_rate},
             {"height_rate", height_rate},
             {"lean_max", lean_max},
             {"lqr_basin", lqr_basin}}};
  }
};

/// The controller of the file comment; models rogue::Controller.
class Quad2dPoleSwingUp {
 public:
  using System = Quad2dPole;
  using State = Quad2dPole::State;
  using Control = Quad2dPole::Control;
  using Config = Quad2dPole::Config;

  /// The phase a control came from (see the file comment), for tests and pictures.
  enum class Phase { down_lqr, up_lqr, balance, brake, coast, pump };

  /// Throws std::invalid_argument for bad parameters or when an LQR cannot be computed.
  explicit Quad2dPoleSwingUp(Quad2dPole system, Quad2dPoleSwingUpParams p = {})
      : system_(std::move(system)), p_(p), lqr_(system_, (p.validate(), p.lqr)) {
    const auto& sp = system_.params();
    const double hover = system_.hover_force();
    k_per_sum_ = hover / (sp.mass * sp.pole_length);
    wdot_per_difference_ = sp.arm_length * hover / sp.inertia;
    hover_sum_ = 2.0 * (sp.mass + sp.pole_mass) / sp.mass;
    max_sum_ = 2.0 * sp.max_thrust;
    accel_per_sum_ = hover / (sp.mass + sp.pole_mass);
    up_cost_ = lqr_.cost_to_go_up();
  }

  Control control(const State& x, const Config& q) const { return decide(x, q).control; }

  /// The phase control(x, q) is in.
  Phase phase(const State& x, const Config& q) const { return decide(x, q).phase; }

  static constexpr std::string_view name() { return "quad2dpole_swing_up"; }
  /// Name and every parameter, for fingerprints.
  std::string describe() const { return std::string(name()) + " " + p_.describe(); }
  const Quad2dPoleSwingUpParams& params() const { return p_; }
  const Quad2dPole& system() const { return system_; }

 private:
  struct Decision {
    Control control;
    Phase phase;
  };

  Decision decide(const State& x, const Config& q) const {
    if (!Quad2dPoleLqr::pole_up(q)) return {lqr_.control(x, q), Phase::down_lqr};
    const State e = lqr_.error(x, q);
    if (e.dot(up_cost_ * e) < p_.lqr_basin) return {lqr_.control(x, q), Phase::up_lqr};
    const double top_error = angle_difference(x[3], std::numbers::pi);
    if (std::abs(top_error + x[7] / p_.inner_rate) < p_.capture)
      return {balance(x, q), Phase::balance};
    return swing(x, q);
  }

  /// The motors for a motor sum and a body angular acceleration (the torque's share first).
  Control motors(double sum, double wdot) const {
    sum = std::clamp(sum, 0.0, max_sum_);
    const double room = std::min(sum, max_sum_ - sum);
    const double d = std::clamp(wdot / wdot_per_difference_, -room, room);
    return system_.clamp_control(Control(0.5 * (sum + d), 0.5 * (sum - d)));
  }

  Control balance(const State& x, const Config& q) const {
    const double g = system_.params().gravity, yaw = x[2];
    Eigen::Vector2d to_goal(x[0] - q[0], x[1] - q[1]);
    const double n = to_goal.norm();
    if (n > p_.lqr.max_position_error) to_goal *= p_.lqr.max_position_error / n;
    const double hz = p_.height_rate, px = p_.position_rate, pr = p_.pole_rate;
    const double az = std::clamp(-hz * hz * to_goal[1] - 1.8 * hz * x[5], -g / 2, g / 2);
    const double sum = std::clamp((system_.params().mass + system_.params().pole_mass) * (g + az) /
                                      (system_.hover_force() * std::cos(yaw)),
                                  0.0, max_sum_);
    const double k = k_per_sum_ * sum;
    // The rotor accelerates along the lean: lean toward the goal, damped by the speed.
    const double lean =
        std::clamp((px * px * to_goal[0] + 1.8 * px * x[4]) / g, -p_.lean_max, p_.lean_max);
    const double pole = angle_difference(wrap_angle(yaw + x[3]), std::numbers::pi);
    const double pole_acc = -(pr * pr * (pole - lean) + 1.8 * pr * (x[6] + x[7]));
    const double e_ref = std::asin(std::clamp(pole_acc / std::max(k, 1e-6), -0.4, 0.4));
    const double e = angle_difference(x[3], std::numbers::pi), ir = p_.inner_rate;
    return motors(sum, k * std::sin(e) + ir * ir * (e - e_ref) + 1.6 * ir * x[7]);
  }

  Decision swing(const State& x, const Config& q) const {
    const double g = system_.params().gravity, vmax = system_.params().max_vel;
    const double yaw = x[2], pole = x[3], w = x[6], vq = x[7], vz = x[5];
    const double k_hover = k_per_sum_ * hover_sum_, k_brake = p_.brake_fraction * k_hover;
    const double dir = vq >= 0 ? 1.0 : -1.0;
    const double to_top = dir > 0 ? std::numbers::pi - pole : std::numbers::pi + pole;
    if (dir * pole > 0) {  // rising toward the top
      const double level = -(p_.yaw_kp * yaw + p_.yaw_kd * w);
      const double kappa = 0.5 * vq * vq / std::max(1e-9, 1.0 + std::cos(pole));
      if (kappa >= k_brake || to_top < p_.brake_angle) {
        // The levelling torque turns the pole too: k compensates while sin q is not small.
        double k = kappa;
        if (std::abs(std::sin(pole)) > 0.3) k -= level / std::sin(pole);
        return {motors(k / k_per_sum_, level), Phase::brake};
      }
      // Coasting at about this rate, the brake starts where kappa reaches k_brake.
      const double c = 1.0 - vq * vq / (2.0 * k_brake);
      const double brake_at = c <= -1 ? std::numbers::pi : std::acos(std::max(-1.0, c));
      const double t = std::max(0.0, to_top - brake_at) / std::max(1e-6, std::abs(vq));
      const double vz_end = vz - (g - accel_per_sum_ * p_.coast_sum) * t;
      const double brake_acc = k_brake / k_per_sum_ * accel_per_sum_ - g;
      if (vz_end >= -vmax + p_.vz_margin &&
          vz_end + brake_acc * p_.brake_time <= vmax - p_.vz_margin)
        return {motors(p_.coast_sum, level), Phase::coast};
    }
    const double v = std::abs(vq) < p_.kick ? (pole >= 0 ? p_.kick : -p_.kick) : vq;
    const double energy = 0.5 * vq * vq + k_hover * (1.0 - std::cos(pole));
    const double want =
        std::clamp((0.5 * p_.pump_speed * p_.pump_speed - energy) / p_.energy_scale, -1.0, 1.0);
    const bool falling = v * std::sin(pole) < 0;  // toward the bottom
    const double vz_ref =
        std::clamp(p_.z_gain * (q[1] - x[1]), -1.0, 1.0) + (want < 0.5 ? p_.vz_reserve : 0.0);
    double sum =
        hover_sum_ + p_.pump_thrust * (falling ? want : -want) + p_.vz_gain * (vz_ref - vz);
    if (vq * std::sin(pole) < 0) {  // the speed at the bottom within speed_limit
      const double room = p_.speed_limit * p_.speed_limit - vq * vq;
      sum = std::min(
          sum, std::max(0.0, room / (2.0 * std::max(1e-9, 1.0 - std::cos(pole)))) / k_per_sum_);
    }
    const double lean = std::clamp(p_.pump_vx_gain * x[4] + p_.pump_x_gain * (x[0] - q[0]),
                                   -p_.pump_yaw_max, p_.pump_yaw_max);
    const double wdot = -p_.pump_torque * want * std::clamp(v / p_.pump_rate, -1.0, 1.0) -
                        p_.pump_yaw_kp * (yaw - lean) - p_.pump_yaw_kd * w;
    return {motors(sum, wdot), Phase::pump};
  }

  Quad2dPole system_;
  Quad2dPoleSwingUpParams p_;
  Quad2dPoleLqr lqr_;
  Eigen::Matrix<double, 8, 8> up_cost_ = Eigen::Matrix<double, 8, 8>::Zero();
  double k_per_sum_ = 0, wdot_per_difference_ = 0, hover_sum_ = 0, max_sum_ = 0;
  double accel_per_sum_ = 0;
};

static_assert(Controller<Quad2dPoleSwingUp, Quad2dPole>);

}  // namespace rogue
