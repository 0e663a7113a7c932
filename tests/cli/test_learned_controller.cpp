// The shipped learned controllers (examples/controllers/*.weights) as users get them: they load
// only for the system they were trained for, behave as Controllers, reach random goals, and
// guide DIRT-RoGuE through Narrow.
#include <doctest/doctest.h>

#include <string>

#include "rogue/cli/roadmap_setup.hpp"
#include "rogue/expansions/controller_expansions.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/rogue_tree.hpp"
#include "rogue/testing/conformance.hpp"
#include "systems/robots.hpp"

using namespace rogue;
using namespace rogue::examples;

namespace {
std::string shipped(const std::string& system) {
  return shipped_policy_path(ROGUE_CONTROLLER_DIR, system).string();
}
}  // namespace

TEST_CASE(
    "learned controllers: each shipped policy loads for its system and passes the conformance "
    "kit") {
  const Unicycle treaded(UnicycleParams::treaded());
  const Car car;
  const auto t = load_learned_controller(shipped("treaded"), treaded);
  const auto c = load_learned_controller(shipped("car"), car);
  CHECK(check_controller(treaded, t).ok());
  CHECK(check_controller(car, c).ok());
  CHECK(t.describe() != c.describe());
}

TEST_CASE("learned controllers: a policy trained for another system or parameters is refused") {
  const Car car;
  try {
    load_learned_controller(shipped("treaded"), car);
    FAIL("loaded the treaded policy for the car");
  } catch (const PolicyFileError& e) {
    CHECK(std::string(e.what()).find("trained for system=treaded, asked for system=car") !=
          std::string::npos);
  }
  UnicycleParams p = UnicycleParams::treaded();
  p.max_wheel_accel = 0.3;
  CHECK_THROWS_WITH_AS(load_learned_controller(shipped("treaded"), Unicycle(p)),
                       doctest::Contains("system_params"), PolicyFileError);
  CHECK_THROWS_WITH_AS(with_controller("learned:/nonexistent.weights", car, [](const auto&) {}),
                       doctest::Contains("no such file"), PolicyFileError);
}

TEST_CASE("learned controllers: the shipped policies reach most random goals (seeded, 300 goals)") {
  // docs/learned_controller.md has the full figures (1000 goals, beside the pose-reaching law).
  const Unicycle treaded(UnicycleParams::treaded());
  const Car car;
  const auto et = evaluate_controller(treaded, load_learned_controller(shipped("treaded"), treaded),
                                      learned_goal_metric(), default_goal_task(), 300, 3);
  const auto ec = evaluate_controller(car, load_learned_controller(shipped("car"), car),
                                      learned_goal_metric(), default_goal_task(), 300, 3);
  MESSAGE("treaded " << et.success_rate() << ", car " << ec.success_rate());
  CHECK(et.success_rate() >= 0.85);
  CHECK(ec.success_rate() >= 0.85);
}

TEST_CASE("learned controllers: DIRT-RoGuE with the learned treaded policy solves Narrow queries") {
  const Scenario sc = load_scenario(std::string(ROGUE_SCENARIO_DIR) + "/narrow.yaml");
  const Unicycle treaded(UnicycleParams::treaded());
  using C = LearnedController<Unicycle>;
  const C controller = load_learned_controller(shipped("treaded"), treaded);
  RoadmapOptions o;
  o.progress = false;
  const auto roadmap =
      std::make_shared<const PlanarRoadmap>(build_planar_roadmap(sc, treaded, controller, o));
  CHECK(roadmap->fingerprint().find("controller") != nullptr);
  CHECK(*roadmap->fingerprint().find("controller") == controller.describe());
  using P = PlanarProblem<Unicycle>;
  for (std::size_t q : {std::size_t{0}, sc.queries.size() - 1}) {
    const auto problem = make_problem(sc, q, treaded, {.radius = 0.5});
    CAPTURE(q);
    RogueTree<P, C> planner(problem, controller, roadmap, {.connection = build_params(o)}, 1);
    const auto s = planner.solve({.iterations = 30000, .stop_at_first_solution = true});
    REQUIRE(s.solved);
    CHECK(s.valid);
    CHECK(planner.expansion_strategy().guided_expansions() > 0);
  }
}
