#pragma once
/// \file
/// Dynobench's car with one trailer (model car1_v0, dynamics "car_with_trailers"): state
/// (x, y, theta0, theta1), the car's rear-axle reference point, the car's heading and the
/// trailer's; controls the speed v and the steering angle phi themselves. Follows
/// quimortiz/dynobench include/dynobench/car.hpp and src/car.cpp (Model_car_with_trailers), with
/// Model_robot::step and RnSOn::integrate (src/robot_models_base.cpp):
///
///   x+      = x + (v cos(theta0)) dt
///   y+      = y + (v sin(theta0)) dt
///   theta0+ = wrap(theta0 + (v / l tan(phi)) dt)
///   theta1+ = wrap(theta1 + (v / d sin(theta0 - theta1)) dt)
///
/// explicit Euler from the old state (the trailer uses the old theta0), both headings wrapped to
/// [-pi, pi), controls never clamped; l the wheelbase (0.25 m), d the hitch length (0.5 m).
///
/// Bounds: v in [min_vel, max_vel] = [-0.1, 0.5] m/s, |phi| <= max_steering_abs = 1.047198 rad
/// (the file's value, pi/3 to 6 digits). Dynobench's x_lb / x_ub bound only the position (from the
/// environment: the world's job here). Its model also keeps the hitch angle
/// |wrap(theta0 - theta1)| < diff_max_abs = pi/4 (Model_car_with_trailers::check_state and the
/// optimiser's inequality constraint; the model file does not set it, the code's default holds);
/// state_in_bounds enforces it, so a plan never jackknifes. Dynobench's trajectory checker does
/// NOT test it, and two of its own reference solutions exceed it (by 0.004 rad in kink_0 and
/// 0.031 rad in parallelpark_0: tests/test_dynobench_firstorder.cpp); set max_hitch_angle to pi
/// to accept what its checker accepts.
///
/// Collision shapes (Model_car_with_trailers::transformation_collision_geometries): the car, a
/// box of `size` (0.5 x 0.25 m) centred at (x, y) and turned by theta0; the trailer, a box of
/// `size_trailer` (0.3 x 0.25 m) centred d behind the reference point along the trailer's
/// heading, at (x, y) - d (cos theta1, sin theta1), turned by theta1.
///
/// Config: (x, y, theta0), the car's pose; from_config puts the trailer in line (theta1 =
/// theta0). Why not the full state: the roadmap's milestones are local goals for a controller
/// that steers the car, and no controller of a car can place the trailer at will: it follows.
/// A milestone with a trailer angle of its own would be reached only by chance (edges would be
/// rare), and the grid would need a fourth axis. In line is where a trailer settles after any
/// forward stretch (theta1' = v/d sin(theta0 - theta1) pulls it toward theta0), so a milestone's
/// state is the one the car most often arrives in; the trailer's remaining offset is part of the
/// roadmap's gap, closed by the tree, whose metric (state_metric) and Dynobench's goal test
/// (CarWithTrailerDistance) do weigh theta1.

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
#include <utility>

#include "rogue/base/angles.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/environment/geometry.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/dynobench/planar_shapes.hpp"

namespace rogue {

/// Parameters of CarWithTrailer; the defaults are models/car1_v0.yaml (and, for
/// max_hitch_angle, which that file does not set, Dynobench's Car_params default).
struct CarWithTrailerParams {
  std::string name = "car1_v0";    ///< the Dynobench model name, reported by name()
  double wheelbase = 0.25;         ///< l, m
  double hitch_length = 0.5;       ///< d, m (hitch_lengths[0]): reference point to trailer centre
  double min_vel = -0.1;           ///< lower bound of v, m/s (reverse)
  double max_vel = 0.5;            ///< upper bound of v, m/s
  double max_steering = 1.047198;  ///< |phi| bound, rad (max_steering_abs)
  /// Dynobench's max_angular_vel (10 rad/s): only its time lower bound reads it; no bound of the
  /// motion (the car turns at most max_vel tan(max_steering) / l = 3.46 rad/s). Kept to report.
  double max_angular_vel = 10.0;
  double max_hitch_angle = std::numbers::pi / 4;  ///< |theta0 - theta1| < this (diff_max_abs)
  double car_length = 0.5;                        ///< car box along theta0, m (size[0])
  double car_width = 0.25;                        ///< car box across, m (size[1])
  double trailer_length = 0.3;                    ///< trailer box along theta1, m (size_trailer[0])
  double trailer_width = 0.25;                    ///< trailer box across, m (size_trailer[1])
  double time_step = 0.1;                         ///< dt, s
  /// Dynobench's distance: position, car heading, trailer heading.
  std::array<double, 3> distance_weights{1.0, 0.5, 0.5};

  /// models/car1_v0.yaml.
  static CarWithTrailerParams car1_v0() { return {}; }

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const {
    auto positive = [&](double v, const char* what) { checked(v, kPositive, name + ": " + what); };
    positive(wheelbase, "wheelbase");
    positive(hitch_length, "hitch_length");
    checked(min_vel, kFinite, name + ": min_vel");
    positive(max_vel, "max_vel");
    if (!(min_vel < max_vel)) throw std::invalid_argument(name + ": min_vel must be < max_vel");
    checked(max_steering,
            {.min = 0, .max = std::numbers::pi / 2, .min_exclusive = true, .max_exclusive = true},
            name + ": max_steering");
    positive(max_angular_vel, "max_angular_vel");
    checked(max_hitch_angle, {.min = 0, .max = std::numbers::pi, .min_exclusive = true},
            name + ": max_hitch_angle");
    positive(car_length, "car_length");
    positive(car_width, "car_width");
    positive(trailer_length, "trailer_length");
    positive(trailer_width, "trailer_width");
    positive(time_step, "time_step");
    for (std::size_t i = 0; i < distance_weights.size(); ++i)
      checked(distance_weights[i], kNonNegative,
              name + ": distance_weights[" + std::to_string(i) + "]");
  }
};

/// Dynobench's distance between two car1 states (Model_car_with_trailers::distance):
/// w0 |(x, y) - (x', y')| + w1 |theta0 - theta0'| + w2 |theta1 - theta1'| (angles the shorter way
/// round). Models rogue::Distance.
class CarWithTrailerDistance {
 public:
  using State = Eigen::Vector4d;
  CarWithTrailerDistance() = default;
  /// Throws std::invalid_argument for a negative or non-finite weight.
  explicit CarWithTrailerDistance(const std::array<double, 3>& weights) : w_(weights) {
    for (double w : w_)
      if (!(w >= 0) || !std::isfinite(w))
        throw std::invalid_argument("CarWithTrailerDistance: weights must be finite and >= 0");
  }
  double distance(const State& a, const State& b) const {
    return w_[0] * std::hypot(a[0] - b[0], a[1] - b[1]) +
           w_[1] * std::abs(angle_difference(a[2], b[2])) +
           w_[2] * std::abs(angle_difference(a[3], b[3]));
  }
  const std::array<double, 3>& weights() const { return w_; }

 private:
  std::array<double, 3> w_{1.0, 0.5, 0.5};
};

static_assert(Distance<CarWithTrailerDistance, Eigen::Vector4d>);

class CarWithTrailer {
 public:
  using State = Eigen::Vector4d;    ///< x, y, theta0 (car), theta1 (trailer)
  using Control = Eigen::Vector2d;  ///< v, phi (steering angle)
  using Config = Eigen::Vector3d;   ///< x, y, theta0 (see the file comment)

  explicit CarWithTrailer(CarWithTrailerParams p = CarWithTrailerParams::car1_v0())
      : p_(std::move(p)) {
    p_.validate();
  }

  const CarWithTrailerParams& params() const { return p_; }
  std::string_view name() const { return p_.name; }
  std::string describe() const {
    char b[320];
    std::snprintf(b, sizeof b,
                  "%s l=%g d=%g v=[%g,%g] phi=%g hitch=%g car=%gx%g trailer=%gx%g dt=%g",
                  p_.name.c_str(), p_.wheelbase, p_.hitch_length, p_.min_vel, p_.max_vel,
                  p_.max_steering, p_.max_hitch_angle, p_.car_length, p_.car_width,
                  p_.trailer_length, p_.trailer_width, p_.time_step);
    return b;
  }
  double time_step() const { return p_.time_step; }

  /// One explicit Euler step in Dynobench's order (file comment); u as given, never clamped.
  State step(const State& x, const Control& u, double dt) const {
    const double v = u[0], phi = u[1];
    const double c = std::cos(x[2]), s = std::sin(x[2]);
    const double trailer_rate = v / p_.hitch_length * std::sin(x[2] - x[3]);
    State n;
    n[0] = x[0] + (v * c) * dt;
    n[1] = x[1] + (v * s) * dt;
    n[2] = wrap_angle(x[2] + (v / p_.wheelbase * std::tan(phi)) * dt);
    n[3] = wrap_angle(x[3] + trailer_rate * dt);
    return n;
  }

  /// Both headings (state components 2 and 3) are angles.
  static constexpr std::array<int, 2> angle_components() { return {2, 3}; }
  Config to_config(const State& x) const { return Config(x[0], x[1], x[2]); }
  /// The car at q with the trailer in line behind it.
  State from_config(const Config& q) const {
    const double heading = wrap_angle(q[2]);
    return State(q[0], q[1], heading, heading);
  }
  /// The car at q, the trailer's angle to it uniform within the hitch limit (as Dynobench's
  /// sample_uniform draws it).
  State sample_state(const Config& q, Rng& rng) const {
    State x = from_config(q);
    x[3] = wrap_angle(x[2] + rng.uniform(-p_.max_hitch_angle, p_.max_hitch_angle));
    return x;
  }

  /// The hitch angle, wrapped: theta0 - theta1 in [-pi, pi).
  static double hitch_angle(const State& x) { return angle_difference(x[2], x[3]); }
  /// Finite, and the hitch angle within its limit (strictly, as Dynobench's check_state; a limit
  /// of pi accepts every state).
  bool state_in_bounds(const State& x) const {
    if (!x.allFinite()) return false;
    return p_.max_hitch_angle >= std::numbers::pi || std::abs(hitch_angle(x)) < p_.max_hitch_angle;
  }

  Control sample_control(Rng& rng) const {
    // Drawn one statement at a time, the second first: in one call's arguments the order of the
    // draws is unspecified (g++ drew them last to first, which every seeded result was made with).
    const double steering = rng.uniform(-p_.max_steering, p_.max_steering);
    const double v = rng.uniform(p_.min_vel, p_.max_vel);
    return Control(v, steering);
  }
  bool control_in_bounds(const Control& u) const {
    constexpr double tol = 1e-9;  // rounding only
    return std::isfinite(u[0]) && std::isfinite(u[1]) && u[0] >= p_.min_vel - tol &&
           u[0] <= p_.max_vel + tol && std::abs(u[1]) <= p_.max_steering + tol;
  }
  Control clamp_control(const Control& u) const {
    return Control(std::clamp(u[0], p_.min_vel, p_.max_vel),
                   std::clamp(u[1], -p_.max_steering, p_.max_steering));
  }
  Control control_lower() const { return Control(p_.min_vel, -p_.max_steering); }
  Control control_upper() const { return Control(p_.max_vel, p_.max_steering); }

  /// Largest |v|, m/s: the reference point never moves faster (the config's position).
  double max_speed() const { return std::max(std::abs(p_.min_vel), std::abs(p_.max_vel)); }
  /// Largest |theta0'|, rad/s.
  double max_turn_rate() const { return max_speed() * std::tan(p_.max_steering) / p_.wheelbase; }
  /// Smallest turning radius of the reference point, m.
  double min_turn_radius() const { return p_.wheelbase / std::tan(p_.max_steering); }
  /// Every step may move the reference point max_speed() dt (the speed is a control).
  double max_travel_from_rest(double t) const {
    if (!(t > 0)) return 0.0;
    return max_speed() * p_.time_step * std::ceil(t / p_.time_step - 1e-9);
  }

  /// Tree metric: position in m, each heading 0.5 m per radian (Dynobench's weights, as a
  /// Euclidean norm).
  WeightedMetric<4> state_metric() const {
    return WeightedMetric<4>({1.0, 1.0, 0.5, 0.5}, {false, false, true, true});
  }
  /// Default configuration metric over the car's pose: SE(2), 0.5 m per radian.
  WeightedMetric<3> config_metric() const { return se2_metric(1.0, 0.5); }
  CarWithTrailerDistance dynobench_distance() const {
    return CarWithTrailerDistance(p_.distance_weights);
  }

  static constexpr std::array<Component, 4> state_components() {
    return {{{"x", "m"}, {"y", "m"}, {"heading", "rad"}, {"trailer_heading", "rad"}}};
  }
  static constexpr std::array<Component, 2> control_components() {
    return {{{"v", "m/s"}, {"steering", "rad"}}};
  }

  /// Dynobench's collision geometry for a car1 state, in its order: the car, then the trailer
  /// (see the file comment for where each is).
  std::array<PlacedShape, 2> collision_shapes(const State& x) const {
    const double d = p_.hitch_length;
    return {{{Footprint::rectangle(p_.car_length, p_.car_width), Pose2{x[0], x[1], x[2]}, "car"},
             {Footprint::rectangle(p_.trailer_length, p_.trailer_width),
              Pose2{x[0] - d * std::cos(x[3]), x[1] - d * std::sin(x[3]), x[3]}, "trailer"}}};
  }

 private:
  CarWithTrailerParams p_;
};

static_assert(System<CarWithTrailer>);

}  // namespace rogue
