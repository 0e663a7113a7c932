#pragma once
/// \file
/// Dynobench in the program: the model file of a scenario's robot, and what the program
/// needs to plan with Dynobench's goal (full state, at rest) and write and check its trajectories
/// (include/rogue/io/dynobench_*.hpp).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <filesystem>
#include <stdexcept>
#include <string>

#include "rogue/cli/data_dirs.hpp"
#include "rogue/cli/robot.hpp"
#include "rogue/io/dynobench_check.hpp"
#include "rogue/io/dynobench_model.hpp"
#include "rogue/io/dynobench_problem.hpp"
#include "rogue/io/dynobench_trajectory.hpp"

namespace rogue::cli {

/// True for a path that names a Dynobench trajectory (.yaml or .yml).
inline bool is_dynobench_trajectory_path(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

/// The Dynobench model file of robot `system` for scenario sc: `given` when not empty; otherwise
/// models/<model>.yaml beside the scenario, then Dynobench's own tree (a problem in
/// envs/<robot>/, its models in models/), then the shipped examples/scenarios/dynobench/models/.
/// Throws std::invalid_argument for a robot Dynobench does not have (of list L), or when no file
/// is found.
template <class L>
std::string dynobench_model_path(const Scenario& sc, const std::string& system,
                                 const std::string& given = "") {
  if (!given.empty()) return given;
  const std::string model =
      L::with_robot(system, [](auto r) { return std::string(decltype(r)::dynobench_model); });
  if (model.empty()) {
    std::string have;
    L::with_each([&](auto r) {
      if (!decltype(r)::dynobench_model.empty())
        have += (have.empty() ? "" : ", ") + std::string(decltype(r)::name);
    });
    throw std::invalid_argument("system '" + L::robot_name(system) +
                                "' has no Dynobench model (Dynobench's robots here: " + have + ")");
  }
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(sc.file).parent_path();
  const fs::path name = fs::path("models") / (model + ".yaml");
  for (const fs::path& p :
       {dir / name, dir / ".." / ".." / name, fs::path(scenario_dir()) / "dynobench" / name})
    if (fs::is_regular_file(p)) return p.lexically_normal().string();
  throw std::invalid_argument("no Dynobench model file " + name.string() + " beside " + sc.file +
                              " or in " + scenario_dir() + "/dynobench (give one with --model)");
}

}  // namespace rogue::cli
