#pragma once
// A seeded, iteration-capped RoGuE plan on a Dynobench problem, checked as the program's users
// see it, shared by the planning tests (test_quad2d_recovery.cpp, test_car1_reversing.cpp; the
// same as test_dynobench_planning.cpp's, which can use this header in its place): the robot's own
// model and goal, the roadmap from its milestone grid with the program's defaults, RogueTree with
// its analytic controller, the plan re-propagated independently (plan_check.hpp) and judged by
// check_dynobench_trajectory.
#include <doctest/doctest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>

#include "plan_check.hpp"
#include "rogue/cli/roadmap_setup.hpp"
#include "rogue/io/dynobench_check.hpp"
#include "rogue/io/dynobench_planning.hpp"
#include "rogue/io/dynobench_trajectory.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/rogue_tree.hpp"

namespace rogue::test {

/// examples/scenarios/dynobench/<name>.yaml.
inline std::string dynobench_problem_file(const std::string& name) {
  return std::string(ROGUE_SCENARIO_DIR) + "/dynobench/" + name + ".yaml";
}

/// Robot R's problem for Dynobench problem `name` (its own robot and model file), planned with
/// RoGuE-DIRT for at most `iterations`, with seed 1, else 2, ... up to `seeds` until one solves;
/// checks the plan as the program's users see it. The roadmap is the program's (`o`: the robot's
/// defaults) built on one thread.
template <class R>
void plans_and_checks(const std::string& name, std::uint64_t seeds, std::uint64_t iterations,
                      const cli::RoadmapOptions& o = cli::roadmap_options(R::defaults)) {
  CAPTURE(name);
  const Scenario sc = load_scenario(dynobench_problem_file(name));
  const typename R::System s = R::make(sc);
  const auto problem = R::problem(sc, 0, s, {.radius = 0.0});  // 0: Dynobench's 0.03
  const auto controller = R::pose_controller(s);
  const auto params = cli::build_params(o);
  auto built = build_roadmap(s, problem.validity, controller, R::roadmap_metric(s, o),
                             R::milestone_grid(sc, s, o), [&] {
                               auto p = params;
                               p.threads = 1;
                               p.progress = nullptr;
                               return p;
                             }());
  REQUIRE(built.num_milestones() > 0);
  const auto roadmap = std::make_shared<const decltype(built)>(std::move(built));
  auto solve = [&](std::uint64_t seed) {
    RogueTree<std::decay_t<decltype(problem)>, std::decay_t<decltype(controller)>> planner(
        problem, controller, roadmap,
        {.connection = params, .goal_leg = 10.0, .leg = R::defaults.leg}, seed);
    return planner.solve({.iterations = iterations, .stop_at_first_solution = true});
  };
  auto sol = solve(1);
  for (std::uint64_t seed = 2; seed <= seeds && !sol.solved; ++seed) sol = solve(seed);
  MESSAGE(name << ": " << std::string(sol.solved ? "solved" : "NOT solved") << " after "
               << sol.stats.iterations << " iterations, cost " << sol.cost << " s, "
               << roadmap->num_milestones() << " milestones, " << roadmap->num_edges() << " edges");
  REQUIRE(sol.solved);
  CHECK(sol.valid);
  check_plan_independently(problem, sol);
  CHECK(sol.goal_distance < 0.03);
  const auto report = check_dynobench_trajectory(s, sc, 0, to_dynobench_trajectory(sol));
  CHECK_MESSAGE(report.feasible(), report.str());
}

}  // namespace rogue::test
