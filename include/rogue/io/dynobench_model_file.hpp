#pragma once
/// \file
/// Which Dynobench model file a problem's robot has, as Dynobench's check_trajectory program
/// finds it (quimortiz/dynobench src/check_trajectory.cpp: models_base_path + robots[0].type +
/// ".yaml"): read_dynobench_robot_type reads robots[0].type of a planar or 3-D problem file,
/// find_dynobench_model_file looks for models/<type>.yaml beside the problem, in ../models/ (our
/// examples/scenarios/dynobench/<robot>/ layout), in ../../models/ (Dynobench's own envs/<robot>/
/// tree), then in the directories given (the program gives its shipped
/// examples/scenarios/dynobench/models/). Kept apart from the model readers, which the program's
/// planning needs none of. Every problem is a ScenarioError naming the file and the key.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "rogue/io/scenario_reader.hpp"
#include "rogue/io/yaml.hpp"

namespace rogue {

/// Dynobench's robot types whose model files ship in examples/scenarios/dynobench/models/ and
/// which the checker reads, for messages.
inline constexpr std::array<std::string_view, 10> kDynobenchRobotTypes{
    "unicycle1_v0", "unicycle1_v1",  "unicycle1_v2", "unicycle2_v0", "car1_v0",
    "quad2d_v0",    "quad2dpole_v0", "acrobot_v0",   "quad3d_v0",    "quad3d_omplapp"};

namespace detail {

template <std::size_t N>
std::string joined(const std::array<std::string_view, N>& names) {
  std::string s;
  for (std::string_view n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

/// A robot type usable as a file name: letters, digits, '_', '-' and '.', not starting with '.'
/// (so that models/<type>.yaml stays in models/).
inline bool plain_model_name(std::string_view type) {
  if (type.empty() || type.front() == '.') return false;
  return std::all_of(type.begin(), type.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

}  // namespace detail

/// robots[0].type of a Dynobench problem file, planar or 3-D (only that key is read). Throws
/// ScenarioError naming the file and the key.
inline std::string read_dynobench_robot_type(const std::string& problem_file) {
  using R = detail::ScenarioReader;
  const R r(problem_file);
  const YAML::Node root =
      detail::parse_yaml(detail::read_text_file(problem_file, "problem file"), problem_file);
  if (!root.IsMap())
    r.fail(root, "", "a YAML map with keys environment and robots", R::describe(root));
  const YAML::Node robots = R::child(root, "robots");
  if (!robots.IsSequence() || robots.size() != 1)
    r.fail(robots, "robots", "a list of exactly 1 robot {type, start, goal}", R::describe(robots));
  r.expect_map(robots[0], "robots[0]", "a map {type, start, goal}");
  return r.string(R::child(robots[0], "type"), "robots[0].type");
}

/// The model file of robot `type` for `problem_file`: models/<type>.yaml beside the problem, in
/// ../models/, in ../../models/, then <dir>/<type>.yaml for each of `model_dirs`, the first that
/// exists. Throws ScenarioError (the problem file, key robots[0].type) for a type that is no
/// plain file name or when no file exists, saying where it looked and which types the shipped
/// models have.
inline std::string find_dynobench_model_file(const std::string& problem_file,
                                             const std::string& type,
                                             const std::vector<std::string>& model_dirs = {}) {
  namespace fs = std::filesystem;
  if (!detail::plain_model_name(type))
    throw ScenarioError(problem_file, "robots[0].type",
                        "expected a Dynobench robot type (a model name: letters, digits, '_', "
                        "'-', '.'), got '" +
                            type + "'");
  const fs::path dir = fs::path(problem_file).parent_path();
  const fs::path name = type + ".yaml";
  std::vector<fs::path> candidates = {dir / "models" / name, dir / ".." / "models" / name,
                                      dir / ".." / ".." / "models" / name};
  for (const std::string& d : model_dirs) candidates.push_back(fs::path(d) / name);
  std::error_code ec;
  for (const fs::path& p : candidates)
    if (fs::is_regular_file(p, ec)) return p.lexically_normal().string();
  std::string looked;
  for (const fs::path& p : candidates)
    looked += (looked.empty() ? "" : ", ") + p.lexically_normal().string();
  const bool known = std::find(kDynobenchRobotTypes.begin(), kDynobenchRobotTypes.end(), type) !=
                     kDynobenchRobotTypes.end();
  throw ScenarioError(
      problem_file, "robots[0].type",
      (known ? "no model file for robot type '" + type + "'"
             : "unknown robot type '" + type + "' (Dynobench's robots rogue checks: " +
                   detail::joined(kDynobenchRobotTypes) + ")") +
          ": expected a model file at one of " + looked);
}

}  // namespace rogue
