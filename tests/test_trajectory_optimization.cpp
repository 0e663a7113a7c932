// Plan improvement by local trajectory optimisation (planners/trajectory_optimization.hpp): on a
// problem with a known optimum (a double integrator's minimum-time rest-to-rest move), on a
// detour around a wall, and inside the planners' anytime loop. Seeded and capped by iterations.
#include <doctest/doctest.h>

#include "improvement_test_helpers.hpp"
#include "plan_check.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/environment/empty_world.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/io/scenario_reader.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/planners/goals.hpp"
#include "rogue/planners/shortcut.hpp"
#include "rogue/planners/trajectory_optimization.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/unicycle.hpp"

using namespace rogue;
using namespace rogue::test;

namespace {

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
constexpr double kDistance = 4.0;

LineProblem line_problem() {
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
PlanPath<Line::State, Line::Control> slow_line_plan(const LineProblem& problem) {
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

}  // namespace

TEST_CASE(
    "trajectory optimisation: a double integrator's rest-to-rest move approaches the minimum "
    "time 2 sqrt(D), every iterate decreasing the objective, controls in bounds") {
  const LineProblem problem = line_problem();
  auto path = slow_line_plan(problem);
  const int slow = path.total_steps();
  REQUIRE(slow * 0.1 > 1.5 * 2 * std::sqrt(kDistance));  // the warm start is far from optimal
  StepPropagator<Line, EmptyWorld> prop(Line{}, EmptyWorld{});
  TrajectoryOptimizer<Line> opt(Line{}, {.iterations = 200});
  Rng rng(1);
  PlannerStats stats;
  for (int round = 0; round < 60; ++round) {
    const int before = path.total_steps();
    const bool better = opt.improve(problem, prop, rng, path, 1, stats);
    CHECK(path.total_steps() <= before);
    CHECK(better == (path.total_steps() < before));
    const auto& j = opt.last_objectives();
    REQUIRE(!j.empty());
    for (std::size_t i = 1; i + (better ? 1 : 0) < j.size(); ++i) CHECK(j[i] < j[i - 1]);
  }
  const auto s = as_solution(problem, path);
  REQUIRE(s.valid);
  for (const auto& seg : path.segments) CHECK(Line{}.control_in_bounds(seg.control));
  const double optimum = 2 * std::sqrt(kDistance);
  MESSAGE("line: " << slow * 0.1 << " s -> " << s.cost << " s (optimum " << optimum << " s), "
                   << stats.optimizations_accepted << " of " << stats.optimization_rounds
                   << " rounds kept");
  CHECK(s.cost <= 1.1 * optimum);
  // Not faster than physics allows: the goal's 0.05 tolerance gives back at most a step or so.
  CHECK(s.cost >= 2 * std::sqrt(kDistance - 0.05) - 0.1);
  CHECK(stats.improvement_derivative_steps > 0);
}

TEST_CASE("trajectory optimisation: a detour round a wall gets shorter and never invalid (seeds)") {
  // The 12 x 8 m world with a wall at x = 4 (y in [-2.5, 2.5]) and a roundabout plan past it.
  const P problem = world_problem({Box{{4, 0}, {0.4, 5}}}, {8, 0});
  const Path detour = waypoint_plan(problem, {{1, -3.2, 1}, {3, 3.2, 0}, {6, 3.2, 0}, {6, -2, 0}});
  StepPropagator<Unicycle, PlanarValidity<Unicycle>> prop(problem.system, problem.validity);
  for (const double shrink : {0.05, 0.1, 0.2, 0.3}) {
    CAPTURE(shrink);
    TrajectoryOptimizer<Unicycle> opt(problem.system, {.shrink = shrink});
    Path path = detour;
    Rng rng(1);
    PlannerStats stats;
    for (int round = 0; round < 10; ++round) {
      const int before = path.total_steps();
      opt.improve(problem, prop, rng, path, 2, stats);
      CHECK(path.total_steps() <= before);
      const auto s = as_solution(problem, path);
      REQUIRE(s.valid);
    }
    MESSAGE("detour, cut " << shrink << ": " << detour.total_steps() * 0.1 << " s -> "
                           << path.total_steps() * 0.1 << " s");
    CHECK(path.total_steps() < detour.total_steps());
  }
}

TEST_CASE(
    "trajectory optimisation: DIRT with it (and with shortcuts in turn) returns valid plans") {
  using Opt = TrajectoryOptimizer<Unicycle>;
  using Both = ImproveInTurn<ControllerShortcut<Pose>, Opt>;
  static const Scenario narrow = load_scenario(std::string(ROGUE_SCENARIO_DIR) + "/narrow.yaml");
  const auto problem =
      planar_problem(narrow, 2, Unicycle(UnicycleParams::treaded()), {.radius = 0.5});
  for (std::uint64_t seed : {1u, 2u}) {
    CAPTURE(seed);
    Dirt<P> plain(problem, {}, RandomExpansion{}, seed);
    const auto without = plain.solve({.iterations = 8000});
    Dirt<P, improve<Opt>> optimized(problem, {}, RandomExpansion{}, seed, Opt(problem.system));
    const auto with = optimized.solve({.iterations = 8000});
    Dirt<P, improve<Both>> both(
        problem, {}, RandomExpansion{}, seed,
        Both(ControllerShortcut<Pose>(Pose(problem.system)), Opt(problem.system)));
    const auto with_both = both.solve({.iterations = 8000});
    REQUIRE(without.solved);
    for (const auto* s : {&with, &with_both}) {
      REQUIRE(s->solved);
      CHECK(s->valid);
      check_plan_independently(problem, *s);
      CHECK(s->stats.improvements_rejected == 0);
      CHECK(s->stats.optimization_rounds > 0);
      for (std::size_t i = 1; i < s->improvements.size(); ++i)
        CHECK(s->improvements[i].cost < s->improvements[i - 1].cost);
    }
    CHECK(with.stats.optimizations_accepted > 0);
    CHECK(with_both.stats.shortcut_attempts > 0);
    MESSAGE("DIRT seed " << seed << ": " << without.cost << " s without, " << with.cost
                         << " s optimised, " << with_both.cost << " s both");
  }
}

TEST_CASE("trajectory optimisation: parameters out of range are refused, naming the field") {
  const Line s;
  CHECK_THROWS_WITH_AS(TrajectoryOptimizer<Line>(s, {.shrink = 0}), doctest::Contains("shrink"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(TrajectoryOptimizer<Line>(s, {.shrink = 1}), doctest::Contains("shrink"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(TrajectoryOptimizer<Line>(s, {.control_weight = -1}),
                       doctest::Contains("control_weight"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(TrajectoryOptimizer<Line>(s, {.finite_difference = 0}),
                       doctest::Contains("finite_difference"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(TrajectoryOptimizer<Line>(s, {.iterations = -1}),
                       doctest::Contains("counts"), std::invalid_argument);
}
