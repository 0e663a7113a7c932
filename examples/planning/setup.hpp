#pragma once
/// \file
/// Glue for the example programs: system by name, footprint, and a Problem from a scenario query.

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "rogue/environment/planar_world.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/planners/problem.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "systems/car.hpp"
#include "systems/unicycle.hpp"

namespace rogue::examples {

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

inline Footprint footprint_of(const Unicycle& s) {
  return Footprint::rectangle(s.params().body_length, s.params().body_width);
}
inline Footprint footprint_of(const Car& s) {
  return Footprint::rectangle(s.params().body_length, s.params().body_width);
}

/// The names `with_system` accepts.
inline const char* system_names() { return "treaded, unicycle2, car"; }

/// Calls f with the system called `name`; throws std::invalid_argument listing the names otherwise.
template <class F>
decltype(auto) with_system(const std::string& name, F&& f) {
  if (name == "treaded") return f(Unicycle(UnicycleParams::treaded()));
  if (name == "unicycle2" || name == "unicycle2_v0") return f(Unicycle(UnicycleParams::unicycle2()));
  if (name == "car") return f(Car{});
  throw std::invalid_argument("unknown system '" + name + "' (expected one of: " +
                              system_names() + ")");
}

/// The problem of query `i` of the scenario for system s. Throws ScenarioError when the query is
/// malformed or its start or goal is in collision for this system.
template <class S>
PlanarProblem<S> make_problem(const Scenario& sc, std::size_t i, const S& s, GoalTest goal = {}) {
  PlanarValidity<S> validity(std::make_shared<const PlanarWorld>(sc.world), footprint_of(s), s);
  check_query(sc, i, validity, s);
  PlanarProblem<S> p{.system = s,
                     .validity = validity,
                     .goal_metric = se2_metric(1.0, goal.heading_weight),
                     .start = start_state(sc, i, s),
                     .goal = goal_config(sc, i, s),
                     .goal_radius = goal.radius,
                     .sample_lower = {sc.world.min().x(), sc.world.min().y(), -M_PI},
                     .sample_upper = {sc.world.max().x(), sc.world.max().y(), M_PI},
                     // d/dt of the goal distance is at most the speed combined with the weighted
                     // turn rate, so the heuristic stays admissible.
                     .heuristic_speed = std::hypot(s.max_speed(),
                                                   goal.heading_weight * s.max_turn_rate())};
  return p;
}

}  // namespace rogue::examples
