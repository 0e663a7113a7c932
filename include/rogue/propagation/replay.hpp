#pragma once
/// \file
/// Re-propagating a returned plan from the start with the planner's own propagation strategy: the
/// check every plan a planner returns must pass (DESIGN.md, section 5).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <sstream>
#include <string>

#include "rogue/problem/solution.hpp"
#include "rogue/propagation/propagator.hpp"

namespace rogue {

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
