// Plan improvement by shortcutting with the controller (improvement/shortcut.hpp): on hand-made
// plans (a zig-zag in an empty world, a detour around a wall) and inside the planners' anytime
// loop. Seeded and capped by iterations.
#include <doctest/doctest.h>

#include "improvement_test_helpers.hpp"
#include "narrow_fixture.hpp"
#include "plan_check.hpp"

#include <memory>
#include <string>
#include <vector>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/improvement/shortcut.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/planners/rrt.hpp"
#include "rogue/rogue_tree.hpp"
#include "rogue/systems/unicycle.hpp"

using namespace rogue;

namespace {

using namespace rogue::test;
using Shortcut = ControllerShortcut<Pose>;

}  // namespace

TEST_CASE("shortcut: a zig-zag plan in an empty world gets strictly cheaper and stays valid") {
  const P problem = world_problem({}, {8, 0});
  Path path = waypoint_plan(problem, {{2, 2, 0}, {4, -2, 0}, {6, 2, 0}});
  const int before = path.total_steps();
  REQUIRE(as_solution(problem, path).valid);

  StepPropagator<Unicycle, PlanarValidity<Unicycle>> prop(problem.system, problem.validity);
  Shortcut shortcut{Pose(problem.system)};
  Rng rng(3);
  PlannerStats stats;
  const bool improved = shortcut.improve(problem, prop, rng, path, 40, stats);
  CHECK(improved);
  CHECK(stats.shortcut_attempts == 40);
  CHECK(stats.shortcuts_accepted >= 1);
  CHECK(path.total_steps() < before);
  CHECK(path.unchanged_prefix < path.segments.size());
  // A straight 8 m run at 0.7 m/s takes at least 11.4 s; the zig-zag took much longer.
  MESSAGE("zig-zag " << before * 0.1 << " s -> " << path.total_steps() * 0.1 << " s");
  CHECK(path.total_steps() * 0.1 < 0.8 * before * 0.1);

  const auto s = as_solution(problem, path);
  CHECK(s.valid);
  CHECK(s.validation_message == "ok");
  check_plan_independently(problem, s);
  // The boundary states are the propagator's: re-propagation ends where the path says.
  CHECK(problem.system.state_metric().distance(s.trajectory.back(), path.states.back()) <=
        kReplayTolerance);
  REQUIRE(path.states.size() == path.segments.size() + 1);
  REQUIRE(path.steps.size() == path.states.size());
  auto x = problem.start;
  for (std::size_t k = 0; k < path.segments.size(); ++k) {
    x = prop.apply(x, path.segments[k].control, path.segments[k].steps).end;
    CHECK(problem.system.state_metric().distance(x, path.states[k + 1]) <= kReplayTolerance);
    CHECK(path.steps[k + 1] == path.steps[k] + path.segments[k].steps);
  }
}

TEST_CASE("shortcut: a shortcut through a wall is refused, and taken once the wall is gone") {
  // The plan goes round a wall between start and goal; the direct rollout would cross it.
  const Box wall{{4, 0}, {0.4, 5}};
  const P walled = world_problem({wall}, {8, 0});
  const P open = world_problem({}, {8, 0});
  const Path detour = waypoint_plan(walled, {{2, 3.2, 0}, {6, 3.2, 0}});
  REQUIRE(as_solution(walled, detour).valid);
  const std::size_t n = detour.segments.size();

  Shortcut shortcut{Pose(walled.system)};
  PlannerStats stats;
  {
    StepPropagator<Unicycle, PlanarValidity<Unicycle>> prop(walled.system, walled.validity);
    Path path = detour;
    CHECK_FALSE(shortcut.try_shortcut(walled, prop, path, 0, n, stats));
    CHECK(path.total_steps() == detour.total_steps());
    CHECK(path.segments.size() == n);
    // Many random attempts: whatever is kept never crosses the wall.
    Rng rng(5);
    shortcut.improve(walled, prop, rng, path, 60, stats);
    CHECK(path.total_steps() <= detour.total_steps());
    const auto s = as_solution(walled, path);
    CHECK(s.valid);
    check_plan_independently(walled, s);
  }
  {
    StepPropagator<Unicycle, PlanarValidity<Unicycle>> prop(open.system, open.validity);
    Path path = detour;
    CHECK(shortcut.try_shortcut(open, prop, path, 0, n, stats));
    CHECK(path.total_steps() < detour.total_steps());
    CHECK(as_solution(open, path).valid);
  }
}

namespace {

const Scenario& narrow() {
  static const Scenario sc = load_scenario(std::string(ROGUE_SCENARIO_DIR) + "/narrow.yaml");
  return sc;
}

template <template <class, class...> class Planner, class Params>
auto solve_narrow(std::size_t query, std::uint64_t seed, Params params, bool shortcutting,
                  std::uint64_t iterations, int attempts = 40) {
  const auto problem = planar_problem(narrow(), query, treaded(), {.radius = 0.5});
  using Improving = Planner<P, improve<Shortcut>>;
  Shortcut shortcut(Pose(problem.system), {.attempts_on_solution = shortcutting ? attempts : 0,
                                           .attempts_periodic = shortcutting ? 10 : 0});
  Improving planner(problem, params, RandomExpansion{}, seed, shortcut);
  auto s = planner.solve({.iterations = iterations});
  if (s.solved) check_plan_independently(problem, s);
  return s;
}

}  // namespace

TEST_CASE("shortcut: with zero attempts the planner is exactly the planner without the option") {
  const auto problem = planar_problem(narrow(), 0, treaded(), {.radius = 0.5});
  Dirt<P> plain(problem, {}, RandomExpansion{}, 2);
  const auto a = plain.solve({.iterations = 6000});
  const auto b = solve_narrow<Dirt>(0, 2, DirtParams{}, false, 6000);
  CHECK(a.stats.dynamics_steps == b.stats.dynamics_steps);
  CHECK(a.stats.nodes_added == b.stats.nodes_added);
  CHECK(a.cost == b.cost);
  CHECK(b.stats.shortcut_attempts == 0);
}

namespace {
/// An improver whose rounds draw random numbers and keep nothing.
struct FutileImprover {
  int* rounds;
  int attempts(bool, std::uint64_t) const { return 3; }
  template <class ProblemT, class PropagatorT, class Path>
  bool improve(const ProblemT&, PropagatorT&, Rng& rng, Path&, int attempts, PlannerStats&) {
    for (int i = 0; i < attempts; ++i) rng.uniform01();
    ++*rounds;
    return false;
  }
};
}  // namespace

TEST_CASE(
    "improvement: rounds that keep nothing leave the tree as without the option (the improver "
    "has its own random generator)") {
  const auto problem = planar_problem(narrow(), 2, treaded(), {.radius = 0.5});
  Dirt<P> plain(problem, {}, RandomExpansion{}, 1);
  const auto a = plain.solve({.iterations = 8000});
  int rounds = 0;
  Dirt<P, improve<FutileImprover>> futile(problem, {}, RandomExpansion{}, 1,
                                          FutileImprover{&rounds});
  const auto b = futile.solve({.iterations = 8000});
  REQUIRE(a.solved);
  CHECK(rounds > 100);
  CHECK(a.stats.nodes_added == b.stats.nodes_added);
  CHECK(a.stats.dynamics_steps == b.stats.dynamics_steps);
  CHECK(a.cost == b.cost);
  CHECK(a.improvements.size() == b.improvements.size());
}

TEST_CASE("shortcut: DIRT and RRT with shortcutting return valid plans no costlier than without") {
  // Same seed, same iteration cap. Not a guarantee for every seed: a shorter plan tightens DIRT's
  // branch and bound and its branch joins the tree, so the two trees grow apart after the first
  // solution (Narrow query 6, seed 4, DIRT ends at 39.6 s with shortcuts and 24.1 s without; see
  // docs/plan_quality.md). Query 2 is one where DIRT solves seeds 1, 2 and 4 within the cap.
  for (std::uint64_t seed : {1u, 2u, 4u}) {
    CAPTURE(seed);
    const auto without = solve_narrow<Dirt>(2, seed, DirtParams{}, false, 8000);
    const auto with = solve_narrow<Dirt>(2, seed, DirtParams{}, true, 8000);
    REQUIRE(without.solved);
    REQUIRE(with.solved);
    CHECK(with.valid);
    CHECK(with.stats.shortcuts_accepted > 0);
    CHECK(with.stats.improvements_rejected == 0);
    CHECK(with.cost < without.cost);
    MESSAGE("DIRT seed " << seed << ": " << without.cost << " s -> " << with.cost << " s");
    // Every improvement, shortcut or grown, is in the anytime record, cheaper than the last.
    REQUIRE(!with.improvements.empty());
    for (std::size_t i = 1; i < with.improvements.size(); ++i)
      CHECK(with.improvements[i].cost < with.improvements[i - 1].cost);
    CHECK(with.improvements.back().cost == doctest::Approx(with.cost));
  }
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    CAPTURE(seed);
    const auto without = solve_narrow<Rrt>(6, seed, RrtParams{}, false, 20000);
    const auto with = solve_narrow<Rrt>(6, seed, RrtParams{}, true, 20000);
    REQUIRE(without.solved);
    REQUIRE(with.solved);
    CHECK(with.valid);
    CHECK(with.cost < without.cost);
    MESSAGE("RRT seed " << seed << ": " << without.cost << " s -> " << with.cost << " s");
  }
}

TEST_CASE("shortcut: RogueTree with shortcutting returns valid plans, every improvement recorded") {
  const auto problem = planar_problem(narrow(), 6, treaded(), {.radius = 0.5});
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    CAPTURE(seed);
    RogueTree<P, Pose, improve<Shortcut>> planner(problem, Pose(problem.system),
                                                  fixture::narrow_roadmap(), {}, seed,
                                                  Shortcut(Pose(problem.system)));
    const auto s = planner.solve({.iterations = 3000});
    REQUIRE(s.solved);
    CHECK(s.valid);
    check_plan_independently(problem, s);
    CHECK(s.stats.shortcut_attempts > 0);
    CHECK(s.stats.improvements_rejected == 0);
    for (std::size_t i = 1; i < s.improvements.size(); ++i)
      CHECK(s.improvements[i].cost < s.improvements[i - 1].cost);
    CHECK(s.improvements.back().cost == doctest::Approx(s.cost));
    MESSAGE("RogueTree seed " << seed << ": " << s.cost << " s, " << s.stats.shortcuts_accepted
                              << " shortcuts kept");
  }
}

TEST_CASE("shortcut: never a costlier or invalid plan, over many seeds (property)") {
  const P problem = world_problem({Box{{4, 0}, {0.4, 5}}}, {8, 0});
  const Path detour = waypoint_plan(problem, {{1, -3.2, 1}, {3, 3.2, 0}, {6, 3.2, 0}, {6, -2, 0}});
  StepPropagator<Unicycle, PlanarValidity<Unicycle>> prop(problem.system, problem.validity);
  Shortcut shortcut{Pose(problem.system), {.toward_goal = 0.1}};
  int improved = 0;
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    CAPTURE(seed);
    Path path = detour;
    Rng rng(seed);
    PlannerStats stats;
    improved += shortcut.improve(problem, prop, rng, path, 8, stats) ? 1 : 0;
    CHECK(path.total_steps() <= detour.total_steps());
    const auto s = as_solution(problem, path);
    REQUIRE(s.valid);
    CHECK(problem.in_goal(s.trajectory.back()));
  }
  CHECK(improved > 0);
}

TEST_CASE("shortcut: parameters out of range are refused, naming the field") {
  const Pose pose(treaded());
  CHECK_THROWS_WITH_AS(Shortcut(pose, {.attempts_on_solution = -1}),
                       "ShortcutParams: attempts must be >= 0", std::invalid_argument);
  CHECK_THROWS_WITH_AS(Shortcut(pose, {.local_goal_radius = 0}),
                       "ShortcutParams.local_goal_radius must be > 0", std::invalid_argument);
  CHECK_THROWS_WITH_AS(Shortcut(pose, {.control_period = -1}),
                       "ShortcutParams.control_period must be > 0", std::invalid_argument);
  CHECK_THROWS_WITH_AS(Shortcut(pose, {.toward_goal = 2}),
                       "ShortcutParams.toward_goal must be in [0, 1]", std::invalid_argument);
}
