#pragma once
// Seeded, iteration-capped RoGuE plans on a Dynobench problem, checked as the program's users see
// them, for every planning test over Dynobench's problems (test_dynobench_planning.cpp,
// test_quad2d_recovery.cpp, test_car1_reversing.cpp, test_quad2dpole_control.cpp): the robot's own
// model and goal, the roadmap from its milestone grid (the program's defaults unless given) built
// on one thread, RogueTree with the robot's analytic controller, every plan re-propagated
// independently (plan_check.hpp) and judged by check_dynobench_trajectory.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "plan_check.hpp"
#include "rogue/cli/roadmap_setup.hpp"
#include "rogue/io/dynobench_check.hpp"
#include "rogue/io/dynobench_planning.hpp"
#include "rogue/io/dynobench_trajectory.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/rogue_tree.hpp"

namespace rogue::test {

/// examples/scenarios/dynobench/<name>.yaml ("quad2dpole_v0/up").
inline std::string dynobench_problem_file(const std::string& name) {
  return std::string(ROGUE_SCENARIO_DIR) + "/dynobench/" + name + ".yaml";
}

/// One seed's outcome (dynobench_plan).
struct DynobenchPlanOutcome {
  bool solved = false;
  bool accepted = false;  ///< re-propagated plan valid and accepted by Dynobench's checker
  std::uint64_t iterations = 0;
  double cost = 0.0;     ///< s, the plan's duration
  double seconds = 0.0;  ///< s of wall-clock time to the first plan (the roadmap not included)
  std::size_t milestones = 0, edges = 0;
};

/// Plans Dynobench problem `name` with robot R (see the file comment) for seeds 1 .. `seeds`,
/// each for at most `iterations` until its first plan, stopping at the first seed that solves if
/// `stop_at_solved`; every plan found is checked (CHECKs).
template <class R>
std::vector<DynobenchPlanOutcome> dynobench_plan(
    const std::string& name, std::uint64_t seeds, std::uint64_t iterations, bool stop_at_solved,
    const cli::RoadmapOptions& o = cli::roadmap_options(R::defaults)) {
  CAPTURE(name);
  const Scenario sc = load_scenario(dynobench_problem_file(name));
  const typename R::System s = R::make(sc);
  const auto problem = R::problem(sc, 0, s, {.radius = 0.0});  // 0: Dynobench's 0.03
  const auto controller = R::pose_controller(s);
  auto params = cli::build_params(o);
  params.threads = 1;
  params.progress = nullptr;
  auto built = build_roadmap(s, problem.validity, controller, R::roadmap_metric(s, o),
                             R::milestone_grid(sc, s, o), params);
  REQUIRE(built.num_milestones() > 0);
  const auto roadmap = std::make_shared<const decltype(built)>(std::move(built));
  std::vector<DynobenchPlanOutcome> out;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    CAPTURE(seed);
    const auto start = std::chrono::steady_clock::now();
    RogueTree<std::decay_t<decltype(problem)>, std::decay_t<decltype(controller)>> planner(
        problem, controller, roadmap,
        {.connection = params, .goal_leg = 10.0, .leg = R::defaults.leg}, seed);
    const auto sol = planner.solve({.iterations = iterations, .stop_at_first_solution = true});
    DynobenchPlanOutcome r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.solved = sol.solved;
    r.iterations = sol.stats.iterations;
    r.cost = sol.cost;
    r.milestones = roadmap->num_milestones();
    r.edges = roadmap->num_edges();
    if (sol.solved) {
      CHECK(sol.valid);
      check_plan_independently(problem, sol);
      CHECK(sol.goal_distance < 0.03);
      const auto report = check_dynobench_trajectory(s, sc, 0, to_dynobench_trajectory(sol));
      CHECK_MESSAGE(report.feasible(), report.str());
      r.accepted = sol.valid && report.feasible();
    }
    out.push_back(r);
    if (stop_at_solved && sol.solved) break;
  }
  return out;
}

/// Plans Dynobench problem `name` with robot R, seeds 1, 2, ... up to `seeds` until one solves
/// (REQUIREd), its plan checked; returns the seed that solved.
template <class R>
std::uint64_t plans_and_checks(const std::string& name, std::uint64_t seeds,
                               std::uint64_t iterations,
                               const cli::RoadmapOptions& o = cli::roadmap_options(R::defaults)) {
  const auto runs = dynobench_plan<R>(name, seeds, iterations, true, o);
  const auto& last = runs.back();
  MESSAGE(name << ": " << std::string(last.solved ? "solved" : "NOT solved") << " with seed "
               << runs.size() << " after " << last.iterations << " iterations, cost " << last.cost
               << " s, " << last.milestones << " milestones, " << last.edges << " edges");
  REQUIRE(last.solved);
  CHECK(last.accepted);
  return runs.size();
}

}  // namespace rogue::test
