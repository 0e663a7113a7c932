#pragma once
/// \file
/// A plan with the states at its segment boundaries: what a tree planner hands its plan
/// improvement policy (`improve<...>`, improvement/) and takes back.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cstddef>
#include <vector>

#include "rogue/problem/solution.hpp"

namespace rogue {

/// A plan with its states at every segment boundary: `states[k]` is reached after `segments[0,
/// k)`, `steps[k]` counts their integration steps (states[0] is the start, steps[0] == 0).
template <class State, class Control>
struct PlanPath {
  std::vector<Segment<Control>> segments;
  std::vector<State> states;
  std::vector<int> steps;
  /// The first `unchanged_prefix` segments are still those the path was built with.
  std::size_t unchanged_prefix = 0;

  int total_steps() const { return steps.empty() ? 0 : steps.back(); }
  void clear() {
    segments.clear();
    states.clear();
    steps.clear();
    unchanged_prefix = 0;
  }
  void push(const Segment<Control>& s, const State& end) {
    segments.push_back(s);
    states.push_back(end);
    steps.push_back(steps.back() + s.steps);
  }
  /// Appends one integration step of `control` ending at `end` (the path has its start),
  /// extending the last segment when it holds the same control (so an expanded plan folds back
  /// into runs); an extended segment is no longer one the path was built with.
  void push_step(const Control& control, const State& end) {
    if (!segments.empty() && segments.back().control == control) {
      unchanged_prefix = std::min(unchanged_prefix, segments.size() - 1);
      ++segments.back().steps;
      ++steps.back();
      states.back() = end;
    } else {
      push({control, 1}, end);
    }
  }
};

}  // namespace rogue
