// Planning with Dynobench's models under Dynobench's rules (io/dynobench_planning.hpp): the
// validity is the checker's, the goal Dynobench's, so a plan the planner returns is one the
// checker accepts. Per system, a seeded, iteration-capped RoGuE plan on a Dynobench problem
// (roadmap from the milestone grid, RogueTree with the system's analytic controller), re-propagated
// independently and judged by check_dynobench_trajectory.
#include <doctest/doctest.h>

#include "dynobench_plan_check.hpp"

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "rogue/cli/dynobench_robots.hpp"
#include "rogue/cli/roadmap_setup.hpp"
#include "rogue/io/dynobench_check.hpp"
#include "rogue/io/dynobench_planning.hpp"
#include "rogue/io/dynobench_trajectory.hpp"
#include "rogue/io/dynobench_world_3d.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/propagation/propagator.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/rogue_tree.hpp"

using namespace rogue;
using namespace rogue::test;

TEST_CASE("DynobenchValidity: the checker's bounds and shapes, no slack") {
  const Scenario sc = load_scenario(dynobench_problem_file("quad2d_v0/quad_obs_column"));
  const Quad2d s = cli::Quad2dRobot::make(sc);
  const auto v = cli::Quad2dRobot::validity(sc, s);
  Quad2d::State x = Quad2d::State::Zero();
  x.head<2>() << 2.0, 1.0;  // the start, left of the column
  CHECK(v.is_valid(x));
  x[0] = 3.0;  // inside the column (centre (3, 1), 0.4 x 4)
  CHECK_FALSE(v.is_valid(x));
  x[0] = 3.0 - 0.2 - 0.3 - 1e-6;  // the body (0.6 wide, level) just left of its face
  CHECK(v.is_valid(x));
  x[0] = 3.0 - 0.2 - 0.3 + 1e-6;
  CHECK_FALSE(v.is_valid(x));
  x[0] = 2.0;
  x[3] = s.params().max_vel;  // at the velocity bound: valid; beyond it: not
  CHECK(v.is_valid(x));
  x[3] = s.params().max_vel + 1e-9;
  CHECK_FALSE(v.is_valid(x));
  x[3] = 0.0;
  x[0] = -1e-9;  // the reference point leaves the world's rectangle
  CHECK_FALSE(v.is_valid(x));
  x[0] = std::nan("");
  CHECK_FALSE(v.is_valid(x));
  // Between states, as the checker: a jump across the column between two free states is refused,
  // a short free one is not; and the planners' propagation checks every step's motion for it.
  Quad2d::State a = Quad2d::State::Zero(), b = Quad2d::State::Zero();
  a.head<2>() << 2.0, 1.0;
  b.head<2>() << 4.0, 1.0;
  CHECK(v.is_valid(a));
  CHECK(v.is_valid(b));
  CHECK_FALSE(v.is_valid_motion(a, b));
  b[0] = 2.3;
  CHECK(v.is_valid_motion(a, b));
  using V = std::decay_t<decltype(v)>;
  static_assert(checks_motion<V>());
  static_assert(std::is_same_v<state_check::type<Quad2d, V>, SweptPropagator<Quad2d, V>>);
}

TEST_CASE("load_scenario reads a 3-D world: its boxes as Dynobench's 3-D reader does, a top view") {
  const std::string file = dynobench_problem_file("quadrotor_v0/window");
  const Scenario sc = load_scenario(file);
  const DynobenchWorld3d oracle = load_dynobench_world_3d(file);
  REQUIRE(sc.world_3d);
  CHECK(sc.world_3d->min() == oracle.min);
  CHECK(sc.world_3d->max() == oracle.max);
  REQUIRE(sc.world_3d->boxes().size() == oracle.obstacles.size());
  REQUIRE(sc.world.boxes().size() == oracle.obstacles.size());
  for (std::size_t k = 0; k < oracle.obstacles.size(); ++k) {
    CHECK(sc.world_3d->boxes()[k].center == oracle.obstacles[k].center);
    CHECK(sc.world_3d->boxes()[k].size == oracle.obstacles[k].size);
    CHECK(sc.world.boxes()[k].center == oracle.obstacles[k].center.head<2>());
  }
  CHECK(sc.world.min() == oracle.min.head<2>());
  CHECK(sc.queries.at(0).start.size() == 13);
  CHECK_THROWS_WITH_AS(
      parse_scenario("environment: {min: [0, 0, 0], max: [1, 1, 1], obstacles: [{type: box, "
                     "center: [0.5, 0.5, 0.5], size: [0.1, 0, 0.1]}]}\n"
                     "robots: [{type: quad3d_v0, start: [0, 0, 0], goal: [1, 1, 1]}]\n",
                     "flat.yaml"),
      doctest::Contains("flat.yaml: environment.obstacles[0].size: expected 3 positive numbers"),
      ScenarioError);
  CHECK_THROWS_WITH_AS(parse_scenario("environment: {min: [0, 0, 0], max: [1, 1]}\n"
                                      "robots: [{type: quad3d_v0, start: [0, 0, 0], goal: [1, 1, "
                                      "1]}]\n",
                                      "mixed.yaml"),
                       doctest::Contains("mixed.yaml: environment.max: expected a list of 3"),
                       ScenarioError);
  // A planar robot refuses a 3-D world, and the quadrotor a planar one, by key.
  const Scenario planar = load_scenario(dynobench_problem_file("quad2d_v0/empty_0"));
  CHECK_THROWS_WITH_AS(cli::Quad3dRobot::world(planar), doctest::Contains("environment.min"),
                       ScenarioError);
  CHECK_THROWS_WITH_AS(cli::Quad2dRobot::world(sc), doctest::Contains("environment.min"),
                       ScenarioError);
}

TEST_CASE("the milestones of the rest configurations are those configurations") {
  // The acrobot's: hanging and upright; the pole's: down and up at each position (an open grid
  // axis holds its cells' centres, which would put the pole or the arm at pi / 2).
  const Scenario ac = load_scenario(dynobench_problem_file("acrobot_v0/swing_up_empty"));
  const Acrobot acrobot = cli::AcrobotRobot::make(ac);
  const auto a = grid_configurations(cli::AcrobotRobot::milestone_grid(
      ac, acrobot, cli::roadmap_options(cli::AcrobotRobot::defaults)));
  REQUIRE(a.size() == 2);
  CHECK(a[0] == Eigen::Vector2d(0, 0));
  CHECK(a[1] == Eigen::Vector2d(std::numbers::pi, 0));
  const Scenario pc = load_scenario(dynobench_problem_file("quad2dpole_v0/move_with_down"));
  const Quad2dPole pole = cli::Quad2dPoleRobot::make(pc);
  const auto p = grid_configurations(cli::Quad2dPoleRobot::milestone_grid(
      pc, pole, cli::roadmap_options(cli::Quad2dPoleRobot::defaults)));
  std::size_t down = 0, up = 0;
  for (const auto& q : p) {
    CHECK(q[2] == 0.0);
    down += q[3] == 0.0;
    up += q[3] == std::numbers::pi;
  }
  CHECK(down + up == p.size());
  CHECK(down == up);
}

TEST_CASE("a Dynobench type that is a robot's alias names its own model file") {
  using L = cli::RobotList<cli::Unicycle1Robot, cli::Quad3dRobot>;
  CHECK(cli::dynobench_robot_type<L>("quad3d") == "quad3d_v0");
  CHECK(cli::dynobench_robot_type<L>("quad3d_v0") == "quad3d_v0");
  CHECK(cli::dynobench_robot_type<L>("quad3d_omplapp") == "quad3d_omplapp");
  CHECK(cli::dynobench_robot_type<L>("unicycle1_v2") == "unicycle1_v2");
  CHECK(cli::dynobench_robot_type<L>("unicycle1") == "unicycle1_v0");
  CHECK(cli::dynobench_robot_type<L>("acrobot_v0") == "acrobot_v0");  // not in L: as it is
  // The robot made for a quadrotor_v1 problem is the omplapp model (thrust and torques).
  const Scenario sc = load_scenario(dynobench_problem_file("quadrotor_v1/empty_0_easy"));
  CHECK(cli::Quad3dRobot::make(sc).name() == "quad3d_omplapp");
}

TEST_CASE("a Dynobench problem's start or goal that the checker refuses is refused first") {
  const std::string text =
      "environment: {min: [0, 0], max: [6, 5], obstacles: [{type: box, center: [3, 1], size: "
      "[0.4, 4]}]}\n"
      "robots: [{type: quad2d_v0, start: [3, 1, 0, 0, 0, 0], goal: [4, 1, 0, 0, 0, 0]}]\n";
  const Scenario sc = parse_scenario(text, "in_column.yaml");
  const Quad2d s = cli::Quad2dRobot::make(sc);
  CHECK_THROWS_WITH_AS(cli::Quad2dRobot::problem(sc, 0, s, {.radius = 0.0}),
                       doctest::Contains("in_column.yaml: robots[0].start: a state within"),
                       ScenarioError);
}

TEST_CASE("the goal region is Dynobench's: the goal state within 0.03 in the model's distance") {
  const Scenario sc = load_scenario(dynobench_problem_file("quad2d_v0/empty_0"));
  const Quad2d s = cli::Quad2dRobot::make(sc);
  const auto p = cli::Quad2dRobot::problem(sc, 0, s, {.radius = 0.0});
  Quad2d::State g = Quad2d::State::Zero();
  g[1] = 1.0;
  const double w0 = s.params().distance_weights[0];
  CHECK(p.in_goal(g));
  g[0] = 0.029 / w0;  // position weight w0: 0.029 in the distance
  CHECK(p.in_goal(g));
  g[0] = 0.031 / w0;
  CHECK_FALSE(p.in_goal(g));
  // The heuristic is a lower bound on the time to the region: from the start (1 m below the
  // goal) no faster than the rate allows, and the straight climb at max_vel takes longer.
  const double h = p.heuristic(p.start);
  CHECK(h > 0.0);
  CHECK(h < 1.0 / s.params().max_vel);
}

TEST_CASE("RoGuE plans Dynobench problems that Dynobench's checker accepts, one per system") {
  // The program's defaults (goal leg 10 s with Dynobench's goal); iteration caps a few times what
  // the seeds needed when this was written.
  plans_and_checks<cli::Unicycle1Robot>("unicycle1_v2/wall_0", 1, 20000);
  plans_and_checks<cli::Car1Robot>("car1_v0/kink_0", 4, 20000);
  plans_and_checks<cli::Quad2dRobot>("quad2d_v0/quad_obs_column", 1, 20000);
  plans_and_checks<cli::Quad2dPoleRobot>("quad2dpole_v0/move_with_down", 1, 20000);
  plans_and_checks<cli::AcrobotRobot>("acrobot_v0/swing_down_easy", 1, 20000);
  plans_and_checks<cli::Quad3dRobot>("quadrotor_v0/empty_0_easy", 1, 20000);
}
