#pragma once
/// \file
/// Dynobench's feasibility rules for a trajectory of any of its models (what its
/// Trajectory::check and update_feasibility decide, quimortiz/dynobench src/motions.cpp,
/// re-implemented here), and which rule a trajectory breaks.
///
/// For states x_0 ... x_N, actions u_0 ... u_{N-1}, the model's distance d (its
/// Model_robot::distance: `dynobench_distance()` of our systems) and the model's step dt, a
/// trajectory is feasible when every rule holds:
/// - `layout`: N >= 0 states present, one action fewer than states, each state and action of the
///   model's length with finite numbers, and (quad3d) each state's quaternion within 1e-5 of unit
///   length (Dynobench aborts on all of these; its so3_distance refuses other quaternions);
/// - `start`: d(x_0, start) < 0.03;
/// - `goal`: d(x_N, goal) < 0.03;
/// - `dynamics`: max_k d(step(x_k, u_k, dt), x_{k+1}) < 0.01, step being our system's, which
///   integrates as Dynobench's does (explicit Euler, angles wrapped, nothing clamped): its
///   "max_jump". Dynobench's check_trajectory records a jump only when run verbose and above
///   1e-3; its checker program runs verbose, so a jump of 1e-3 or more counts there as here, and
///   a smaller one, which it drops, is below the tolerance anyway. (The `max_jump: 0` its
///   solution files record comes from quiet runs.)
/// - `state_bounds`: every state's bound violation max(x - x_ub, x_lb - x, 0) over its entries is
///   < 0.01, with Dynobench's x_lb / x_ub for the model (dynobench_bounds below) and, for the
///   position entries, the world's min / max (see "Position bounds");
/// - `control_bounds`: likewise for the actions with u_lb / u_ub;
/// - `collision`: the model's collision shapes at each state (`collision_shapes(x)`: boxes placed
///   in the plane for the planar models, a sphere for the quadrotors), and between states at
///   most `collision_step` apart (io/dynobench_sweep.hpp; Dynobench tests states only), overlap
///   no obstacle.
///   Dynobench accepts a penetration below 0.01 (FCL's signed distance); we accept none, which is
///   stricter by at most that.
/// All comparisons are strict, as Dynobench's. The report keeps, per rule, the worst value, the
/// index where it occurs and the first index over the tolerance.
///
/// Dynobench's x_lb / x_ub and u_lb / u_ub per model (each model's constructor; an entry not
/// named is unbounded; "position" is the world's rectangle, see below):
/// - unicycle1_v*: position; v in [min_vel, max_vel], omega in [min_angular_vel,
///   max_angular_vel];
/// - unicycle2_v0: position, |v| <= max_vel, |omega| <= max_angular_vel; |a| <= max_acc_abs,
///   |alpha| <= max_angular_acc;
/// - car1_v0: position (the hitch angle is not bounded here); v in [min_vel, max_vel],
///   |phi| <= max_steering_abs;
/// - quad2d_v0: position, |vx|, |vz| <= max_vel, |w| <= max_angular_vel; each u in [0, max_f];
/// - quad2dpole_v0: position, |yaw| <= yaw_max, |vx|, |vz| <= max_vel, |w|, |q'| <=
///   max_angular_vel; each u in [0, max_f];
/// - acrobot_v0: |q1'|, |q2'| <= max_angular_vel, no position; |torque| <= max_torque;
/// - quad3d_v0, quad3d_omplapp: position, each |v_i| <= max_vel, |w_i| <= max_angular_vel; each
///   motor force in [0, max_f], or [u_lb, u_ub].
///
/// Position bounds: every model but the acrobot (fixed pivot) bounds its position entries (the
/// reference point, not the shape) by the environment's min / max when built with them
/// (Model_robot::set_position_lb / _ub), as Dynobench's planners build it, so we do; its
/// stand-alone checker (check_trajectory.cpp) builds it without them. The car's hitch-angle limit
/// (diff_max_abs) is only its check_state's, and two of Dynobench's own car1 solutions exceed it:
/// not checked here either.
///
/// A model of the check is a type with (concept DynobenchCheckModel) `State` and `Control`
/// (fixed-size vectors), `step(x, u, dt)`, `time_step()`, `dynobench_distance()` with
/// `distance(a, b)`, `collision_shapes(x)` (a range of shapes), `name()`, and a
/// `dynobench_bounds(model)` found by argument-dependent lookup; it is checked in a world
/// (concept DynobenchCheckWorld) whose collision tests for its shapes are found likewise.
/// Here: unicycle2_v0's model DynobenchUnicycle2 (the Unicycle with the model file's distance)
/// and the planar world (PlacedShape against boxes); io/dynobench_check_models.hpp: our other
/// Dynobench systems and the 3-D world (a Sphere against boxes), kept apart so that what plans
/// with unicycle2 does not compile them; io/dynobench_check_problem.hpp: a problem file.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <optional>
#include <ranges>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "rogue/base/function_ref.hpp"
#include "rogue/environment/planar_world.hpp"
#include "rogue/io/dynobench_model.hpp"
#include "rogue/io/dynobench_problem.hpp"
#include "rogue/io/dynobench_report.hpp"
#include "rogue/io/dynobench_sweep.hpp"
#include "rogue/io/dynobench_trajectory.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/systems/body.hpp"
#include "rogue/systems/dynobench/planar_shapes.hpp"

namespace rogue {

/// A model's x_lb / x_ub and u_lb / u_ub as Dynobench sets them, without the world: the first
/// `position_size` state entries (2 in the plane, 3 in space; 0 when the model ignores the world)
/// are bounded by the world's min / max when checked (see the file comment).
struct DynobenchBounds {
  Eigen::VectorXd state_lower, state_upper, control_lower, control_upper;
  int position_size = 0;

  /// Every entry unbounded.
  static DynobenchBounds unbounded(int state_size, int control_size, int position_size) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {Eigen::VectorXd::Constant(state_size, -inf), Eigen::VectorXd::Constant(state_size, inf),
            Eigen::VectorXd::Constant(control_size, -inf),
            Eigen::VectorXd::Constant(control_size, inf), position_size};
  }
  /// |x_i| <= bound for i in [first, first + count).
  void symmetric_state(int first, int count, double bound) {
    state_lower.segment(first, count).setConstant(-bound);
    state_upper.segment(first, count).setConstant(bound);
  }
};

/// unicycle2_v0 as the checker sees it: our Unicycle with the model file's parameters, stepped
/// as Dynobench does (explicit Euler, the velocities never clamped: `constrain`), the model
/// file's distance, its body box at (x, y, heading). Models DynobenchCheckModel.
class DynobenchUnicycle2 {
 public:
  using State = Unicycle::State;
  using Control = Unicycle::Control;

  explicit DynobenchUnicycle2(DynobenchModel model)
      : model_(std::move(model)), euler_(never_clamped(model_.params)) {}

  const DynobenchModel& model() const { return model_; }
  std::string_view name() const { return "unicycle2_v0"; }
  double time_step() const { return model_.params.time_step; }
  State step(const State& x, const Control& u, double dt) const { return euler_.step(x, u, dt); }
  DynobenchDistance dynobench_distance() const { return model_.distance(); }
  std::array<PlacedShape, 1> collision_shapes(const State& x) const {
    return {{{footprint_of(euler_), Pose2{x[0], x[1], x[2]}, "body"}}};
  }
  /// The start or goal of a scenario query: 3 numbers are a pose at rest (our own scenarios'
  /// queries), 5 a full state (Dynobench's files).
  const Unicycle& system() const { return euler_; }
  static constexpr auto state_components() { return Unicycle::state_components(); }

 private:
  static UnicycleParams never_clamped(UnicycleParams p) {
    p.velocity_bounds = UnicycleParams::VelocityBounds::constrain;
    return p;
  }
  DynobenchModel model_;
  Unicycle euler_;
};

/// Dynobench's bounds of each model (the table in the file comment, from each model's
/// constructor in quimortiz/dynobench src/*.cpp).
inline DynobenchBounds dynobench_bounds(const DynobenchUnicycle2& m) {
  const UnicycleParams& p = m.model().params;
  DynobenchBounds b = DynobenchBounds::unbounded(5, 2, 2);
  b.symmetric_state(3, 1, p.max_speed);
  b.symmetric_state(4, 1, p.max_turn_rate);
  b.control_lower << -p.max_accel, -p.max_turn_accel;
  b.control_upper << p.max_accel, p.max_turn_accel;
  return b;
}
namespace detail {

template <class M>
using DynobenchShapeOf = std::remove_cvref_t<std::ranges::range_reference_t<
    decltype(std::declval<const M&>().collision_shapes(std::declval<const typename M::State&>()))>>;

}  // namespace detail

/// What the check needs of a model (see the file comment).
template <class M>
concept DynobenchCheckModel = requires(const M& m, const typename M::State& x,
                                       const typename M::Control& u) {
  requires(M::State::SizeAtCompileTime > 0);
  requires(M::Control::SizeAtCompileTime > 0);
  { m.step(x, u, 0.1) } -> std::convertible_to<typename M::State>;
  { m.time_step() } -> std::convertible_to<double>;
  { m.dynobench_distance().distance(x, x) } -> std::convertible_to<double>;
  { m.collision_shapes(x) } -> std::ranges::range;
  { m.name() } -> std::convertible_to<std::string_view>;
  { dynobench_bounds(m) } -> std::convertible_to<DynobenchBounds>;
};

/// A model whose shapes are placed in the plane (checked in a PlanarWorld).
template <class M>
concept DynobenchPlanarModel =
    DynobenchCheckModel<M> && std::same_as<detail::DynobenchShapeOf<M>, PlacedShape>;

/// A world model M's trajectories can be checked in: its bounds (min(), max(), as many numbers as
/// the model's position_size) and, by argument-dependent lookup, the first obstacle one of M's
/// shapes overlaps, the obstacle in words and the shape's name (PlanarWorld below; BoxWorld3d in
/// io/dynobench_check_models.hpp).
template <class W, class M>
concept DynobenchCheckWorld = DynobenchCheckModel<M> &&
    requires(const W& w, const detail::DynobenchShapeOf<M>& shape, std::size_t k) {
  { w.min().size() } -> std::convertible_to<Eigen::Index>;
  { w.max().size() } -> std::convertible_to<Eigen::Index>;
  { dynobench_first_obstacle(w, shape) } -> std::convertible_to<std::optional<std::size_t>>;
  { dynobench_obstacle_text(w, k) } -> std::convertible_to<std::string>;
  { dynobench_shape_name(shape) } -> std::convertible_to<std::string_view>;
  { dynobench_shape_motion(shape, shape) } -> std::convertible_to<double>;
  { dynobench_shape_between(shape, shape, 0.5) } -> std::convertible_to<decltype(shape)>;
};

/// The collision tests of the planar models' world, found by argument-dependent lookup as a
/// world of the check must have them (io/dynobench_check_models.hpp has the 3-D world's): the
/// first obstacle a placed shape overlaps, an obstacle in words, a shape's name.
inline std::optional<std::size_t> dynobench_first_obstacle(const PlanarWorld& world,
                                                           const PlacedShape& s) {
  return world.first_collision(s.footprint, s.pose);
}
inline std::string dynobench_obstacle_text(const PlanarWorld& world, std::size_t k) {
  const Box& b = world.boxes()[k];
  return "obstacle " + std::to_string(k) + " (centre " + detail::format_values(b.center) +
         ", size " + detail::format_values(b.size) + ")";
}
inline std::string_view dynobench_shape_name(const PlacedShape& s) {
  return s.body;
}

namespace detail {

/// What the rules need of a model, on Eigen::VectorXd rows of the model's sizes.
struct DynobenchCheckOps {
  Eigen::Index state_size = 0, control_size = 0;
  std::string state_named, control_named;  ///< "quad2d_v0's state: x, z, ..." for messages
  FunctionRef<std::optional<std::string>(const Eigen::VectorXd&)> state_problem;
  FunctionRef<double(const Eigen::VectorXd&, const Eigen::VectorXd&)> distance;
  FunctionRef<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&)> step;
  FunctionRef<std::optional<DynobenchOverlap>(const Eigen::VectorXd&)> overlap;
  /// Strictly between two consecutive states (io/dynobench_sweep.hpp).
  FunctionRef<std::optional<DynobenchOverlap>(const Eigen::VectorXd&, const Eigen::VectorXd&)>
      overlap_between;
  DynobenchBounds bounds;  ///< with the world's rectangle on the position entries
};

/// The rules of the file comment with the model's operations.
inline DynobenchReport check_dynobench_rules(const DynobenchCheckOps& ops,
                                             const Eigen::VectorXd& start,
                                             const Eigen::VectorXd& goal,
                                             const DynobenchTrajectory& t,
                                             const DynobenchTolerances& tol) {
  DynobenchReport rep = fresh_dynobench_report(tol);

  auto& layout = rep.rules[0];
  std::string why;
  if (t.states.empty())
    why = "no states";
  else if (t.actions.size() + 1 != t.states.size())
    why = std::to_string(t.states.size()) + " states for " + std::to_string(t.actions.size()) +
          " actions (expected one state more than actions)";
  if (why.empty()) why = row_layout_problem(t.states, "states", ops.state_size, ops.state_named);
  if (why.empty())
    why = row_layout_problem(t.actions, "actions", ops.control_size, ops.control_named);
  for (std::size_t k = 0; why.empty() && k < t.states.size(); ++k)
    if (const std::optional<std::string> p = ops.state_problem(t.states[k]))
      why = "states[" + std::to_string(k) + "]: " + *p;
  if (!why.empty()) {
    layout.ok = false;
    layout.value = 1.0;
    layout.detail = why;
    return rep;
  }

  const std::size_t last = t.states.size() - 1;
  endpoint_rule(rep.rules[1], 0, t.states.front(), ops.distance(t.states.front(), start), start,
                "start");
  endpoint_rule(rep.rules[2], last, t.states.back(), ops.distance(t.states.back(), goal), goal,
                "goal");

  auto& jump = rep.rules[3];
  for (std::size_t k = 0; k < t.actions.size(); ++k)
    observe(jump, k, ops.distance(ops.step(t.states[k], t.actions[k]), t.states[k + 1]));
  jump.ok = !jump.first;
  if (!jump.ok) {
    const std::size_t k = *jump.first;
    jump.detail = "step(states[" + std::to_string(k) + "], actions[" + std::to_string(k) +
                  "]) = " + format_values(ops.step(t.states[k], t.actions[k])) + " but states[" +
                  std::to_string(k + 1) + "] = " + format_values(t.states[k + 1]) +
                  " (worst jump " + format_double(jump.value) + " at action " +
                  std::to_string(jump.index) + ", expected < " + format_double(jump.tolerance) +
                  ")";
  }

  const DynobenchBounds& b = ops.bounds;
  bounds_rule(rep.rules[4], t.states, b.state_lower, b.state_upper, "states");
  bounds_rule(rep.rules[5], t.actions, b.control_lower, b.control_upper, "actions");

  auto& col = rep.rules[6];
  std::size_t hits = 0;
  for (std::size_t k = 0; k < t.states.size(); ++k) {
    // At state k, then (when it is free) on the way to state k + 1: a stretch counts once.
    std::optional<DynobenchOverlap> o = ops.overlap(t.states[k]);
    if (!o && k + 1 < t.states.size()) o = ops.overlap_between(t.states[k], t.states[k + 1]);
    if (!o) continue;
    if (!col.first) {
      col.first = k;
      col.detail =
          (o->fraction > 0
               ? "between states[" + std::to_string(k) + "] and [" + std::to_string(k + 1) + "] (" +
                     format_double(o->fraction) + " of the way)"
               : "states[" + std::to_string(k) + "] = " + format_values(t.states[k])) +
          " overlaps " + o->obstacle + " with shape " + std::to_string(o->shape) +
          (o->shape_name.empty() ? std::string() : " (" + o->shape_name + ")");
    }
    ++hits;
  }
  col.value = static_cast<double>(hits);
  col.index = col.first.value_or(0);
  col.ok = hits == 0;
  if (!col.ok) col.detail += "; " + std::to_string(hits) + " state(s) or stretch(es) in collision";
  return rep;
}

}  // namespace detail

/// Applies Dynobench's rules (file comment) to `t` for the problem (start, goal) in `world` (a
/// PlanarWorld for planar models, a BoxWorld3d for the quadrotors) with `model`. Never throws for
/// a bad trajectory: a malformed one breaks `layout`, the other rules then reported ok with value
/// 0. Throws std::invalid_argument when the model's position has another dimension than the world.
template <DynobenchCheckModel M, class World>
requires DynobenchCheckWorld<World, M> DynobenchReport
check_dynobench_trajectory(const M& model, const World& world, const typename M::State& start,
                           const typename M::State& goal, const DynobenchTrajectory& t,
                           const DynobenchTolerances& tol = {}) {
  using State = typename M::State;
  using Control = typename M::Control;
  using V = Eigen::VectorXd;
  const auto d = model.dynobench_distance();
  const double dt = model.time_step();
  auto state_problem = [&](const V& x) -> std::optional<std::string> {
    if constexpr (requires { dynobench_state_problem(model, State(x)); })
      return dynobench_state_problem(model, State(x));
    else
      return std::nullopt;
  };
  auto distance = [&](const V& a, const V& b) { return d.distance(State(a), State(b)); };
  auto step = [&](const V& x, const V& u) { return V(model.step(State(x), Control(u), dt)); };
  auto overlap = [&](const V& x) -> std::optional<detail::DynobenchOverlap> {
    std::size_t i = 0;
    for (const auto& shape : model.collision_shapes(State(x))) {
      if (const auto obstacle = dynobench_first_obstacle(world, shape))
        return detail::DynobenchOverlap{i, std::string(dynobench_shape_name(shape)),
                                        dynobench_obstacle_text(world, *obstacle)};
      ++i;
    }
    return std::nullopt;
  };
  auto overlap_between = [&](const V& a, const V& b) {
    const double diagonal = (world.max() - world.min()).norm();
    return detail::dynobench_overlap_between(world, model.collision_shapes(State(a)),
                                             model.collision_shapes(State(b)), tol.collision_step,
                                             std::ceil(diagonal / tol.collision_step) + 1);
  };
  DynobenchBounds bounds = dynobench_bounds(model);
  if (bounds.position_size > 0) {
    if (bounds.position_size != world.min().size())
      throw std::invalid_argument(std::string(model.name()) + ": " +
                                  std::to_string(bounds.position_size) + " position bounds for a " +
                                  std::to_string(world.min().size()) + "-D world");
    bounds.state_lower.head(bounds.position_size) = world.min();
    bounds.state_upper.head(bounds.position_size) = world.max();
  }
  const detail::DynobenchCheckOps ops{State::SizeAtCompileTime,
                                      Control::SizeAtCompileTime,
                                      detail::state_named(model),
                                      detail::control_named(model),
                                      state_problem,
                                      distance,
                                      step,
                                      overlap,
                                      overlap_between,
                                      std::move(bounds)};
  return detail::check_dynobench_rules(ops, start, goal, t, tol);
}

/// Query i's start or goal `v` (at `key` of `file`) as the model's full state: exactly as many
/// numbers as the model's state has (Dynobench's problems give full states), with unicycle2's
/// exception: 3 numbers are a pose at rest there, as our own scenarios write queries. Quad3d's
/// quaternion is normalised as Dynobench's reader does. Throws ScenarioError naming the file, the
/// key, what was expected and what was found.
template <DynobenchCheckModel M>
typename M::State dynobench_problem_state(const M& model, const std::string& file,
                                          const std::string& key, const Eigen::VectorXd& v) {
  using State = typename M::State;
  constexpr Eigen::Index n = State::SizeAtCompileTime;
  if constexpr (std::same_as<M, DynobenchUnicycle2>) {
    if (v.size() == 3 && v.allFinite()) return model.system().from_config(Unicycle::Config(v));
  }
  if (v.size() != n)
    throw ScenarioError(file, key,
                        "expected " + std::to_string(n) + " numbers (" +
                            detail::state_named(model) + "), got " + std::to_string(v.size()));
  if (!v.allFinite())
    throw ScenarioError(file, key, "expected finite numbers, got " + detail::format_values(v));
  State x(v);
  if constexpr (requires { dynobench_normalize_problem_state(model, x); })
    if (const std::optional<std::string> why = dynobench_normalize_problem_state(model, x))
      throw ScenarioError(file, key, *why);
  return x;
}

/// Query `i` of a scenario as the model's start and goal states (dynobench_problem_state);
/// ScenarioError for a bad query index or a start or goal of the wrong length.
template <DynobenchCheckModel M>
std::pair<typename M::State, typename M::State> dynobench_query_states(const M& model,
                                                                       const Scenario& scenario,
                                                                       std::size_t i) {
  if (i >= scenario.queries.size())
    throw ScenarioError(scenario.file, scenario.queries_from_robot ? "robots[0]" : "queries",
                        "expected a query index below " + std::to_string(scenario.queries.size()) +
                            ", got " + std::to_string(i));
  const std::string key = query_key(scenario, i);
  const Query& q = scenario.queries[i];
  return {dynobench_problem_state(model, scenario.file, key + ".start", q.start),
          dynobench_problem_state(model, scenario.file, key + ".goal", q.goal)};
}

/// check_dynobench_trajectory for query `i` of a planar scenario (a Dynobench problem read by
/// load_scenario): its world and the query's start and goal (dynobench_query_states).
template <DynobenchPlanarModel M>
DynobenchReport check_dynobench_trajectory(const M& model, const Scenario& scenario, std::size_t i,
                                           const DynobenchTrajectory& t,
                                           const DynobenchTolerances& tol = {}) {
  const auto [start, goal] = dynobench_query_states(model, scenario, i);
  return check_dynobench_trajectory(model, scenario.world, start, goal, t, tol);
}

/// unicycle2_v0 (the model file read by load_dynobench_model): the rules for the problem
/// (start, goal) in `world`, or for query `i` of a scenario (full states, as Dynobench files give
/// them; 3 numbers are taken at rest).
inline DynobenchReport check_dynobench_trajectory(const DynobenchModel& model,
                                                  const PlanarWorld& world,
                                                  const Unicycle::State& start,
                                                  const Unicycle::State& goal,
                                                  const DynobenchTrajectory& t,
                                                  const DynobenchTolerances& tol = {}) {
  return check_dynobench_trajectory(DynobenchUnicycle2(model), world, start, goal, t, tol);
}
inline DynobenchReport check_dynobench_trajectory(const DynobenchModel& model,
                                                  const Scenario& scenario, std::size_t i,
                                                  const DynobenchTrajectory& t,
                                                  const DynobenchTolerances& tol = {}) {
  return check_dynobench_trajectory(DynobenchUnicycle2(model), scenario, i, t, tol);
}

static_assert(DynobenchCheckModel<DynobenchUnicycle2> && DynobenchPlanarModel<DynobenchUnicycle2>);
static_assert(DynobenchCheckWorld<PlanarWorld, DynobenchUnicycle2>);

}  // namespace rogue
