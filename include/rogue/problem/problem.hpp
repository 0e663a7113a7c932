#pragma once
/// \file
/// A planning problem: system, validity, start state and goal region, plus what planners sample.
///
/// The goal region is, by default, the ball { x : goal_metric.distance(M(x), goal) < goal_radius }
/// around the goal configuration. A problem whose fourth template argument is a GoalRegion
/// (concepts/goal.hpp: StateGoal, GoalSet or your own) tests `goal_region` instead, e.g. a goal
/// over the full state; `goal` is then still the configuration that RRT's goal bias samples (at
/// rest) and that RoGuE connects to the roadmap, so make it one inside the region. Which goal
/// test was used is part of every reported result (describe_goal()).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cmath>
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

namespace rogue {

/// The default goal region of a Problem: the ball around its goal configuration.
struct ConfigBall {};

template <System S, ValidityChecker<typename S::State> V,
          Distance<typename S::Config> GoalMetric =
              decltype(std::declval<const S&>().config_metric()),
          class Region = ConfigBall>
requires std::same_as<Region, ConfigBall> || GoalRegion<Region, typename S::State>
struct Problem {
  using SystemType = S;
  using ValidityType = V;
  using GoalMetricType = GoalMetric;
  using RegionType = Region;
  static constexpr bool has_goal_region = !std::same_as<Region, ConfigBall>;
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

  /// A goal region that replaces the ball (when Region is not ConfigBall).
  [[no_unique_address]] Region goal_region{};

  bool in_goal(const State& x) const {
    if constexpr (has_goal_region)
      return goal_region.contains(x);
    else
      return goal_distance(x) < goal_radius;
  }
  /// Distance to the goal: of M(x) to the goal configuration, or the region's own.
  double goal_distance(const State& x) const {
    if constexpr (has_goal_region)
      return goal_region.distance(x);
    else
      return goal_metric.distance(system.to_config(x), goal);
  }
  /// Lower bound on the time to reach the goal region, seconds.
  double heuristic(const State& x) const {
    if constexpr (has_goal_region) {
      return goal_region.heuristic(x);
    } else {
      const double d = goal_distance(x) - goal_radius;
      return d > 0 ? d / heuristic_speed : 0.0;
    }
  }
  /// The goal test in words.
  std::string describe_goal() const {
    if constexpr (has_goal_region)
      return goal_region.describe();
    else
      return "d(M(x), " + detail::format_values(goal) + ") < " + detail::format_double(goal_radius);
  }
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
    if (!has_goal_region) {
      checked(goal_radius, kPositive, "Problem.goal_radius");
      checked(heuristic_speed, kPositive, "Problem.heuristic_speed");
    }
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
