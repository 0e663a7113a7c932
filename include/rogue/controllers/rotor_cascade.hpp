#pragma once
/// \file
/// Pieces shared by the cascaded goal-reaching controllers of Dynobench's planar and 3-D
/// quadrotors (controllers/quad2d_reaching.hpp, controllers/quad3d_reaching.hpp): the gains of the
/// cascade position -> velocity -> acceleration (thrust vector) -> attitude -> body rate ->
/// torque, and the velocity reference that approaches a goal as fast as the robot can still
/// brake.
///
/// Why a cascade and not an LQR about hover: Dynobench's recovery problems start upside down, far
/// outside any linearisation about hover, and the velocity bounds of these models are planning
/// constraints. Each loop of the cascade saturates its own quantity (speed, tilt, body rate) at a
/// margin inside its bound, which a saturated LQR cannot promise. Near hover the cascade is a
/// linear PD law with the gains below.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "rogue/base/finite.hpp"

namespace rogue {

/// Gains and margins of the rotor cascades; the defaults were tuned on Dynobench's quad2d_v0,
/// quad3d_v0 and quad3d_omplapp (see each controller's file comment for what they achieve).
struct RotorCascadeParams {
  double k_position = 1.5;   ///< commanded speed per metre of position error, 1/s
  double k_velocity = 4.0;   ///< commanded acceleration per m/s of velocity error, 1/s
  double k_attitude = 10.0;  ///< commanded body rate per radian of attitude error, 1/s
  /// Time in which the body rate is brought to its command, s (>= the step: a shorter one
  /// overshoots in one explicit Euler step).
  double rate_time_constant = 0.03;
  /// Velocity commands stay within this fraction of the velocity bound (per axis): room for the
  /// overshoot while the attitude catches up.
  double speed_fraction = 0.6;
  /// Body-rate commands stay within this fraction of the angular-velocity bound.
  double rate_fraction = 0.9;
  /// The approach speed is the one from which the robot stops within the remaining distance at
  /// this fraction of its largest deceleration along that axis.
  double brake_fraction = 0.5;
  /// The commanded thrust vector stays within this fraction of the largest total thrust.
  double thrust_fraction = 0.9;
  /// The commanded thrust vector's vertical part is at least this fraction of the weight, which
  /// bounds the commanded tilt below 90 degrees (a commanded fall is capped at 1 - this, in g).
  double min_lift_fraction = 0.25;
  /// The commanded thrust vector's tilt from the vertical is at most this, rad: a commanded tilt
  /// near 90 degrees would send a rotor that starts upside down through the long way round.
  double max_tilt = 0.6;
  /// Each velocity component is kept within this fraction of its bound by the last layer
  /// (choosing the collective thrust), when the robot can; each body rate by the torque.
  double velocity_guard = 0.97;

  /// Every parameter, "k_position=1.5 k_velocity=4 ...", for fingerprints.
  std::string describe() const {
    std::string s;
    auto add = [&s](const char* key, double v) {
      s += (s.empty() ? "" : " ") + std::string(key) + "=" + detail::format_double(v);
    };
    add("k_position", k_position);
    add("k_velocity", k_velocity);
    add("k_attitude", k_attitude);
    add("rate_time_constant", rate_time_constant);
    add("speed_fraction", speed_fraction);
    add("rate_fraction", rate_fraction);
    add("brake_fraction", brake_fraction);
    add("thrust_fraction", thrust_fraction);
    add("min_lift_fraction", min_lift_fraction);
    add("max_tilt", max_tilt);
    add("velocity_guard", velocity_guard);
    return s;
  }

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const {
    auto check = [](double v, const NumberRule& rule, const char* field) {
      checked(v, rule, std::string("RotorCascadeParams.") + field);
    };
    const NumberRule fraction{.min = 0, .max = 1, .min_exclusive = true};
    check(k_position, kPositive, "k_position");
    check(k_velocity, kPositive, "k_velocity");
    check(k_attitude, kPositive, "k_attitude");
    check(rate_time_constant, kPositive, "rate_time_constant");
    check(speed_fraction, fraction, "speed_fraction");
    check(rate_fraction, fraction, "rate_fraction");
    check(brake_fraction, fraction, "brake_fraction");
    check(thrust_fraction, fraction, "thrust_fraction");
    check(min_lift_fraction, fraction, "min_lift_fraction");
    check(velocity_guard, fraction, "velocity_guard");
    check(max_tilt, {.min = 0, .max = 1.5, .min_exclusive = true}, "max_tilt");
  }
};

namespace detail {

/// The signed speed toward a goal `error` metres away along one axis: proportional near the
/// goal, capped by the speed from which a deceleration `brake` (m/s^2) stops the robot in time,
/// and by `limit`.
inline double approach_speed(double error, double gain, double brake, double limit) {
  const double d = std::abs(error);
  const double speed = std::min({gain * d, std::sqrt(2.0 * brake * d), limit});
  return std::copysign(speed, error);
}

/// The collective thrust in [lo, hi] closest to `thrust` among those that keep the next
/// velocity v0 + b thrust (explicit Euler: v0 is the velocity after one step of gravity alone, b
/// the body axis times dt / m) within +-bound in every component, or, when none does, one that
/// exceeds the bound least.
template <int N>
double guarded_collective(const Eigen::Matrix<double, N, 1>& v0,
                          const Eigen::Matrix<double, N, 1>& b, double bound, double thrust,
                          double lo, double hi) {
  auto excess = [&](double f) { return std::max((v0 + b * f).cwiseAbs().maxCoeff() - bound, 0.0); };
  if (excess(thrust) <= 0.0) return thrust;
  // The best lies at an end of the range or where a component meets its bound.
  std::array<double, 2 + 2 * N> candidates{};
  int n = 0;
  candidates[n++] = lo;
  candidates[n++] = hi;
  for (int i = 0; i < N; ++i) {
    if (std::abs(b[i]) < 1e-15) continue;
    for (const double s : {bound, -bound}) candidates[n++] = std::clamp((s - v0[i]) / b[i], lo, hi);
  }
  double best = thrust, best_excess = excess(thrust);
  for (int i = 0; i < n; ++i) {
    const double e = excess(candidates[i]);
    const bool closer = std::abs(candidates[i] - thrust) < std::abs(best - thrust);
    if (e < best_excess - 1e-15 || (e <= best_excess + 1e-15 && closer)) {
      best = candidates[i];
      best_excess = e;
    }
  }
  return best;
}

}  // namespace detail

}  // namespace rogue
