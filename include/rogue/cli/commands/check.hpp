#pragma once
/// \file
/// `rogue check`: Dynobench's feasibility rules on a trajectory file for a problem of any of
/// Dynobench's models rogue has (io/dynobench_check_problem.hpp), each broken rule on a line
/// (exit 0: feasible, 1: not; a bad problem, model or trajectory file is an error, exit 2).
///
/// The command's body, check_command, is in cli/commands/check_body.hpp: it brings every
/// Dynobench model and model reader, which nothing else of the program needs (a sixth of a
/// unit's compile time and memory, the quadrotor most of it). cli/main.hpp includes it; a program
/// compiled in several units (cli/app.hpp everywhere) includes it in the unit that adds `check`.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <CLI/CLI.hpp>

#include <cstddef>
#include <memory>
#include <string>

#include "rogue/cli/commands/common.hpp"

namespace rogue::cli {

struct CheckOptions {
  std::string scenario, plan, model, system;
  std::size_t query = 0;
};

/// `rogue check` for the robots of list L (defined in cli/commands/check_body.hpp): the exit
/// code.
template <class L>
int check_command(const CheckOptions& o);

/// Adds `check` to `app` for the robots of list L (the unit that instantiates it includes
/// cli/commands/check_body.hpp).
template <class L>
CLI::App* add_check(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<CheckOptions>();
  auto* check = app.add_subcommand(
      "check",
      "apply Dynobench's feasibility rules to a trajectory for a Dynobench problem of any of its "
      "models (exit 0: feasible, 1: not)");
  check->add_option("--scenario", o->scenario, "problem or scenario file, or built-in name")
      ->required();
  check->add_option("--plan", o->plan, "Dynobench trajectory (YAML states:, actions:)")->required();
  check->add_option("--query", o->query, "query index in the scenario")->check(whole_option(0));
  check->add_option("--system", o->system,
                    "robot: a Dynobench robot type (e.g. quad2d_v0) or one of ours that Dynobench "
                    "has (default: the file's robots[0].type)");
  check->add_option("--model", o->model,
                    "Dynobench model file (default: models/<type>.yaml beside the problem, in "
                    "../models, ../../models, else the shipped one)");
  commands.add(check, [o] { return check_command<L>(*o); });
  return check;
}

}  // namespace rogue::cli
