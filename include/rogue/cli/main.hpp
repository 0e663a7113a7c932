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

// rogue::cli::main, run and add_commands are in cli/app.hpp; here they get check's body too, so
// that one unit is a whole program.
