#pragma once
/// \file
/// 5-D kinematic bicycle ("car"): state (x, y, heading, steering angle phi, v), controls
/// (steering rate, acceleration), explicit Euler at a fixed step. Rear-axle reference point.
///
///   x' = v cos(theta), y' = v sin(theta), theta' = v tan(phi) / L, phi' = u_phi, v' = u_a
///
/// phi and v saturate at their bounds, so every control in bounds is admissible everywhere.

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
#include "rogue/concepts/system.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/body.hpp"

namespace rogue {

struct CarParams {
  std::string name = "car";
  double wheelbase = 0.6;                        ///< L, m
  double max_steering = std::numbers::pi / 3.0;  ///< |phi| bound, rad
  double min_speed = -0.2;                       ///< m/s (reverse)
  double max_speed = 0.7;                        ///< m/s
  double max_steering_rate = 0.5;                ///< |u_phi| bound, rad/s
  double max_accel = 0.2;                        ///< |u_a| bound, m/s^2
  double body_length = 0.9;                      ///< footprint along the heading, m
  double body_width = 0.5;                       ///< footprint across the heading, m
  double time_step = 0.1;                        ///< s

  void validate() const {
    auto positive = [&](double v, const char* what) { checked(v, kPositive, name + ": " + what); };
    positive(wheelbase, "wheelbase");
    positive(max_steering, "max_steering");
    positive(max_speed, "max_speed");
    positive(max_steering_rate, "max_steering_rate");
    positive(max_accel, "max_accel");
    positive(body_length, "body_length");
    positive(body_width, "body_width");
    positive(time_step, "time_step");
    if (!(min_speed <= 0.0))
      throw std::invalid_argument(name + ": min_speed must be <= 0 (a car at rest is a state)");
    if (!(max_steering < std::numbers::pi / 2))
      throw std::invalid_argument(name + ": max_steering must be < pi/2");
  }
};

class Car {
 public:
  using State = Eigen::Matrix<double, 5, 1>;  ///< x, y, heading, phi, v
  using Control = Eigen::Vector2d;            ///< steering rate, acceleration
  using Config = Eigen::Vector3d;             ///< x, y, heading

  explicit Car(CarParams p = {}) : p_(std::move(p)) { p_.validate(); }

  const CarParams& params() const { return p_; }
  std::string_view name() const { return p_.name; }
  /// Every parameter, for roadmap fingerprints and reports.
  std::string describe() const {
    char b[320];
    std::snprintf(b, sizeof b, "%s L=%g phi=%g v=[%g,%g] phi_rate=%g a=%g body=%gx%g dt=%g",
                  p_.name.c_str(), p_.wheelbase, p_.max_steering, p_.min_speed, p_.max_speed,
                  p_.max_steering_rate, p_.max_accel, p_.body_length, p_.body_width, p_.time_step);
    return b;
  }
  double time_step() const { return p_.time_step; }

  State step(const State& x, const Control& u, double dt) const {
    State n;
    const double v = x[4];
    n[0] = x[0] + dt * v * std::cos(x[2]);
    n[1] = x[1] + dt * v * std::sin(x[2]);
    n[2] = wrap_angle(x[2] + dt * v * std::tan(x[3]) / p_.wheelbase);
    n[3] = std::clamp(x[3] + dt * u[0], -p_.max_steering, p_.max_steering);
    n[4] = std::clamp(v + dt * u[1], p_.min_speed, p_.max_speed);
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

  Control sample_control(Rng& rng) const {
    // Drawn one statement at a time, the second first: in one call's arguments the order of the
    // draws is unspecified (g++ drew them last to first, which every seeded result was made with).
    const double accel = rng.uniform(-p_.max_accel, p_.max_accel);
    const double steering_rate = rng.uniform(-p_.max_steering_rate, p_.max_steering_rate);
    return Control(steering_rate, accel);
  }
  bool control_in_bounds(const Control& u) const {
    constexpr double tol = 1e-9;
    return std::isfinite(u[0]) && std::isfinite(u[1]) &&
           std::abs(u[0]) <= p_.max_steering_rate + tol && std::abs(u[1]) <= p_.max_accel + tol;
  }
  Control clamp_control(const Control& u) const {
    return Control(std::clamp(u[0], -p_.max_steering_rate, p_.max_steering_rate),
                   std::clamp(u[1], -p_.max_accel, p_.max_accel));
  }
  State sample_state(const Config& q, Rng& rng) const {
    State x = from_config(q);
    x[3] = rng.uniform(-p_.max_steering, p_.max_steering);
    x[4] = rng.uniform(p_.min_speed, p_.max_speed);
    return x;
  }

  double max_speed() const { return std::max(p_.max_speed, -p_.min_speed); }
  /// The farthest the position moves within t seconds from rest (explicit Euler, speed within
  /// [min_speed, max_speed], its change a step at most max_accel dt): the roadmap's reach bound.
  double max_travel_from_rest(double t) const {
    return euler_travel_from_rest(max_speed(), p_.max_accel, p_.time_step, t);
  }
  double max_turn_rate() const { return max_speed() * std::tan(p_.max_steering) / p_.wheelbase; }

  /// Tree metric: position in m, heading 0.5 m/rad, steering 0.3 m/rad, speed 1 s.
  WeightedMetric<5> state_metric() const {
    return WeightedMetric<5>({1.0, 1.0, 0.5, 0.3, 1.0}, {false, false, true, false, false});
  }
  WeightedMetric<3> config_metric() const { return se2_metric(1.0, 0.5); }

  static constexpr std::array<Component, 5> state_components() {
    return {{{"x", "m"}, {"y", "m"}, {"heading", "rad"}, {"steering", "rad"}, {"v", "m/s"}}};
  }
  static constexpr std::array<Component, 2> control_components() {
    return {{{"steering_rate", "rad/s"}, {"accel", "m/s^2"}}};
  }

 private:
  CarParams p_;
};

static_assert(System<Car>);

}  // namespace rogue
