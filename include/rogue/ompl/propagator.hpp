#pragma once
/// \file
/// OmplPropagator: rogue::StepPropagator's semantics on an OmplSystem without its round trips.
///
/// StepPropagator calls system.step(x) and validity.is_valid(next) per integration step; on the
/// OMPL adapters each converts an Eigen state into OMPL's layout. This propagator keeps the
/// current state in OMPL's layout across a propagation: per step, one StatePropagator call from
/// the previous OMPL state, one SpaceInformation::isValid on the result, and one conversion back
/// (for the end state, the trajectory and the stop predicate). Same states, same validity, same
/// step count as StepPropagator (the OMPL test compares both). Controller rollouts (rare on the
/// Random expansion's path) go through an inner StepPropagator.
///
/// Use it as the planners' propagation strategy: `rogue::propagator<rogue::ompl::ompl_check>`.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cstdint>
#include <utility>
#include <vector>

#include "rogue/ompl/space.hpp"
#include "rogue/propagation/propagator.hpp"

namespace rogue::ompl {

template <int N, int M, int K = N>
class OmplPropagator {
 public:
  using SystemType = OmplSystem<N, M, K>;
  using State = typename SystemType::State;
  using Control = typename SystemType::Control;
  using Config = typename SystemType::Config;
  using Result = PropagationResult<State>;

  OmplPropagator(SystemType system, OmplValidity<N> validity)
      : inner_(std::move(system), std::move(validity)),
        current_(inner_.system().space_information()->getStateSpace()),
        next_(inner_.system().space_information()->getStateSpace()),
        control_(inner_.system().space_information()->getControlSpace()) {}

  Result apply(const State& x, const Control& u, int steps,
               std::vector<State>* trajectory = nullptr) {
    return apply_until(
        x, u, steps, [](const State&) { return false; }, trajectory);
  }

  template <class Stop>
  Result apply_until(const State& x, const Control& u, int steps, Stop&& stop,
                     std::vector<State>* trajectory = nullptr) {
    const SystemType& system = inner_.system();
    const auto& si = *system.space_information();
    const auto& propagator = *si.getStatePropagator();
    const double dt = system.time_step();
    Result r{x, 0, 0.0, true};
    system.states().to_state(x, current_.get());
    system.to_control(u, control_.get());
    ob::State* from = current_.get();
    ob::State* to = next_.get();
    for (int i = 0; i < steps; ++i) {
      propagator.propagate(from, control_.get(), dt, to);
      ++steps_;
      if (!si.isValid(to)) {
        r.valid = false;
        break;
      }
      std::swap(from, to);
      r.end = system.states().to_vector(from);
      ++r.steps;
      if (trajectory) trajectory->push_back(r.end);
      if (stop(r.end)) break;
    }
    r.duration = r.steps * dt;
    return r;
  }

  template <class C, class Metric, class Stop>
  RolloutResult<State, Control> rollout(const State& x, C& controller, const Config& q,
                                        const Metric& metric, const RolloutParams& p, Stop&& stop,
                                        std::vector<State>* trajectory = nullptr) {
    return inner_.rollout(x, controller, q, metric, p, std::forward<Stop>(stop), trajectory);
  }
  template <class C, class Metric>
  RolloutResult<State, Control> rollout(const State& x, C& controller, const Config& q,
                                        const Metric& metric, const RolloutParams& p,
                                        std::vector<State>* trajectory = nullptr) {
    return inner_.rollout(x, controller, q, metric, p, trajectory);
  }

  bool is_valid(const State& x) const { return inner_.is_valid(x); }
  std::uint64_t dynamics_steps() const { return steps_ + inner_.dynamics_steps(); }
  const SystemType& system() const { return inner_.system(); }

 private:
  StepPropagator<SystemType, OmplValidity<N>> inner_;
  ScratchState current_, next_;
  ScratchControl control_;
  std::uint64_t steps_ = 0;
};

/// The propagation strategy for `rogue::propagator<...>` on OmplProblem<N, M>.
struct ompl_check {
  template <class S, class V>
  using type = OmplPropagator<S::State::RowsAtCompileTime, S::Control::RowsAtCompileTime,
                              S::Config::RowsAtCompileTime>;
};

}  // namespace rogue::ompl
