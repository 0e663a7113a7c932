#pragma once
/// \file
/// A Dynobench problem as a planning Problem: the scenario's world and query, the model's
/// unicycle2 (velocity bounds as constraints) and Dynobench's goal over the full state.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cstddef>
#include <numbers>

#include "rogue/io/dynobench_model.hpp"
#include "rogue/io/scenario_problem.hpp"

namespace rogue {

/// A Problem whose goal region is Dynobench's (DynobenchGoal).
using DynobenchProblem =
    Problem<Unicycle, PlanarValidity<Unicycle>, WeightedMetric<3>, DynobenchGoal>;

/// Query i of the scenario for the model's system with Dynobench's goal: inside when the
/// model's distance to the goal state is below `tolerance` (0.03 in Dynobench). `goal` (the
/// configuration RRT's goal bias samples and RoGuE connects to the roadmap) is the goal state's
/// pose; samples are over the world. Throws ScenarioError like planar_problem.
inline DynobenchProblem dynobench_problem(const Scenario& scenario, std::size_t i,
                                          const DynobenchModel& model, double tolerance = 0.03) {
  const Unicycle s = model.system();
  PlanarValidity<Unicycle> validity = planar_validity(scenario, s);
  check_query(scenario, i, validity, s);
  const Unicycle::State goal = goal_state(scenario, i, s);
  constexpr double pi = std::numbers::pi;
  return DynobenchProblem{.system = s,
                          .validity = validity,
                          .goal_metric = s.config_metric(),
                          .start = start_state(scenario, i, s),
                          .goal = s.to_config(goal),
                          .goal_radius = tolerance,
                          .sample_lower = {scenario.world.min().x(), scenario.world.min().y(), -pi},
                          .sample_upper = {scenario.world.max().x(), scenario.world.max().y(), pi},
                          .heuristic_speed = s.max_speed(),
                          .goal_region = dynobench_goal(model, goal, tolerance)};
}

}  // namespace rogue
