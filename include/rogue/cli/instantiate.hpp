#pragma once
/// \file
/// A program over rogue::cli in several translation units: the per-robot bodies of the commands
/// (a robot's planners, its roadmap commands, its learning commands) are function templates;
/// these macros declare them `extern` where the commands are wired and instantiate them, a group
/// at a time, in units of their own. A robot's whole program in one unit
/// (`rogue::cli::main<MyRobot>`, cli/main.hpp) needs about 2 GB of compiler memory; split in
/// five units, none needs more than about 1.45 GB and they compile in parallel
/// (tests/consumer/cli_consumer*.cpp, examples/apps/):
///
/// ```cpp
/// // main.cpp: every command, R's bodies and check's compiled elsewhere
/// #include <rogue/cli/app.hpp>
/// #include <rogue/cli/instantiate.hpp>
/// using MyRobots = rogue::cli::RobotList<MyRobot>;
/// ROGUE_CLI_ROBOT_BODIES(extern, MyRobot, rogue::cli::LocalRoadmapBuild)
/// ROGUE_CLI_CHECK_BODY(extern, MyRobots)
/// int main(int argc, char** argv) { return rogue::cli::main<MyRobot>(argc, argv); }
///
/// // planning.cpp
/// #include <rogue/cli/instantiate.hpp>
/// #include <rogue/cli/run.hpp>
/// ROGUE_CLI_PLANNING_BODIES(, MyRobot)
/// ```
/// and likewise a unit with ROGUE_CLI_ROADMAP_BODIES (headers: rogue/cli/roadmap_bodies.hpp),
/// one with ROGUE_CLI_LEARNING_BODIES (rogue/cli/learning_bodies.hpp) and one with
/// ROGUE_CLI_CHECK_BODY (rogue/cli/commands/check_body.hpp). PREFIX is `extern`
/// (a declaration) or empty (the instantiation); R is a robot description (cli/robot.hpp), Build
/// a roadmap build hook (cli/commands/roadmap.hpp: LocalRoadmapBuild, or the MPI one). The
/// macros need the templates declared, so include them after the headers named above.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

/// R's planning run with expansion entry E (cli/run.hpp: run_query_with).
#define ROGUE_CLI_RUN_BODY(PREFIX, R, E)                                                   \
  PREFIX template rogue::RunRecord rogue::cli::run_query_with<R, E>(                       \
      const rogue::Scenario&, const rogue::cli::RunConfig&, const rogue::cli::AnyRoadmap&, \
      const rogue::DynobenchModel*, const R::System&);

/// R's planners with each of the program's expansions (cli/run.hpp).
#define ROGUE_CLI_PLANNING_BODIES(PREFIX, R)                      \
  ROGUE_CLI_RUN_BODY(PREFIX, R, rogue::cli::RandomExpansionEntry) \
  ROGUE_CLI_RUN_BODY(PREFIX, R, rogue::cli::RlgExpansionEntry)    \
  ROGUE_CLI_RUN_BODY(PREFIX, R, rogue::cli::RogueExpansionEntry)

/// R's roadmap commands: a run's roadmap, the suite's, roadmap build (by Build) and update,
/// naive, bound (rogue/cli/roadmap_bodies.hpp).
#define ROGUE_CLI_ROADMAP_BODIES(PREFIX, R, Build)                                              \
  PREFIX template rogue::cli::AnyRoadmap rogue::cli::roadmap_for_as<R>(                         \
      const rogue::Scenario&, const rogue::cli::RunConfig&, const std::string&,                 \
      const std::string&);                                                                      \
  PREFIX template rogue::cli::AnyRoadmap rogue::cli::suite_roadmap_as<R>(                       \
      const std::string&, const rogue::Scenario&, const std::string&, const std::string&,       \
      const rogue::cli::RoadmapOptions&);                                                       \
  PREFIX template int rogue::cli::roadmap_build_as<R, Build>(                                   \
      const rogue::Scenario&, const rogue::cli::RunConfig&, const std::string&, int);           \
  PREFIX template int rogue::cli::roadmap_update_as<R>(                                         \
      const rogue::Scenario&, const rogue::Scenario&, const rogue::cli::RoadmapCommandOptions&, \
      const rogue::cli::RoadmapOptions&);                                                       \
  PREFIX template void rogue::cli::naive_as<R>(const rogue::Scenario&, const std::string&,      \
                                               const rogue::cli::SuiteOptions&, std::size_t&,   \
                                               std::size_t&, std::size_t&);                     \
  PREFIX template int rogue::cli::bound_as<R>(const rogue::Scenario&, const std::string&);

/// R's learning commands: train, controller eval, baseline (rogue/cli/learning_bodies.hpp).
#define ROGUE_CLI_LEARNING_BODIES(PREFIX, R)                                             \
  PREFIX template int rogue::cli::train_as<R>(const rogue::cli::TrainOptions&);          \
  PREFIX template int rogue::cli::controller_eval_as<R>(const rogue::cli::EvalOptions&); \
  PREFIX template rogue::cli::BaselineSummary rogue::cli::baseline_as<R>(                \
      const rogue::Scenario&, const rogue::cli::BaselineOptions&, const std::string&);

/// `check` for the robots of list L (a RobotList type, or an alias of one: a macro argument
/// holds no unbracketed comma) (rogue/cli/commands/check_body.hpp: every Dynobench model, ~0.2 GB
/// of compiler memory: keep it out of the unit that wires the commands).
#define ROGUE_CLI_CHECK_BODY(PREFIX, L) \
  PREFIX template int rogue::cli::check_command<L>(const rogue::cli::CheckOptions&);

/// All of R's bodies.
#define ROGUE_CLI_ROBOT_BODIES(PREFIX, R, Build) \
  ROGUE_CLI_PLANNING_BODIES(PREFIX, R)           \
  ROGUE_CLI_ROADMAP_BODIES(PREFIX, R, Build)     \
  ROGUE_CLI_LEARNING_BODIES(PREFIX, R)
