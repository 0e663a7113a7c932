// A scenario file's `roadmap:` map (include/rogue/cli/roadmap_setup.hpp, read_scenario_roadmap):
// each value goes through its command-line flag's rule, and a wrong one is refused naming the
// file, the key path and the line.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rogue/cli/roadmap_setup.hpp"
#include "systems/robots.hpp"

using namespace rogue;
using namespace rogue::examples;

namespace {
const std::string kWorld =
    "environment: {min: [-5, -5], max: [5, 5]}\n"
    "robots:\n  - {type: treaded, start: [-4, 0, 0], goal: [4, 0, 0]}\n";

// A scenario file `name` in a fresh directory whose third line is `roadmap_line`.
std::string scenario_file(const std::string& name, const std::string& roadmap_line) {
  const auto dir = std::filesystem::temp_directory_path() / "rogue_test_scenario_roadmap";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << kWorld << roadmap_line << "\n";
  return path;
}

std::string error_of(const std::string& path) {
  try {
    read_scenario_roadmap(path, {});
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "accepted";
}
}  // namespace

TEST_CASE("scenario roadmap: the file's values replace the defaults, the rest stay") {
  const std::string path = scenario_file(
      "good.yaml", "roadmap: {spacing: 2, headings: 8, tmax: 7.5, reach_radius: .inf}");
  const RoadmapOptions o = read_scenario_roadmap(path, {});
  CHECK(o.spacing == 2.0);
  CHECK(o.headings == 8);
  CHECK(o.t_max == 7.5);
  CHECK(o.reach_radius == std::numeric_limits<double>::infinity());  // as --reach inf: no limit
  CHECK(o.eps == RoadmapOptions{}.eps);
  CHECK(read_scenario_roadmap(scenario_file("none.yaml", ""), {}).spacing == 1.0);
  // for_scenario reads the same map, under the user's flags.
  const Scenario sc = load_scenario(path);
  CHECK(for_scenario({}, sc, "treaded").spacing == 2.0);
  RoadmapOptions mine;
  mine.spacing = 3.0;
  mine.given = RoadmapOptions::kSpacing;
  CHECK(for_scenario(mine, sc, "treaded").spacing == 3.0);
}

TEST_CASE("scenario roadmap: NaN, negative and out-of-range values are refused by key path") {
  struct Case {
    const char* line;
    const char* message;  // after "<path>: "
  };
  const Case cases[] = {
      {"roadmap: {eps: nan}", "roadmap.eps: expected a number > 0, got nan (line 4)"},
      {"roadmap: {eps: .nan}", "roadmap.eps: expected a number > 0, got nan (line 4)"},
      {"roadmap: {spacing: -1}", "roadmap.spacing: expected a number > 0, got -1 (line 4)"},
      {"roadmap: {tmax: .inf}", "roadmap.tmax: expected a number > 0, got inf (line 4)"},
      {"roadmap: {control_period: 0}",
       "roadmap.control_period: expected a number > 0, got 0 (line 4)"},
      {"roadmap: {z_spacing: -inf}", "roadmap.z_spacing: expected a number > 0, got -inf (line 4)"},
      {"roadmap: {reach_radius: nan}",
       "roadmap.reach_radius: expected a number > 0 or inf, got nan (line 4)"},
      {"roadmap: {eps: [1, 2]}",
       "roadmap.eps: expected a number > 0, got a list of 2 items (line 4)"},
      {"roadmap: {eps: abc}", "roadmap.eps: expected a number > 0, got 'abc' (line 4)"},
      {"roadmap: {headings: 2.5}",
       "roadmap.headings: expected a whole number in [1, 2147483647], got '2.5' (line 4)"},
      {"roadmap: {headings: 0}",
       "roadmap.headings: expected a whole number in [1, 2147483647], got '0' (line 4)"},
      {"roadmap: {headings: 4294967300}",
       "roadmap.headings: expected a whole number in [1, 2147483647], got '4294967300' (line 4)"},
      {"roadmap: {spacng: 2}",
       "roadmap.spacng: expected one of the roadmap keys headings, spacing, tmax, eps, "
       "control_period, reach_radius, z_spacing, got 'spacng' (line 4)"},
      {"roadmap: 2",
       "roadmap: expected a map of roadmap options, e.g. {spacing: 2}, got '2' "
       "(line 4)"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.line);
    const std::string path = scenario_file("narrow.yaml", c.line);
    CHECK(error_of(path) == path + ": " + c.message);
  }
  // Through for_scenario, as every command reads it: the same refusal, even under the flag.
  const std::string path = scenario_file("narrow.yaml", "roadmap: {eps: nan}");
  RoadmapOptions mine;
  mine.given = RoadmapOptions::kEps;
  CHECK_THROWS_WITH_AS(for_scenario(mine, load_scenario(path), "treaded"),
                       (path + ": roadmap.eps: expected a number > 0, got nan (line 4)").c_str(),
                       ScenarioError);
}
