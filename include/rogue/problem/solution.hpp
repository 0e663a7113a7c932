#pragma once
/// \file
/// Plans (piecewise-constant controls) and what a planner returns (re-propagating a plan:
/// propagation/replay.hpp).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "rogue/concepts/expansion.hpp"  // Segment: a plan is made of them
#include "rogue/problem/budget.hpp"

namespace rogue {

/// The time at integration step `k` of a plan with step `dt`, s, computed from the step index: when
/// a second holds a whole number n of steps (dt = 0.1, 0.05, 0.01 s, ...) it is k / n, the double
/// nearest the decimal (so files read 0.3, not k * dt = 0.30000000000000004); otherwise k * dt.
inline double step_time(std::size_t k, double dt) {
  const double per_second = std::round(1.0 / dt);
  if (per_second >= 1 && std::abs(per_second * dt - 1.0) < 1e-12)
    return static_cast<double>(k) / per_second;
  return static_cast<double>(k) * dt;
}

template <class State, class Control>
struct Solution {
  /// The plan ends in the goal region. When false and `plan` is not empty, the plan is the best
  /// approximate one: it ends at the tree node closest to the goal.
  bool solved = false;
  bool approximate = false;
  /// Re-propagating `plan` from the start with the planner's propagator stayed valid, kept every
  /// control within bounds, reproduced the tree's end state and, when solved, ended in the goal
  /// region. A planner result with solved && !valid is a bug; `validation_message` says why.
  bool valid = false;
  std::string validation_message;
  double cost = std::numeric_limits<double>::infinity();           ///< plan duration, s
  double goal_distance = std::numeric_limits<double>::infinity();  ///< of the plan's end state
  double time_step = 0.0;
  std::vector<Segment<Control>> plan;
  std::vector<State> trajectory;          ///< the start, then one state per integration step
  std::vector<Improvement> improvements;  ///< anytime record: every time the best cost improved
  PlannerStats stats;

  double time_to_first_solution() const {
    return improvements.empty() ? std::numeric_limits<double>::quiet_NaN()
                                : improvements.front().seconds;
  }
};

}  // namespace rogue
