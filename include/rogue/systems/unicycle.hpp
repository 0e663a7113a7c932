#pragma once
/// \file
/// Second-order unicycle / differential drive: state (x, y, heading, v, omega), controls the
/// accelerations (a, alpha), explicit Euler at a fixed step.
///
/// Two ways to bound it, both fully configurable:
/// - `LimitModel::body`: |v| <= max_speed, |omega| <= max_turn_rate, |a| <= max_accel,
///   |alpha| <= max_turn_accel (Dynobench's unicycle2_v0: all 0.5 / 0.5 / 0.25 / 0.25).
/// - `LimitModel::wheels`: a differential drive of track width b whose wheel speeds
///   v -+ omega b/2 stay within +-max_wheel_speed and wheel accelerations a -+ alpha b/2 within
///   +-max_wheel_accel. We keep (v, omega) as the state and express the wheel limits in that form:
///   the admissible (a, alpha) and (v, omega) sets are diamonds, not boxes. The `treaded` preset
///   (the RoGuE paper's vehicle) is this model.
///
/// Two ways to treat the velocity bounds, per system (`VelocityBounds`):
/// - `saturate`: velocities that would leave their bounds saturate at the bound (the wheel speeds
///   saturate in the wheel model), so every control in bounds is admissible from every state. The
///   `treaded` preset keeps this.
/// - `constrain` (Dynobench's semantics, the `unicycle2` preset): the integrator never clamps; a
///   state outside the velocity bounds is invalid. `state_in_bounds(x)` says so, and
///   StepPropagator refuses such a state like a collision, so a plan that would need saturation
///   is never produced and Dynobench's dynamics check (step(x_k, u_k) against x_{k+1}) holds.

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
#include "rogue/concepts/system.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/body.hpp"

namespace rogue {

struct UnicycleParams {
  enum class LimitModel { body, wheels };
  enum class VelocityBounds { saturate, constrain };
  std::string name = "unicycle2";
  LimitModel limits = LimitModel::body;
  VelocityBounds velocity_bounds = VelocityBounds::constrain;
  double max_speed = 0.5;        ///< |v| bound, m/s (body model)
  double max_turn_rate = 0.5;    ///< |omega| bound, rad/s (body model)
  double max_accel = 0.25;       ///< |a| bound, m/s^2 (body model)
  double max_turn_accel = 0.25;  ///< |alpha| bound, rad/s^2 (body model)
  double track_width = 0.6;      ///< b, m (wheel model)
  double max_wheel_speed = 0.7;  ///< m/s (wheel model)
  double max_wheel_accel = 0.2;  ///< m/s^2 (wheel model)
  double body_length = 0.5;      ///< footprint along the heading, m
  double body_width = 0.25;      ///< footprint across the heading, m
  double time_step = 0.1;        ///< integration step, s

  /// The RoGuE paper's treaded vehicle: track 0.6 m, wheels +-0.7 m/s and +-0.2 m/s^2, body
  /// 0.9 x 0.6 m, step 0.1 s.
  static UnicycleParams treaded() {
    UnicycleParams p;
    p.name = "treaded";
    p.limits = LimitModel::wheels;
    p.velocity_bounds = VelocityBounds::saturate;
    p.track_width = 0.6;
    p.max_wheel_speed = 0.7;
    p.max_wheel_accel = 0.2;
    p.body_length = 0.9;
    p.body_width = 0.6;
    return p;
  }
  /// Dynobench's unicycle2_v0: |v|, |omega| <= 0.5, |a|, |alpha| <= 0.25, box 0.5 x 0.25 m,
  /// velocity bounds as constraints.
  static UnicycleParams unicycle2() { return UnicycleParams{}; }

  void validate() const {
    auto positive = [&](double v, const char* what) { checked(v, kPositive, name + ": " + what); };
    positive(time_step, "time_step");
    positive(body_length, "body_length");
    positive(body_width, "body_width");
    if (limits == LimitModel::body) {
      positive(max_speed, "max_speed");
      positive(max_turn_rate, "max_turn_rate");
      positive(max_accel, "max_accel");
      positive(max_turn_accel, "max_turn_accel");
    } else {
      positive(track_width, "track_width");
      positive(max_wheel_speed, "max_wheel_speed");
      positive(max_wheel_accel, "max_wheel_accel");
    }
  }
};

class Unicycle {
 public:
  using State = Eigen::Matrix<double, 5, 1>;  ///< x, y, heading, v, omega
  using Control = Eigen::Vector2d;            ///< a, alpha
  using Config = Eigen::Vector3d;             ///< x, y, heading

  explicit Unicycle(UnicycleParams p = UnicycleParams::treaded()) : p_(std::move(p)) {
    p_.validate();
  }

  const UnicycleParams& params() const { return p_; }
  std::string_view name() const { return p_.name; }
  /// Every parameter, for roadmap fingerprints and reports. `constrain` appends
  /// " velocity_bounds=constrain"; `saturate` (the original behaviour) appends nothing, so the
  /// descriptions, hence the fingerprints of roadmaps and policy files made before the choice
  /// existed (examples/controllers/treaded.weights), stay valid for the saturating vehicles.
  std::string describe() const {
    char b[320];
    std::snprintf(
        b, sizeof b,
        "%s limits=%s v=%g w=%g a=%g alpha=%g track=%g wheel_v=%g wheel_a=%g body=%gx%g "
        "dt=%g",
        p_.name.c_str(), p_.limits == UnicycleParams::LimitModel::body ? "body" : "wheels",
        p_.max_speed, p_.max_turn_rate, p_.max_accel, p_.max_turn_accel, p_.track_width,
        p_.max_wheel_speed, p_.max_wheel_accel, p_.body_length, p_.body_width, p_.time_step);
    return std::string(b) + (constrained() ? " velocity_bounds=constrain" : "");
  }
  double time_step() const { return p_.time_step; }
  /// Velocity bounds as constraints (not saturation).
  bool constrained() const {
    return p_.velocity_bounds == UnicycleParams::VelocityBounds::constrain;
  }

  /// Under `constrain`: the velocities are within their bounds (up to 1e-9, rounding only), else
  /// the state is invalid. Always true under `saturate`, where step() keeps them in.
  bool state_in_bounds(const State& x) const {
    if (!constrained()) return true;
    constexpr double tol = 1e-9;
    if (p_.limits == UnicycleParams::LimitModel::body)
      return std::abs(x[3]) <= p_.max_speed + tol && std::abs(x[4]) <= p_.max_turn_rate + tol;
    const double half = 0.5 * p_.track_width * x[4];
    return std::abs(x[3] - half) <= p_.max_wheel_speed + tol &&
           std::abs(x[3] + half) <= p_.max_wheel_speed + tol;
  }

  State step(const State& x, const Control& u, double dt) const {
    State n;
    const double v = x[3], w = x[4];
    n[0] = x[0] + dt * v * std::cos(x[2]);
    n[1] = x[1] + dt * v * std::sin(x[2]);
    n[2] = wrap_angle(x[2] + dt * w);
    n[3] = v + dt * u[0];
    n[4] = w + dt * u[1];
    if (!constrained()) saturate_velocity(n);
    return n;
  }

  /// The heading (state component 2) is an angle: differences of states wrap there.
  static constexpr std::array<int, 1> angle_components() { return {2}; }
  Config to_config(const State& x) const { return Config(x[0], x[1], x[2]); }
  State from_config(const Config& q) const {
    State x;
    x << q[0], q[1], wrap_angle(q[2]), 0.0, 0.0;
    return x;
  }

  /// Uniform over the admissible control set (a box, or the wheel-acceleration diamond).
  Control sample_control(Rng& rng) const {
    if (p_.limits == UnicycleParams::LimitModel::body) {
      // Drawn one statement at a time, the second first: in one call's arguments the order of the
      // draws is unspecified (g++ drew them last to first, which every seeded result was made
      // with).
      const double turn = rng.uniform(-p_.max_turn_accel, p_.max_turn_accel);
      const double accel = rng.uniform(-p_.max_accel, p_.max_accel);
      return Control(accel, turn);
    }
    // Uniform wheel accelerations map linearly, hence uniformly, onto the diamond.
    const double al = rng.uniform(-p_.max_wheel_accel, p_.max_wheel_accel);
    const double ar = rng.uniform(-p_.max_wheel_accel, p_.max_wheel_accel);
    return Control(0.5 * (al + ar), (ar - al) / p_.track_width);
  }
  bool control_in_bounds(const Control& u) const {
    constexpr double tol = 1e-9;
    if (!std::isfinite(u[0]) || !std::isfinite(u[1])) return false;
    if (p_.limits == UnicycleParams::LimitModel::body)
      return std::abs(u[0]) <= p_.max_accel + tol && std::abs(u[1]) <= p_.max_turn_accel + tol;
    const double half = 0.5 * p_.track_width * u[1];
    return std::abs(u[0] - half) <= p_.max_wheel_accel + tol &&
           std::abs(u[0] + half) <= p_.max_wheel_accel + tol;
  }
  /// The control nearest u (componentwise) that keeps the next state within the velocity bounds
  /// too, under `constrain` with body limits (the trajectory optimiser's projection); otherwise
  /// clamp_control(u).
  Control admissible_control(const State& x, const Control& u) const {
    if (!constrained() || p_.limits != UnicycleParams::LimitModel::body) return clamp_control(u);
    const double dt = p_.time_step;
    auto within = [&](double a, double vel, double vmax, double amax) {
      const double lo = std::max(-amax, (-vmax - vel) / dt), hi = std::min(amax, (vmax - vel) / dt);
      return lo <= hi ? std::clamp(a, lo, hi) : std::clamp(a, -amax, amax);
    };
    return Control(within(u[0], x[3], p_.max_speed, p_.max_accel),
                   within(u[1], x[4], p_.max_turn_rate, p_.max_turn_accel));
  }
  /// Projects a control onto the admissible set (controllers use it to respect the bounds).
  Control clamp_control(const Control& u) const {
    if (p_.limits == UnicycleParams::LimitModel::body)
      return Control(std::clamp(u[0], -p_.max_accel, p_.max_accel),
                     std::clamp(u[1], -p_.max_turn_accel, p_.max_turn_accel));
    const double half = 0.5 * p_.track_width * u[1];
    const double al = std::clamp(u[0] - half, -p_.max_wheel_accel, p_.max_wheel_accel);
    const double ar = std::clamp(u[0] + half, -p_.max_wheel_accel, p_.max_wheel_accel);
    return Control(0.5 * (al + ar), (ar - al) / p_.track_width);
  }

  State sample_state(const Config& q, Rng& rng) const {
    State x = from_config(q);
    if (p_.limits == UnicycleParams::LimitModel::body) {
      x[3] = rng.uniform(-p_.max_speed, p_.max_speed);
      x[4] = rng.uniform(-p_.max_turn_rate, p_.max_turn_rate);
    } else {
      const double vl = rng.uniform(-p_.max_wheel_speed, p_.max_wheel_speed);
      const double vr = rng.uniform(-p_.max_wheel_speed, p_.max_wheel_speed);
      x[3] = 0.5 * (vl + vr);
      x[4] = (vr - vl) / p_.track_width;
    }
    return x;
  }

  /// Largest forward speed, m/s (bounds the rate at which position can change).
  double max_speed() const {
    return p_.limits == UnicycleParams::LimitModel::body ? p_.max_speed : p_.max_wheel_speed;
  }
  /// The farthest the position moves within t seconds from rest (explicit Euler, the forward
  /// speed's change a step bounded by the body's or a wheel's acceleration, its value by
  /// max_speed(), saturated or constrained alike): the roadmap builder's reach bound.
  double max_travel_from_rest(double t) const {
    const bool body = p_.limits == UnicycleParams::LimitModel::body;
    return euler_travel_from_rest(max_speed(), body ? p_.max_accel : p_.max_wheel_accel,
                                  p_.time_step, t);
  }
  /// Largest turn rate, rad/s.
  double max_turn_rate() const {
    return p_.limits == UnicycleParams::LimitModel::body
               ? p_.max_turn_rate
               : 2.0 * p_.max_wheel_speed / p_.track_width;
  }

  /// Tree metric: position in m, heading weighted by half a metre per radian, and velocities by
  /// one second (a velocity difference of 1 m/s counts like 1 m).
  WeightedMetric<5> state_metric() const {
    return WeightedMetric<5>({1.0, 1.0, 0.5, 1.0, 0.5}, {false, false, true, false, false});
  }
  /// Default configuration metric: SE(2), 0.5 m per radian of heading.
  WeightedMetric<3> config_metric() const { return se2_metric(1.0, 0.5); }

  static constexpr std::array<Component, 5> state_components() {
    return {{{"x", "m"}, {"y", "m"}, {"heading", "rad"}, {"v", "m/s"}, {"omega", "rad/s"}}};
  }
  static constexpr std::array<Component, 2> control_components() {
    return {{{"a", "m/s^2"}, {"alpha", "rad/s^2"}}};
  }

 private:
  void saturate_velocity(State& n) const {
    if (p_.limits == UnicycleParams::LimitModel::body) {
      n[3] = std::clamp(n[3], -p_.max_speed, p_.max_speed);
      n[4] = std::clamp(n[4], -p_.max_turn_rate, p_.max_turn_rate);
      return;
    }
    const double half = 0.5 * p_.track_width * n[4];
    const double vl = n[3] - half, vr = n[3] + half, m = p_.max_wheel_speed;
    if (std::abs(vl) <= m && std::abs(vr) <= m) return;  // no round trip: keeps step(x, u, 0) == x
    const double cl = std::clamp(vl, -m, m), cr = std::clamp(vr, -m, m);
    n[3] = 0.5 * (cl + cr);
    n[4] = (cr - cl) / p_.track_width;
  }

  UnicycleParams p_;
};

static_assert(System<Unicycle>);

}  // namespace rogue
