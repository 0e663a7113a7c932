// The shipped MuJoCo robots and scenes: the public facts the models match, the scenes' layouts and
// queries, the analytic controllers, and RoGuE planning end to end with re-propagated plans.
// Compiled where MuJoCo is installed.
#if ROGUE_HAS_MUJOCO

#include <doctest/doctest.h>

#include "plan_check.hpp"

#include <cmath>
#include <numbers>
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

const std::string dir = ROGUE_SCENARIO_DIR;

const Scenario& scene(const std::string& name) {
  static std::map<std::string, Scenario> cache;
  if (!cache.count(name)) cache.emplace(name, load_scenario(dir + "/" + name + ".yaml"));
  return cache.at(name);
}

Mushr empty_car() {
  return make_mushr(mujoco::Model::load(dir + "/mujoco/empty_car.xml"));
}
X2 empty_quadrotor() {
  return make_x2(mujoco::Model::load(dir + "/mujoco/empty_quadrotor.xml"));
}

int count_geoms(const mujoco::Model& m, const std::string& prefix) {
  int n = 0;
  for (int g = 0; g < m->ngeom; ++g) n += m.name(mjOBJ_GEOM, g).rfind(prefix, 0) == 0;
  return n;
}

}  // namespace

TEST_CASE("mushr: the MuSHR's facts: 5.8 kg, 27-d state, throttle c drives at about c m/s") {
  const Mushr s = empty_car();
  const mjModel* m = s.model().get();
  CHECK(m->nq + m->nv == 27);
  CHECK(m->body_subtreemass[s.layout().root_body()] == doctest::Approx(5.8).epsilon(0.02));
  CHECK(s.control_upper()[0] == doctest::Approx(0.38));
  CHECK(s.control_lower()[0] == doctest::Approx(-0.38));
  for (double c : {0.5, 1.0}) {
    CAPTURE(c);
    Mushr::State x = s.from_config({0, 0, 0.3});
    for (int k = 0; k < 200; ++k) x = s.step(x, Mushr::Control(0.0, c), s.time_step());
    const double yaw = mujoco::yaw_of(x.data() + 3);
    CHECK(yaw == doctest::Approx(0.3).epsilon(0.02));  // straight on
    const double speed = x[14] * std::cos(yaw) + x[15] * std::sin(yaw);
    MESSAGE("mushr: throttle " << c << " gives " << speed << " m/s after 2 s");
    CHECK(speed == doctest::Approx(c).epsilon(0.05));
  }
  // Full steering at 0.5 m/s: a circle of about wheelbase / tan(0.38) = 0.74 m radius.
  Mushr::State x = s.from_config({0, 0, 0});
  double min_y = 0, max_y = 0;
  for (int k = 0; k < 1200; ++k) {
    x = s.step(x, Mushr::Control(0.38, 0.5), s.time_step());
    if (k > 300) min_y = std::min(min_y, x[1]), max_y = std::max(max_y, x[1]);
  }
  MESSAGE("mushr: turning radius at full steering, 0.5 m/s: " << (max_y - min_y) / 2 << " m");
  CHECK((max_y - min_y) / 2 == doctest::Approx(0.77).epsilon(0.1));
  CHECK(mujoco::tilt_of(x.data() + 3) < 0.05);  // and it stays on its wheels
}

TEST_CASE("x2: the X2's facts: 1.325 kg, 13-d state, hovers at mg/4 per rotor") {
  const X2 s = empty_quadrotor();
  const mjModel* m = s.model().get();
  CHECK(m->nq + m->nv == 13);
  CHECK(m->body_subtreemass[s.layout().root_body()] == doctest::Approx(1.325));
  CHECK(s.control_lower() == X2::Control::Zero());
  CHECK(s.control_upper() == X2::Control::Constant(5.0));
  X2::State x = s.from_config({0, 0, 2});
  for (int k = 0; k < 200; ++k) x = s.step(x, X2::Control::Constant(kX2Hover), s.time_step());
  MESSAGE("x2: drift after 2 s at hover thrust: " << (x.head<3>() - Eigen::Vector3d(0, 0, 2)).norm()
                                                  << " m");
  CHECK((x.head<3>() - Eigen::Vector3d(0, 0, 2)).norm() < 0.01);
  // Random controls centre on hover.
  Rng rng(1);
  X2::Control mean = X2::Control::Zero();
  for (int k = 0; k < 4000; ++k) mean += s.sample_control(rng) / 4000.0;
  CHECK((mean - X2::Control::Constant(kX2Hover)).norm() < 0.05);
}

TEST_CASE("mujoco scenes: layouts as specified, every query free at rest") {
  {
    const auto s = make_mushr(mujoco::Model::load(scene("maze").mujoco_model));
    CHECK(count_geoms(s.model(), "wall") == 38);
  }
  {
    const auto s = make_x2(mujoco::Model::load(scene("pillars").mujoco_model));
    CHECK(count_geoms(s.model(), "pillar") == 16);
    REQUIRE(scene("pillars").z_range.has_value());
  }
  {
    const auto s = make_mushr(mujoco::Model::load(scene("friction").mujoco_model));
    const mjModel* m = s.model().get();
    CHECK(count_geoms(s.model(), "floor_r") == 25);
    double lowest = 1e9, highest = 0;
    for (int g = 0; g < m->ngeom; ++g)
      if (s.model().name(mjOBJ_GEOM, g).rfind("floor_r", 0) == 0) {
        CHECK(m->geom_priority[g] > 0);  // the patch's friction wins over the wheels'
        lowest = std::min(lowest, m->geom_friction[3 * g]);
        highest = std::max(highest, m->geom_friction[3 * g]);
      }
    CHECK(highest / lowest >= 10);
  }
  for (const char* name : {"maze", "terrain", "friction", "pillars"}) {
    CAPTURE(name);
    const Scenario& sc = scene(name);
    with_system(sc.robot_type, sc,
                [&](const auto& s) { CHECK_NOTHROW(check_queries(sc, validity_for(sc, s), s)); });
  }
}

TEST_CASE("mushr on the terrain: placed at rest on the hills, it stays there") {
  const Scenario& sc = scene("terrain");
  const Mushr s = make_mushr(mujoco::Model::load(sc.mujoco_model));
  const auto v = validity_for(sc, s);
  for (std::size_t i = 0; i < sc.queries.size(); ++i) {
    CAPTURE(i);
    Mushr::State x = start_state(sc, i, s);
    const Eigen::Vector3d q0 = s.to_config(x);
    for (int k = 0; k < 100; ++k) x = s.step(x, Mushr::Control::Zero(), s.time_step());
    CHECK(v.is_valid(x));
    CHECK((s.to_config(x) - q0).head<2>().norm() < 0.1);
  }
}

TEST_CASE("mujoco analytic controllers pass the conformance kit") {
  {
    const Mushr s = empty_car();
    // The car closes 34% of the distance on average here (0.83 m left of 1.24): a goal within
    // about a turning radius (0.77 m) across its heading makes the polar law orbit, as it does
    // for the planar car; hence 0.75 rather than the kit's default 0.5.
    const auto r = check_controller(
        s, MushrPoseReaching(s),
        {.trials = 100,
         .rollouts = 40,
         .config_extent = 3.0,
         .rollout = {.control_period = 0.2, .max_duration = 10.0, .goal_radius = 0.5},
         .max_remaining_fraction = 0.75});
    CHECK_MESSAGE(r.ok(), r.str());
  }
  {
    const X2 s = empty_quadrotor();
    // Starts 1 to 7 m above the floor; a rollout stops on entering the 0.3 m ball, so about 0.3
    // of 1.45 m remains when every goal is reached.
    const auto r = check_controller(
        s, X2PositionControl(s),
        {.trials = 100,
         .rollouts = 40,
         .config_extent = 3.0,
         .config_centre = {0.0, 0.0, 4.0},
         .rollout = {.control_period = 0.05, .max_duration = 10.0, .goal_radius = 0.3},
         .max_remaining_fraction = 0.25});
    CHECK_MESSAGE(r.ok(), r.str());
  }
}

TEST_CASE(
    "mushr learned policy: trained in the empty scene, it loads in every car scene and reaches "
    "goals") {
  const std::string weights = shipped_policy_path(ROGUE_CONTROLLER_DIR, "mushr").string();
  const Mushr empty = empty_car();
  const auto policy = load_learned_controller(weights, empty);
  // The robot's hash, not the scene's, is what a policy is checked against.
  for (const char* name : {"maze", "terrain", "friction"}) {
    CAPTURE(name);
    const Mushr s = make_mushr(mujoco::Model::load(scene(name).mujoco_model));
    CHECK(s.robot_hash() == empty.robot_hash());
    CHECK(s.describe() != empty.describe());
    CHECK_NOTHROW(load_learned_controller(weights, s));
  }
  // ... and refused for another robot.
  CHECK_THROWS_AS(load_learned_controller(weights, empty_quadrotor()), PolicyFileError);
  // Seeded: 200 goals of the mushr task (0.5 to 3 m, T_max 5 s, decisions 0.2 s).
  const auto e =
      evaluate_controller(empty, policy, goal_metric_for(empty), goal_task_for("mushr"), 200, 5);
  const auto pose = evaluate_controller(empty, MushrPoseReaching(empty), goal_metric_for(empty),
                                        goal_task_for("mushr"), 200, 5);
  MESSAGE("mushr learned " << e.success_rate() << ", pose " << pose.success_rate());
  CHECK(e.success_rate() >= 0.9);
  CHECK(e.success_rate() > pose.success_rate());
}

TEST_CASE(
    "x2 learned policy: loads in the pillars scene, refused for the car, reaches goals in space") {
  const std::string weights = shipped_policy_path(ROGUE_CONTROLLER_DIR, "x2").string();
  const X2 empty = empty_quadrotor();
  const auto policy = load_learned_controller(weights, empty);
  CHECK_NOTHROW(load_learned_controller(
      weights, make_x2(mujoco::Model::load(scene("pillars").mujoco_model))));
  CHECK_THROWS_AS(load_learned_controller(weights, empty_car()), PolicyFileError);
  const auto e = evaluate_controller(empty, policy, goal_metric_for(empty), goal_task_for("x2"),
                                     200, 5, SpatialGoalSampler{});
  MESSAGE("x2 learned " << e.success_rate());
  CHECK(e.success_rate() >= 0.9);
}

TEST_CASE(
    "mushr maze and x2 pillars: DIRT-RoGuE solves within an iteration cap, plans re-propagate") {
  auto solve = [](const Scenario& sc, const auto& s, const auto& controller, RoadmapOptions o,
                  std::size_t query, std::uint64_t iterations) {
    using C = std::decay_t<decltype(controller)>;
    o = for_scenario(o, sc, std::string(s.name()));
    o.progress = false;
    const auto roadmap =
        std::make_shared<const PlanarRoadmap>(build_planar_roadmap(sc, s, controller, o));
    const auto problem = make_problem(sc, query, s, {.radius = sc.eps});
    RogueTree<std::decay_t<decltype(problem)>, C> planner(problem, controller, roadmap,
                                                          {.connection = build_params(o)}, 1);
    const auto sol = planner.solve({.iterations = iterations, .stop_at_first_solution = true});
    REQUIRE(sol.solved);
    CHECK(sol.valid);
    check_plan_independently(problem, sol);
    return sol.stats.dynamics_steps;
  };
  {
    // A small roadmap (two headings, neighbours within 1.5 m) keeps the test quick.
    RoadmapOptions o;
    o.headings = 2;
    o.reach_radius = 1.5;
    o.given = RoadmapOptions::kHeadings | RoadmapOptions::kReach;
    const Scenario& sc = scene("maze");
    const Mushr s = make_mushr(mujoco::Model::load(sc.mujoco_model));
    CHECK(solve(sc, s, MushrPoseReaching(s), o, 0, 20000) > 0);
  }
  {
    RoadmapOptions o;
    o.spacing = 4.0;
    o.given = RoadmapOptions::kSpacing;
    const Scenario& sc = scene("pillars");
    const X2 s = make_x2(mujoco::Model::load(sc.mujoco_model));
    CHECK(solve(sc, s, X2PositionControl(s), o, 0, 20000) > 0);
  }
}

#endif  // ROGUE_HAS_MUJOCO
