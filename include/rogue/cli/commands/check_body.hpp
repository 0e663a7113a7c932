#pragma once
/// \file
/// The body of `rogue check` (cli/commands/check.hpp): the problem file's robot (or --system)
/// checked with its model (or --model), found by dynobench_model_file and chosen by its
/// `dynamics` (io/dynobench_check_problem.hpp). Apart from check.hpp because it brings every
/// Dynobench model and model reader; include it in the unit that adds the command.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "rogue/cli/commands/check.hpp"
#include "rogue/cli/data_dirs.hpp"
#include "rogue/cli/dynobench.hpp"
#include "rogue/io/dynobench_check_problem.hpp"
#include "rogue/io/dynobench_model_file.hpp"
#include "rogue/io/dynobench_trajectory.hpp"
#include "rogue/io/scenario_reader.hpp"

namespace rogue::cli {

template <class L>
int check_command(const CheckOptions& o) {
  const std::string file = resolve_scenario(o.scenario, scenario_dir());
  DynobenchCheckOptions c;
  c.model_file = o.model;
  c.query = o.query;
  if (c.model_file.empty()) {
    const std::string robot = o.system.empty() ? read_dynobench_robot_type(file) : o.system;
    try {
      c.model_file = dynobench_model_file(
          file, dynobench_robot_type<L>(robot, "; and Dynobench's own robot types: " +
                                                   detail::joined(kDynobenchRobotTypes)));
    } catch (const std::exception& e) {
      if (o.system.empty()) throw;
      // The type is the option's, not robots[0].type: say so.
      throw std::invalid_argument("--system " + o.system + ": " + e.what());
    }
  }
  const DynobenchTrajectory t = load_dynobench_trajectory(o.plan);
  const DynobenchProblemCheck r = check_dynobench_problem(file, t, c);
  std::printf("%s on %s query %zu (model %s): %s%s", o.plan.c_str(), r.problem.c_str(), o.query,
              r.model_file.c_str(), r.report.feasible() ? "" : "infeasible\n",
              r.report.str().c_str());
  if (r.report.feasible()) std::printf("\n");
  return r.report.feasible() ? 0 : 1;
}

}  // namespace rogue::cli
