#pragma once
/// \file
/// A planning problem: system, validity, start state and goal region, plus what planners sample.
///
/// Every problem has a goal region (a GoalRegion, concepts/goal.hpp), which planners test. By
/// default it is the ConfigBall { x : goal_metric.distance(M(x), goal) < goal_radius } made from
/// the problem's own fields when the problem is made (problem/goals.hpp). A problem whose fourth
/// template argument is another GoalRegion (StateGoal, GoalSet or your own) tests that one
/// instead, e.g. a goal over the full state; `goal` is then still the configuration that RRT's
/// goal bias samples (at rest) and that RoGuE connects to the roadmap, so make it one inside the
/// region. Which goal test was used is part of every reported result (describe_goal()).
#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cmath>
#include <concepts>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rogue/base/fingerprint.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/goal.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/concepts/validity.hpp"
#include "rogue/problem/goals.hpp"

namespace rogue {

namespace detail {
/// A Problem's goal region when none is given: built from the problem's fields for a region that
/// can be (ConfigBall, the default), value-initialised otherwise (a stateless region).
template <class Region, class S, class Metric, class Config>
Region default_goal_region(const S& system, const Metric& metric, const Config& goal, double radius,
                           double speed) {
  if constexpr (std::constructible_from<Region, const S&, const Metric&, const Config&, double,
                                        double>)
    return Region(system, metric, goal, radius, speed);
  else
    return Region{};
}
}  // namespace detail

template <System S, ValidityChecker<typename S::State> V,
          Distance<typename S::Config> GoalMetric =
              decltype(std::declval<const S&>().config_metric()),
          GoalRegion<typename S::State> Region = ConfigBall<S, GoalMetric>>
struct Problem {
  using SystemType = S;
  using ValidityType = V;
  using GoalMetricType = GoalMetric;
  using RegionType = Region;
  using State = typename S::State;
  using Control = typename S::Control;
  using Config = typename S::Config;

  S system;
  V validity;
  GoalMetric goal_metric;
  State start;
  Config goal;
  double goal_radius = 0.5;
  /// Box over configurations from which planners sample (wrapped axes use their full range).
  Config sample_lower;
  Config sample_upper;
  /// An upper bound on how fast goal_metric.distance(M(x), goal) can shrink, per second. The
  /// heuristic max(0, d - goal_radius) / heuristic_speed is admissible when this holds.
  double heuristic_speed = 1.0;

  /// The goal region planners test. Unless given, the ball made from the fields above when the
  /// problem is made (aggregate initialisation runs this after them): assigning `goal`,
  /// `goal_radius` or `heuristic_speed` later does not move it, and check() refuses the
  /// mismatch; assign `goal_region` too (or make a new Problem).
  Region goal_region =
      detail::default_goal_region<Region>(system, goal_metric, goal, goal_radius, heuristic_speed);

  bool in_goal(const State& x) const { return goal_region.contains(x); }
  /// Distance to the goal, in the region's own distance.
  double goal_distance(const State& x) const { return goal_region.distance(x); }
  /// Lower bound on the time to reach the goal region, seconds.
  double heuristic(const State& x) const { return goal_region.heuristic(x); }
  /// The goal test in words.
  std::string describe_goal() const { return goal_region.describe(); }
  Config sample_config(Rng& rng) const {
    Config q = sample_lower;
    for (int i = 0; i < q.size(); ++i) q[i] = rng.uniform(sample_lower[i], sample_upper[i]);
    return q;
  }
  State sample_state(Rng& rng) const { return system.sample_state(sample_config(rng), rng); }

  /// Throws std::invalid_argument naming the offending field ("Problem.goal_radius: expected a
  /// number > 0, got nan"). Planners call it once.
  void check() const {
    checked_finite(start, "Problem.start");
    checked_finite(goal, "Problem.goal");
    checked(goal_radius, kPositive, "Problem.goal_radius");
    checked(heuristic_speed, kPositive, "Problem.heuristic_speed");
    // The default region copied the fields when the problem was made; a field assigned since
    // would silently not be the goal test.
    if constexpr (std::same_as<Region, ConfigBall<S, GoalMetric>>)
      if (!(goal_region.goal() == goal) || goal_region.radius() != goal_radius ||
          goal_region.speed() != heuristic_speed)
        throw std::invalid_argument(
            "Problem.goal_region: the goal ball differs from Problem.goal, goal_radius or "
            "heuristic_speed (assigned after the problem was made?); assign goal_region too");
    checked_finite(sample_lower, "Problem.sample_lower");
    checked_finite(sample_upper, "Problem.sample_upper");
    for (int i = 0; i < sample_lower.size(); ++i)
      checked(sample_upper[i], {.min = sample_lower[i]},
              "Problem.sample_upper[" + std::to_string(i) + "] (>= sample_lower)");
    if (!state_admissible(system, start))
      throw std::invalid_argument("Problem.start is outside the system's state (velocity) bounds");
    if (!validity.is_valid(start))
      throw std::invalid_argument("Problem.start is in collision or outside the world bounds");
  }
};

}  // namespace rogue
