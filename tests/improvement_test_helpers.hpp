#pragma once
// Plans for the plan-improvement tests (shortcut, trajectory optimisation): a treaded vehicle in a
// 12 x 8 m world, a roundabout plan that drives the pose controller through waypoints, and a
// path checked as a planner's solution.
#include <doctest/doctest.h>

#include <utility>
#include <vector>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/planners/shortcut.hpp"
#include "rogue/planners/solution.hpp"
#include "rogue/systems/unicycle.hpp"

namespace rogue::test {

using Pose = PoseReaching<Unicycle>;
using P = PlanarProblem<Unicycle>;
using Path = PlanPath<Unicycle::State, Unicycle::Control>;

inline Unicycle treaded() {
  return Unicycle(UnicycleParams::treaded());
}

/// A 12 x 8 m world around the origin, with the given boxes.
inline P world_problem(std::vector<Box> boxes, const Eigen::Vector2d& goal) {
  const Unicycle s = treaded();
  const Eigen::Vector2d lo(-2, -4), hi(10, 4);
  PlanarValidity<Unicycle> validity(PlanarWorld(lo, hi, std::move(boxes)), footprint_of(s), s);
  return P{.system = s,
           .validity = validity,
           .goal_metric = se2_metric(1.0, 0.0),
           .start = s.from_config({0, 0, 0}),
           .goal = {goal.x(), goal.y(), 0},
           .goal_radius = 0.5,
           .sample_lower = {lo.x(), lo.y(), -M_PI},
           .sample_upper = {hi.x(), hi.y(), M_PI},
           .heuristic_speed = s.max_speed()};
}

/// The plan that drives the pose controller through `waypoints` (each within 0.3 m) and then into
/// the problem's goal region, with its boundary states, as a planner would hand it over.
inline Path waypoint_plan(const P& problem, const std::vector<Eigen::Vector3d>& waypoints) {
  StepPropagator<Unicycle, PlanarValidity<Unicycle>> prop(problem.system, problem.validity);
  Pose pose(problem.system);
  Path path;
  path.states.push_back(problem.start);
  path.steps.push_back(0);
  auto follow = [&](const Eigen::Vector3d& q, double radius) {
    std::vector<Unicycle::State> traj;
    const auto r = prop.rollout(
        path.states.back(), pose, q, problem.system.config_metric(),
        {.control_period = 0.5, .max_duration = 30, .goal_radius = radius},
        [&](const Unicycle::State& x) { return radius == 0 && problem.in_goal(x); }, &traj);
    REQUIRE(r.valid);
    int k = 0;
    for (const auto& [u, steps] : r.segments) {
      k += steps;
      path.push({u, steps}, traj[static_cast<std::size_t>(k) - 1]);
    }
  };
  for (const auto& q : waypoints) follow(q, 0.3);
  follow(problem.goal, 0.0);  // radius 0: only the goal region stops it
  REQUIRE(problem.in_goal(path.states.back()));
  path.unchanged_prefix = path.segments.size();
  return path;
}

/// The path as a planner's solution, re-propagated and checked by the library's validation.
template <class Problem, class PathT>
auto as_solution(const Problem& problem, const PathT& path) {
  Solution<typename Problem::State, typename Problem::Control> s;
  s.solved = true;
  s.plan = path.segments;
  s.cost = path.total_steps() * problem.system.time_step();
  validate_solution(problem, path.states.back(), s);
  return s;
}

}  // namespace rogue::test
