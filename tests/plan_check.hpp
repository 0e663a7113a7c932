#pragma once
// Independent check of a returned plan, shared by the planner tests: replay it step by step with
// the system and the validity checker directly (not through the planner's code) and require every
// control in bounds, every state valid and within the system's own state bounds, the end in the
// goal region, the cost equal to the plan's duration and the reported trajectory ending where the
// replay ends (up to rounding).
#include <doctest/doctest.h>

#include "rogue/concepts/system.hpp"
#include "rogue/problem/solution.hpp"
#include "rogue/propagation/replay.hpp"

template <class P, class Sol>
void check_plan_independently(const P& problem, const Sol& s) {
  auto x = problem.start;
  double t = 0;
  for (const auto& seg : s.plan) {
    REQUIRE(problem.system.control_in_bounds(seg.control));
    REQUIRE(seg.steps > 0);
    for (int k = 0; k < seg.steps; ++k) {
      x = problem.system.step(x, seg.control, problem.system.time_step());
      REQUIRE(problem.validity.is_valid(x));
      REQUIRE(rogue::state_admissible(problem.system, x));  // velocity bounds as constraints
    }
    t += seg.steps * problem.system.time_step();
  }
  CHECK(problem.in_goal(x));
  CHECK(t == doctest::Approx(s.cost));
  REQUIRE(!s.trajectory.empty());
  // Equal up to rounding: GCC may contract a step's multiply-adds differently in different inlined
  // copies under -march=native (see kReplayTolerance).
  CHECK(problem.system.state_metric().distance(s.trajectory.back(), x) <= rogue::kReplayTolerance);
}
