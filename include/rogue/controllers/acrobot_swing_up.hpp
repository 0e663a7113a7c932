#pragma once
/// \file
/// Goal-reaching controller for Dynobench's acrobot acrobot_v0 (systems/dynobench/acrobot.hpp):
/// energy shaping through the elbow (after M. W. Spong, "The swing up control problem for the
/// Acrobot", IEEE Control Systems 15(1), 1995), handing over to a discrete LQR about the goal
/// equilibrium once the state is inside its basin. SLOW AND PARTIAL: see "Measured" below; it is
/// a baseline, not a controller to plan with (a learned policy is trained for this robot).
///
/// What "reaching q = (q1, q2)" means: coming to rest at one of the acrobot's two straight
/// equilibria, UP (q1 = pi, q2 = 0) when q's first joint is nearer pi than 0, else DOWN (0, 0). A
/// resting acrobot needs no torque at the unactuated shoulder, which other configurations with
/// q2 = 0 do not give; those two are what Dynobench's acrobot problems ask for (swing_up_*:
/// (0, 0) to (pi, 0); swing_down*: to (0, 0)). q's second joint is ignored.
///
/// The law, per control step (designed to be re-evaluated every dt):
/// - Inside the basin of the goal's LQR (cost-to-go e'Pe below lqr_basin_up / lqr_basin_down, e
///   the state minus the target, angles wrapped): u = -K e. K and P come from the discrete
///   Riccati equation for the system's own dt (controllers/lqr.hpp).
/// - Elsewhere, energy shaping. E is the total energy, E* the goal's at rest. The elbow tracks,
///   by a PD law (k_p, k_d), the reference
///     q2_ref = amplitude sat((E* - E) / energy_scale) sat(q1' / swing_rate),
///   bending in phase with the shoulder's swing. That pumps energy in while E < E* and, with the
///   sign reversed, takes it out while E > E*. Below kick_rate the shoulder rate is taken at
///   +-kick_rate, so a start at rest breaks into a relay oscillation instead of holding still.
/// - Either way the torque is clamped to its bound and then, where it can be, to the interval
///   that keeps both next joint rates within rate_fraction of their bound (each is affine in the
///   torque under explicit Euler), the elbow's first.
///
/// Why not better (measured, see the report): Dynobench's bounds (|u| <= 10 N m, |q'| <= 8 rad/s)
/// leave the LQR at the top a tiny basin (about 0.013 rad of q1 alone at rest), and at the
/// bottom its slowest closed-loop mode decays with a time constant of 11.7 s whatever the
/// weights (the elbow barely reaches that mode). Explicit Euler at dt = 0.01 also adds energy,
/// about 1.5 J/s at a full swing, which energy removal has to beat. Spong's collocated partial
/// feedback linearisation, tried first, saturated the torque and the elbow rate and pumped
/// nothing.
///
/// Measured (tests/test_dynobench_controllers.cpp, 50 seeded starts at rest, 60 s, a run counts
/// only while it stays within the rate bounds): up from |q1|, |q2| <= 0.3: 40/50 reach 0.03
/// (mean 20 s); down from anywhere: 29/50 (mean 38 s; 21 runs leave the rate bounds while
/// falling from high up). Dynobench's own problems, empty world: swing_up reached in 30.6 s,
/// swing_down_easy in 45.8 s, swing_down not at all (its fall leaves the rate bounds).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "rogue/base/angles.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/controllers/lqr.hpp"
#include "rogue/systems/dynobench/acrobot.hpp"

namespace rogue {

/// Gains of AcrobotSwingUp.
struct AcrobotSwingUpParams {
  double k_p = 60.0;  ///< elbow stiffness of the swing, N m / rad
  double k_d = 10.0;  ///< elbow damping of the swing, N m s / rad
  /// The elbow's reference swings to +-amplitude (rad) in phase with the shoulder's rate ...
  double amplitude = 2.0;
  double swing_rate = 1.0;  ///< ... saturating at this shoulder rate, rad/s ...
  /// ... scaled by the energy error over this (J), saturated to +-1: negative above the goal's
  /// energy, which takes energy out.
  double energy_scale = 10.0;
  /// Below this |q1'| (rad/s) the swing takes q1' as +-kick_rate (its sign; + at 0): at rest the
  /// reference would vanish and the robot would not start.
  double kick_rate = 0.1;
  /// The torque keeps both next joint rates within this fraction of their bound where it can.
  double rate_fraction = 0.9;
  double angle_weight = 10.0;  ///< LQR Q for both joint angles, 1/rad^2
  double rate_weight = 1.0;    ///< LQR Q for both joint rates, s^2/rad^2
  double torque_weight = 1.0;  ///< LQR R, 1/(N m)^2
  /// The LQR about the top takes over below this cost-to-go e'Pe. Every sampled state below
  /// about 300 (0.013 rad of q1 alone, at rest) is caught under the torque bound; 1e4 hands it
  /// more states, some of which it drops, and reached the most goals (0.2e4 to 4e4 tried).
  double lqr_basin_up = 1e4;
  /// The same for the LQR about the bottom, whose basin is much larger (1e4 to 1e6 tried).
  double lqr_basin_down = 1e5;

  /// Every parameter, "k_p=60 ...", for fingerprints.
  std::string describe() const {
    std::string s;
    auto add = [&s](const char* key, double v) {
      s += (s.empty() ? "" : " ") + std::string(key) + "=" + detail::format_double(v);
    };
    add("k_p", k_p);
    add("k_d", k_d);
    add("amplitude", amplitude);
    add("swing_rate", swing_rate);
    add("energy_scale", energy_scale);
    add("kick_rate", kick_rate);
    add("rate_fraction", rate_fraction);
    add("angle_weight", angle_weight);
    add("rate_weight", rate_weight);
    add("torque_weight", torque_weight);
    add("lqr_basin_up", lqr_basin_up);
    add("lqr_basin_down", lqr_basin_down);
    return s;
  }

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const {
    auto check = [](double v, const NumberRule& rule, const char* field) {
      checked(v, rule, std::string("AcrobotSwingUpParams.") + field);
    };
    check(k_p, kNonNegative, "k_p");
    check(k_d, kNonNegative, "k_d");
    check(amplitude, kPositive, "amplitude");
    check(swing_rate, kPositive, "swing_rate");
    check(energy_scale, kPositive, "energy_scale");
    check(kick_rate, kPositive, "kick_rate");
    check(rate_fraction, {.min = 0, .max = 1, .min_exclusive = true}, "rate_fraction");
    check(angle_weight, kPositive, "angle_weight");
    check(rate_weight, kPositive, "rate_weight");
    check(torque_weight, kPositive, "torque_weight");
    check(lqr_basin_up, kPositive, "lqr_basin_up");
    check(lqr_basin_down, kPositive, "lqr_basin_down");
  }
};

/// The controller of the file comment; models rogue::Controller.
class AcrobotSwingUp {
 public:
  using System = Acrobot;
  using State = Acrobot::State;
  using Control = Acrobot::Control;
  using Config = Acrobot::Config;

  /// Throws std::invalid_argument for bad parameters or when an LQR cannot be computed.
  explicit AcrobotSwingUp(Acrobot system, AcrobotSwingUpParams p = {})
      : system_(std::move(system)), p_(p) {
    p_.validate();
    up_ = lqr_at(std::numbers::pi);
    down_ = lqr_at(0.0);
  }

  /// True when goal q asks for the upright equilibrium.
  static bool upright(const Config& q) { return std::abs(wrap_angle(q[0])) > std::numbers::pi / 2; }

  /// The target state of goal q (see the file comment).
  State target(const Config& q) const {
    return State(upright(q) ? wrap_angle(std::numbers::pi) : 0.0, 0.0, 0.0, 0.0);
  }

  /// Total energy (kinetic plus potential, zero potential at the pivot's height), J.
  double energy(const State& x) const {
    const auto& a = system_.params();
    const double c2 = std::cos(x[1]);
    const double h = a.m2 * a.l1 * a.lc2;
    const double m11 = a.I1 + a.I2 + a.m2 * a.l1 * a.l1 + 2.0 * h * c2;
    const double m12 = a.I2 + h * c2, m22 = a.I2;
    const double kinetic = 0.5 * (m11 * x[2] * x[2] + 2.0 * m12 * x[2] * x[3] + m22 * x[3] * x[3]);
    const double potential = -a.gravity * ((a.m1 * a.lc1 + a.m2 * a.l1) * std::cos(x[0]) +
                                           a.m2 * a.lc2 * std::cos(x[0] + x[1]));
    return kinetic + potential;
  }

  Control control(const State& x, const Config& q) const {
    const bool up = upright(q);
    const State t = target(q);
    State e = x - t;
    e[0] = angle_difference(x[0], t[0]);
    e[1] = angle_difference(x[1], t[1]);
    const Lqr& lqr = up ? up_ : down_;
    const double u = e.dot(lqr.cost_to_go * e) < (up ? p_.lqr_basin_up : p_.lqr_basin_down)
                         ? -(lqr.gain * e)(0)
                         : swing(x, energy(t));
    return system_.clamp_control(Control(guarded(x, u)));
  }

  static constexpr std::string_view name() { return "acrobot_swing_up"; }
  /// Name and every parameter, for fingerprints.
  std::string describe() const { return std::string(name()) + " " + p_.describe(); }
  const AcrobotSwingUpParams& params() const { return p_; }
  const Acrobot& system() const { return system_; }

 private:
  struct Lqr {
    Eigen::Matrix<double, 1, 4> gain;
    Eigen::Matrix4d cost_to_go;
  };

  Lqr lqr_at(double q1) const {
    const State x(wrap_angle(q1), 0.0, 0.0, 0.0);
    const auto j = step_jacobians(system_, x, Control(0.0), system_.time_step());
    Eigen::Vector4d diagonal(p_.angle_weight, p_.angle_weight, p_.rate_weight, p_.rate_weight);
    const Eigen::Matrix4d Q = diagonal.asDiagonal();
    const Eigen::Matrix<double, 1, 1> R(p_.torque_weight);
    const auto s = discrete_lqr<4, 1>(j.A, j.B, Q, R);
    return {s.gain, s.cost_to_go};
  }

  /// The swing torque toward energy `goal_energy` (see the file comment).
  double swing(const State& x, double goal_energy) const {
    const double shoulder =
        std::abs(x[2]) < p_.kick_rate ? std::copysign(p_.kick_rate, x[2]) : x[2];
    const double share = std::clamp((goal_energy - energy(x)) / p_.energy_scale, -1.0, 1.0);
    const double amplitude = share * p_.amplitude;
    const double elbow_ref = amplitude * std::clamp(shoulder / p_.swing_rate, -1.0, 1.0);
    double u = p_.k_p * (elbow_ref - wrap_angle(x[1])) - p_.k_d * x[3];
    return u;
  }

  /// u clamped to the torque bound and, where the torque can, to what keeps both next joint rates
  /// within rate_fraction of their bound: each is affine in u (explicit Euler), so the admissible
  /// torques are an interval per joint; the elbow's first (the torque moves it most), then the
  /// shoulder's if the two intervals meet.
  double guarded(const State& x, double u) const {
    const auto& a = system_.params();
    const double dt = system_.time_step(), w_max = p_.rate_fraction * a.max_angular_vel;
    const State base = x + dt * system_.derivative(x, Control(0.0));
    const State slope =
        dt * (system_.derivative(x, Control(1.0)) - system_.derivative(x, Control(0.0)));
    double lo = -a.max_torque, hi = a.max_torque;
    for (const int i : {3, 2}) {
      if (std::abs(slope[i]) < 1e-12) continue;
      double l = (-w_max - base[i]) / slope[i], h = (w_max - base[i]) / slope[i];
      if (l > h) std::swap(l, h);
      if (std::max(lo, l) <= std::min(hi, h)) {
        lo = std::max(lo, l);
        hi = std::min(hi, h);
      }
    }
    return std::clamp(u, lo, hi);
  }

  Acrobot system_;
  AcrobotSwingUpParams p_;
  Lqr up_, down_;
};

static_assert(Controller<AcrobotSwingUp, Acrobot>);

}  // namespace rogue
