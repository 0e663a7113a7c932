#pragma once
/// \file
/// Pose-reaching controller for Dynobench's first-order planar vehicles: Unicycle1 (models
/// unicycle1_v0, v1, v2) and CarWithTrailer (car1_v0), whose controls are velocities (speed and
/// turn rate, or speed and steering angle).
///
/// The law, evaluated afresh at every call from the current state (a feedback law; nothing is
/// stored between calls, so copies on several threads need no locks):
/// 1. Plan the fastest path from the current pose to the goal pose made of at most three
///    constant-control pieces the vehicle can drive (below). Its duration is the path time.
/// 2. The path's own control: the ONE constant control that, held for `control_period`, covers
///    the path's distance and heading change over that time (the time-weighted mean of its
///    pieces; within the bounds because each piece is and the control set is a box; for the car,
///    the mean curvature as a steering angle).
/// 3. Vehicles that cannot turn on the spot also score a grid of constant controls over the
///    whole control box (21 for a unicycle, 14 for the car), each held for the period through the
///    system's own step: the time until the hold enters the goal ball (`goal_radius`, as the
///    rollout's), else the period plus the path time from where it ends; a hold that leaves the
///    state bounds (the car's hitch limit) is out. The best score wins, the path's own control on
///    ties. This is what makes the law converge: paths are planned at `turn_margin` (0.8) of the
///    largest turn rate, and a vehicle that drifted off a final circle of the planned radius (the
///    Euler steps alone shift it by about r omega dt / 2) gets back with the full rate, where a
///    path planned at the limit could only start another loop. Measured with the path's control
///    alone, planned at the full rate: unicycle1_v1 reached 84% of the goals below at eps 0.5
///    with 1 s holds, 62% at eps 0.1 with 0.1 s holds (100% and 100% with this step).
///
/// The paths, by what the vehicle can do:
/// - It can stop and turn on the spot (the speed range holds 0: unicycle1_v0): turn to face the
///   goal position, drive straight at full speed, turn to the goal heading; or the same backwards
///   when the speed range holds negative speeds; each turn the quicker way round at that side's
///   rate. Step 3 is skipped: these paths have no tightest circle to drift off, and their time
///   jumps at the goal position (facing a centimetre's offset is a half turn), which would make a
///   greedy choice chatter.
/// - It cannot stop (a minimum forward speed: unicycle1_v1, v2): a Dubins path (the fastest of
///   LSL, RSR, LSR, RSL, LRL, RLR) whose left and right turns may have different radii: arcs at
///   the minimum speed and turn_margin of that side's largest rate (radius 0.25 / 0.4 = 0.625 m,
///   and 1.25 m to the right for unicycle1_v2), straights at max_vel.
/// - The car with trailer, forward: all at max_vel, no turn tighter than the radius R at which
///   the trailer's steady
///   hitch angle asin(d / R) is `hitch_margin` of its limit (0.8 x pi/4: R = 0.85 m for d = 0.5 m;
///   the car alone could turn at 0.14 m); the scored controls reach half-way from there to the
///   limit (R = 0.77 m). With the curvature within 1/R the hitch angle never exceeds the larger of
///   its start value and asin(d / R), since (theta0 - theta1)' = v (kappa - sin(theta0 - theta1) /
///   d); so a trailer that starts within its limit stays within it. The trailer is not steered: it
///   follows the car, and straightens behind it on every straight.
/// - The car with trailer, backing up (allow_reverse, min_vel < 0): when the trailer's goal pose
///   (in line behind q) lies behind the trailer within a cone (reverse_cone) and backing up
///   there at |min_vel| (ahead plus aside) is sooner than the forward path plus three hitch
///   lengths of straightening. Backing up, a trailer is unstable (the hitch angle grows: it
///   jackknifes), so it is steered: seen from behind it is a forward vehicle of curvature
///   -tan(hitch) / d, which follows the line through its goal pose (a damped approach, within the
///   curvature of hitch_margin of the limit), and the car's curvature sin(hitch) / d +
///   hitch_gain (hitch - reference) holds the hitch angle that gives it (its error decays by e
///   per 1 / hitch_gain metres backed). Arriving at the goal on the line with the hitch
///   straight is arriving at the full state, the trailer in line: what a forward approach gets
///   only after a long straight. This is what parks the car in Dynobench's parallelpark_0.
///
/// Measured (tests/test_dynobench_firstorder.cpp, "first-order pose reaching: 50 random starts
/// and goals", run with -s to print): 50 seeded random start and goal poses in a 6 x 6 m empty
/// world (the size of Dynobench's problems), the car's trailer starting in line, reached = inside
/// eps of the goal pose (the car's) in se2_metric(1, 0.5), T_max = 60 s, the controller's
/// control_period and goal_radius equal to the rollout's. Mean time of the reaching rollouts in
/// brackets.
///
///   model          period   eps 0.5        eps 0.1        eps 0.03
///   unicycle1_v0   1 s      100% (9.6 s)   100% (11.4 s)  100% (11.8 s)
///   unicycle1_v0   0.1 s    100% (9.6 s)   100% (11.4 s)  100% (11.7 s)
///   unicycle1_v1   1 s      100% (13.0 s)  100% (17.9 s)  100% (21.3 s)
///   unicycle1_v1   0.1 s    100% (10.3 s)  100% (11.6 s)  100% (11.7 s)
///   unicycle1_v2   1 s      100% (14.4 s)  100% (17.0 s)  100% (19.0 s)
///   unicycle1_v2   0.1 s    100% (12.9 s)  100% (14.2 s)  100% (14.4 s)
///   car1_v0        1 s      100% (11.9 s)  100% (14.9 s)   86% (23.0 s)
///   car1_v0        0.1 s    100% (11.8 s)  100% (13.6 s)  100% (19.3 s)
///
/// With the trailer starting bent (uniform within its limit), eps 0.1: 100% at both periods.
/// No rollout ever left the hitch limit. With the trailer's goal in line (Dynobench's full-state
/// goal, 0.03 in its distance), tests/test_car1_reversing.cpp: from 1 m ahead of the goal and up
/// to 0.45 m aside (a parallel park) 46% of 200 seeded starts, forward only 2%; from 0.05-0.4 m
/// ahead with small errors 26% against 1%. A call costs one path plan, plus (step 3) one hold of a
/// period and one plan per scored control (22 for a unicycle, 15 for the car): the 1300 rollouts
/// of the table take about a second (-O1).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <concepts>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rogue/base/angles.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/controllers/first_order_paths.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/dynobench/car1.hpp"
#include "rogue/systems/dynobench/unicycle1.hpp"

namespace rogue {

/// Options of FirstOrderPoseReaching.
struct FirstOrderPoseParams {
  /// How long the rollout holds each control, s: set it to the rollout's control period (the
  /// returned control reproduces the path over this time; a longer hold overshoots the path's
  /// switching points, a shorter one lags behind them).
  double control_period = 1.0;
  /// Unicycles: the planned paths turn at this fraction of each side's largest rate (in (0, 1]);
  /// the candidate controls use the full rate, which corrects the drift that a path planned at
  /// the limit could not (a goal on a tightest circle that the robot has drifted off is reached
  /// only after another full loop).
  double turn_margin = 0.8;
  /// Car only: the planned turns keep the trailer's steady hitch angle at this fraction of the
  /// system's limit, the candidate controls at half-way between it and the limit (in (0, 1)).
  double hitch_margin = 0.8;
  /// The rollout's goal radius in the system's config_metric() (se2_metric(1, 0.5): m, and 0.5 m
  /// per radian): scoring a candidate control, a hold that enters this ball ends there, as the
  /// rollout does. Set it to the rollout's; a larger one would count near misses as arrivals.
  double goal_radius = 0.5;
  /// Vehicles that can stop: also consider driving to the goal backwards. The car with trailer
  /// (whose speed range holds negative speeds): back the trailer to its goal pose, steering the
  /// hitch angle, when that is sooner than the forward path.
  bool allow_reverse = true;
  /// Car only, backing up: the hitch angle's error decays by e per 1 / hitch_gain metres backed
  /// (1/m).
  double hitch_gain = 15.0;
  /// Car only, backing up: the trailer heads for its goal line at this angle per metre off it
  /// (rad/m), at most reverse_intercept (rad), and turns toward that heading at
  /// reverse_heading_gain curvature per radian (1/m): a damped approach (about 0.2 m).
  double reverse_lateral_gain = 4.0;
  double reverse_intercept = 0.6;
  double reverse_heading_gain = 8.0;
  /// Car only: backing up is tried when the trailer's goal lies behind it within |lateral| <=
  /// reverse_cone ahead + reverse_cone_offset (m), the trailer facing away from it within
  /// reverse_heading (rad). Outside the cone the line is not met before the goal. Measured
  /// (tests/test_car1_reversing.cpp, test_dynobench_firstorder.cpp): this cone keeps the car's
  /// pose reaching as it was without reversing (eps 0.03: 84% and 100% at 1 s and 0.1 s holds);
  /// the wider one Car1Robot uses (1, 0.05 m, 1.2 rad) backs up from further aside, which
  /// Dynobench's full-state goal in a parking slot needs, but then often drives back and forth
  /// near a pose goal (56% and 66%).
  double reverse_cone = 0.5;
  double reverse_cone_offset = 0.02;
  double reverse_heading = 0.6;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const {
    checked(control_period, kPositive, "FirstOrderPoseParams.control_period");
    checked(goal_radius, kNonNegative, "FirstOrderPoseParams.goal_radius");
    checked(turn_margin, {.min = 0, .max = 1, .min_exclusive = true},
            "FirstOrderPoseParams.turn_margin");
    checked(hitch_margin, {.min = 0, .max = 1, .min_exclusive = true, .max_exclusive = true},
            "FirstOrderPoseParams.hitch_margin");
    checked(hitch_gain, kPositive, "FirstOrderPoseParams.hitch_gain");
    checked(reverse_lateral_gain, kPositive, "FirstOrderPoseParams.reverse_lateral_gain");
    checked(reverse_intercept, {.min = 0, .max = std::numbers::pi / 2, .min_exclusive = true},
            "FirstOrderPoseParams.reverse_intercept");
    checked(reverse_heading_gain, kPositive, "FirstOrderPoseParams.reverse_heading_gain");
    checked(reverse_cone, kNonNegative, "FirstOrderPoseParams.reverse_cone");
    checked(reverse_cone_offset, kNonNegative, "FirstOrderPoseParams.reverse_cone_offset");
    checked(reverse_heading, {.min = 0, .max = std::numbers::pi},
            "FirstOrderPoseParams.reverse_heading");
  }
};

/// Pose-reaching law for Unicycle1 and CarWithTrailer (see the file comment); models
/// rogue::Controller. Holds its parameters, a copy of the system and its candidate controls;
/// copies are independent.
template <class S>
requires std::same_as<S, Unicycle1> || std::same_as<S, CarWithTrailer>
class FirstOrderPoseReaching {
 public:
  using System = S;
  using State = typename S::State;
  using Control = typename S::Control;
  using Config = typename S::Config;

  /// Throws std::invalid_argument for bad parameters, or (Unicycle1) for a vehicle that cannot
  /// turn both ways, which no path here serves.
  explicit FirstOrderPoseReaching(S system, FirstOrderPoseParams p = {})
      : system_(std::move(system)), p_(p) {
    p_.validate();
    hold_steps_ =
        std::max(1, static_cast<int>(std::lround(p_.control_period / system_.time_step())));
    setup();
  }

  /// The control toward the goal pose q (the car's pose for the car) from x; within the bounds.
  Control control(const State& x, const Config& q) const {
    const detail::PiecewisePath path = plan(system_.to_config(x), q);
    if constexpr (std::same_as<S, CarWithTrailer>) {
      if (reverses_) {
        // Forward, the trailer straightens behind the car by e per hitch length driven: three
        // of them (e^-3, 5% of its angle) after the car's path ends.
        const double settle = 3.0 * system_.params().hitch_length / system_.params().max_vel;
        const std::optional<Reversing> back = reverse(x, q);
        if (back && back->time < path.duration + settle && holds_in_bounds(x, back->control))
          return back->control;
      }
    }
    Control best = path_control(path);
    if (candidates_.empty()) return best;
    double best_cost = hold_cost(x, best, q);
    for (const Control& u : candidates_) {
      const double c = hold_cost(x, u, q);
      if (c < best_cost - 1e-9) {
        best_cost = c;
        best = u;
      }
    }
    return best;
  }

  /// The path time from pose `from` to pose `to` (s) that scores the controls: the fastest
  /// planned path's duration (infinite when none).
  double path_time(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
    return plan(from, to).duration;
  }

  static constexpr std::string_view name() { return "first_order_pose"; }
  /// Name and every parameter, for fingerprints.
  std::string describe() const {
    std::string s(name());
    auto add = [&s](const char* key, double v) {
      char buf[32];
      const auto res = std::to_chars(buf, buf + sizeof buf, v);
      s += ' ';
      s += key;
      s += '=';
      s.append(buf, res.ptr);
    };
    add("control_period", p_.control_period);
    add("goal_radius", p_.goal_radius);
    if constexpr (std::same_as<S, CarWithTrailer>) {
      add("hitch_margin", p_.hitch_margin);
      add("hitch_gain", p_.hitch_gain);
      add("reverse_lateral_gain", p_.reverse_lateral_gain);
      add("reverse_intercept", p_.reverse_intercept);
      add("reverse_heading_gain", p_.reverse_heading_gain);
      add("reverse_cone", p_.reverse_cone);
      add("reverse_cone_offset", p_.reverse_cone_offset);
      add("reverse_heading", p_.reverse_heading);
    } else
      add("turn_margin", p_.turn_margin);
    s += p_.allow_reverse ? " reverse=1" : " reverse=0";
    return s;
  }
  const FirstOrderPoseParams& params() const { return p_; }
  const S& system() const { return system_; }
  /// The turn radii the planned paths use, left and right, m (0 for turns on the spot).
  std::pair<double, double> turn_radii() const {
    if (can_turn_on_spot_) return {0.0, 0.0};
    return {model_.radius(1), model_.radius(-1)};
  }
  /// The constant controls tried besides the path's own (see the file comment).
  const std::vector<Control>& candidates() const { return candidates_; }

 private:
  detail::PiecewisePath plan(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
    return can_turn_on_spot_ ? detail::turn_drive_turn(from, to, model_)
                             : detail::dubins(from, to, model_);
  }

  /// The constant control that reproduces the path's first period (its heading change and
  /// length), within the bounds: the mean of pieces that each are.
  Control path_control(const detail::PiecewisePath& path) const {
    const detail::PathPiece mean = detail::mean_over(path, p_.control_period);
    if constexpr (std::same_as<S, Unicycle1>) {
      // At the goal, or no path: the slowest admissible straight.
      if (!(mean.duration > 0)) return system_.clamp_control(Control(0.0, 0.0));
      return system_.clamp_control(Control(mean.v, mean.omega));
    } else {
      const auto& cp = system_.params();
      if (!(mean.duration > 0) || !(mean.v > 0)) return Control(cp.max_vel, 0.0);
      // Curvature omega / v as a steering angle: tan(phi) = l omega / v.
      return system_.clamp_control(Control(mean.v, std::atan(cp.wheelbase * mean.omega / mean.v)));
    }
  }

  /// Backing up (car only): the control and the time it expects to take.
  struct Reversing {
    Control control;
    double time;
  };

  /// The car with trailer backing up to q (the car's goal pose, the trailer in line behind it),
  /// when the trailer's goal lies behind it, within the cone |lateral| <= reverse_cone ahead +
  /// reverse_cone_offset, the trailer facing away from it within reverse_heading; nullopt
  /// otherwise. The
  /// trailer, seen from behind, is a forward vehicle (heading theta1 + pi, curvature -tan(hitch) /
  /// d: its centre moves at v cos(hitch) along theta1 and turns at v sin(hitch) / d) that follows
  /// the line through its goal pose: it heads for the line at an intercept angle of
  /// reverse_lateral_gain per metre off it (at most reverse_intercept), turns toward that heading
  /// at reverse_heading_gain per radian, within the curvature of hitch_margin of the hitch
  /// limit; the car holds the hitch angle that gives this curvature (reverse_hitch). The time:
  /// ahead plus lateral, at |min_vel|.
  std::optional<Reversing> reverse(const State& x, const Config& q) const {
    const auto& cp = system_.params();
    const double d = cp.hitch_length;
    const Eigen::Vector2d trailer(x[0] - d * std::cos(x[3]), x[1] - d * std::sin(x[3]));
    const Eigen::Vector2d goal(q[0] - d * std::cos(q[2]), q[1] - d * std::sin(q[2]));
    const double travel = q[2] + std::numbers::pi;  // the trailer's direction backing up
    const Eigen::Vector2d along(std::cos(travel), std::sin(travel)), left(-along[1], along[0]);
    const double ahead = (goal - trailer).dot(along);
    const double lateral = (trailer - goal).dot(left);
    const double heading = angle_difference(x[3] + std::numbers::pi, travel);
    if (!(ahead > 0) || std::abs(lateral) > p_.reverse_cone * ahead + p_.reverse_cone_offset ||
        std::abs(heading) > p_.reverse_heading)
      return std::nullopt;
    const double intercept =
        -std::clamp(p_.reverse_lateral_gain * lateral, -p_.reverse_intercept, p_.reverse_intercept);
    const double limit = p_.hitch_margin * cp.max_hitch_angle;
    const double kappa_max = std::tan(limit) / d;
    const double kappa = std::clamp(p_.reverse_heading_gain * angle_difference(intercept, heading),
                                    -kappa_max, kappa_max);
    const double hitch_reference = -std::atan(d * kappa);
    return Reversing{reverse_hitch(x, hitch_reference), (ahead + std::abs(lateral)) / -cp.min_vel};
  }

  /// Backing up at min_vel, the car's curvature that brings the hitch angle to `reference`:
  /// kappa0 = sin(hitch) / d + hitch_gain (hitch - reference). Backing up, hitch' = v (kappa0 -
  /// sin(hitch) / d) with v < 0, so the error decays by e per 1 / hitch_gain metres backed;
  /// unsteered (kappa0 = 0) the hitch angle of a reversing trailer grows: it jackknifes.
  Control reverse_hitch(const State& x, double reference) const {
    const auto& cp = system_.params();
    const double hitch = CarWithTrailer::hitch_angle(x);
    const double kappa0 = std::sin(hitch) / cp.hitch_length + p_.hitch_gain * (hitch - reference);
    return system_.clamp_control(Control(cp.min_vel, std::atan(cp.wheelbase * kappa0)));
  }

  /// Every state of a period's hold of u from x within the system's bounds.
  bool holds_in_bounds(const State& x, const Control& u) const {
    State y = x;
    for (int k = 1; k <= hold_steps_; ++k) {
      y = system_.step(y, u, system_.time_step());
      if (!system_.state_in_bounds(y)) return false;
    }
    return true;
  }

  /// Time to the goal when u is held for a period from x: the step at which the pose enters
  /// the goal ball, if it does (the rollout stops there), else the period plus the path time
  /// from where the period ends; infinite when a state on the way leaves the system's bounds (the
  /// car's hitch limit). A state that is merely on a good path does not end the score early:
  /// the hold goes on past it.
  double hold_cost(const State& x, const Control& u, const Config& q) const {
    const double dt = system_.time_step();
    State y = x;
    for (int k = 1; k <= hold_steps_; ++k) {
      y = system_.step(y, u, dt);
      if (!system_.state_in_bounds(y)) return std::numeric_limits<double>::infinity();
      if (goal_metric_.distance(system_.to_config(y), q) < p_.goal_radius) return k * dt;
    }
    return hold_steps_ * dt + path_time(system_.to_config(y), q);
  }

  void setup() {
    auto grid = [](double lo, double hi, int n) {
      std::vector<double> v;
      for (int i = 0; i < n; ++i) v.push_back(lo + (hi - lo) * i / (n - 1));
      return v;
    };
    if constexpr (std::same_as<S, Unicycle1>) {
      const auto& up = system_.params();
      if (!(up.min_angular_vel < 0 && up.max_angular_vel > 0))
        throw std::invalid_argument(std::string(system_.name()) +
                                    ": FirstOrderPoseReaching needs turn rates of both signs");
      model_.left_rate = p_.turn_margin * up.max_angular_vel;
      model_.right_rate = -p_.turn_margin * up.min_angular_vel;
      model_.straight_speed = up.max_vel;
      can_turn_on_spot_ = up.min_vel <= 0.0;
      if (can_turn_on_spot_)
        model_.reverse_speed = p_.allow_reverse && up.min_vel < 0 ? up.min_vel : 0.0;
      else  // tightest planned turns: the minimum speed
        model_.left_speed = model_.right_speed = up.min_vel;
      // Candidates span the whole box: the full turn rate corrects what the planned one cannot.
      // A vehicle that turns on the spot needs none (its paths have no tightest circle to drift
      // off), and its path time jumps at the goal position (facing a centimetre's offset is a
      // half turn), which would make a greedy choice among them chatter.
      if (!can_turn_on_spot_)
        for (double v : grid(up.min_vel, up.max_vel, 3))
          for (double w : grid(up.min_angular_vel, up.max_angular_vel, 7))
            candidates_.push_back(system_.clamp_control(Control(v, w)));
    } else {
      const auto& cp = system_.params();
      // Turns whose steady hitch angle is a fraction of the limit; see the file comment.
      auto radius_for = [&](double fraction) {
        const double steady = fraction * cp.max_hitch_angle;
        const double r = steady < std::numbers::pi / 2 ? cp.hitch_length / std::sin(steady) : 0.0;
        return std::max(system_.min_turn_radius(), r);
      };
      const double planned = radius_for(p_.hitch_margin);
      const double tightest = radius_for(0.5 * (1.0 + p_.hitch_margin));
      can_turn_on_spot_ = false;
      model_.straight_speed = model_.left_speed = model_.right_speed = cp.max_vel;
      model_.left_rate = model_.right_rate = cp.max_vel / planned;
      for (double v : {cp.max_vel, 0.5 * cp.max_vel})
        for (double kappa : grid(-1.0 / tightest, 1.0 / tightest, 7))
          candidates_.push_back(system_.clamp_control(Control(v, std::atan(cp.wheelbase * kappa))));
      reverses_ = p_.allow_reverse && cp.min_vel < 0;
    }
  }

  S system_;
  FirstOrderPoseParams p_;
  int hold_steps_ = 1;
  WeightedMetric<3> goal_metric_ = system_.config_metric();
  detail::TurnModel model_;
  bool reverses_ = false;  ///< the car backs up (allow_reverse and a negative min_vel)
  bool can_turn_on_spot_ = false;
  std::vector<Control> candidates_;
};

static_assert(Controller<FirstOrderPoseReaching<Unicycle1>, Unicycle1>);
static_assert(Controller<FirstOrderPoseReaching<CarWithTrailer>, CarWithTrailer>);

}  // namespace rogue
