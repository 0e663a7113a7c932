#pragma once
/// \file
/// The Expansion role: how a tree node grows. Planners (RRT, DIRT) work with every expansion.
///
/// Notation: `e` an Expansion, `problem` a const Problem, `request` an ExpansionRequest, `rng` a
/// rogue::Rng, `propagator` a Propagator, `out` a std::vector<Candidate>.
///
/// Valid expressions and semantics:
/// - `e.expand(problem, request, rng, propagator, out)`: appends candidate edges from
///   request.state to `out`; each is already propagated (with validity checking) by `propagator`.
///   `request.expansions` says how many times this node was expanded before (RoGuE acts
///   differently the first time) and `request.count` how many candidates are wanted (the blossom
///   size); the expansion stops early when `request.stop_before(i, propagator)` says the
///   planner's budget is spent.
///
/// Refinement GuidedExpansion, an optional capability detected by the planners: `e.guidance(x)`
/// -> double, a cost-to-go estimate other than the goal heuristic (RoGuE: the roadmap's wavefront
/// value). DIRT's greedy descent then continues from a child whose heuristic or guidance is
/// better than its parent's.
///
/// Models: RandomExpansion, RlgExpansion, RogueExpansion (expansions/).
///
/// The vocabulary of the role lives here with it (a candidate's segments are a plan's segments,
/// Segment; the blossom's budget check, BlossomStop), so that the concept names no type of a
/// higher layer.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <cstdint>
#include <limits>
#include <vector>

#include "rogue/base/random.hpp"
#include "rogue/base/small_vector.hpp"
#include "rogue/base/stopwatch.hpp"
#include "rogue/concepts/propagator.hpp"

namespace rogue {

/// Hold `control` for `steps` integration steps: one piece of a plan.
template <class Control>
struct Segment {
  Control control;
  int steps = 0;
  bool operator==(const Segment& o) const { return steps == o.steps && control == o.control; }
};

/// What an expansion checks between the candidates of a blossom, so that a blossom of any size
/// ends with the run's budget: the wall-clock deadline on the run's stopwatch and the
/// propagator's dynamics-step count at which the run stops.
struct BlossomStop {
  const detail::Stopwatch* clock = nullptr;
  double seconds = std::numeric_limits<double>::infinity();
  std::uint64_t dynamics_steps = std::numeric_limits<std::uint64_t>::max();

  template <class Propagator>
  bool reached(const Propagator& propagator) const {
    if (propagator.dynamics_steps() >= dynamics_steps) return true;
    return clock && seconds < std::numeric_limits<double>::infinity() &&
           clock->seconds() >= seconds;
  }
};

/// A propagated edge proposal. Random expansions produce one segment; controller rollouts one per
/// control period.
template <class State, class Control>
struct Candidate {
  State end;
  SmallVector<Segment<Control>, 1> segments;
  int steps = 0;
  double duration = 0.0;
  bool valid = false;
  double sort_key = 0.0;  ///< filled in by the planner
};

/// Appends the candidate "hold u from the request's state" that propagation `r` produced.
template <class State, class Control>
void append_candidate(std::vector<Candidate<State, Control>>& out, const Control& u,
                      const PropagationResult<State>& r) {
  auto& c = out.emplace_back();
  c.end = r.end;
  c.segments.push_back({u, r.steps});
  c.steps = r.steps;
  c.duration = r.duration;
  c.valid = r.valid && r.steps > 0;
}

/// What a planner asks of an expansion: grow `state`, expanded `expansions` times before, into
/// `count` candidates.
template <class State>
struct ExpansionRequest {
  const State& state;
  unsigned expansions = 0;
  int count = 1;
  /// When set, a blossom stops making candidates once it is reached (the first is always made).
  const BlossomStop* stop = nullptr;
  template <class Propagator>
  bool stop_before(int candidate, const Propagator& propagator) const {
    return candidate > 0 && stop && stop->reached(propagator);
  }
};

template <class E, class P, class Prop>
concept Expansion = requires(E& e, const P& problem, const ExpansionRequest<typename P::State>& req,
                             Rng& rng, Prop& propagator,
                             std::vector<Candidate<typename P::State, typename P::Control>>& out) {
  e.expand(problem, req, rng, propagator, out);
};

template <class E, class State>
concept GuidedExpansion = requires(const E& e, const State& x) {
  { e.guidance(x) } -> std::convertible_to<double>;
};

}  // namespace rogue
