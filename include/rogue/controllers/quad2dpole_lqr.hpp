#pragma once
/// \file
/// LQR goal-reaching controller for Dynobench's planar rotor with a pole, quad2dpole_v0
/// (systems/dynobench/quad2dpole.hpp): a discrete LQR about hover, one gain for the pole hanging
/// down and one for it standing up, both computed at construction for the system's own dt
/// (controllers/lqr.hpp: finite-difference Jacobians of the step, doubling DARE).
///
/// What "reaching q = (x, z, yaw, pole angle)" means: hovering at rest at (x, z), level, the pole
/// straight down (pole angle 0) or straight up (pi), whichever is nearer q's pole angle. Those are
/// the only resting configurations (a tilted rotor or a slanted pole accelerates), and the ones
/// Dynobench's quad2dpole problems ask for: goals with pole angle 0 (down, move_with_down) or
/// 3.14 (up, move_with_up, up_obs, window*). q's yaw is ignored. The target state is
/// (x, z, 0, 0 or pi, 0, 0, 0, 0) and the hover control u = (m + m_p) / m for both motors.
///
/// The law: u = u_hover - K e, e the state minus the target with both angles' differences
/// wrapped and the position error clamped to `max_position_error` (so a far goal stays in the
/// linear region: the rotor flies there at a speed the gain sets), then each motor clamped to
/// [0, max_f].
///
/// What it does NOT do: swing the pole over. It reaches goals whose pole angle is the start's
/// (down to down from a wide range of starts, up to up only from starts very near up), so the
/// Dynobench problems that start with the pole down and ask for it up (up, up_obs, window,
/// window_easy, window_hard) are out of its reach, and so is down (which starts with the pole up
/// at rest and lets it fall: the fall exceeds the pole-rate bound). A learned policy is trained
/// for this robot. Quad2dPoleSwingUp (controllers/quad2dpole_swing_up.hpp) swings it over and
/// hands the end to this LQR.
///
/// Measured (tests/test_dynobench_controllers.cpp, 50 seeded starts at rest, starts and goals in
/// [0, 3]^2 m, 15 s, a run counts only while it stays within the state bounds):
///
///   goal pole   start                                within 0.1   within 0.03   mean / worst
///   down        level, |pole| <= 1.5                 50/50        50/50         6.5 / 8.9 s
///   down        |yaw| <= 0.5, |pole| <= 0.5          50/50        50/50         6.4 / 10.2 s
///   down        level, |pole| <= pi                  38/50        38/50         7.0 / 9.2 s
///   up          level, pole within 0.05 of up        50/50        50/50         4.7 / 9.8 s
///   up          level, pole within 0.15 of up        25/50        25/50         4.7 / 9.1 s
///   up          level, pole down                      0/50         0/50         -
///
/// The balance about up is fragile because of the bounds: balancing a 0.15 rad lean asks for
/// more differential thrust than the motors have (the gain asks each motor for about 52 hover
/// units per radian of lean, against a range of [0, 3]), and a saturated LQR overshoots. The 12
/// failures from |pole| <= pi are poles that start high and swing through faster than the 5 rad/s
/// bound.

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
#include "rogue/systems/dynobench/quad2dpole.hpp"

namespace rogue {

/// Weights of Quad2dPoleLqr's cost (diagonal Q over the error state, R over the two motors in
/// units of m g / 2) and its position clamp.
struct Quad2dPoleLqrParams {
  double position_weight = 10.0;    ///< Q for x and z, 1/m^2
  double yaw_weight = 10.0;         ///< Q for the rotor's tilt, 1/rad^2
  double pole_weight = 10.0;        ///< Q for the pole angle, 1/rad^2
  double velocity_weight = 1.0;     ///< Q for vx and vz, s^2/m^2
  double rate_weight = 1.0;         ///< Q for the tilt rate and the pole rate, s^2/rad^2
  double control_weight = 1.0;      ///< R for each motor
  double max_position_error = 0.5;  ///< m: the position error the gain sees is clamped to this

  /// Every parameter, "position_weight=10 ...", for fingerprints.
  std::string describe() const {
    std::string s;
    auto add = [&s](const char* key, double v) {
      s += (s.empty() ? "" : " ") + std::string(key) + "=" + detail::format_double(v);
    };
    add("position_weight", position_weight);
    add("yaw_weight", yaw_weight);
    add("pole_weight", pole_weight);
    add("velocity_weight", velocity_weight);
    add("rate_weight", rate_weight);
    add("control_weight", control_weight);
    add("max_position_error", max_position_error);
    return s;
  }

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const {
    auto check = [](double v, const NumberRule& rule, const char* field) {
      checked(v, rule, std::string("Quad2dPoleLqrParams.") + field);
    };
    check(position_weight, kPositive, "position_weight");
    check(yaw_weight, kPositive, "yaw_weight");
    check(pole_weight, kPositive, "pole_weight");
    check(velocity_weight, kPositive, "velocity_weight");
    check(rate_weight, kPositive, "rate_weight");
    check(control_weight, kPositive, "control_weight");
    check(max_position_error, kPositive, "max_position_error");
  }
};

/// The LQR of the file comment; models rogue::Controller.
class Quad2dPoleLqr {
 public:
  using System = Quad2dPole;
  using State = Quad2dPole::State;
  using Control = Quad2dPole::Control;
  using Config = Quad2dPole::Config;
  using Gain = Eigen::Matrix<double, 2, 8>;

  /// Throws std::invalid_argument for bad parameters or when either gain cannot be computed (a
  /// model whose hover needs more than max_f, say).
  explicit Quad2dPoleLqr(Quad2dPole system, Quad2dPoleLqrParams p = {})
      : system_(std::move(system)), p_(p) {
    p_.validate();
    const auto& sp = system_.params();
    const double hover = (sp.mass + sp.pole_mass) / sp.mass;
    if (!(hover < sp.max_thrust))
      throw std::invalid_argument(std::string(system_.name()) +
                                  ": Quad2dPoleLqr needs max_f above the hover control " +
                                  std::to_string(hover));
    hover_ = Control(hover, hover);
    down_ = lqr_at(0.0);
    up_ = lqr_at(std::numbers::pi);
  }

  /// True when goal q asks for the pole up (its pole angle nearer pi than 0).
  static bool pole_up(const Config& q) { return std::abs(wrap_angle(q[3])) > std::numbers::pi / 2; }

  /// The target state of goal q (see the file comment).
  State target(const Config& q) const {
    State t = State::Zero();
    t[0] = q[0];
    t[1] = q[1];
    t[3] = pole_up(q) ? -std::numbers::pi : 0.0;  // wrap_angle(pi)
    return t;
  }

  /// The error the gain sees: x minus the target of q, both angles' differences wrapped, the
  /// position error clamped to max_position_error.
  State error(const State& x, const Config& q) const {
    const State t = target(q);
    State e = x - t;
    e[2] = angle_difference(x[2], t[2]);
    e[3] = angle_difference(x[3], t[3]);
    const double d = std::hypot(e[0], e[1]);
    if (d > p_.max_position_error) e.head<2>() *= p_.max_position_error / d;
    return e;
  }

  Control control(const State& x, const Config& q) const {
    const State e = error(x, q);
    const Control u = hover_ - (pole_up(q) ? up_.gain : down_.gain) * e;
    // Saturation with the torque first: the difference of the motors within what one motor can
    // give, then their sum within what that difference leaves. Clamping each motor on its own
    // would cut the thrust whenever the torque saturates, and the pole with it.
    const double f_max = system_.params().max_thrust;
    const double difference = std::clamp(u[0] - u[1], -f_max, f_max);
    const double sum =
        std::clamp(u[0] + u[1], std::abs(difference), 2.0 * f_max - std::abs(difference));
    return system_.clamp_control(Control(0.5 * (sum + difference), 0.5 * (sum - difference)));
  }

  /// The gains (u = u_hover - K e) about the pole down and up.
  const Gain& gain_down() const { return down_.gain; }
  const Gain& gain_up() const { return up_.gain; }
  /// The Riccati solution P about up (the cost-to-go e'Pe of error(x, q)).
  const Eigen::Matrix<double, 8, 8>& cost_to_go_up() const { return up_.cost_to_go; }
  static constexpr std::string_view name() { return "quad2dpole_lqr"; }
  /// Name and every parameter, for fingerprints.
  std::string describe() const { return std::string(name()) + " " + p_.describe(); }
  const Quad2dPoleLqrParams& params() const { return p_; }
  const Quad2dPole& system() const { return system_; }

 private:
  LqrSolution<8, 2> lqr_at(double pole_angle) const {
    State x = State::Zero();
    x[3] = wrap_angle(pole_angle);
    const auto j = step_jacobians(system_, x, hover_, system_.time_step());
    Eigen::Matrix<double, 8, 1> diagonal;
    diagonal << p_.position_weight, p_.position_weight, p_.yaw_weight, p_.pole_weight,
        p_.velocity_weight, p_.velocity_weight, p_.rate_weight, p_.rate_weight;
    const Eigen::Matrix<double, 8, 8> Q = diagonal.asDiagonal();
    const Eigen::Matrix2d R = p_.control_weight * Eigen::Matrix2d::Identity();
    return discrete_lqr<8, 2>(j.A, j.B, Q, R);
  }

  Quad2dPole system_;
  Quad2dPoleLqrParams p_;
  Control hover_ = Control::Ones();
  LqrSolution<8, 2> down_{}, up_{};
};

static_assert(Controller<Quad2dPoleLqr, Quad2dPole>);

}  // namespace rogue
