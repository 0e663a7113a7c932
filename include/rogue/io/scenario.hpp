#pragma once
/// \file
/// Scenario files: a planar world plus a set of planning queries, in the YAML layout of the
/// Dynobench problems, so that public problem files load as they are.
///
/// ```yaml
/// name: narrow                     # optional; default: the file name without extension
/// environment:
///   min: [-10, -10]                # world rectangle, min < max on both axes
///   max: [10, 10]
///   obstacles:                     # optional; only `type: box` (axis aligned, full size)
///     - {type: box, center: [x, y], size: [w, h]}
/// robots:                          # exactly one robot
///   - type: unicycle2_v0           # robot model name
///     start: [x, y, theta, ...]    # 3 numbers (a configuration, at rest) or a full state
///     goal: [x, y, theta, ...]     # 3 numbers (a configuration) or a full state
/// eps: 0.5                         # optional goal radius, > 0; default 0.5
/// default_system: unicycle         # optional name of the system to plan with
/// queries:                         # optional, non-empty
///   - {start: [x, y, theta], goal: [x, y, theta]}
/// mujoco_model: maze.xml            # optional: the world is this MuJoCo scene (relative paths are
///                                  # against the scenario's directory); the obstacles are its
///                                  geoms
/// z_range: [0.3, 7.7]              # optional: bounds on a flying robot's height, lo < hi
/// ```
///
/// Which queries a scenario holds: the `queries` list when the file has one (then the robot's own
/// start and goal are optional and, if present, only validated); otherwise the robot's start and
/// goal as the single query 0. Keys we do not know are ignored, so Dynobench files with more keys
/// load unchanged.
///
/// Errors: everything wrong with a file throws ScenarioError, whose message names the file, the key
/// path (e.g. `environment.obstacles[3].size`), what was expected and what was found, plus the
/// line when yaml-cpp knows it. Checks that need a System (dimensions, collisions) are in
/// start_state, goal_config and check_query, because the loader does not know the robot's model.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "rogue/concepts/validity.hpp"
#include "rogue/core/fingerprint.hpp"
#include "rogue/environment/geometry.hpp"
#include "rogue/environment/planar_world.hpp"

namespace rogue {

/// Any problem with a scenario file or one of its queries. what() reads
/// "<file>: <key path>: <what was expected and what was found>".
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, std::string key, const std::string& problem)
      : std::runtime_error(file + ": " + (key.empty() ? std::string() : key + ": ") + problem),
        file_(std::move(file)),
        key_(std::move(key)) {}

  /// The file (or label) the error is about.
  const std::string& file() const { return file_; }
  /// The key path inside the file, e.g. `environment.obstacles[3].size`; empty for the whole file.
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  std::string key_;
};

/// One planning query. `start` has 3 numbers (a configuration at rest) or a full state; `goal` has
/// 3 numbers (a configuration) or a full state. Use start_state and goal_config to get typed
/// values.
struct Query {
  Eigen::VectorXd start;
  Eigen::VectorXd goal;
};

/// A loaded scenario: the world, the goal radius and the queries.
struct Scenario {
  std::string name;            ///< `name`, or the file name without extension
  std::string file;            ///< the path (or label) it was read from, for messages
  std::string robot_type;      ///< `robots[0].type`, e.g. "unicycle2_v0"
  std::string default_system;  ///< `default_system`, empty when absent
  PlanarWorld world;
  double eps = 0.5;            ///< goal radius
  std::vector<Query> queries;  ///< never empty in a loaded scenario
  /// True when the queries are robots[0]'s start and goal (the file has no `queries` list); only
  /// changes the key path that messages name.
  bool queries_from_robot = false;
  /// `mujoco_model` resolved against the scenario's directory; empty for a planar world.
  std::string mujoco_model;
  /// `z_range`: height bounds of a flying robot's root; nullopt when absent.
  std::optional<std::array<double, 2>> z_range;
};

/// The key path of query i in its file: `queries[i]`, or `robots[0]` for a robot's own query.
inline std::string query_key(const Scenario& scenario, std::size_t i) {
  return scenario.queries_from_robot ? std::string("robots[0]")
                                     : "queries[" + std::to_string(i) + "]";
}

namespace detail {

/// Reads YAML nodes and turns every problem into a ScenarioError naming the key path.
class ScenarioReader {
 public:
  explicit ScenarioReader(std::string file) : file_(std::move(file)) {}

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

  PlanarWorld environment(const YAML::Node& env) const {
    const std::string key = "environment";
    expect_map(env, key, "a map {min, max, obstacles}");
    const Eigen::Vector2d lo = point(child(env, "min"), key + ".min");
    const YAML::Node max_node = child(env, "max");
    const Eigen::Vector2d hi = point(max_node, key + ".max");
    if (!(lo.x() < hi.x()) || !(lo.y() < hi.y()))
      fail(max_node, key + ".max",
           "each coordinate greater than environment.min " + format_values(lo), format_values(hi));

    std::vector<Box> boxes;
    const YAML::Node obstacles = child(env, "obstacles");
    if (obstacles.IsDefined() && !obstacles.IsNull()) {
      const std::string okey = key + ".obstacles";
      if (!obstacles.IsSequence())
        fail(obstacles, okey, "a list of obstacles", describe(obstacles));
      for (std::size_t i = 0; i < obstacles.size(); ++i) {
        const YAML::Node o = obstacles[i];
        const std::string k = index(okey, i);
        expect_map(o, k, "a map {type: box, center, size}");
        const YAML::Node type_node = child(o, "type");
        const std::string type = string(type_node, k + ".type");
        if (type != "box")
          fail(type_node, k + ".type", "'box' (the only obstacle type)", "'" + type + "'");
        Box b;
        b.center = point(child(o, "center"), k + ".center");
        const YAML::Node size_node = child(o, "size");
        b.size = point(size_node, k + ".size");
        if (!(b.size.x() > 0.0) || !(b.size.y() > 0.0))
          fail(size_node, k + ".size", "2 positive numbers (full width and height)",
               format_values(b.size));
        boxes.push_back(b);
      }
    }
    return PlanarWorld(lo, hi, std::move(boxes));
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

    if (const YAML::Node n = child(root, "default_system"); n.IsDefined())
      sc.default_system = string(n, "default_system");

    if (const YAML::Node n = child(root, "eps"); n.IsDefined()) {
      sc.eps = number(n, "eps");
      if (!(sc.eps > 0.0)) fail(n, "eps", "a goal radius > 0", format_double(sc.eps));
    }

    sc.world = environment(child(root, "environment"));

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
};

}  // namespace detail

/// Parses scenario text; `file_label` names it in messages and in Scenario::file (and gives the
/// default name). Throws ScenarioError.
inline Scenario parse_scenario(const std::string& yaml_text, const std::string& file_label) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(file_label, "",
                        "malformed YAML at line " + std::to_string(e.mark.line + 1) + ", column " +
                            std::to_string(e.mark.column + 1) + ": " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file_label, "", std::string("malformed YAML: ") + e.what());
  }
  try {
    return detail::ScenarioReader(file_label).scenario(root);
  } catch (const YAML::Exception& e) {
    // The reader checks node types before it converts, so this is a safety net, not a path.
    throw ScenarioError(file_label, "", std::string("cannot read the YAML: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(file_label, "environment", e.what());
  }
}

/// Reads and parses a scenario file. Throws ScenarioError (missing, unreadable, malformed, ...).
inline Scenario load_scenario(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw ScenarioError(path, "", "cannot read the scenario: no such file");
  if (std::filesystem::is_directory(path, ec))
    throw ScenarioError(path, "",
                        "cannot read the scenario: expected a YAML file, got a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, "", "cannot read the scenario: the file cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(path, "", "cannot read the scenario: read error");
  return parse_scenario(text.str(), path);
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

namespace detail {

/// What start_state, goal_config and check_query use of a System: fixed-size State and Config
/// and the configuration map both ways.
template <class S>
concept QuerySystem = requires(const S& s, const typename S::State& x,
                               const typename S::Config& q) {
  { s.to_config(x) } -> std::convertible_to<typename S::Config>;
  { s.from_config(q) } -> std::convertible_to<typename S::State>;
}
&&(S::State::SizeAtCompileTime > 0) && (S::Config::SizeAtCompileTime > 0);

inline const Query& query_at(const Scenario& sc, std::size_t i) {
  if (i >= sc.queries.size())
    throw ScenarioError(sc.file, "queries",
                        "expected a query index below " + std::to_string(sc.queries.size()) +
                            ", got " + std::to_string(i));
  return sc.queries[i];
}

template <class S>
void check_vector(const Scenario& sc, const std::string& key, const Eigen::VectorXd& v) {
  constexpr int nq = S::Config::SizeAtCompileTime, nx = S::State::SizeAtCompileTime;
  if (v.size() != nq && v.size() != nx)
    throw ScenarioError(sc.file, key,
                        "expected " + std::to_string(nq) + " numbers (a configuration) or " +
                            std::to_string(nx) + " (a full state), got " +
                            std::to_string(v.size()));
  if (!v.allFinite())
    throw ScenarioError(sc.file, key, "expected finite numbers, got " + format_values(v));
}

/// Why `x` is not valid, in words, as precisely as the checker allows.
template <class Validity, class S>
std::string invalid_reason(const Validity& validity, const S& system, const typename S::State& x) {
  if (!x.allFinite()) return "is not finite";
  if constexpr (requires {
                  { validity.world() } -> std::convertible_to<const PlanarWorld&>;
                  { validity.footprint() } -> std::convertible_to<const Footprint&>;
                }) {
    const typename S::Config q = system.to_config(x);
    const Pose2 pose{q[0], q[1], q[2]};
    const PlanarWorld& world = validity.world();
    if (!world.in_bounds(validity.footprint(), pose))
      return "is outside the world bounds " + format_values(world.min()) + " to " +
             format_values(world.max());
    if (const auto k = world.first_collision(validity.footprint(), pose)) {
      const Box& b = world.boxes()[*k];
      return "is in collision with obstacle " + std::to_string(*k) + " (centre " +
             format_values(b.center) + ", size " + format_values(b.size) + ")";
    }
  }
  if constexpr (requires {
                  { validity.violation(x) } -> std::convertible_to<std::optional<std::string>>;
                }) {
    if (const std::optional<std::string> why = validity.violation(x)) return "is invalid: " + *why;
  }
  return "is not valid (in collision or outside the world bounds)";
}

}  // namespace detail

/// The start of query i as a State: 3 numbers (Config size) become `system.from_config(q)`, a
/// State-sized vector is copied. Throws ScenarioError for a bad index, size or non-finite value.
template <detail::QuerySystem S>
typename S::State start_state(const Scenario& scenario, std::size_t i, const S& system) {
  const Eigen::VectorXd& v = detail::query_at(scenario, i).start;
  detail::check_vector<S>(scenario, query_key(scenario, i) + ".start", v);
  if (v.size() == S::Config::SizeAtCompileTime) return system.from_config(typename S::Config(v));
  return typename S::State(v);
}

/// The goal of query i as a Config: 3 numbers (Config size) are taken as they are; a State-sized
/// vector (the Dynobench form) is mapped by `system.to_config`. Throws ScenarioError like
/// start_state.
template <detail::QuerySystem S>
typename S::Config goal_config(const Scenario& scenario, std::size_t i, const S& system) {
  const Eigen::VectorXd& v = detail::query_at(scenario, i).goal;
  detail::check_vector<S>(scenario, query_key(scenario, i) + ".goal", v);
  if (v.size() == S::Config::SizeAtCompileTime) return typename S::Config(v);
  return system.to_config(typename S::State(v));
}

/// Throws ScenarioError unless query i has a well-formed start and goal that are both valid: the
/// start state, and the goal configuration at rest (`system.from_config(goal)`). With a
/// PlanarValidity the message says which obstacle is hit or that the footprint leaves the world.
template <class Validity, detail::QuerySystem S>
requires ValidityChecker<Validity, typename S::State>
void check_query(const Scenario& scenario, std::size_t i, const Validity& validity,
                 const S& system) {
  const typename S::State x0 = start_state(scenario, i, system);
  if (!validity.is_valid(x0))
    throw ScenarioError(scenario.file, query_key(scenario, i) + ".start",
                        detail::format_values(detail::query_at(scenario, i).start) + " " +
                            detail::invalid_reason(validity, system, x0));
  const typename S::State xg = system.from_config(goal_config(scenario, i, system));
  if (!validity.is_valid(xg))
    throw ScenarioError(scenario.file, query_key(scenario, i) + ".goal",
                        detail::format_values(detail::query_at(scenario, i).goal) + " " +
                            detail::invalid_reason(validity, system, xg));
}

/// check_query for every query of the scenario, in order.
template <class Validity, detail::QuerySystem S>
requires ValidityChecker<Validity, typename S::State>
void check_queries(const Scenario& scenario, const Validity& validity, const S& system) {
  for (std::size_t i = 0; i < scenario.queries.size(); ++i)
    check_query(scenario, i, validity, system);
}

}  // namespace rogue
