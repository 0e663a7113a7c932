// Plan improvement by free-time trajectory optimisation (improvement/free_time_optimization.hpp):
// on a problem with a known optimum (a double integrator's minimum-time rest-to-rest move), on a
// detour around a wall with Dynobench's velocity constraints, and inside the planners' anytime
// loop (DIRT, RogueTree). Seeded and capped by iterations.
#include <doctest/doctest.h>

#include "improvement_test_helpers.hpp"
#include "narrow_fixture.hpp"
#include "plan_check.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "rogue/improvement/free_time_optimization.hpp"
#include "rogue/io/scenario_reader.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/rogue_tree.hpp"

using namespace rogue;
using namespace rogue::test;

TEST_CASE(
    "free-time optimisation: a double integrator's rest-to-rest move reaches the minimum time "
    "2 sqrt(D), the objective decreasing at every accepted step, controls in bounds") {
  const LineProblem problem = line_problem();
  auto path = slow_line_plan(problem);
  const int slow = path.total_steps();
  REQUIRE(slow * 0.1 > 1.5 * 2 * std::sqrt(kDistance));  // the warm start is far from optimal
  StepPropagator<Line, EmptyWorld> prop(Line{}, EmptyWorld{});
  FreeTimeOptimizer<Line> opt(Line{});
  Rng rng(1);
  PlannerStats stats;
  for (int round = 0; round < 8; ++round) {
    const int before = path.total_steps();
    const bool better = opt.improve(problem, prop, rng, path, 1, stats);
    CHECK(path.total_steps() <= before);
    CHECK(better == (path.total_steps() < before));
    const auto& j = opt.last_objectives();
    REQUIRE(!j.empty());
    for (std::size_t i = 1; i < j.size(); ++i) CHECK(j[i] < j[i - 1]);
    const auto s = as_solution(problem, path);
    REQUIRE(s.valid);
  }
  for (const auto& seg : path.segments) CHECK(Line{}.control_in_bounds(seg.control));
  const double cost = path.total_steps() * 0.1, optimum = 2 * std::sqrt(kDistance);
  MESSAGE("line, free time: " << slow * 0.1 << " s -> " << cost << " s (optimum " << optimum
                              << " s), " << stats.optimizations_accepted << " of "
                              << stats.optimization_rounds << " rounds kept");
  // The 8.3 s plan reaches the optimum (to a step); then each pull-in variant is tried at most
  // once on it, and no round after that until the plan changes.
  CHECK(cost <= optimum + 0.1 + 1e-9);
  CHECK(cost >= 2 * std::sqrt(kDistance - 0.05) - 0.1);  // not faster than physics allows
  const auto failed = stats.optimization_rounds - stats.optimizations_accepted;
  CHECK(failed >= 1);
  CHECK(failed <= FreeTimeOptimizer<Line>::kPullInVariants.size());
  const auto rounds = stats.optimization_rounds;
  CHECK_FALSE(opt.improve(problem, prop, rng, path, 1, stats));
  CHECK(stats.optimization_rounds == rounds);
  CHECK(stats.improvement_derivative_steps > 0);
}

TEST_CASE(
    "free-time optimisation: a detour round a wall under velocity constraints gets shorter, "
    "never invalid, every velocity and control within bounds") {
  // The 12 x 8 m world with a wall at x = 4, and Dynobench's unicycle2 (|v|, |w| <= 0.5 as
  // constraints): a time-optimal speed profile runs into them.
  P problem = world_problem({Box{{4, 0}, {0.4, 5}}}, {8, 0});
  problem.system = Unicycle(UnicycleParams::unicycle2());
  problem.validity = PlanarValidity<Unicycle>(problem.validity.shared_world(),
                                              footprint_of(problem.system), problem.system);
  const Path detour = waypoint_plan(problem, {{1, -3.2, 1}, {3, 3.2, 0}, {6, 3.2, 0}, {6, -2, 0}});
  REQUIRE(as_solution(problem, detour).valid);
  StepPropagator<Unicycle, PlanarValidity<Unicycle>> prop(problem.system, problem.validity);
  FreeTimeOptimizer<Unicycle> opt(problem.system);
  Path path = detour;
  Rng rng(1);
  PlannerStats stats;
  for (int round = 0; round < 4; ++round) {
    const int before = path.total_steps();
    opt.improve(problem, prop, rng, path, 1, stats);
    CHECK(path.total_steps() <= before);
    const auto s = as_solution(problem, path);
    REQUIRE(s.valid);
    for (const auto& x : s.trajectory) REQUIRE(problem.system.state_in_bounds(x));
    for (const auto& seg : path.segments) REQUIRE(problem.system.control_in_bounds(seg.control));
  }
  MESSAGE("detour, free time: " << detour.total_steps() * 0.1 << " s -> "
                                << path.total_steps() * 0.1 << " s, "
                                << stats.optimizations_accepted << " rounds kept");
  CHECK(path.total_steps() < 0.95 * detour.total_steps());
}

TEST_CASE(
    "free-time optimisation: DIRT and RogueTree with it return valid plans, each cheaper than "
    "the last") {
  using Opt = FreeTimeOptimizer<Unicycle>;
  static const Scenario narrow = load_scenario(std::string(ROGUE_SCENARIO_DIR) + "/narrow.yaml");
  const auto dirt_problem = planar_problem(narrow, 2, treaded(), {.radius = 0.5});
  const auto tree_problem = planar_problem(narrow, 6, treaded(), {.radius = 0.5});
  std::uint64_t kept = 0;
  for (std::uint64_t seed : {1u, 2u}) {
    CAPTURE(seed);
    Dirt<P, improve<Opt>> dirt(dirt_problem, {}, RandomExpansion{}, seed, Opt(treaded()));
    RogueTree<P, Pose, improve<Opt>> tree(tree_problem, Pose(treaded()), fixture::narrow_roadmap(),
                                          {}, seed, Opt(treaded()));
    const auto d = dirt.solve({.iterations = 8000});
    const auto r = tree.solve({.iterations = 3000});
    auto check = [&](const std::string& planner, const P& problem, const auto& s) {
      CAPTURE(planner);
      REQUIRE(s.solved);
      CHECK(s.valid);
      check_plan_independently(problem, s);
      CHECK(s.stats.improvements_rejected == 0);
      CHECK(s.stats.optimization_rounds > 0);
      for (std::size_t i = 1; i < s.improvements.size(); ++i)
        CHECK(s.improvements[i].cost < s.improvements[i - 1].cost);
      kept += s.stats.optimizations_accepted;
      MESSAGE(planner << " seed " << seed << ": " << s.cost << " s, "
                      << s.stats.optimizations_accepted << " of " << s.stats.optimization_rounds
                      << " rounds kept");
    };
    check("DIRT", dirt_problem, d);
    check("RogueTree", tree_problem, r);
  }
  CHECK(kept > 0);
}

TEST_CASE("free-time optimisation: parameters out of range are refused, naming the field") {
  const Line s;
  CHECK_THROWS_WITH_AS(FreeTimeOptimizer<Line>(s, {.min_time_scale = 0}),
                       doctest::Contains("min_time_scale"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(FreeTimeOptimizer<Line>(s, {.min_time_scale = 1}),
                       doctest::Contains("min_time_scale"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(FreeTimeOptimizer<Line>(s, {.goal_weight = 0}),
                       doctest::Contains("goal_weight"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(FreeTimeOptimizer<Line>(s, {.track_weight = -1}),
                       doctest::Contains("track_weight"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(FreeTimeOptimizer<Line>(s, {.pull_in_slack = -0.1}),
                       doctest::Contains("pull_in_slack"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(FreeTimeOptimizer<Line>(s, {.finite_difference = 0}),
                       doctest::Contains("finite_difference"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(FreeTimeOptimizer<Line>(s, {.work_share = -1}),
                       doctest::Contains("work_share"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(FreeTimeOptimizer<Line>(s, {.iterations = -1}), doctest::Contains("counts"),
                       std::invalid_argument);
}

TEST_CASE("free-time optimisation: work_share defers rounds while their steps exceed the tree's") {
  const LineProblem problem = line_problem();
  auto path = slow_line_plan(problem);
  StepPropagator<Line, EmptyWorld> prop(Line{}, EmptyWorld{});
  FreeTimeOptimizer<Line> opt(Line{}, {.work_share = 1});
  Rng rng(1);
  PlannerStats stats;
  // Nothing spent yet: the first round may run (0 <= 1 x 0) and is kept.
  REQUIRE(opt.improve(problem, prop, rng, path, 1, stats));
  // Its steps, through the propagator or not, are the round's, not the tree's.
  const std::uint64_t spent = stats.improvement_derivative_steps + prop.dynamics_steps();
  REQUIRE(spent > 0);
  auto other = slow_line_plan(problem);
  CHECK_FALSE(opt.improve(problem, prop, rng, other, 1, stats));
  CHECK(stats.optimization_rounds == 1);
  // Once the tree has spent as many, rounds run again.
  prop.apply(problem.start, Line::Control(0.0), static_cast<int>(spent) - 1);
  CHECK_FALSE(opt.improve(problem, prop, rng, other, 1, stats));
  CHECK(stats.optimization_rounds == 1);
  prop.apply(problem.start, Line::Control(0.0), 1);
  CHECK(opt.improve(problem, prop, rng, other, 1, stats));
  CHECK(stats.optimization_rounds == 2);
}
