#pragma once
/// \file
/// Reading scenario files (the layout is described in scenario.hpp): parse_scenario,
/// load_scenario and resolve_scenario. Every problem is a ScenarioError naming the file and the
/// key path.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include "rogue/base/fingerprint.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/environment/box_world_3d.hpp"
#include "rogue/environment/geometry.hpp"
#include "rogue/environment/planar_world.hpp"
#include "rogue/io/obstacle_lines.hpp"
#include "rogue/io/scenario_types.hpp"
#include "rogue/io/yaml.hpp"

namespace rogue {

namespace detail {

/// Reads YAML nodes and turns every problem into a ScenarioError naming the key path.
class ScenarioReader {
 public:
  explicit ScenarioReader(std::string file) : file_(std::move(file)) {}

  /// The obstacles, already read by take_obstacle_lines: environment.obstacles is then the empty
  /// list that took their place.
  void use_obstacles(std::vector<Box> boxes) { prepared_ = std::move(boxes); }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& expected,
                         const std::string& got) const {
    std::string where;
    if (at.IsDefined() && at.Mark().line >= 0)
      where = " (line " + std::to_string(at.Mark().line + 1) + ")";
    throw ScenarioError(file_, key, "expected " + expected + ", got " + got + where);
  }

  static std::string describe(const YAML::Node& n) {
    if (!n.IsDefined()) return "nothing (the key is missing)";
    switch (n.Type()) {
      case YAML::NodeType::Null:
        return "nothing (null)";
      case YAML::NodeType::Scalar:
        return "'" + n.Scalar() + "'";
      case YAML::NodeType::Sequence:
        return n.size() == 0
                   ? std::string("an empty list")
                   : "a list of " + std::to_string(n.size()) + " item" + (n.size() == 1 ? "" : "s");
      case YAML::NodeType::Map:
        return "a map";
      default:
        return "nothing";
    }
  }

  /// `map[name]` where `map` is known to be a map; an undefined node when the key is absent.
  static YAML::Node child(const YAML::Node& map, const char* name) {
    // Const access never inserts the key, but yields an "invalid" node whose type queries throw;
    // a fresh undefined node answers them.
    const YAML::Node n = map[name];
    return n.IsDefined() ? n : YAML::Node(YAML::NodeType::Undefined);
  }

  static std::string join(const std::string& parent, const char* name) {
    return parent.empty() ? std::string(name) : parent + "." + name;
  }
  static std::string index(const std::string& parent, std::size_t i) {
    return parent + "[" + std::to_string(i) + "]";
  }

  void expect_map(const YAML::Node& n, const std::string& key, const std::string& what) const {
    if (!n.IsMap()) fail(n, key, what, describe(n));
  }

  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "a string", describe(n));
    return n.Scalar();
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "a finite number", describe(n));
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, "a finite number", describe(n));
    }
    if (!std::isfinite(v)) fail(n, key, "a finite number", n.Scalar());
    return v;
  }

  /// A number `rule` admits, e.g. "roadmap.eps: expected a number > 0, got nan (line 3)". nan
  /// and inf (with or without YAML's leading dot) read as themselves, so that the message says
  /// what is wrong with them rather than that they are not numbers.
  double number(const YAML::Node& n, const std::string& key, const NumberRule& rule) const {
    if (!n.IsScalar()) fail(n, key, rule.describe(), describe(n));
    double v = 0.0;
    if (!YAML::convert<double>::decode(n, v)) {
      const std::string& s = n.Scalar();
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (r.ec != std::errc{} || r.ptr != s.data() + s.size())
        fail(n, key, rule.describe(), describe(n));
    }
    if (!rule.admits(v)) fail(n, key, rule.describe(), format_double(v));
    return v;
  }

  /// A list of numbers with exactly `exact` items, or at least `at_least` when exact is 0.
  Eigen::VectorXd numbers(const YAML::Node& n, const std::string& key, std::size_t exact,
                          std::size_t at_least, const std::string& what) const {
    const bool count_ok = n.IsSequence() && (exact ? n.size() == exact : n.size() >= at_least);
    if (!count_ok) fail(n, key, what, describe(n));
    Eigen::VectorXd v(static_cast<Eigen::Index>(n.size()));
    for (std::size_t i = 0; i < n.size(); ++i)
      v[static_cast<Eigen::Index>(i)] = number(n[i], index(key, i));
    return v;
  }

  Eigen::Vector2d point(const YAML::Node& n, const std::string& key) const {
    return numbers(n, key, 2, 0, "a list of 2 numbers");
  }

  Eigen::VectorXd vector_at_least3(const YAML::Node& n, const std::string& key) const {
    return numbers(n, key, 0, 3, "a list of at least 3 numbers (x, y, heading, ...)");
  }

  Query query(const YAML::Node& n, const std::string& key) const {
    expect_map(n, key, "a map {start, goal}");
    return {vector_at_least3(child(n, "start"), join(key, "start")),
            vector_at_least3(child(n, "goal"), join(key, "goal"))};
  }

  /// `environment.obstacles`, boxes {type: box, center, size} of B (Box or Box3) whose centre and
  /// size `read(node, key)` reads, sizes positive (`size_expected` says how many numbers);
  /// absent or null: none.
  template <class B, class Read>
  std::vector<B> obstacle_boxes(const YAML::Node& obstacles, Read&& read,
                                const char* size_expected) const {
    std::vector<B> boxes;
    if (!obstacles.IsDefined() || obstacles.IsNull()) return boxes;
    const std::string okey = "environment.obstacles";
    if (!obstacles.IsSequence()) fail(obstacles, okey, "a list of obstacles", describe(obstacles));
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const YAML::Node o = obstacles[i];
      const std::string k = index(okey, i);
      expect_map(o, k, "a map {type: box, center, size}");
      const YAML::Node type_node = child(o, "type");
      const std::string type = string(type_node, k + ".type");
      if (type != "box")
        fail(type_node, k + ".type", "'box' (the only obstacle type)", "'" + type + "'");
      B b;
      b.center = read(child(o, "center"), k + ".center");
      const YAML::Node size_node = child(o, "size");
      b.size = read(size_node, k + ".size");
      if (!(b.size.array() > 0.0).all())
        fail(size_node, k + ".size", size_expected, format_values(b.size));
      boxes.push_back(b);
    }
    return boxes;
  }

  PlanarWorld environment(const YAML::Node& env) const {
    const std::string key = "environment";
    expect_map(env, key, "a map {min, max, obstacles}");
    const Eigen::Vector2d lo = point(child(env, "min"), key + ".min");
    const YAML::Node max_node = child(env, "max");
    const Eigen::Vector2d hi = point(max_node, key + ".max");
    // A world past +-1e6 m is a typo (or a probe): a roadmap grid over it overflows its cell count
    // and distances lose every digit that a 1 m footprint needs.
    for (const auto& [v, k, node] :
         {std::tuple{lo, ".min", child(env, "min")}, {hi, ".max", max_node}})
      if (!(v.cwiseAbs().maxCoeff() <= kCoordinateLimit))
        fail(node, key + k, "coordinates within +-1e6 m", format_values(v));
    if (!(lo.x() < hi.x()) || !(lo.y() < hi.y()))
      fail(max_node, key + ".max",
           "each coordinate greater than environment.min " + format_values(lo), format_values(hi));

    auto point_at = [&](const YAML::Node& n, const std::string& k) { return point(n, k); };
    return PlanarWorld(lo, hi,
                       prepared_ ? *prepared_
                                 : obstacle_boxes<Box>(child(env, "obstacles"), point_at,
                                                       "2 positive numbers (full width and "
                                                       "height)"));
  }

  /// True when `environment.min` holds 3 numbers: a 3-D world (environment_3d).
  static bool is_3d_environment(const YAML::Node& env) {
    if (!env.IsMap()) return false;
    const YAML::Node lo = child(env, "min");
    return lo.IsSequence() && lo.size() == 3;
  }

  /// A 3-D world of boxes (Dynobench's quadrotor problems): min and max of 3 numbers, min < max,
  /// within +-1e6 m, obstacles {type: box, center, size} of 3 numbers each, sizes positive.
  BoxWorld3d environment_3d(const YAML::Node& env) const {
    const std::string key = "environment";
    auto vec3 = [&](const YAML::Node& n, const std::string& k) {
      return Eigen::Vector3d(numbers(n, k, 3, 0, "a list of 3 numbers"));
    };
    const YAML::Node min_node = child(env, "min"), max_node = child(env, "max");
    const Eigen::Vector3d lo = vec3(min_node, key + ".min"), hi = vec3(max_node, key + ".max");
    for (const auto& [v, k, node] : {std::tuple{lo, ".min", min_node}, {hi, ".max", max_node}})
      if (!(v.cwiseAbs().maxCoeff() <= kCoordinateLimit))
        fail(node, key + k, "coordinates within +-1e6 m", format_values(v));
    if (!(lo.array() < hi.array()).all())
      fail(max_node, key + ".max",
           "each coordinate greater than environment.min " + format_values(lo), format_values(hi));
    return BoxWorld3d(lo, hi,
                      obstacle_boxes<Box3>(child(env, "obstacles"), vec3,
                                           "3 positive numbers (full sizes along x, y, z)"));
  }

  /// A 3-D world's top view: its (x, y) rectangle and its boxes' (x, y) footprints.
  static PlanarWorld top_view(const BoxWorld3d& w) {
    std::vector<Box> boxes;
    for (const Box3& b : w.boxes()) boxes.push_back(Box{b.center.head<2>(), b.size.head<2>()});
    return PlanarWorld(w.min().head<2>(), w.max().head<2>(), std::move(boxes));
  }

  Scenario scenario(const YAML::Node& root) const {
    if (!root.IsMap())
      fail(root, "", "a YAML map with keys environment and robots",
           root.IsNull() ? std::string("an empty document") : describe(root));
    Scenario sc;
    sc.file = file_;

    if (const YAML::Node n = child(root, "name"); n.IsDefined())
      sc.name = string(n, "name");
    else
      sc.name = std::filesystem::path(file_).stem().string();
    if (invalid_utf8_at(sc.name))  // a file name is bytes, a scenario name is text
      throw ScenarioError(file_, "name",
                          "expected a UTF-8 name, got the file name's '" + printable_text(sc.name) +
                              "' (give the scenario a `name:`)");

    if (const YAML::Node n = child(root, "eps"); n.IsDefined()) {
      sc.eps = number(n, "eps");
      if (!(sc.eps > 0.0)) fail(n, "eps", "a goal radius > 0", format_double(sc.eps));
    }

    if (const YAML::Node env = child(root, "environment"); is_3d_environment(env)) {
      sc.world_3d = std::make_shared<const BoxWorld3d>(environment_3d(env));
      sc.world = top_view(*sc.world_3d);
    } else {
      sc.world = environment(env);
    }

    if (const YAML::Node n = child(root, "mujoco_model"); n.IsDefined()) {
      const std::filesystem::path model = string(n, "mujoco_model");
      sc.mujoco_model =
          (model.is_absolute() ? model : std::filesystem::path(file_).parent_path() / model)
              .lexically_normal()
              .string();
    }
    if (const YAML::Node n = child(root, "z_range"); n.IsDefined()) {
      const Eigen::Vector2d z = point(n, "z_range");
      if (!(z[0] < z[1])) fail(n, "z_range", "[lo, hi] with lo < hi", format_values(z));
      sc.z_range = std::array<double, 2>{z[0], z[1]};
    }

    const YAML::Node queries = child(root, "queries");
    const bool listed = queries.IsDefined();
    const YAML::Node robots = child(root, "robots");
    const std::string robot_list = "a list of exactly 1 robot {type, start, goal}";
    if (!robots.IsSequence() || robots.size() == 0)
      fail(robots, "robots", robot_list, describe(robots));
    if (robots.size() != 1)
      fail(robots, "robots", robot_list + " (multi-robot problems are not supported)",
           describe(robots));
    const YAML::Node robot = robots[0];
    expect_map(robot, "robots[0]", "a map {type, start, goal}");
    sc.robot_type = string(child(robot, "type"), "robots[0].type");
    // Older files named the robot twice; two names for one robot must agree.
    if (const YAML::Node n = child(root, "default_system"); n.IsDefined()) {
      if (const std::string d = string(n, "default_system"); d != sc.robot_type)
        fail(n, "default_system",
             "the robot of robots[0].type ('" + sc.robot_type +
                 "'), or no default_system at all (the file's robot is robots[0].type)",
             "'" + d + "'");
    }
    // With a `queries` list the robot's own start and goal are optional, but never silently wrong.
    const bool robot_has_query =
        child(robot, "start").IsDefined() || child(robot, "goal").IsDefined();
    std::optional<Query> robot_query;
    if (!listed || robot_has_query) robot_query = query(robot, "robots[0]");

    if (listed) {
      if (!queries.IsSequence() || queries.size() == 0)
        fail(queries, "queries", "a non-empty list of {start, goal} maps", describe(queries));
      for (std::size_t i = 0; i < queries.size(); ++i)
        sc.queries.push_back(query(queries[i], index("queries", i)));
    } else {
      sc.queries.push_back(*robot_query);
      sc.queries_from_robot = true;
    }
    return sc;
  }

 private:
  std::string file_;
  std::optional<std::vector<Box>> prepared_;
};

/// The whole of a text file; `what` names it in the ScenarioError for a missing, unreadable or
/// directory path ("scenario", "model file", ...).
inline std::string read_text_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw ScenarioError(path, "", "cannot read the " + what + ": no such file");
  if (std::filesystem::is_directory(path, ec))
    throw ScenarioError(path, "",
                        "cannot read the " + what + ": expected a YAML file, got a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, "", "cannot read the " + what + ": the file cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(path, "", "cannot read the " + what + ": read error");
  return text.str();
}

}  // namespace detail

/// Parses scenario text; `file_label` names it in messages and in Scenario::file (and gives the
/// default name). Throws ScenarioError.
inline Scenario parse_scenario(const std::string& yaml_text, const std::string& file_label) {
  detail::ScenarioReader reader(file_label);
  YAML::Node root;
  bool parsed = false;
  // Long obstacle lists in write_scenario's one-line form skip yaml-cpp (obstacle_lines.hpp),
  // provided yaml-cpp then finds the empty list left in their place where it was put.
  if (std::optional<detail::ObstacleLines> lines = detail::take_obstacle_lines(yaml_text)) {
    root = detail::parse_yaml(lines->text, file_label);
    using R = detail::ScenarioReader;
    const YAML::Node env = root.IsMap() ? R::child(root, "environment") : YAML::Node();
    const YAML::Node list = env.IsMap() ? R::child(env, "obstacles") : YAML::Node();
    parsed =
        list.IsSequence() && list.size() == 0 && list.Mark().line == static_cast<int>(lines->line);
    if (parsed) reader.use_obstacles(std::move(lines->boxes));
  }
  if (!parsed) root = detail::parse_yaml(yaml_text, file_label);
  try {
    return reader.scenario(root);
  } catch (const YAML::Exception& e) {
    // The reader checks node types before it converts, so this is a safety net, not a path.
    throw ScenarioError(file_label, "", std::string("cannot read the YAML: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(file_label, "environment", e.what());
  }
}

/// Reads and parses a scenario file. Throws ScenarioError (missing, unreadable, malformed, ...).
inline Scenario load_scenario(const std::string& path) {
  return parse_scenario(detail::read_text_file(path, "scenario"), path);
}

/// Maps a built-in scenario name to a file: returns `name_or_path` itself when it is an existing
/// file, else `<scenario_dir>/<name>.yaml` (or `<scenario_dir>/<name>` when the name already ends
/// in .yaml) when that exists. Otherwise throws ScenarioError listing the built-in names.
inline std::string resolve_scenario(const std::string& name_or_path,
                                    const std::string& scenario_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  const fs::path dir(scenario_dir);
  const bool has_ext = fs::path(name_or_path).extension() == ".yaml";
  const fs::path candidate = dir / (has_ext ? name_or_path : name_or_path + ".yaml");
  if (!name_or_path.empty() && fs::is_regular_file(candidate, ec)) return candidate.string();

  std::vector<std::string> names;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".yaml" && it->is_regular_file(ec))
      names.push_back(it->path().stem().string());
  std::sort(names.begin(), names.end());
  std::string available;
  for (const std::string& n : names) available += (available.empty() ? "" : ", ") + n;
  throw ScenarioError(
      name_or_path, "",
      "expected an existing scenario file or the name of a built-in scenario in " + scenario_dir +
          " (available: " + (available.empty() ? std::string("none") : available) + ")");
}

}  // namespace rogue
