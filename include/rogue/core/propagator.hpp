#pragma once
/// \file
/// StepPropagator: integrates a System inside an environment and checks validity at every step.
///
/// It is the single place where the dynamics are called during planning, so its step counter is
/// the planner's cost in "dynamics steps" (the cost unit the paper reports for MuJoCo). One
/// Propagator per thread: it is cheap to copy and holds no shared mutable state.

#include <cstdint>
#include <utility>
#include <vector>

#include "rogue/concepts/propagator.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/concepts/validity.hpp"

namespace rogue {

template <System S, ValidityChecker<typename S::State> V>
class StepPropagator {
 public:
  using SystemType = S;
  using State = typename S::State;
  using Control = typename S::Control;
  using Result = PropagationResult<State>;

  StepPropagator(S system, V validity) : system_(std::move(system)), validity_(std::move(validity)) {}

  /// Holds u for `steps` integration steps from x, stopping at the first invalid state. With a
  /// trajectory pointer, appends every valid state reached (not x itself).
  Result apply(const State& x, const Control& u, int steps,
               std::vector<State>* trajectory = nullptr) {
    return apply_until(x, u, steps, [](const State&) { return false; }, trajectory);
  }

  /// As apply, and also stops (validly) right after the first state for which `stop(state)` holds,
  /// e.g. entering the goal region: a segment that passes through the goal ends there.
  template <class Stop>
  Result apply_until(const State& x, const Control& u, int steps, Stop&& stop,
                     std::vector<State>* trajectory = nullptr) {
    Result r{x, 0, 0.0, true};
    const double dt = system_.time_step();
    for (int i = 0; i < steps; ++i) {
      State next = system_.step(r.end, u, dt);
      ++dynamics_steps_;
      if (!validity_.is_valid(next)) {
        r.valid = false;
        break;
      }
      r.end = next;
      ++r.steps;
      if (trajectory) trajectory->push_back(r.end);
      if (stop(r.end)) break;
    }
    r.duration = r.steps * dt;
    return r;
  }

  bool is_valid(const State& x) const { return validity_.is_valid(x); }
  std::uint64_t dynamics_steps() const { return dynamics_steps_; }
  void reset_counter() { dynamics_steps_ = 0; }
  const S& system() const { return system_; }
  const V& validity() const { return validity_; }

 private:
  S system_;
  V validity_;
  std::uint64_t dynamics_steps_ = 0;
};

}  // namespace rogue
