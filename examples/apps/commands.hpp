#pragma once
// The subcommands of our program, each added by a function compiled in one of the commands_*.cpp
// units (so that no unit instantiates every command's glue for every robot); main.cpp calls them
// in the order `rogue --help` lists them.
#include <CLI/CLI.hpp>

#include "rogue/cli/commands/common.hpp"

namespace rogue::examples {

// commands_planning.cpp
void add_plan_command(CLI::App& app, cli::Commands& commands);
void add_demo_command(CLI::App& app, cli::Commands& commands);
void add_bench_command(CLI::App& app, cli::Commands& commands);
// commands_roadmap.cpp
void add_check_command(CLI::App& app, cli::Commands& commands);
void add_bound_command(CLI::App& app, cli::Commands& commands);
void add_roadmap_command(CLI::App& app, cli::Commands& commands);
void add_naive_command(CLI::App& app, cli::Commands& commands);
void add_world_command(CLI::App& app, cli::Commands& commands);
// commands_learning.cpp
void add_train_command(CLI::App& app, cli::Commands& commands);
void add_baseline_command(CLI::App& app, cli::Commands& commands);
void add_controller_command(CLI::App& app, cli::Commands& commands);

}  // namespace rogue::examples
