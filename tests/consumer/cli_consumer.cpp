// A user's own program over rogue::cli: a robot of their own (hover_robot.hpp: a holonomic point
// that turns, with its own PD controller) gets the `rogue` program's commands (plan, bench,
// roadmap, train, check,
// ...) through rogue::cli::main, with no rogue example code. Run with a command line, it is that
// program; run without one, it plans a query of its own planar world (a scenario YAML it writes)
// through the entry point with each expansion and checks the JSON record: solved and valid.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <rogue/cli/app.hpp>
#include <rogue/cli/instantiate.hpp>

#include "hover_robot.hpp"

// The robot's planners, roadmap and learning commands and `check` are compiled in units of their
// own (cli_consumer_{planning,roadmap,learning,check}.cpp): the whole program in this one unit
// (rogue/cli/main.hpp) would need about 2 GB of compiler memory.
ROGUE_CLI_ROBOT_BODIES(extern, HoverRobot, rogue::cli::LocalRoadmapBuild)
ROGUE_CLI_CHECK_BODY(extern, HoverRobots)

namespace {

const char* kWorld = R"(name: courtyard
environment:
  min: [-5, -5]
  max: [5, 5]
  obstacles:
    - {type: box, center: [0, -1.5], size: [1, 7]}
robots:
  - {type: hover, start: [-3, 0, 0], goal: [3, 0, 0]}
eps: 0.5
roadmap: {spacing: 1}
)";

// Runs the program's entry point with `args` as its command line, stdout captured.
int run_program(std::vector<std::string> args, std::string& out) {
  args.insert(args.begin(), "cli_consumer");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::stringstream captured;
  auto* old = std::cout.rdbuf(captured.rdbuf());
  const int rc = rogue::cli::main<HoverRobot>(static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(old);
  out = captured.str();
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) return rogue::cli::main<HoverRobot>(argc, argv);  // the program itself
  { std::ofstream("courtyard.yaml") << kWorld; }
  int failures = 0;
  for (const char* expansion : {"rogue", "rlg", "random"}) {
    std::string out;
    const int rc = run_program({"plan", "--scenario", "courtyard.yaml", "--expansion", expansion,
                                "--seed", "1", "--iterations", "3000", "--time", "inf", "--json"},
                               out);
    const auto record = nlohmann::json::parse(out, nullptr, false);
    const bool ok = rc == 0 && !record.is_discarded() && record.value("solved", false) &&
                    record.value("valid", false) && record.value("system", "") == "hover";
    std::printf("plan --expansion %s: exit %d, %s\n", expansion, rc,
                ok ? "solved and valid" : ("FAILED: " + out).c_str());
    failures += !ok;
  }
  // An unknown robot is refused with the list of the program's robots.
  std::string out;
  if (run_program({"plan", "--scenario", "courtyard.yaml", "--system", "treaded"}, out) != 2) {
    std::printf("plan --system treaded: expected a refusal\n");
    ++failures;
  }
  return failures == 0 ? 0 : 1;
}
