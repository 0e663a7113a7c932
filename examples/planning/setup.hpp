#pragma once
/// \file
/// Glue for the example programs: system by name, footprint, validity, and a Problem from a
/// scenario query, for planar worlds (boxes) and MuJoCo scenes alike.

#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "planning/data_dirs.hpp"
#include "rogue/environment/planar_world.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/planners/problem.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/car.hpp"
#include "rogue/systems/unicycle.hpp"
#include "systems/mujoco_robots.hpp"

namespace rogue::examples {

/// The names `with_system` accepts.
inline const char* system_names() {
#if ROGUE_HAS_MUJOCO
  return "treaded, unicycle2, car (planar worlds); mushr, x2 (MuJoCo scenes)";
#else
  return "treaded, unicycle2, car (this build has no MuJoCo: mushr and x2 are unavailable)";
#endif
}

inline bool is_mujoco_system(const std::string& name) {
  return name == "mushr" || name == "x2";
}

/// Calls f with the system called `name` for scenario sc: a planar system for a planar world, a
/// MuJoCo system made from the scenario's MuJoCo scene. Throws ScenarioError when the two do not
/// match (a planar system would ignore a MuJoCo scene's obstacles) and std::invalid_argument for
/// an unknown name.
template <class F>
decltype(auto) with_system(const std::string& name, const Scenario& sc, F&& f) {
  const bool mujoco_scene = !sc.mujoco_model.empty();
  if (is_mujoco_system(name) && !mujoco_scene)
    throw ScenarioError(sc.file, "mujoco_model",
                        "system '" + name +
                            "' needs a MuJoCo scene, and this scenario is a planar "
                            "world (try maze, terrain, friction or pillars)");
  if (!is_mujoco_system(name) && mujoco_scene &&
      (name == "treaded" || name == "unicycle2" || name == "unicycle2_v0" || name == "car"))
    throw ScenarioError(sc.file, "mujoco_model",
                        "this scenario is a MuJoCo scene (" + sc.mujoco_model +
                            "); plan with mushr or x2, not the planar system '" + name + "'");
  if (name == "treaded") return f(Unicycle(UnicycleParams::treaded()));
  if (name == "unicycle2" || name == "unicycle2_v0")
    return f(Unicycle(UnicycleParams::unicycle2()));
  if (name == "car") return f(Car{});
#if ROGUE_HAS_MUJOCO
  if (name == "mushr") return f(make_mushr(mujoco::Model::load(sc.mujoco_model)));
  if (name == "x2") return f(make_x2(mujoco::Model::load(sc.mujoco_model)));
#endif
  throw std::invalid_argument("unknown system '" + name + "' (expected one of: " + system_names() +
                              ")");
}

/// Calls f with the system called `name` in its empty world: the planar systems as they are, the
/// MuJoCo ones in the flat empty scene their controllers are trained in.
template <class F>
decltype(auto) with_system(const std::string& name, F&& f) {
  Scenario empty;
  empty.file = "(empty world)";
#if ROGUE_HAS_MUJOCO
  if (name == "mushr")
    empty.mujoco_model = empty_world_file(scenario_dir(), static_cast<Mushr*>(nullptr));
  if (name == "x2")
    empty.mujoco_model = empty_world_file(scenario_dir(), static_cast<X2*>(nullptr));
#endif
  return with_system(name, empty, std::forward<F>(f));
}

/// The validity of system s in scenario sc: footprint against boxes in a planar world.
template <class S>
PlanarValidity<S> validity_for(const Scenario& sc, const S& s) {
  return planar_validity(sc, s);
}

/// The problem of query `i` of the scenario for system s (planar_problem for the planar vehicles).
template <class S>
PlanarProblem<S> make_problem(const Scenario& sc, std::size_t i, const S& s, GoalTest goal = {}) {
  return planar_problem(sc, i, s, goal);
}

#if ROGUE_HAS_MUJOCO
template <int NX, int NU>
using MujocoProblem =
    Problem<mujoco::MujocoSystem<NX, NU>, mujoco::MujocoValidity<NX>, WeightedMetric<3>>;

/// Contacts with the scene's obstacles, the world rectangle (and z_range) on the root position,
/// and the robot's tilt limit.
template <int NX, int NU>
mujoco::MujocoValidity<NX> validity_for(const Scenario& sc, const mujoco::MujocoSystem<NX, NU>& s) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  mujoco::ValidityParams p;
  p.lower = {sc.world.min().x(), sc.world.min().y(), sc.z_range ? (*sc.z_range)[0] : -inf};
  p.upper = {sc.world.max().x(), sc.world.max().y(), sc.z_range ? (*sc.z_range)[1] : inf};
  p.max_tilt = max_tilt_of(s);
  return mujoco::MujocoValidity<NX>(s.model(), s.params().robot, p);
}

/// The problem of query `i` of a MuJoCo scene. A ground robot's goal is its position (heading
/// weighted by goal.heading_weight); a flying robot's goal is its position in space.
template <int NX, int NU>
MujocoProblem<NX, NU> make_problem(const Scenario& sc, std::size_t i,
                                   const mujoco::MujocoSystem<NX, NU>& s, GoalTest goal = {}) {
  auto validity = validity_for(sc, s);
  check_query(sc, i, validity, s);
  const bool planar = s.params().config == mujoco::ConfigMap::planar;
  const auto lower = validity.params().lower, upper = validity.params().upper;
  return MujocoProblem<NX, NU>{
      .system = s,
      .validity = validity,
      .goal_metric = planar ? se2_metric(1.0, goal.heading_weight) : s.config_metric(),
      .start = start_state(sc, i, s),
      .goal = goal_config(sc, i, s),
      .goal_radius = goal.radius,
      .sample_lower = {lower.x(), lower.y(), planar ? -M_PI : lower.z()},
      .sample_upper = {upper.x(), upper.y(), planar ? M_PI : upper.z()},
      .heuristic_speed = planar ? std::hypot(s.max_speed(), goal.heading_weight * s.max_turn_rate())
                                : s.max_speed()};
}
#endif

}  // namespace rogue::examples
