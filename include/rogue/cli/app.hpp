#pragma once
/// \file
/// The program's pieces: every subcommand's add_NAME (cli/commands/), setup_app and
/// parse_and_run, without the body of `check` (cli/commands/check_body.hpp), which brings every
/// Dynobench model and reader. cli/main.hpp is this plus check's body and the whole program in
/// one call; a program compiled in several units includes this one everywhere (a precompiled
/// header of it stays free of what only `check` needs) and check_body.hpp in the unit that adds
/// `check` (our examples/apps/ does).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "rogue/cli/commands/baseline.hpp"
#include "rogue/cli/commands/bench.hpp"
#include "rogue/cli/commands/bound.hpp"
#include "rogue/cli/commands/check.hpp"
#include "rogue/cli/commands/common.hpp"
#include "rogue/cli/commands/controller.hpp"
#include "rogue/cli/commands/demo.hpp"
#include "rogue/cli/commands/naive.hpp"
#include "rogue/cli/commands/plan.hpp"
#include "rogue/cli/commands/roadmap.hpp"
#include "rogue/cli/commands/train.hpp"
#include "rogue/cli/commands/world.hpp"
#include "rogue/cli/robot.hpp"
#include "rogue/version.hpp"

namespace rogue::cli {

/// The program's description and version flag on `app`; one subcommand is required.
inline void setup_app(CLI::App& app) {
  app.description("rogue: kinodynamic planning with Roadmaps with Gaps over Controllers");
  // Every option's default in --help ("[10]"), subcommands included: CLI11 copies these option
  // defaults into each subcommand made after this call.
  app.option_defaults()->always_capture_default();
  app.require_subcommand(1);
  app.set_version_flag("--version", "rogue " ROGUE_VERSION);
}

/// Parses the command line and runs the chosen subcommand: its exit code; a command-line error
/// exits as CLI11 does (its message and usage), any other error with "rogue: error: ..." and 2.
inline int parse_and_run(CLI::App& app, const Commands& commands, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return commands.run();
  } catch (const std::exception& e) {
    std::cerr << "rogue: error: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace rogue::cli
