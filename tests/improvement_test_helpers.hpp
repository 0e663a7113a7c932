#pragma once
// Plans for the plan-improvement tests (shortcut, trajectory optimisation): a treaded vehicle in a
// 12 x 8 m world, a roundabout plan that drives the pose controller through waypoints, a path
// checked as a planner's solution, and a double integrator with a known minimum time.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <utility>
#include <vector>

#include "rogue/concepts/system.hpp"
#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/environment/empty_world.hpp"
#include "rogue/improvement/shortcut.hpp"
#include "rogue/improvement/trajectory_optimization.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/problem/goals.hpp"
#include "rogue/problem/solution.hpp"
#include "rogue/propagation/propagator.hpp"
#include "rogue/spaces/weighted_metric.hpp"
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

/// x'' = u on a line, |u| <= 1, no velocity limit: from rest to rest over a distance D the
/// minimum time is 2 sqrt(D) (bang-bang, switching half way).
struct Line {
  using State = Eigen::Vector2d;  // position, velocity
  using Control = Eigen::Matrix<double, 1, 1>;
  using Config = Eigen::Matrix<double, 1, 1>;
  State step(const State& x, const Control& u, double dt) const {
    const double v = x[1] + dt * u[0];
    return State(x[0] + dt * v, v);  // semi-implicit Euler
  }
  double time_step() const { return 0.1; }
  Config to_config(const State& x) const { return Config(x[0]); }
  State from_config(const Config& q) const { return State(q[0], 0); }
  Control sample_control(Rng& rng) const { return Control(rng.uniform(-1, 1)); }
  bool control_in_bounds(const Control& u) const { return std::abs(u[0]) <= 1 + 1e-9; }
  Control clamp_control(const Control& u) const { return Control(std::clamp(u[0], -1.0, 1.0)); }
  State sample_state(const Config& q, Rng& rng) const { return State(q[0], rng.uniform(-1, 1)); }
  WeightedMetric<2> state_metric() const { return WeightedMetric<2>(); }
  WeightedMetric<1> config_metric() const { return WeightedMetric<1>(); }
  double max_speed() const { return 10; }
  std::string_view name() const { return "line"; }
};
static_assert(System<Line>);
static_assert(FiniteDifferentiable<Line>);

using LineGoal = StateGoal<Line::State, WeightedMetric<2>>;
using LineProblem = Problem<Line, EmptyWorld, WeightedMetric<1>, LineGoal>;
inline constexpr double kDistance = 4.0;

inline LineProblem line_problem() {
  LineProblem p{.system = Line{},
                .validity = EmptyWorld{},
                .goal_metric = WeightedMetric<1>(),
                .start = Line::State(0, 0),
                .goal = Line::Config(kDistance),
                .goal_radius = 0.05,
                .sample_lower = Line::Config(-1),
                .sample_upper = Line::Config(kDistance + 1),
                .heuristic_speed = 10,
                .goal_region = LineGoal(Line::State(kDistance, 0), WeightedMetric<2>(), 0.05, 10)};
  return p;
}

/// A slow but valid rest-to-rest plan: a damped PD law with |u| <= 0.4, until in the goal.
inline PlanPath<Line::State, Line::Control> slow_line_plan(const LineProblem& problem) {
  PlanPath<Line::State, Line::Control> path;
  path.states.push_back(problem.start);
  path.steps.push_back(0);
  StepPropagator<Line, EmptyWorld> prop(Line{}, EmptyWorld{});
  while (!problem.in_goal(path.states.back())) {
    const auto& x = path.states.back();
    const Line::Control u(std::clamp(0.4 * (kDistance - x[0]) - 1.0 * x[1], -0.4, 0.4));
    const auto r = prop.apply(x, u, 1);
    REQUIRE(r.valid);
    path.push({u, 1}, r.end);
    REQUIRE(path.segments.size() < 2000);
  }
  path.unchanged_prefix = path.segments.size();
  return path;
}

}  // namespace rogue::test
