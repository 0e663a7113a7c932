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
///   - type: unicycle2_v0           # the robot the file is for (the CLI plans with it)
///     start: [x, y, theta, ...]    # 3 numbers (a configuration, at rest) or a full state
///     goal: [x, y, theta, ...]     # 3 numbers (a configuration) or a full state
/// eps: 0.5                         # optional goal radius, > 0; default 0.5
/// default_system: unicycle2_v0    # optional, older files: must equal robots[0].type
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

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "rogue/base/fingerprint.hpp"
#include "rogue/concepts/query_system.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/concepts/validity.hpp"
#include "rogue/io/scenario_reader.hpp"
#include "rogue/io/scenario_types.hpp"

namespace rogue {

namespace detail {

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

/// A query's start or goal `v` (at `key`) as a State: Config-sized vectors become
/// `system.from_config(q)` (at rest), State-sized ones are copied.
template <class S>
typename S::State state_of(const Scenario& sc, const std::string& key, const Eigen::VectorXd& v,
                           const S& system) {
  check_vector<S>(sc, key, v);
  if (v.size() == S::Config::SizeAtCompileTime) return system.from_config(typename S::Config(v));
  return typename S::State(v);
}

/// Why `x` is not valid, in words, as precisely as the checker allows.
template <class Validity, class S>
std::string invalid_reason(const Validity& validity, const S& system, const typename S::State& x) {
  if (!x.allFinite()) return "is not finite";
  if (!state_admissible(system, x)) return "is outside the system's velocity bounds";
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
template <QuerySystem S>
typename S::State start_state(const Scenario& scenario, std::size_t i, const S& system) {
  return detail::state_of(scenario, query_key(scenario, i) + ".start",
                          detail::query_at(scenario, i).start, system);
}

/// The goal of query i as a Config: 3 numbers (Config size) are taken as they are; a State-sized
/// vector (the Dynobench form) is mapped by `system.to_config`. Throws ScenarioError like
/// start_state.
template <QuerySystem S>
typename S::Config goal_config(const Scenario& scenario, std::size_t i, const S& system) {
  const Eigen::VectorXd& v = detail::query_at(scenario, i).goal;
  detail::check_vector<S>(scenario, query_key(scenario, i) + ".goal", v);
  if (v.size() == S::Config::SizeAtCompileTime) return typename S::Config(v);
  return system.to_config(typename S::State(v));
}

/// The goal of query i as a full State: a State-sized vector (the Dynobench form: a goal state,
/// e.g. at rest) is copied, 3 numbers (Config size) become `system.from_config(q)` (at rest).
/// Throws ScenarioError like start_state.
template <QuerySystem S>
typename S::State goal_state(const Scenario& scenario, std::size_t i, const S& system) {
  return detail::state_of(scenario, query_key(scenario, i) + ".goal",
                          detail::query_at(scenario, i).goal, system);
}

/// Throws ScenarioError unless query i has a well-formed start and goal that are both valid: the
/// start state, and the goal configuration at rest (`system.from_config(goal)`). With a
/// PlanarValidity the message says which obstacle is hit or that the footprint leaves the world.
template <class Validity, QuerySystem S>
requires ValidityChecker<Validity, typename S::State>
void check_query(const Scenario& scenario, std::size_t i, const Validity& validity,
                 const S& system) {
  const typename S::State x0 = start_state(scenario, i, system);
  if (!state_admissible(system, x0) || !validity.is_valid(x0))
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
template <class Validity, QuerySystem S>
requires ValidityChecker<Validity, typename S::State>
void check_queries(const Scenario& scenario, const Validity& validity, const S& system) {
  for (std::size_t i = 0; i < scenario.queries.size(); ++i)
    check_query(scenario, i, validity, system);
}

}  // namespace rogue
