// Plan improvement by local trajectory optimisation (improvement/trajectory_optimization.hpp): on a
// problem with a known optimum (a double integrator's minimum-time rest-to-rest move), on a
// detour around a wall, and inside the planners' anytime loop. Seeded and capped by iterations.
#include <doctest/doctest.h>

#include "improvement_test_helpers.hpp"
#include "plan_check.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/environment/empty_world.hpp"
#include "rogue/improvement/shortcut.hpp"
#include "rogue/improvement/trajectory_optimization.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/io/scenario_reader.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/problem/goals.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/unicycle.hpp"

using namespace rogue;
using namespace rogue::test;

TEST_CASE(
    "trajectory optimisation: a double integrator's rest-to-rest move approaches the minimum "
    "time 2 sqrt(D), every iterate decreasing the objective, controls in bounds") {
  const LineProblem problem = line_problem();
  auto path = slow_line_plan(problem);
  const int slow = path.total_steps();
  REQUIRE(slow * 0.1 > 1.5 * 2 * std::sqrt(kDistance));  // the warm start is far from optimal
  StepPropagator<Line, EmptyWorld> prop(Line{}, EmptyWorld{});
  TrajectoryOptimizer<Line> opt(Line{}, {.iterations = 200});
  Rng rng(1);
  PlannerStats stats;
  for (int round = 0; round < 60; ++round) {
    const int before = path.total_steps();
    const bool better = opt.improve(problem, prop, rng, path, 1, stats);
    CHECK(path.total_steps() <= before);
    CHECK(better == (path.total_steps() < before));
    const auto& j = opt.last_objectives();
    REQUIRE(!j.empty());
    for (std::size_t i = 1; i + (better ? 1 : 0) < j.size(); ++i) CHECK(j[i] < j[i - 1]);
  }
  const auto s = as_solution(problem, path);
  REQUIRE(s.valid);
  for (const auto& seg : path.segments) CHECK(Line{}.control_in_bounds(seg.control));
  const double optimum = 2 * std::sqrt(kDistance);
  MESSAGE("line: " << slow * 0.1 << " s -> " << s.cost << " s (optimum " << optimum << " s), "
                   << stats.optimizations_accepted << " of " << stats.optimization_rounds
                   << " rounds kept");
  CHECK(s.cost <= 1.1 * optimum);
  // Not faster than physics allows: the goal's 0.05 tolerance gives back at most a step or so.
  CHECK(s.cost >= 2 * std::sqrt(kDistance - 0.05) - 0.1);
  CHECK(stats.improvement_derivative_steps > 0);
}

TEST_CASE("trajectory optimisation: a detour round a wall gets shorter and never invalid (seeds)") {
  // The 12 x 8 m world with a wall at x = 4 (y in [-2.5, 2.5]) and a roundabout plan past it.
  const P problem = world_problem({Box{{4, 0}, {0.4, 5}}}, {8, 0});
  const Path detour = waypoint_plan(problem, {{1, -3.2, 1}, {3, 3.2, 0}, {6, 3.2, 0}, {6, -2, 0}});
  StepPropagator<Unicycle, PlanarValidity<Unicycle>> prop(problem.system, problem.validity);
  for (const double shrink : {0.05, 0.1, 0.2, 0.3}) {
    CAPTURE(shrink);
    TrajectoryOptimizer<Unicycle> opt(problem.system, {.shrink = shrink});
    Path path = detour;
    Rng rng(1);
    PlannerStats stats;
    for (int round = 0; round < 10; ++round) {
      const int before = path.total_steps();
      opt.improve(problem, prop, rng, path, 2, stats);
      CHECK(path.total_steps() <= before);
      const auto s = as_solution(problem, path);
      REQUIRE(s.valid);
    }
    MESSAGE("detour, cut " << shrink << ": " << detour.total_steps() * 0.1 << " s -> "
                           << path.total_steps() * 0.1 << " s");
    CHECK(path.total_steps() < detour.total_steps());
  }
}

TEST_CASE(
    "trajectory optimisation: DIRT with it (and with shortcuts in turn) returns valid plans") {
  using Opt = TrajectoryOptimizer<Unicycle>;
  using Both = ImproveInTurn<ControllerShortcut<Pose>, Opt>;
  static const Scenario narrow = load_scenario(std::string(ROGUE_SCENARIO_DIR) + "/narrow.yaml");
  const auto problem =
      planar_problem(narrow, 2, Unicycle(UnicycleParams::treaded()), {.radius = 0.5});
  for (std::uint64_t seed : {1u, 2u}) {
    CAPTURE(seed);
    Dirt<P> plain(problem, {}, RandomExpansion{}, seed);
    const auto without = plain.solve({.iterations = 8000});
    Dirt<P, improve<Opt>> optimized(problem, {}, RandomExpansion{}, seed, Opt(problem.system));
    const auto with = optimized.solve({.iterations = 8000});
    Dirt<P, improve<Both>> both(
        problem, {}, RandomExpansion{}, seed,
        Both(ControllerShortcut<Pose>(Pose(problem.system)), Opt(problem.system)));
    const auto with_both = both.solve({.iterations = 8000});
    REQUIRE(without.solved);
    for (const auto* s : {&with, &with_both}) {
      REQUIRE(s->solved);
      CHECK(s->valid);
      check_plan_independently(problem, *s);
      CHECK(s->stats.improvements_rejected == 0);
      CHECK(s->stats.optimization_rounds > 0);
      for (std::size_t i = 1; i < s->improvements.size(); ++i)
        CHECK(s->improvements[i].cost < s->improvements[i - 1].cost);
    }
    CHECK(with.stats.optimizations_accepted > 0);
    CHECK(with_both.stats.shortcut_attempts > 0);
    MESSAGE("DIRT seed " << seed << ": " << without.cost << " s without, " << with.cost
                         << " s optimised, " << with_both.cost << " s both");
  }
}

TEST_CASE("trajectory optimisation: parameters out of range are refused, naming the field") {
  const Line s;
  CHECK_THROWS_WITH_AS(TrajectoryOptimizer<Line>(s, {.shrink = 0}), doctest::Contains("shrink"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(TrajectoryOptimizer<Line>(s, {.shrink = 1}), doctest::Contains("shrink"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(TrajectoryOptimizer<Line>(s, {.control_weight = -1}),
                       doctest::Contains("control_weight"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(TrajectoryOptimizer<Line>(s, {.finite_difference = 0}),
                       doctest::Contains("finite_difference"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(TrajectoryOptimizer<Line>(s, {.iterations = -1}),
                       doctest::Contains("counts"), std::invalid_argument);
}
