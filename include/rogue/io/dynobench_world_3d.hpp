#pragma once
/// \file
/// Dynobench's 3-D problem files (quimortiz/dynobench `envs/quadrotor_v0/*.yaml`,
/// `envs/quadrotor_v1/*.yaml`): the world and the robot's start and goal, as its
/// Problem::read_from_yaml (src/motions.cpp) reads them:
/// ```yaml
/// name: quadrotor_v0-window          # optional
/// environment:
///   min: [1, 0.5, 1]                 # world bounds, m
///   max: [5, 5.5, 3]
///   obstacles:                       # optional; may be empty
///     - type: box
///       center: [4, 3, 2]
///       size: [2, .3, 2]             # full extents, m
/// robots:
///   - type: quad3d_v0                # the model file's name
///     start: [4, 1, 2, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]
///     goal: [4, 5, 2, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]
/// ```
/// Everything is checked: min and max three finite numbers within +-1e6 with min < max on every
/// axis, each obstacle a box with a 3-D centre and a positive 3-D size, exactly one robot with a
/// type and start and goal lists of numbers (their length is the model's business, see
/// io/dynobench_quad3d_models.hpp). Dynobench also reads sphere obstacles; none of its 3-D
/// problems has one, and this reader refuses them rather than dropping them. Every problem is a
/// ScenarioError naming the file, the key, what was expected and what was found.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "rogue/environment/box_world_3d.hpp"
#include "rogue/io/scenario_reader.hpp"
#include "rogue/io/yaml.hpp"

namespace rogue {

/// What a Dynobench 3-D problem file says.
struct DynobenchWorld3d {
  std::string file;  ///< where it was read from, for messages
  std::string name;  ///< `name`, or the file name without extension
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  std::vector<Box3> obstacles;
  std::string robot_type;  ///< robots[0].type, e.g. "quad3d_v0"
  Eigen::VectorXd start;   ///< robots[0].start, as written
  Eigen::VectorXd goal;    ///< robots[0].goal, as written

  /// The world as a BoxWorld3d (the reader has checked what its constructor would refuse).
  BoxWorld3d world() const { return BoxWorld3d(min, max, obstacles); }
};

namespace detail {

inline DynobenchWorld3d read_dynobench_world_3d(const YAML::Node& root, const std::string& file) {
  using R = ScenarioReader;
  const R r(file);
  if (!root.IsMap())
    r.fail(root, "", "a YAML map with keys environment and robots",
           root.IsNull() ? std::string("an empty document") : R::describe(root));
  DynobenchWorld3d w;
  w.file = file;
  if (const YAML::Node n = R::child(root, "name"); n.IsDefined())
    w.name = r.string(n, "name");
  else
    w.name = std::filesystem::path(file).stem().string();

  auto point3 = [&](const YAML::Node& n, const std::string& key) -> Eigen::Vector3d {
    return r.numbers(n, key, 3, 0, "a list of 3 numbers (x, y, z)");
  };

  const YAML::Node env = R::child(root, "environment");
  r.expect_map(env, "environment", "a map {min, max, obstacles}");
  const YAML::Node min_node = R::child(env, "min"), max_node = R::child(env, "max");
  w.min = point3(min_node, "environment.min");
  w.max = point3(max_node, "environment.max");
  // Past +-1e6 m a 0.25 m sphere is below the resolution of the numbers: a typo, or a probe.
  for (const auto& [v, key, node] : {std::tuple{w.min, "environment.min", min_node},
                                     std::tuple{w.max, "environment.max", max_node}})
    if (!(v.cwiseAbs().maxCoeff() <= kCoordinateLimit))
      r.fail(node, key, "coordinates within +-1e6 m", format_values(v));
  if (!(w.min.array() < w.max.array()).all())
    r.fail(max_node, "environment.max",
           "each coordinate greater than environment.min " + format_values(w.min),
           format_values(w.max));

  const YAML::Node obstacles = R::child(env, "obstacles");
  if (obstacles.IsDefined() && !obstacles.IsNull()) {
    const std::string okey = "environment.obstacles";
    if (!obstacles.IsSequence())
      r.fail(obstacles, okey, "a list of obstacles", R::describe(obstacles));
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const YAML::Node o = obstacles[i];
      const std::string k = R::index(okey, i);
      r.expect_map(o, k, "a map {type: box, center, size}");
      const YAML::Node type_node = R::child(o, "type");
      const std::string type = r.string(type_node, k + ".type");
      if (type != "box")
        r.fail(type_node, k + ".type", "'box' (the only obstacle type rogue's 3-D world has)",
               "'" + type + "'");
      Box3 b;
      b.center = point3(R::child(o, "center"), k + ".center");
      const YAML::Node size_node = R::child(o, "size");
      b.size = point3(size_node, k + ".size");
      if (!(b.size.array() > 0.0).all())
        r.fail(size_node, k + ".size", "3 positive numbers (full extents along x, y, z)",
               format_values(b.size));
      if (!(b.center.cwiseAbs().maxCoeff() <= kCoordinateLimit) ||
          !(b.size.maxCoeff() <= kCoordinateLimit))
        r.fail(o, k, "a box within +-1e6 m", format_values(b.center) + " " + format_values(b.size));
      w.obstacles.push_back(b);
    }
  }

  const YAML::Node robots = R::child(root, "robots");
  const std::string robot_list = "a list of exactly 1 robot {type, start, goal}";
  if (!robots.IsSequence() || robots.size() == 0)
    r.fail(robots, "robots", robot_list, R::describe(robots));
  if (robots.size() != 1)
    r.fail(robots, "robots", robot_list + " (multi-robot problems are not supported)",
           R::describe(robots));
  const YAML::Node robot = robots[0];
  r.expect_map(robot, "robots[0]", "a map {type, start, goal}");
  w.robot_type = r.string(R::child(robot, "type"), "robots[0].type");
  w.start = r.numbers(R::child(robot, "start"), "robots[0].start", 0, 3,
                      "a list of at least 3 numbers (a state: x, y, z, ...)");
  w.goal = r.numbers(R::child(robot, "goal"), "robots[0].goal", 0, 3,
                     "a list of at least 3 numbers (a state: x, y, z, ...)");
  return w;
}

}  // namespace detail

/// Parses a Dynobench 3-D problem; `file_label` names it in messages. Throws ScenarioError.
inline DynobenchWorld3d parse_dynobench_world_3d(const std::string& yaml_text,
                                                 const std::string& file_label) {
  return detail::read_dynobench_world_3d(detail::parse_yaml(yaml_text, file_label), file_label);
}

/// Reads a Dynobench 3-D problem file (e.g. envs/quadrotor_v0/window.yaml). Throws ScenarioError
/// (missing, unreadable, malformed, ...).
inline DynobenchWorld3d load_dynobench_world_3d(const std::string& path) {
  return parse_dynobench_world_3d(detail::read_text_file(path, "problem file"), path);
}

}  // namespace rogue
