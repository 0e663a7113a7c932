#pragma once
/// \file
/// The Expansion role: how a tree node grows. Planners (RRT, DIRT) work with every expansion.
///
/// `e.expand(problem, request, rng, propagator, out)` appends candidate edges from request.state to
/// `out`; each is already propagated (with validity checking) by `propagator`. `request.expansions`
/// says how many times this node was expanded before (RoGuE acts differently the first time) and
/// `request.count` how many candidates are wanted (the blossom size); the expansion stops early
/// when `request.stop_before(i, propagator)` says the planner's budget is spent.
///
/// Optional capability, detected: `e.guidance(state)` -> double, a cost-to-go estimate other than
/// the goal heuristic (RoGuE: the roadmap's wavefront value). DIRT's greedy descent then continues
/// from a child whose heuristic or guidance is better than its parent's.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <limits>
#include <vector>
#include "rogue/base/small_vector.hpp"
#include "rogue/propagation/propagator.hpp"

#include "rogue/problem/budget.hpp"
#include "rogue/problem/solution.hpp"

namespace rogue {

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
