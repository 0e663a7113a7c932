#pragma once
/// \file
/// Archetypes: one minimal model of each role concept, in namespace rogue::archetype (as
/// Boost.Graph ships its archetypes).
///
/// Each archetype has only what its concept asks, nothing more, so a component instantiated on
/// archetypes proves that it asks for no more than its concepts document: tests/test_archetypes.cpp
/// runs Dirt, Rrt and RogueTree on them alone. They also run: the System is a planar double
/// integrator (position and velocity, per-axis acceleration control), the validity a square world
/// with one square obstacle, the controller a saturated PD law that reaches any configuration of
/// the free world. Use them as starting points for your own models and to test components you
/// write against the concepts.
///
/// Each archetype is static_assert-ed to model its concept at the end of this header.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rogue/base/fingerprint.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/evaluation_episodes.hpp"
#include "rogue/concepts/expansion.hpp"
#include "rogue/concepts/finite_differentiable.hpp"
#include "rogue/concepts/goal.hpp"
#include "rogue/concepts/goal_observation.hpp"
#include "rogue/concepts/nearest_neighbors.hpp"
#include "rogue/concepts/propagator.hpp"
#include "rogue/concepts/query_system.hpp"
#include "rogue/concepts/roadmap_guide.hpp"
#include "rogue/concepts/roadmap_in_rows.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/concepts/validity.hpp"

namespace rogue::archetype {

using State = Eigen::Vector4d;    ///< x, y, vx, vy
using Control = Eigen::Vector2d;  ///< ax, ay
using Config = Eigen::Vector2d;   ///< x, y

/// Distance: only `distance`, Euclidean, over fixed-size Eigen vectors.
template <class Point>
struct Distance {
  double distance(const Point& a, const Point& b) const { return (a - b).norm(); }
};

/// AxisDecomposableDistance: Euclidean over the Dim axes of Point, no wrapped axis.
template <class Point, int Dim>
struct AxisDistance {
  static constexpr int dimension = Dim;
  double distance(const Point& a, const Point& b) const {
    return std::sqrt(squared_distance(a, b));
  }
  double squared_distance(const Point& a, const Point& b) const { return (a - b).squaredNorm(); }
  double squared_axis_gap(int, double v, double lo, double hi) const {
    const double g = v < lo ? lo - v : (v > hi ? v - hi : 0.0);
    return g * g;
  }
  double axis_lower(int) const { return -std::numeric_limits<double>::infinity(); }
  double axis_upper(int) const { return std::numeric_limits<double>::infinity(); }
};

/// System: a planar double integrator, explicit Euler, speeds clamped to [-1, 1] per axis and
/// accelerations in [-1, 1] per axis.
struct System {
  using State = archetype::State;
  using Control = archetype::Control;
  using Config = archetype::Config;
  State step(const State& x, const Control& u, double dt) const {
    State y;
    y << x[0] + dt * x[2], x[1] + dt * x[3], std::clamp(x[2] + dt * u[0], -1.0, 1.0),
        std::clamp(x[3] + dt * u[1], -1.0, 1.0);
    return y;
  }
  double time_step() const { return 0.1; }
  Config to_config(const State& x) const { return x.head<2>(); }
  State from_config(const Config& q) const { return State(q[0], q[1], 0.0, 0.0); }
  Control sample_control(Rng& rng) const {
    // Drawn one statement at a time, the second first: in one call's arguments the order of the
    // draws is unspecified (g++ drew them last to first, which every seeded result was made with).
    const double u1 = rng.uniform(-1, 1);
    const double u0 = rng.uniform(-1, 1);
    return Control(u0, u1);
  }
  bool control_in_bounds(const Control& u) const { return u.cwiseAbs().maxCoeff() <= 1.0; }
  State sample_state(const Config& q, Rng& rng) const {
    const double v1 = rng.uniform(-1, 1);  // as sample_control: the last first
    const double v0 = rng.uniform(-1, 1);
    return State(q[0], q[1], v0, v1);
  }
  AxisDistance<State, 4> state_metric() const { return {}; }
  Distance<Config> config_metric() const { return {}; }
  /// Both speed components are at most 1.
  double max_speed() const { return std::sqrt(2.0); }
  std::string_view name() const { return "archetype"; }
};

/// FiniteDifferentiable: the System and the projection of a control onto its bounds.
struct FiniteDifferentiableSystem : System {
  Control clamp_control(const Control& u) const { return u.cwiseMax(-1.0).cwiseMin(1.0); }
};

/// The free world of Validity and MotionValidity: the square |x|, |y| < 10 without the obstacle
/// |x|, |y| <= 1 (between the tests' start and goal).
namespace detail {
inline bool in_free_world(double x, double y) {
  const bool inside = std::abs(x) < 10 && std::abs(y) < 10;
  const bool obstacle = std::abs(x) <= 1 && std::abs(y) <= 1;
  return inside && !obstacle;
}
/// Whether the segment a -> b meets the closed obstacle square (slab test).
inline bool segment_meets_obstacle(const State& a, const State& b) {
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 2; ++i) {
    const double d = b[i] - a[i];
    if (d == 0.0) {
      if (std::abs(a[i]) > 1) return false;
      continue;
    }
    double lo = (-1 - a[i]) / d, hi = (1 - a[i]) / d;
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return false;
  }
  return true;
}
}  // namespace detail

/// ValidityChecker: only `is_valid`.
struct Validity {
  bool is_valid(const State& x) const { return detail::in_free_world(x[0], x[1]); }
};

/// MotionValidityChecker: exact for the segment between two states (the world square is convex,
/// so both ends inside it and a segment that misses the obstacle is a valid motion).
struct MotionValidity {
  bool is_valid(const State& x) const { return detail::in_free_world(x[0], x[1]); }
  bool is_valid_motion(const State& a, const State& b) const {
    return is_valid(a) && is_valid(b) && !detail::segment_meets_obstacle(a, b);
  }
};

/// Controller: a saturated PD law toward q that returns exactly System::Control.
struct Controller {
  Control control(const State& x, const Config& q) const {
    const Control u = 2.0 * (q - x.head<2>()) - 2.0 * x.tail<2>();
    return u.cwiseMax(-1.0).cwiseMin(1.0);
  }
};

/// GoalRegion: near the configuration (5, 0) and slow (within 0.5 of (5, 0, 0, 0)).
struct GoalRegion {
  bool contains(const State& x) const { return distance(x) < 0.5; }
  double distance(const State& x) const { return (x - State(5, 0, 0, 0)).norm(); }
  /// The state moves at most sqrt(2) (position) + sqrt(2) (velocity) per second.
  double heuristic(const State& x) const {
    return std::max(0.0, distance(x) - 0.5) / (2 * std::sqrt(2.0));
  }
  std::string describe() const { return "within 0.5 of (5, 0, 0, 0)"; }
};

/// NearestNeighbors: a linear scan with only the concept's members (and construction from the
/// metric, which the planners' nearest-neighbour strategies use).
template <class Point, class Metric>
class NearestNeighbors {
 public:
  explicit NearestNeighbors(Metric metric = {}) : metric_(std::move(metric)) {}
  std::size_t insert(const Point& p) {
    points_.push_back(p);
    live_.push_back(true);
    ++size_;
    return points_.size() - 1;
  }
  void remove(std::size_t id) {
    if (id < live_.size() && live_[id]) {
      live_[id] = false;
      --size_;
    }
  }
  void clear() {
    points_.clear();
    live_.clear();
    size_ = 0;
  }
  std::size_t size() const { return size_; }
  const Point& point(std::size_t id) const { return points_[id]; }
  std::optional<Neighbor> nearest(const Point& p) const {
    std::optional<Neighbor> best;
    for (std::size_t id = 0; id < points_.size(); ++id) {
      if (!live_[id]) continue;
      const double d = metric_.distance(p, points_[id]);
      if (!best || d < best->distance) best = Neighbor{id, d};  // ids ascend: ties keep the first
    }
    return best;
  }
  void k_nearest(const Point& p, std::size_t k, std::vector<Neighbor>& out) const {
    within(p, std::numeric_limits<double>::infinity(), out);
    std::sort(out.begin(), out.end(), [](const Neighbor& a, const Neighbor& b) {
      return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
    });
    if (out.size() > k) out.resize(k);
  }
  void within(const Point& p, double r, std::vector<Neighbor>& out) const {
    out.clear();
    for (std::size_t id = 0; id < points_.size(); ++id) {
      if (!live_[id]) continue;
      const double d = metric_.distance(p, points_[id]);
      if (d <= r) out.push_back(Neighbor{id, d});
    }
  }

 protected:
  Metric metric_;
  std::vector<Point> points_;
  std::vector<bool> live_;
  std::size_t size_ = 0;
};

/// RegionNearestNeighbors (what DIRT asks): NearestNeighbors with a reach per point.
template <class Point, class Metric>
class RegionNearestNeighbors : public NearestNeighbors<Point, Metric> {
 public:
  using NearestNeighbors<Point, Metric>::NearestNeighbors;
  std::size_t insert(const Point& p) {
    reach_.push_back(0.0);
    return NearestNeighbors<Point, Metric>::insert(p);
  }
  void clear() {
    reach_.clear();
    NearestNeighbors<Point, Metric>::clear();
  }
  void set_reach(std::size_t id, double r) { reach_[id] = r; }
  double reach(std::size_t id) const { return reach_[id]; }
  void containing(const Point& p, std::vector<Neighbor>& out) const {
    out.clear();
    for (std::size_t id = 0; id < this->points_.size(); ++id) {
      if (!this->live_[id]) continue;
      const double d = this->metric_.distance(p, this->points_[id]);
      if (d <= reach_[id]) out.push_back(Neighbor{id, d});
    }
  }

 private:
  std::vector<double> reach_;
};

/// Nearest-neighbour strategies (the planners' `nearest<...>` option) over the archetypes.
struct nearest_neighbors : nearest_strategy<NearestNeighbors> {};
struct region_nearest_neighbors : nearest_strategy<RegionNearestNeighbors> {};

/// Propagator: checks every integration state with the validity checker; with only the
/// concept's members (and construction from the system and the validity checker, which the
/// propagation strategies use).
template <class S, class V>
class Propagator {
 public:
  using SystemType = S;
  using State = typename S::State;
  using Control = typename S::Control;

  Propagator(S system, V validity) : system_(std::move(system)), validity_(std::move(validity)) {}

  PropagationResult<State> apply(const State& x, const Control& u, int steps,
                                 std::vector<State>* trajectory = nullptr) {
    return apply_until(
        x, u, steps, [](const State&) { return false; }, trajectory);
  }
  template <class Stop>
  PropagationResult<State> apply_until(const State& x, const Control& u, int steps, Stop&& stop,
                                       std::vector<State>* trajectory = nullptr) {
    PropagationResult<State> r{x, 0, 0.0, true};
    for (int i = 0; i < steps; ++i) {
      const State next = system_.step(r.end, u, system_.time_step());
      ++dynamics_steps_;
      if (!validity_.is_valid(next)) {
        r.valid = false;
        break;
      }
      r.end = next;
      ++r.steps;
      if (trajectory) trajectory->push_back(next);
      if (stop(next)) break;
    }
    r.duration = r.steps * system_.time_step();
    return r;
  }
  template <class C, class M, class Stop>
  RolloutResult<State, Control> rollout(const State& x, C& controller, const typename S::Config& q,
                                        const M& metric, const RolloutParams& p, Stop&& stop,
                                        std::vector<State>* trajectory = nullptr) {
    RolloutResult<State, Control> r{x, {}, 0, 0.0, true, false, 0};
    const double dt = system_.time_step();
    const int period = std::max(1, static_cast<int>(std::lround(p.control_period / dt)));
    const int max_steps = static_cast<int>(std::lround(p.max_duration / dt));
    auto in_ball = [&](const State& y) {
      return metric.distance(system_.to_config(y), q) < p.goal_radius;
    };
    r.reached = in_ball(x);
    bool stopped = false;
    while (r.steps < max_steps && r.valid && !r.reached && !stopped) {
      const Control u = controller.control(r.end, q);
      ++r.controller_calls;
      const auto seg = apply_until(
          r.end, u, std::min(period, max_steps - r.steps),
          [&](const State& y) { return in_ball(y) || (stopped = stop(y)); }, trajectory);
      if (seg.steps > 0) r.segments.emplace_back(u, seg.steps);
      r.end = seg.end;
      r.steps += seg.steps;
      r.valid = seg.valid;
      r.reached = seg.steps > 0 && in_ball(r.end);
    }
    r.duration = r.steps * dt;
    return r;
  }
  template <class C, class M>
  RolloutResult<State, Control> rollout(const State& x, C& controller, const typename S::Config& q,
                                        const M& metric, const RolloutParams& p,
                                        std::vector<State>* trajectory = nullptr) {
    return rollout(
        x, controller, q, metric, p, [](const State&) { return false; }, trajectory);
  }
  bool is_valid(const State& x) const { return validity_.is_valid(x); }
  std::uint64_t dynamics_steps() const { return dynamics_steps_; }
  const S& system() const { return system_; }

 private:
  S system_;
  V validity_;
  std::uint64_t dynamics_steps_ = 0;
};

/// Propagation strategy (the planners' `propagator<...>` option) over the archetype.
struct propagation {
  template <class S, class V>
  using type = Propagator<S, V>;
};

/// Expansion: `count` candidates, each a random control held for 1 to 10 integration steps, a
/// candidate that enters the goal region ending there. Of the problem it uses only State,
/// Control, system.sample_control and in_goal.
struct Expansion {
  template <class P, class Prop>
  void expand(const P& problem, const ExpansionRequest<typename P::State>& request, Rng& rng,
              Prop& propagator,
              std::vector<Candidate<typename P::State, typename P::Control>>& out) const {
    for (int i = 0; i < request.count && !request.stop_before(i, propagator); ++i) {
      const typename P::Control u = problem.system.sample_control(rng);
      const int steps = static_cast<int>(rng.uniform_int(1, 10));
      append_candidate(out, u, propagator.apply_until(request.state, u, steps, [&](const auto& y) {
        return problem.in_goal(y);
      }));
    }
  }
};

/// RoadmapGuide: knows no successor anywhere (so RoGuE falls back to random local goals) and an
/// infinite cost-to-go.
template <class StateT, class ConfigT>
struct RoadmapGuide {
  std::optional<ConfigT> local_goal(const StateT&) const { return std::nullopt; }
  double cost_to_go(const StateT&) const { return std::numeric_limits<double>::infinity(); }
};

/// GoalObservation: the goal's offset from the robot's position, as floats.
struct GoalObservation {
  static constexpr int size = 2;
  Eigen::Matrix<float, 2, 1> observe(const State& x, const Config& q) const {
    return (q - x.head<2>()).cast<float>();
  }
  std::string_view name() const { return "archetype offset"; }
};

/// RoadmapInRows: two milestones, (-5, 0) and (5, 0), and one edge of 12 s from the first to
/// the second.
struct RoadmapInRows {
  static constexpr int dimension = 2;
  std::size_t num_milestones() const { return 2; }
  std::size_t num_edges() const { return 1; }
  Config milestone(std::size_t v) const { return Config(v == 0 ? -5.0 : 5.0, 0.0); }
  std::size_t out_degree(std::size_t v) const { return v == 0 ? 1 : 0; }
  OutEdge out_edge(std::size_t, std::size_t) const { return {1, 12.0}; }
  const RoadmapStats& stats() const { return stats_; }
  const Fingerprint& fingerprint() const { return fingerprint_; }
  RoadmapStats stats_{.milestones = 2, .edges = 1};
  Fingerprint fingerprint_{};
};

/// EvaluationEpisodes: a goal sampler naming one episode, from (-5, 0) at rest to (5, 0).
struct EvaluationEpisodes {
  std::vector<std::pair<State, Config>> evaluation_episodes() const {
    return {{State(-5, 0, 0, 0), Config(5, 0)}};
  }
};

static_assert(rogue::Distance<Distance<Config>, Config>);
static_assert(rogue::AxisDecomposableDistance<AxisDistance<State, 4>, State>);
static_assert(rogue::System<System>);
static_assert(rogue::QuerySystem<System>);
static_assert(rogue::FiniteDifferentiable<FiniteDifferentiableSystem>);
static_assert(!rogue::FiniteDifferentiable<System>);
static_assert(rogue::ValidityChecker<Validity, State>);
static_assert(rogue::MotionValidityChecker<MotionValidity, State>);
static_assert(!rogue::MotionValidityChecker<Validity, State>);
static_assert(rogue::Controller<Controller, System>);
static_assert(rogue::GoalRegion<GoalRegion, State>);
static_assert(rogue::NearestNeighbors<NearestNeighbors<State, AxisDistance<State, 4>>, State>);
static_assert(
    !rogue::RegionNearestNeighbors<NearestNeighbors<State, AxisDistance<State, 4>>, State>);
static_assert(
    rogue::RegionNearestNeighbors<RegionNearestNeighbors<State, AxisDistance<State, 4>>, State>);
static_assert(rogue::Propagator<Propagator<System, Validity>>);
static_assert(rogue::RoadmapGuide<RoadmapGuide<State, Config>, State, Config>);
static_assert(rogue::GoalObservation<GoalObservation, System>);
static_assert(rogue::RoadmapInRows<RoadmapInRows>);
static_assert(rogue::EvaluationEpisodes<EvaluationEpisodes, State, Config>);
// The Expansion concept is stated over a problem type; the smallest one the archetype uses:
namespace detail {
struct ExpansionProblem {
  using State = archetype::State;
  using Control = archetype::Control;
  System system;
  bool in_goal(const State&) const { return false; }
};
}  // namespace detail
static_assert(rogue::Expansion<Expansion, detail::ExpansionProblem, Propagator<System, Validity>>);

}  // namespace rogue::archetype
