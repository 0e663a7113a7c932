#pragma once
/// \file
/// Plans (piecewise-constant controls), their re-propagation, and what a planner returns.

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "rogue/core/propagator.hpp"
#include "rogue/planners/budget.hpp"

namespace rogue {

/// Hold `control` for `steps` integration steps.
template <class Control>
struct Segment {
  Control control;
  int steps = 0;
  bool operator==(const Segment& o) const { return steps == o.steps && control == o.control; }
};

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

/// How far (state metric) a re-propagated plan may end from the tree's end state: rounding only.
inline constexpr double kReplayTolerance = 1e-6;

/// Re-propagates `plan` from the problem's start with a fresh propagator of the planner's
/// propagation strategy (so the planner's step count is not disturbed) and fills solution.valid,
/// .validation_message, .trajectory, .goal_distance. `expected_end` is the state the planner's tree
/// holds for the plan's end.
template <class Propagation = state_check, class ProblemT, class State, class Control>
void validate_solution(const ProblemT& problem, const State& expected_end,
                       Solution<State, Control>& solution) {
  typename Propagation::template type<typename ProblemT::SystemType,
                                      typename ProblemT::ValidityType>
      propagator(problem.system, problem.validity);
  solution.trajectory.clear();
  solution.trajectory.push_back(problem.start);
  solution.time_step = problem.system.time_step();
  State x = problem.start;
  std::ostringstream why;
  bool ok = propagator.is_valid(x);
  if (!ok) why << "start state is invalid";
  for (std::size_t i = 0; ok && i < solution.plan.size(); ++i) {
    const auto& seg = solution.plan[i];
    if (!problem.system.control_in_bounds(seg.control)) {
      ok = false;
      why << "segment " << i << ": control out of bounds";
      break;
    }
    const auto r = propagator.apply(x, seg.control, seg.steps, &solution.trajectory);
    x = r.end;
    if (!r.valid) {
      ok = false;
      why << "segment " << i << ": invalid state after " << r.steps << " of " << seg.steps
          << " steps";
    }
  }
  solution.goal_distance = problem.goal_distance(x);
  // The same controls give the same states up to rounding: a compiler may contract a * b + c
  // into one fused multiply-add in one inlined copy of step() and not in another (GCC does with
  // -march=native), which moves the end state by ~1e-15. What is executed is the re-propagated
  // trajectory (checked above and below); a larger gap means the dynamics are not deterministic.
  const double drift = problem.system.state_metric().distance(x, expected_end);
  if (ok && !(drift <= kReplayTolerance)) {
    ok = false;
    why << "re-propagated end state is " << drift
        << " from the tree's (state metric): non-deterministic dynamics?";
  }
  if (ok && solution.solved && !problem.in_goal(x)) {
    ok = false;
    why << "plan does not end in the goal region (distance " << solution.goal_distance << ")";
  }
  solution.valid = ok;
  solution.validation_message = ok ? "ok" : why.str();
}

}  // namespace rogue
