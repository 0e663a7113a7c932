// Archetypes: minimal types that model only what each concept asks for, instantiated with every
// planner. If a planner needed more than its concepts document, this file would not compile.
// Negative tests show that a type missing one member is rejected by the concept.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "rogue/base/small_vector.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/nearest_neighbors.hpp"
#include "rogue/concepts/propagator.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/concepts/validity.hpp"
#include "rogue/expansions/random.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/planners/rrt.hpp"
#include "rogue/propagation/propagator.hpp"

namespace archetype {

using State = Eigen::Vector2d;
using Control = Eigen::Matrix<double, 1, 1>;
using Config = Eigen::Matrix<double, 1, 1>;

/// Only the AxisDecomposableDistance members.
struct StateMetric {
  static constexpr int dimension = 2;
  double squared_distance(const State& a, const State& b) const { return (a - b).squaredNorm(); }
  double distance(const State& a, const State& b) const { return (a - b).norm(); }
  double squared_axis_gap(int, double v, double lo, double hi) const {
    const double g = v < lo ? lo - v : (v > hi ? v - hi : 0.0);
    return g * g;
  }
  double axis_lower(int) const { return -1e300; }
  double axis_upper(int) const { return 1e300; }
};

/// Only the Distance member.
struct ConfigMetric {
  double distance(const Config& a, const Config& b) const { return std::abs(a[0] - b[0]); }
};

/// A 1-D double integrator with only the System members.
struct System {
  using State = archetype::State;
  using Control = archetype::Control;
  using Config = archetype::Config;
  State step(const State& x, const Control& u, double dt) const {
    return State(x[0] + dt * x[1], std::clamp(x[1] + dt * u[0], -1.0, 1.0));
  }
  double time_step() const { return 0.1; }
  Config to_config(const State& x) const { return Config(x[0]); }
  State from_config(const Config& q) const { return State(q[0], 0.0); }
  Control sample_control(rogue::Rng& r) const { return Control(r.uniform(-1, 1)); }
  bool control_in_bounds(const Control& u) const { return std::abs(u[0]) <= 1; }
  State sample_state(const Config& q, rogue::Rng& r) const { return State(q[0], r.uniform(-1, 1)); }
  StateMetric state_metric() const { return {}; }
  ConfigMetric config_metric() const { return {}; }
  double max_speed() const { return 1.0; }
  std::string_view name() const { return "archetype"; }
};

struct Validity {
  bool is_valid(const State& x) const { return std::abs(x[0]) < 10; }
};

struct Controller {
  Control control(const State& x, const Config& q) { return Control(q[0] > x[0] ? 1.0 : -1.0); }
};

/// Only the MotionValidityChecker members.
struct MotionValidity {
  bool is_valid(const State& x) const { return std::abs(x[0]) < 10; }
  bool is_valid_motion(const State&, const State& b) const { return is_valid(b); }
};

/// Only the GoalRegion members: near x = 5 and slow.
struct Region {
  bool contains(const State& x) const { return distance(x) < 0.5; }
  double distance(const State& x) const { return std::hypot(x[0] - 5, x[1]); }
  double heuristic(const State& x) const { return std::max(0.0, distance(x) - 0.5) / 2.0; }
  std::string describe() const { return "near 5, slow"; }
};

// Broken variants: each lacks exactly one member.
struct NoStep : System {
  State step(const State&, const Control&, double) const = delete;
};
struct NoToConfig {
  using State = archetype::State;
  using Control = archetype::Control;
  using Config = archetype::Config;
  State step(const State& x, const Control&, double) const { return x; }
  double time_step() const { return 0.1; }
  State from_config(const Config& q) const { return State(q[0], 0.0); }
};
struct NoSampleState : System {
  void sample_state() const = delete;
};
struct NoName : System {
  void name() const = delete;
};
struct SquaredOnly {
  double squared_distance(const State& a, const State& b) const { return (a - b).squaredNorm(); }
};
struct InvalidityChecker {
  int is_valid(const State&) const { return 1; }  // wrong return type
};
struct NoControl {};

}  // namespace archetype

using P = rogue::Problem<archetype::System, archetype::Validity, archetype::ConfigMetric>;
using Prop = rogue::StepPropagator<archetype::System, archetype::Validity>;

static_assert(rogue::System<archetype::System>);
static_assert(rogue::Distance<archetype::ConfigMetric, archetype::Config>);
static_assert(rogue::AxisDecomposableDistance<archetype::StateMetric, archetype::State>);
static_assert(rogue::ValidityChecker<archetype::Validity, archetype::State>);
static_assert(rogue::Controller<archetype::Controller, archetype::System>);
static_assert(rogue::Propagator<Prop>);
static_assert(rogue::MotionValidityChecker<archetype::MotionValidity, archetype::State>);
static_assert(!rogue::MotionValidityChecker<archetype::Validity, archetype::State>);
static_assert(
    rogue::Propagator<rogue::SweptPropagator<archetype::System, archetype::MotionValidity>>);
static_assert(rogue::GoalRegion<archetype::Region, archetype::State>);
static_assert(!rogue::GoalRegion<archetype::Validity, archetype::State>);
static_assert(rogue::Expansion<rogue::RandomExpansion, P, Prop>);
static_assert(rogue::NearestNeighbors<rogue::KdTree<archetype::State, archetype::StateMetric>,
                                      archetype::State>);
static_assert(rogue::NearestNeighbors<rogue::LinearScan<archetype::State, archetype::StateMetric>,
                                      archetype::State>);

static_assert(!rogue::System<archetype::NoStep>);
static_assert(!rogue::SteppableSystem<archetype::NoStep>);
static_assert(!rogue::System<archetype::NoToConfig>);
static_assert(!rogue::ConfigMappedSystem<archetype::NoToConfig>);
static_assert(!rogue::System<archetype::NoSampleState>);
static_assert(!rogue::SamplingSystem<archetype::NoSampleState>);
static_assert(!rogue::System<archetype::NoName>);
static_assert(!rogue::MeasuredSystem<archetype::NoName>);
static_assert(!rogue::Distance<archetype::SquaredOnly, archetype::State>);
static_assert(!rogue::ValidityChecker<archetype::InvalidityChecker, archetype::State>);
static_assert(!rogue::Controller<archetype::NoControl, archetype::System>);
static_assert(!rogue::Distance<archetype::NoControl, archetype::State>);

// Options: the resolved types.
static_assert(std::is_same_v<rogue::PlannerOptions<>::Expansion, rogue::RandomExpansion>);
static_assert(
    std::is_same_v<rogue::PlannerOptions<rogue::nearest<rogue::linear_scan>>::NearestStrategy,
                   rogue::linear_scan>);

namespace {
P archetype_problem() {
  return P{.system = {},
           .validity = {},
           .goal_metric = {},
           .start = archetype::State(-5, 0),
           .goal = archetype::Config(5.0),
           .goal_radius = 0.5,
           .sample_lower = archetype::Config(-10.0),
           .sample_upper = archetype::Config(10.0),
           .heuristic_speed = 1.0};
}
}  // namespace

TEST_CASE("every planner runs on the archetypes, with every nearest-neighbour strategy") {
  const auto problem = archetype_problem();
  rogue::Dirt<P> a(problem);
  rogue::Dirt<P, rogue::nearest<rogue::linear_scan>> b(problem);
  rogue::Rrt<P> c(problem);
  rogue::Rrt<P, rogue::expansion<rogue::RandomExpansion>, rogue::nearest<rogue::linear_scan>> d(
      problem);
  // A 1-D double integrator from -5 to 5 is easy: all of them should solve it.
  CHECK(a.solve({.iterations = 3000}).solved);
  CHECK(b.solve({.iterations = 3000}).solved);
  CHECK(c.solve({.iterations = 3000}).solved);
  CHECK(d.solve({.iterations = 3000}).solved);
}

TEST_CASE("planners run on a goal-region archetype and with the swept propagator archetype") {
  using R = rogue::Problem<archetype::System, archetype::MotionValidity, archetype::ConfigMetric,
                           archetype::Region>;
  const R problem{.system = {},
                  .validity = {},
                  .goal_metric = {},
                  .start = archetype::State(-5, 0),
                  .goal = archetype::Config(5.0),
                  .sample_lower = archetype::Config(-10.0),
                  .sample_upper = archetype::Config(10.0),
                  .goal_region = {}};
  rogue::Dirt<R, rogue::propagator<rogue::swept_check>> a(problem);
  rogue::Rrt<R, rogue::propagator<rogue::swept_check>> b(problem);
  const auto sa = a.solve({.iterations = 5000});
  const auto sb = b.solve({.iterations = 20000});
  REQUIRE(sa.solved);
  CHECK(sa.valid);
  CHECK(problem.goal_region.contains(sa.trajectory.back()));
  CHECK(sb.valid);
}

TEST_CASE("SmallVector keeps Eigen's alignment after it outgrows its inline storage") {
  // A rollout of many held 4-d controls: with boost's default allocator the heap copy was only
  // 16-byte aligned, and AVX code (-march=native) crashed on it.
  rogue::SmallVector<std::pair<Eigen::Vector4d, int>, 2> v;
  for (int i = 0; i < 300; ++i) v.emplace_back(Eigen::Vector4d::Constant(i), i);
  for (const auto& e : v)
    CHECK(reinterpret_cast<std::uintptr_t>(e.first.data()) % alignof(Eigen::Vector4d) == 0);
  CHECK(v[299].first[3] == 299.0);
}
