// Goal regions defined by the user: a goal over the full state (arrive at rest) and a set of goals,
// through the planners and the re-validation of their plans.
#include <doctest/doctest.h>

#include "narrow_fixture.hpp"
#include "plan_check.hpp"

#include <memory>
#include <string>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/problem/goals.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/rogue_tree.hpp"
#include "rogue/systems/unicycle.hpp"

using namespace rogue;

namespace {

using State = Unicycle::State;
using AtRest = StateGoal<State, WeightedMetric<5>>;

using fixture::narrow;
using fixture::treaded;
/// Query q of Narrow with the goal region `region`; `goal` stays the query's configuration.
template <class Region>
Problem<Unicycle, PlanarValidity<Unicycle>, WeightedMetric<3>, Region> with_region(std::size_t q,
                                                                                   Region region) {
  const auto p = planar_problem(narrow(), q, treaded(), {.radius = 0.5});
  return {p.system,      p.validity,     p.goal_metric,  p.start,           p.goal,
          p.goal_radius, p.sample_lower, p.sample_upper, p.heuristic_speed, std::move(region)};
}
/// At rest within 0.3 of the query's goal pose in the vehicle's state metric. The metric's
/// weighted state derivative is at most 1.5 per second (speed, half the turn rate, the
/// accelerations), which keeps the heuristic admissible.
AtRest at_rest(std::size_t q) {
  const auto p = planar_problem(narrow(), q, treaded());
  return AtRest(treaded().from_config(p.goal), treaded().state_metric(), 0.3, 1.5);
}

const std::shared_ptr<const Roadmap<Eigen::Vector3d>>& roadmap() {
  return fixture::narrow_roadmap();
}

}  // namespace

TEST_CASE("StateGoal: inside means close in every state component, velocities included") {
  const AtRest g(State(1, 2, 0, 0, 0), treaded().state_metric(), 0.3, 1.5);
  CHECK(g.contains(State(1.1, 2, 0, 0, 0)));
  CHECK_FALSE(g.contains(State(1, 2, 0, 0.5, 0)));  // at the goal pose, but moving
  CHECK(g.distance(State(1, 2, 0, 0.5, 0)) == doctest::Approx(0.5));
  CHECK(g.heuristic(State(1, 2, 0, 0.5, 0)) == doctest::Approx(0.2 / 1.5));
  CHECK(g.heuristic(State(1.1, 2, 0, 0, 0)) == 0.0);
  CHECK(g.describe().find("(1, 2, 0, 0, 0)") != std::string::npos);
  CHECK_THROWS_AS(AtRest(State::Constant(NAN), treaded().state_metric(), 0.3, 1.5),
                  std::invalid_argument);
  CHECK_THROWS_WITH_AS(AtRest(State::Zero(), treaded().state_metric(), 0.0, 1.5),
                       "StateGoal: tolerance: expected a number > 0, got 0", std::invalid_argument);
  CHECK_THROWS_WITH_AS(AtRest(State::Zero(), treaded().state_metric(), 0.3, NAN),
                       "StateGoal: rate: expected a number > 0, got nan", std::invalid_argument);
}

TEST_CASE("GoalSet: inside one member is inside; distance and heuristic are the members' minimum") {
  const GoalSet<AtRest> set({AtRest(State(0, 0, 0, 0, 0), treaded().state_metric(), 0.3, 1.5),
                             AtRest(State(5, 0, 0, 0, 0), treaded().state_metric(), 0.3, 1.5)});
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {  // oracle: the members one by one
    const State x = treaded().sample_state({rng.uniform(-2, 7), rng.uniform(-2, 2), 0}, rng);
    const auto& a = set.members()[0];
    const auto& b = set.members()[1];
    CHECK(set.contains(x) == (a.contains(x) || b.contains(x)));
    CHECK(set.distance(x) == std::min(a.distance(x), b.distance(x)));
    CHECK(set.heuristic(x) == std::min(a.heuristic(x), b.heuristic(x)));
  }
  CHECK_THROWS_AS(GoalSet<AtRest>({}), std::invalid_argument);
}

TEST_CASE("RogueTree with a goal over the full state arrives at rest, and the plan is checked so") {
  for (std::size_t q : {1u, 5u}) {
    CAPTURE(q);
    const auto problem = with_region(q, at_rest(q));
    RogueTree<decltype(problem), PoseReaching<Unicycle>> planner(
        problem, PoseReaching<Unicycle>(treaded()), roadmap(), {}, 2);
    const auto s = planner.solve({.iterations = 60000, .stop_at_first_solution = true});
    REQUIRE(s.solved);
    CHECK(s.valid);
    check_plan_independently(problem, s);  // in_goal: the full-state test
    const State& end = s.trajectory.back();
    CHECK(std::abs(end[3]) < 0.3);  // stopped (v)
    CHECK(problem.describe_goal().find("full state") != std::string::npos);
  }
}

TEST_CASE("RogueTree with a set of goals ends in one of them") {
  // The roadmap leads to query 5's goal configuration; the set also holds query 4's.
  const auto problem = with_region(5, GoalSet<AtRest>({at_rest(4), at_rest(5)}));
  RogueTree<decltype(problem), PoseReaching<Unicycle>> planner(
      problem, PoseReaching<Unicycle>(treaded()), roadmap(), {}, 4);
  const auto s = planner.solve({.iterations = 60000, .stop_at_first_solution = true});
  REQUIRE(s.solved);
  CHECK(s.valid);
  check_plan_independently(problem, s);
  const State& end = s.trajectory.back();
  CHECK((problem.goal_region.members()[0].contains(end) ||
         problem.goal_region.members()[1].contains(end)));
}

TEST_CASE("RogueTree with goal_leg: the leg is RogueTree's too, and its plans are checked") {
  // The full-state goal of query 1, RogueTreeParams::goal_leg = T_max: legs are made, and the
  // plan replays into the goal region independently.
  const auto problem = with_region(1, at_rest(1));
  RogueTreeParams params;
  params.goal_leg = 10.0;
  RogueTree<decltype(problem), PoseReaching<Unicycle>> planner(
      problem, PoseReaching<Unicycle>(treaded()), roadmap(), params, 2);
  const auto s = planner.solve({.iterations = 60000, .stop_at_first_solution = true});
  REQUIRE(s.solved);
  CHECK(s.valid);
  check_plan_independently(problem, s);
  CHECK(planner.expansion_strategy().goal_legs() >= 1);
  CHECK(planner.expansion_strategy().params().goal_leg == 10.0);
  params.goal_leg = -1.0;
  CHECK_THROWS_WITH_AS((RogueTree<decltype(problem), PoseReaching<Unicycle>>(
                           problem, PoseReaching<Unicycle>(treaded()), roadmap(), params, 2)),
                       "RogueTreeParams.goal_leg: expected a number >= 0, got -1",
                       std::invalid_argument);
}
