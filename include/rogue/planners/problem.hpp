#pragma once
/// \file
/// A planning problem: system, validity, start state and goal region, plus what planners sample.
///
/// The goal region is { x : goal_metric.distance(M(x), goal) < goal_radius }. Which metric and
/// radius were used is part of every reported result (see describe_goal_test()).

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/concepts/validity.hpp"
#include "rogue/core/random.hpp"

namespace rogue {

template <System S, ValidityChecker<typename S::State> V,
          Distance<typename S::Config> GoalMetric =
              decltype(std::declval<const S&>().config_metric())>
struct Problem {
  using SystemType = S;
  using ValidityType = V;
  using GoalMetricType = GoalMetric;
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

  bool in_goal(const State& x) const { return goal_distance(x) < goal_radius; }
  double goal_distance(const State& x) const {
    return goal_metric.distance(system.to_config(x), goal);
  }
  /// Lower bound on the time to reach the goal region, seconds.
  double heuristic(const State& x) const {
    const double d = goal_distance(x) - goal_radius;
    return d > 0 ? d / heuristic_speed : 0.0;
  }
  Config sample_config(Rng& rng) const {
    Config q = sample_lower;
    for (int i = 0; i < q.size(); ++i) q[i] = rng.uniform(sample_lower[i], sample_upper[i]);
    return q;
  }
  State sample_state(Rng& rng) const { return system.sample_state(sample_config(rng), rng); }

  /// Throws std::invalid_argument naming the offending field. Planners call it once.
  void check() const {
    auto finite = [](const auto& v) {
      for (int i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i])) return false;
      return true;
    };
    if (!finite(start)) throw std::invalid_argument("problem.start contains NaN or infinity");
    if (!finite(goal)) throw std::invalid_argument("problem.goal contains NaN or infinity");
    if (!(goal_radius > 0) || !std::isfinite(goal_radius))
      throw std::invalid_argument("problem.goal_radius must be finite and > 0");
    if (!(heuristic_speed > 0) || !std::isfinite(heuristic_speed))
      throw std::invalid_argument("problem.heuristic_speed must be finite and > 0");
    if (!finite(sample_lower) || !finite(sample_upper))
      throw std::invalid_argument("problem.sample_lower/upper must be finite");
    for (int i = 0; i < sample_lower.size(); ++i)
      if (!(sample_lower[i] <= sample_upper[i]))
        throw std::invalid_argument("problem.sample_lower[" + std::to_string(i) +
                                    "] must be <= sample_upper");
    if (!validity.is_valid(start))
      throw std::invalid_argument("problem.start is in collision or outside the world bounds");
  }
};

}  // namespace rogue
