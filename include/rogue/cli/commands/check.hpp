#pragma once
/// \file
/// `rogue check`: Dynobench's feasibility rules on a trajectory file, each broken rule on a line
/// (exit 0: feasible, 1: not).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "rogue/cli/commands/common.hpp"
#include "rogue/cli/dynobench.hpp"
#include "rogue/io/dynobench_check.hpp"

namespace rogue::cli {

struct CheckOptions {
  std::string scenario, plan, model, system;
  std::size_t query = 0;
};

template <class L>
int check_command(const CheckOptions& o) {
  const auto sc = load(o.scenario);
  const std::string system = o.system.empty() ? L::scenario_robot(sc) : o.system;
  if (o.query >= sc.queries.size())
    throw std::invalid_argument("--query " + std::to_string(o.query) + ": " + sc.file + " has " +
                                std::to_string(sc.queries.size()) + " queries");
  const auto model = load_dynobench_model(dynobench_model_path<L>(sc, system, o.model));
  const auto t = load_dynobench_trajectory(o.plan);
  const auto report = check_dynobench_trajectory(model, sc, o.query, t);
  std::printf("%s on %s query %zu (model %s): %s%s", o.plan.c_str(), sc.name.c_str(), o.query,
              model.file.c_str(), report.feasible() ? "" : "infeasible\n", report.str().c_str());
  if (report.feasible()) std::printf("\n");
  return report.feasible() ? 0 : 1;
}

/// Adds `check` to `app` for the robots of list L.
template <class L>
CLI::App* add_check(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<CheckOptions>();
  auto* check = app.add_subcommand(
      "check", "apply Dynobench's feasibility rules to a trajectory (exit 0: feasible, 1: not)");
  check->add_option("--scenario", o->scenario, "scenario file or built-in name")->required();
  check->add_option("--plan", o->plan, "Dynobench trajectory (YAML states:, actions:)")->required();
  check->add_option("--query", o->query, "query index in the scenario")->check(whole_option(0));
  check->add_option("--system", o->system, "robot (default: the file's robot)");
  check->add_option("--model", o->model, "Dynobench model file (default: found as for plan)");
  commands.add(check, [o] { return check_command<L>(*o); });
  return check;
}

}  // namespace rogue::cli
