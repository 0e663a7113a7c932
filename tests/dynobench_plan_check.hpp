#pragma once
// A seeded, iteration-capped RoGuE plan on a Dynobench problem, checked as the program's users see
// it: robot R's problem for the file (its own robot and model), a roadmap from R's milestone grid
// with R's controller, RogueTree with the program's defaults (goal leg 10 s, R's leg), seeds 1, 2,
// ... up to `seeds` until one solves; the plan re-propagated independently (plan_check.hpp) and
// judged by check_dynobench_trajectory. For any Dynobench robot of cli/dynobench_robots.hpp
// (tests/test_dynobench_planning.cpp's plans_and_checks is the same and can use this).
#include <doctest/doctest.h>

#include "plan_check.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>

#include "rogue/cli/roadmap_setup.hpp"
#include "rogue/io/dynobench_check.hpp"
#include "rogue/io/dynobench_trajectory.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/rogue_tree.hpp"

/// The shipped Dynobench problem `name` ("quad2dpole_v0/up").
inline std::string dynobench_problem_file(const std::string& name) {
  return std::string(ROGUE_SCENARIO_DIR) + "/dynobench/" + name + ".yaml";
}

/// Plans Dynobench problem `name` with robot R as the file comment says; returns the seed that
/// solved (REQUIREs one).
template <class R>
std::uint64_t dynobench_plans_and_checks(const std::string& name, std::uint64_t seeds,
                                         std::uint64_t iterations) {
  using namespace rogue;
  CAPTURE(name);
  const Scenario sc = load_scenario(dynobench_problem_file(name));
  const typename R::System s = R::make(sc);
  const auto problem = R::problem(sc, 0, s, {.radius = 0.0});  // 0: Dynobench's 0.03
  const auto controller = R::pose_controller(s);
  cli::RoadmapOptions o = cli::roadmap_options(R::defaults);
  auto params = cli::build_params(o);
  params.threads = 1;
  params.progress = nullptr;
  auto built = build_roadmap(s, problem.validity, controller, R::roadmap_metric(s, o),
                             R::milestone_grid(sc, s, o), params);
  REQUIRE(built.num_milestones() > 0);
  const auto roadmap = std::make_shared<const decltype(built)>(std::move(built));
  auto solve = [&](std::uint64_t seed) {
    RogueTree<std::decay_t<decltype(problem)>, std::decay_t<decltype(controller)>> planner(
        problem, controller, roadmap,
        {.connection = params, .goal_leg = 10.0, .leg = R::defaults.leg}, seed);
    return planner.solve({.iterations = iterations, .stop_at_first_solution = true});
  };
  std::uint64_t seed = 1;
  auto sol = solve(seed);
  while (seed < seeds && !sol.solved) sol = solve(++seed);
  MESSAGE(name << ": " << std::string(sol.solved ? "solved" : "NOT solved") << " with seed " << seed
               << " after " << sol.stats.iterations << " iterations, cost " << sol.cost << " s, "
               << roadmap->num_milestones() << " milestones, " << roadmap->num_edges() << " edges");
  REQUIRE(sol.solved);
  CHECK(sol.valid);
  check_plan_independently(problem, sol);
  CHECK(sol.goal_distance < 0.03);
  const auto report = check_dynobench_trajectory(s, sc, 0, to_dynobench_trajectory(sol));
  CHECK_MESSAGE(report.feasible(), report.str());
  return seed;
}
