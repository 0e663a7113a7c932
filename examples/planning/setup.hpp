#pragma once
/// \file
/// Glue for the example programs: validity and a Problem from a scenario query, for planar
/// worlds (boxes) and MuJoCo scenes alike (the robots themselves are in systems/robots.hpp).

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
#include "rogue/problem/problem.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/car.hpp"
#include "rogue/systems/unicycle.hpp"
#include "systems/robots.hpp"

namespace rogue::examples {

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
  p.max_tilt = RobotOf<mujoco::MujocoSystem<NX, NU>>::max_tilt;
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
