#pragma once
/// \file
/// The GoalRegion role: which states count as arrived, and how far a state is from them.
///
/// Notation: `g` a const GoalRegion, `x` a State.
/// Valid expressions and semantics:
/// - `g.contains(x)` -> bool: x is in the goal region (the planners' goal test and the check of
///   every returned plan).
/// - `g.distance(x)` -> double >= 0: how far x is from the goal, in the region's own distance;
///   the approximate solution is the tree node that minimises it.
/// - `g.heuristic(x)` -> double >= 0: a lower bound on the time, in seconds, from x into the
///   region (admissible: DIRT's branch and bound relies on it).
/// - `g.describe()` -> std::string: the goal test in words, printed with every result.
/// Models (problem/goals.hpp): ConfigBall (the ball around a goal configuration, every Problem's
/// default, made from its goal, goal_radius and goal_metric), StateGoal (a goal over the full
/// state: arrive at rest, say) and GoalSet (any of several regions); archetype::GoalRegion
/// (concepts/archetypes.hpp). Write your own for anything else.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <string>

namespace rogue {

template <class G, class State>
concept GoalRegion = std::copy_constructible<G> && requires(const G& g, const State& x) {
  { g.contains(x) } -> std::same_as<bool>;
  { g.distance(x) } -> std::convertible_to<double>;
  { g.heuristic(x) } -> std::convertible_to<double>;
  { g.describe() } -> std::convertible_to<std::string>;
};

}  // namespace rogue
