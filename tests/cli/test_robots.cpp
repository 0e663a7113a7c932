// The example program's robot catalogue (examples/systems/robots.hpp): robots by name and alias,
// the unknown-name error, the file's robot, and the defaults each description gives.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>
#include <type_traits>

#include "rogue/cli/roadmap_setup.hpp"
#include "systems/robots.hpp"

using namespace rogue;
using namespace rogue::examples;

namespace {
std::string error_of(auto&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

Scenario planar_scenario(const std::string& robot_type) {
  return parse_scenario("environment: {min: [-5, -5], max: [5, 5]}\nrobots:\n  - {type: " +
                            robot_type + ", start: [-4, 0, 0], goal: [4, 0, 0]}\n",
                        "inline.yaml");
}
}  // namespace

TEST_CASE("robots: names and aliases give their robot's system, with its own parameters") {
  const Scenario sc = planar_scenario("treaded");
  CHECK(with_system("treaded", sc, [](const auto& s) { return std::string(s.name()); }) ==
        "treaded");
  CHECK(with_system("unicycle2_v0", sc, [](const auto& s) { return std::string(s.name()); }) ==
        "unicycle2");
  CHECK(with_system("car", sc, [](const auto& s) { return std::string(s.name()); }) == "car");
  CHECK(robot_name("unicycle2_v0") == "unicycle2");
  CHECK(is_known_robot("unicycle2"));
  CHECK_FALSE(is_known_robot("quadcopter_v0"));
  // The two unicycles share a type; what depends on the type comes from the first listed.
  static_assert(std::is_same_v<RobotOf<Unicycle>, Treaded>);
  static_assert(std::is_same_v<RobotOf<Car>, CarRobot>);
}

TEST_CASE("robots: an unknown name is an error that lists every known robot") {
  const std::string e = error_of([] { robot_name("segway"); });
  CHECK(e.find("unknown system 'segway'") != std::string::npos);
  for (const char* name : {"treaded", "unicycle2", "unicycle2_v0", "car"}) {
    INFO(name);
    CHECK(e.find(name) != std::string::npos);
  }
#if ROGUE_HAS_MUJOCO
  CHECK(e.find("mushr") != std::string::npos);
  CHECK(e.find("x2") != std::string::npos);
#endif
}

TEST_CASE("robots: a scenario plans with its file's robot; an unknown type names the field") {
  CHECK(scenario_robot(planar_scenario("unicycle2_v0")) == "unicycle2");
  CHECK(scenario_robot(planar_scenario("car")) == "car");
  const std::string e = error_of([] { scenario_robot(planar_scenario("quadcopter_v0")); });
  CHECK(e.find("inline.yaml") != std::string::npos);
  CHECK(e.find("robots[0].type") != std::string::npos);
  CHECK(e.find("unknown robot type 'quadcopter_v0'") != std::string::npos);
  CHECK(e.find("treaded") != std::string::npos);
  // A planar robot in a MuJoCo scene would ignore its obstacles: refused.
  Scenario scene = planar_scenario("treaded");
  scene.mujoco_model = "maze.xml";
  CHECK(error_of([&] {
          with_system("treaded", scene, [](const auto&) { return 0; });
        }).find("plan with a MuJoCo robot") != std::string::npos);
}

TEST_CASE("robots: each description's roadmap and goal-task defaults reach for_scenario") {
  const Scenario sc = planar_scenario("treaded");
  const RoadmapOptions paper = for_scenario({}, sc, "treaded");
  CHECK(paper.control_period == 1.0);
  CHECK(paper.t_max == 10.0);
  CHECK(goal_task_for("car").max_duration == 10.0);
#if ROGUE_HAS_MUJOCO
  const RoadmapOptions car = for_scenario({}, sc, "mushr");
  CHECK(car.control_period == 0.2);
  CHECK(car.reach_radius == 3.0);
  CHECK(goal_task_for("x2").control_period == 0.05);
  // What the user set wins over the robot's default.
  RoadmapOptions mine;
  mine.t_max = 7.0;
  mine.given = RoadmapOptions::kTmax;
  CHECK(for_scenario(mine, sc, "x2").t_max == 7.0);
  CHECK(for_scenario(mine, sc, "x2").spacing == 2.0);
#endif
}
