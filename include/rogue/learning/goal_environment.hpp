#pragma once
/// \file
/// Where a goal-reaching policy acts while it is trained and judged: one decision of the goal task
/// (learning/goal_task.hpp) turned into dynamics steps, in an empty world or in a planning scene.
///
/// A policy's action (scaled onto its action box) becomes the control held for one decision by an
/// action map:
/// - DirectControl: the action is the control (then the system's projection onto its admissible
///   controls, as PolicyController deploys it). A policy of this kind is a goal-reaching
///   controller: the shipped ones, and the flat SAC+HER baseline trained in a scene.
/// - LocalGoalControl: the action is a local goal, an offset of the robot's configuration, and a
///   given goal-reaching controller turns it into the control (the hierarchical H-SAC+HER
///   baseline: a high-level policy over the controller trained in the empty world).
///
/// The validity V is checked at every step: EmptyWorld checks nothing (the empty world the
/// shipped policies were trained in, unchanged); any other checker also checks the system's
/// state bounds (state_admissible), exactly as the planners' StepPropagator does, and an invalid
/// state ends the decision and the episode as a failure.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "rogue/base/angles.hpp"
#include "rogue/base/steps.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/concepts/validity.hpp"
#include "rogue/controllers/policy.hpp"
#include "rogue/environment/empty_world.hpp"
#include "rogue/learning/goal_task.hpp"
#include "rogue/problem/solution.hpp"

namespace rogue {

/// The action is the control (the policy's action box in the system's units, then projected).
struct DirectControl {
  template <System S>
  typename S::Control control(const S& s, const typename S::State&,
                              const Eigen::VectorXd& scaled_action) {
    return policy_control(s, scaled_action);
  }
};

/// The action is an offset of the configuration, q_lg = config(x) + action (the heading entry, at
/// `heading_index` when >= 0, wrapped to [-pi, pi)); `controller` drives toward q_lg for the
/// decision. The policy's action box bounds the local goal's range.
template <class C>
struct LocalGoalControl {
  C controller;
  int heading_index = -1;  ///< the configuration's angle entry, or -1 (a point in space)

  template <System S>
  requires Controller<C, S>
  typename S::Config local_goal(const S& s, const typename S::State& x,
                                const Eigen::VectorXd& offset) const {
    typename S::Config q = s.to_config(x);
    for (Eigen::Index i = 0; i < q.size(); ++i) q[i] += offset[i];
    if (heading_index >= 0) q[heading_index] = wrap_angle(q[heading_index]);
    return q;
  }
  template <System S>
  requires Controller<C, S>
  typename S::Control control(const S& s, const typename S::State& x,
                              const Eigen::VectorXd& offset) {
    return controller.control(x, local_goal(s, x, offset));
  }
};

/// One decision's outcome.
template <class State, class Control>
struct DecisionOutcome {
  State end;
  Control control;
  int steps = 0;         ///< dynamics steps (engine calls) taken
  bool reached = false;  ///< entered the goal ball
  bool failed = false;   ///< an invalid state (collision, out of bounds): the episode ends
};

/// A whole deterministic episode: the plan (control and steps per decision) and how it ended.
template <class State, class Control>
struct EpisodeOutcome {
  std::vector<Segment<Control>> plan;
  State end;
  std::uint64_t steps = 0;
  double duration = 0.0;  ///< s
  bool reached = false, failed = false;
};

template <System S, class Metric, class Act = DirectControl, class V = EmptyWorld>
requires Distance<Metric, typename S::Config> && ValidityChecker<V, typename S::State>
class GoalEnvironment {
 public:
  using State = typename S::State;
  using Config = typename S::Config;
  using Control = typename S::Control;
  using Decision = DecisionOutcome<State, Control>;
  using Episode = EpisodeOutcome<State, Control>;

  GoalEnvironment(S system, Metric metric, GoalTaskParams task, Act act = {}, V validity = {})
      : system_(std::move(system)),
        metric_(std::move(metric)),
        task_(task),
        act_(std::move(act)),
        validity_(std::move(validity)) {
    task_.validate();
    period_ = at_least_one_step(task_.control_period, system_.time_step(), "control_period");
  }

  bool in_goal(const State& x, const Config& g) const {
    return metric_.distance(system_.to_config(x), g) < task_.goal_radius;
  }
  /// The system's bounds and the scene's validity (nothing in the empty world).
  bool is_valid(const State& x) const {
    if constexpr (std::is_same_v<V, EmptyWorld>)
      return true;
    else
      return state_admissible(system_, x) && validity_.is_valid(x);
  }

  /// Holds the action's control for one decision from x toward goal g, stopping on entering the
  /// goal ball or at the first invalid state.
  Decision decide(const State& x, const Config& g, const Eigen::VectorXd& scaled_action) {
    Decision d{x, act_.control(system_, x, scaled_action)};
    const double dt = system_.time_step();
    for (int k = 0; k < period_; ++k) {
      const State y = system_.step(d.end, d.control, dt);
      ++d.steps;
      if (!is_valid(y)) {
        d.failed = true;
        break;
      }
      d.end = y;
      if ((d.reached = in_goal(y, g))) break;
    }
    return d;
  }

  /// Runs `action(x, g)` (scaled actions) decision after decision from x0 until the goal, an
  /// invalid state, or T_max. The plan keeps the decisions that stayed valid.
  template <class ActionOf>
  Episode drive(const State& x0, const Config& g, ActionOf&& action) {
    Episode e;
    e.end = x0;
    e.reached = in_goal(x0, g);
    for (int t = 0; t < task_.horizon() && !e.reached && !e.failed; ++t) {
      const Decision d = decide(e.end, g, action(e.end, g));
      e.steps += static_cast<std::uint64_t>(d.steps);
      e.failed = d.failed;
      e.reached = d.reached;
      const int kept = d.failed ? d.steps - 1 : d.steps;
      if (kept > 0) e.plan.push_back({d.control, kept});
      e.duration += kept * system_.time_step();
      e.end = d.end;
    }
    return e;
  }

  const S& system() const { return system_; }
  const Metric& metric() const { return metric_; }
  const GoalTaskParams& task() const { return task_; }
  Act& action_map() { return act_; }
  const V& validity() const { return validity_; }

 private:
  S system_;
  Metric metric_;
  GoalTaskParams task_;
  Act act_;
  V validity_;
  int period_ = 1;
};

}  // namespace rogue
