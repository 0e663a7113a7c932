#include <doctest/doctest.h>

#include "planar_test_helpers.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "rogue/base/random.hpp"
#include "rogue/environment/site_generator.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/io/scenario_writer.hpp"

using namespace rogue;

namespace {

using rogue::test::same_world;

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "t.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no ScenarioError)";
}

const std::string robots = "robots:\n  - {type: treaded, start: [1, 1, 0], goal: [2, 2, 0]}\n";

}  // namespace

TEST_CASE("write_scenario: a generated site loads back equal, bit for bit") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rogue_site_test";
  std::filesystem::create_directories(dir);
  for (const SiteKind kind : {SiteKind::warehouse, SiteKind::campus}) {
    const Scenario sc = site_scenario(generate_site({kind, 150, 90, 5, 6}));
    const std::filesystem::path file = dir / (sc.name + ".yaml");
    write_scenario(file, sc);
    const Scenario back = load_scenario(file.string());
    CHECK(back.name == sc.name);
    CHECK(back.robot_type == "treaded");
    CHECK(back.eps == sc.eps);
    CHECK(same_world(back.world, sc.world));
    REQUIRE(back.queries.size() == 6);
    for (std::size_t i = 0; i < 6; ++i) {
      CHECK(back.queries[i].start == sc.queries[i].start);
      CHECK(back.queries[i].goal == sc.queries[i].goal);
    }
  }
  // Numbers that need all 17 digits, a name that needs quoting, the robot's own query, z_range.
  Scenario sc;
  sc.name = "odd: name # with [brackets]";
  sc.robot_type = "unicycle2_v0";
  sc.world = PlanarWorld({-0.1, 1.0 / 3.0}, {1e5 + 0.1, 2.0 / 3.0 + 1e-12},
                         {Box{{0.1 + 0.2, 0.5}, {1e-7, std::nextafter(1.0, 2.0)}}});
  sc.eps = 0.30000000000000004;
  sc.queries = {
      {Eigen::Vector3d(0.1, 0.4, -3.141592653589793), Eigen::Vector3d(5, 0.6, 1.5707963267948966)}};
  sc.queries_from_robot = true;
  sc.z_range = std::array<double, 2>{0.3, 7.7};
  const std::filesystem::path file = dir / "odd.yaml";
  write_scenario(file, sc);
  const Scenario back = load_scenario(file.string());
  CHECK(back.name == sc.name);
  CHECK(back.eps == sc.eps);
  CHECK(same_world(back.world, sc.world));
  CHECK(back.queries_from_robot);
  CHECK(back.queries[0].start == sc.queries[0].start);
  CHECK(back.queries[0].goal == sc.queries[0].goal);
  CHECK(back.z_range == sc.z_range);
  std::filesystem::remove_all(dir);
}

TEST_CASE(
    "obstacle lines in write_scenario's form are read without yaml-cpp, with the same result") {
  const std::string lines =
      "environment:\n  min: [0, 0]\n  max: [10, 10]\n  obstacles:\n"
      "    - {type: box, center: [1.5, 2], size: [0.25, 1e-3]}\n"
      "    - {type: box, center: [-3, 4.0], size: [2., 1E+1]}\n";
  REQUIRE(detail::take_obstacle_lines(lines + robots).has_value());
  CHECK(detail::take_obstacle_lines(lines + robots)->boxes.size() == 2);
  const Scenario fast = parse_scenario(lines + robots, "t.yaml");
  REQUIRE(fast.world.boxes().size() == 2);
  CHECK(fast.world.boxes()[1].center == Eigen::Vector2d(-3, 4));
  CHECK(fast.world.boxes()[1].size == Eigen::Vector2d(2, 10));
  // The same list in other layouts goes through yaml-cpp alone: a comment inside it, a block map,
  // a compact sequence, hex-free but spaced differently. Each reads the same boxes.
  const std::string variants[] = {
      "environment:\n  min: [0, 0]\n  max: [10, 10]\n  obstacles:\n"
      "    - {type: box, center: [1.5, 2], size: [0.25, 1e-3]}\n# a comment\n"
      "    - {type: box, center: [-3, 4.0], size: [2., 1E+1]}\n",
      "environment:\n  min: [0, 0]\n  max: [10, 10]\n  obstacles:\n"
      "  - {type: box, center: [1.5, 2], size: [0.25, 1e-3]}\n"
      "  - {type: box, center: [-3, 4.0], size: [2., 1E+1]}\n",
      "environment:\n  min: [0, 0]\n  max: [10, 10]\n  obstacles:\n"
      "    - {type: box, center: [1.5,2], size: [0.25, 1e-3]}\n"
      "    - type: box\n      center: [-3, 4.0]\n      size: [2., 1E+1]\n",
      // A line of one space after the list: shorter than the indent it is compared with.
      lines + " \n"};
  for (const std::string& v : variants) {
    INFO(v);
    CHECK_FALSE(detail::take_obstacle_lines(v + robots).has_value());
    CHECK(same_world(parse_scenario(v + robots, "t.yaml").world, fast.world));
  }
}

TEST_CASE("obstacle lines: errors are yaml-cpp's, with the key path and the file's line numbers") {
  const std::string head = "environment:\n  min: [0, 0]\n  max: [10, 10]\n  obstacles:\n";
  const std::string box = "    - {type: box, center: [1, 2], size: [1, 1]}\n";
  // A size of 0 in the one-line form: the whole file goes to yaml-cpp, which names the key.
  const std::string zero =
      error_of(head + box + "    - {type: box, center: [1, 2], size: [0, 1]}\n" + robots);
  CHECK(zero.find("environment.obstacles[1].size") != std::string::npos);
  // An error after a fast-read list reports the line of the file, not of the shortened text.
  const std::string eps = error_of(head + box + box + box + robots + "eps: x\n");
  CHECK(eps.find("eps: expected a finite number, got 'x' (line 10)") != std::string::npos);
  // A key given twice is still refused.
  CHECK(error_of(head + box + "  obstacles:\n" + box + robots).find("obstacles") !=
        std::string::npos);
}

TEST_CASE("write_scenario + load_scenario: 10^4 boxes in random places load back equal") {
  Rng rng(5);
  std::vector<Box> boxes(10000);
  for (Box& b : boxes)
    b = {{rng.uniform(-50, 50), rng.uniform(-50, 50)}, {rng.uniform(0.1, 2), rng.uniform(0.1, 2)}};
  Scenario sc;
  sc.name = "random";
  sc.robot_type = "treaded";
  sc.world = PlanarWorld({-50, -50}, {50, 50}, boxes);
  sc.queries = {{Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(2, 2, 0)}};
  const Scenario back = parse_scenario(scenario_yaml(sc), "random.yaml");
  CHECK(same_world(back.world, sc.world));
  CHECK(back.world.uses_grid());
}
