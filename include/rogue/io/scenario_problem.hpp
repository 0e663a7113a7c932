#pragma once
/// \file
/// Planning problems from a scenario's queries for the planar vehicles: the validity of a
/// system's footprint in the scenario's world, and the Problem of query i with a position (and
/// optionally heading) goal test.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "rogue/environment/planar_world.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/problem/problem.hpp"
#include "rogue/spaces/weighted_metric.hpp"

namespace rogue {

template <class S>
using PlanarProblem = Problem<S, PlanarValidity<S>, WeightedMetric<3>>;

/// The goal test d(M(x), qG) < radius with d = sqrt(dx^2 + dy^2 + (heading_weight * dtheta)^2).
struct GoalTest {
  double radius = 0.5;
  double heading_weight = 0.0;  ///< 0: position only
  std::string describe() const {
    char buf[160];
    if (heading_weight == 0.0)
      std::snprintf(buf, sizeof buf, "||p - p_goal|| < %g m (heading ignored)", radius);
    else
      std::snprintf(buf, sizeof buf, "sqrt(|dp|^2 + (%g dtheta)^2) < %g", heading_weight, radius);
    return buf;
  }
};

/// The validity of system s in the scenario's planar world: its footprint (footprint_of(s),
/// found by argument-dependent lookup) against the world's bounds and boxes.
template <class S>
PlanarValidity<S> planar_validity(const Scenario& sc, const S& s) {
  return PlanarValidity<S>(std::make_shared<const PlanarWorld>(sc.world), footprint_of(s), s);
}

/// The problem of query `i` of the scenario for the planar system s (configuration x, y,
/// heading): start at rest at the query's start, goal test `goal`, samples over the world.
/// Throws ScenarioError when the query is malformed or its start or goal is in collision.
template <class S>
PlanarProblem<S> planar_problem(const Scenario& sc, std::size_t i, const S& s, GoalTest goal = {}) {
  PlanarValidity<S> validity = planar_validity(sc, s);
  check_query(sc, i, validity, s);
  constexpr double pi = std::numbers::pi;
  return PlanarProblem<S>{
      .system = s,
      .validity = validity,
      .goal_metric = se2_metric(1.0, goal.heading_weight),
      .start = start_state(sc, i, s),
      .goal = goal_config(sc, i, s),
      .goal_radius = goal.radius,
      .sample_lower = {sc.world.min().x(), sc.world.min().y(), -pi},
      .sample_upper = {sc.world.max().x(), sc.world.max().y(), pi},
      // d/dt of the goal distance is at most the speed combined with the weighted turn rate, so
      // the heuristic stays admissible.
      .heuristic_speed = std::hypot(s.max_speed(), goal.heading_weight * s.max_turn_rate())};
}

}  // namespace rogue
