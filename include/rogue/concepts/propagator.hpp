#pragma once
/// \file
/// The Propagator role: integrates a System inside an environment, checking validity at every step.
///
/// `p.apply(x, u, steps)` -> PropagationResult holds u for `steps` integration steps from x (the
/// duration is steps * time_step) and stops at the first invalid state; `p.apply(x, u, steps,
/// &trajectory)` also records every state. `p.dynamics_steps()` counts calls to the dynamics: the
/// cost unit the paper reports. `p.system()` gives the system.

#include <concepts>
#include <cstdint>
#include <vector>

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

template <class P>
concept Propagator = requires {
  typename P::SystemType;
}
&&System<typename P::SystemType>&& requires(
    P& p, const P& cp, const typename P::SystemType::State& x,
    const typename P::SystemType::Control& u, int steps,
    std::vector<typename P::SystemType::State>* trajectory) {
  { p.apply(x, u, steps) } -> std::same_as<PropagationResult<typename P::SystemType::State>>;
  {
    p.apply(x, u, steps, trajectory)
    } -> std::same_as<PropagationResult<typename P::SystemType::State>>;
  { cp.dynamics_steps() } -> std::convertible_to<std::uint64_t>;
  { cp.system() } -> std::convertible_to<const typename P::SystemType&>;
};

}  // namespace rogue
