#pragma once
/// \file
/// The Propagator role: integrates a System inside an environment, checking validity at every step.
///
/// Notation: `p` a Propagator, `x` a State, `u` a Control, `steps` an int, `stop` a predicate on
/// states, `trajectory` a std::vector<State>* (may be null), `c` a Controller, `q` a Config, `m` a
/// Distance over Config, `rp` RolloutParams.
///
/// Valid expressions and semantics:
/// - `p.apply(x, u, steps[, trajectory])` -> PropagationResult: holds u for `steps` integration
///   steps from x (the duration is steps * time_step) and stops at the first invalid state;
///   appends every valid state reached (not x) to *trajectory.
/// - `p.apply_until(x, u, steps, stop[, trajectory])`: as apply, and also stops (validly) right
///   after the first state for which stop(state) holds (entering the goal region, say).
/// - `p.rollout(x, c, q, m, rp[, stop][, trajectory])` -> RolloutResult: runs controller c toward
///   q, one decision every rp.control_period, for at most rp.max_duration, until inside
///   B(q, rp.goal_radius) under m, at the first invalid state, or when stop holds.
/// - `p.is_valid(x)`: the validity the propagator checks states with.
/// - `p.dynamics_steps()` counts calls to the dynamics: the cost unit the paper reports.
/// - `p.system()` gives the system.
/// Models: StepPropagator (checks every integration state), SweptPropagator (also the motion
/// between consecutive states). Planners, plan re-validation and the roadmap builder take a
/// propagation strategy (a type with `template <class S, class V> using type = ...`) so that
/// one choice covers every propagation of a run.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "rogue/base/finite.hpp"
#include "rogue/base/small_vector.hpp"
#include "rogue/concepts/system.hpp"

namespace rogue {

/// What a propagation produced.
template <class State>
struct PropagationResult {
  State end;            ///< last valid state reached (the start if the first step failed)
  int steps = 0;        ///< integration steps taken that ended in valid states
  double duration = 0;  ///< steps * time_step, seconds
  bool valid = false;   ///< true when all requested steps stayed valid
};

/// How a controller is run toward a local goal.
struct RolloutParams {
  double control_period = 1.0;  ///< the controller is queried every period; its control is held
  double max_duration = 10.0;   ///< T_max, s
  double goal_radius = 0.5;     ///< eps: the rollout stops on entering B(q, eps)

  /// Throws std::invalid_argument "<who>.control_period: expected a number > 0, got nan" (each
  /// field finite and > 0: a NaN T_max would make every rollout end at once).
  void validate(const std::string& who) const {
    checked(control_period, kPositive, who + ".control_period");
    checked(max_duration, kPositive, who + ".max_duration");
    checked(goal_radius, kPositive, who + ".goal_radius");
  }
};

/// What a controller rollout produced: the held controls (one segment per controller query) and
/// where they led.
template <class State, class Control>
struct RolloutResult {
  State end;
  SmallVector<std::pair<Control, int>, 12> segments;  ///< (control, steps)
  int steps = 0;
  double duration = 0.0;
  bool valid = true;     ///< no invalid state was reached (the rollout stops at the first one)
  bool reached = false;  ///< ended inside B(goal, goal_radius)
  int controller_calls = 0;
};

namespace detail {
/// Minimal controller and distance types for stating the concept (declared, never defined).
template <class S>
struct ControllerArchetype {
  typename S::Control control(const typename S::State&, const typename S::Config&) const;
};
template <class Point>
struct DistanceArchetype {
  double distance(const Point&, const Point&) const;
};
}  // namespace detail

template <class P>
concept Propagator = requires {
  typename P::SystemType;
}
&&System<typename P::SystemType>&& requires(
    P& p, const P& cp, const typename P::SystemType::State& x,
    const typename P::SystemType::Control& u, const typename P::SystemType::Config& q, int steps,
    std::vector<typename P::SystemType::State>* trajectory,
    bool (*stop)(const typename P::SystemType::State&),
    detail::ControllerArchetype<typename P::SystemType>& c,
    const detail::DistanceArchetype<typename P::SystemType::Config>& m, const RolloutParams& rp) {
  { p.apply(x, u, steps) } -> std::same_as<PropagationResult<typename P::SystemType::State>>;
  {
    p.apply(x, u, steps, trajectory)
    } -> std::same_as<PropagationResult<typename P::SystemType::State>>;
  {
    p.apply_until(x, u, steps, stop)
    } -> std::same_as<PropagationResult<typename P::SystemType::State>>;
  {
    p.apply_until(x, u, steps, stop, trajectory)
    } -> std::same_as<PropagationResult<typename P::SystemType::State>>;
  p.rollout(x, c, q, m, rp);
  p.rollout(x, c, q, m, rp, stop, trajectory);
  { cp.is_valid(x) } -> std::same_as<bool>;
  { cp.dynamics_steps() } -> std::convertible_to<std::uint64_t>;
  { cp.system() } -> std::convertible_to<const typename P::SystemType&>;
};

}  // namespace rogue
