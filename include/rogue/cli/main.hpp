#pragma once
/// \file
/// The `rogue` program over a list of robots: a user's own program gets plan, check, bound, demo,
/// roadmap, train, baseline, controller, bench, naive and world for robots of its own in a few
/// lines (tests/consumer/cli_consumer.cpp):
///
/// ```cpp
/// #include <rogue/cli/main.hpp>
/// struct MyRobot : rogue::cli::PlanarRobot<MySystem> { ... };  // cli/robot.hpp
/// int main(int argc, char** argv) { return rogue::cli::main<MyRobot>(argc, argv); }
/// ```
///
/// The pieces are public too, for a program that wants some commands only, or its own
/// (add_commands, and each add_NAME of cli/commands/), or that builds its commands in several
/// translation units (our examples/apps/ does: each one instantiates a few of them; cli/app.hpp
/// is this without check's body, cli/commands/check_body.hpp).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <CLI/CLI.hpp>

#include "rogue/cli/app.hpp"
#include "rogue/cli/commands/check_body.hpp"

namespace rogue::cli {

/// Every subcommand, in the order `--help` lists them, for the robots of list L; roadmaps built
/// by `Build` (cli/commands/roadmap.hpp).
template <class L, class Build = LocalRoadmapBuild>
void add_commands(CLI::App& app, Commands& commands) {
  add_plan<L>(app, commands);
  add_check<L>(app, commands);
  add_bound<L>(app, commands);
  add_demo<L>(app, commands);
  add_roadmap<L, Build>(app, commands);
  add_train<L>(app, commands);
  add_baseline<L>(app, commands);
  add_controller<L>(app, commands);
  add_bench<L>(app, commands);
  add_naive<L>(app, commands);
  add_world<L>(app, commands);
}

/// The whole program for the robots of list L (RobotList<...>), roadmaps built by `Build`.
template <class L, class Build = LocalRoadmapBuild>
int run(int argc, char** argv) {
  CLI::App app;
  setup_app(app);
  Commands commands;
  add_commands<L, Build>(app, commands);
  return parse_and_run(app, commands, argc, argv);
}

/// The whole program for robots Rs... (descriptions, cli/robot.hpp).
template <class... Rs>
int main(int argc, char** argv) {
  return run<RobotList<Rs...>>(argc, argv);
}

}  // namespace rogue::cli
