#pragma once
/// \file
/// The RoadmapGuide role: what RogueExpansion consults for a node's local goal.
///
/// Notation: `g` a const RoadmapGuide, `x` a State.
/// Valid expressions and semantics:
/// - `g.local_goal(x)` -> std::optional<Config>: the successor of x's nearest milestone on the
///   way to the goal; nullopt where the wavefront is infinite (RoGuE then uses a random local
///   goal).
/// - `g.cost_to_go(x)` -> double: the wavefront value there (infinity where undefined); it is
///   RogueExpansion's guidance, which drives DIRT's greedy descent.
/// Models: WavefrontGuide (roadmap/query.hpp), over a prepared RoadmapQuery.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <optional>

namespace rogue {

template <class G, class State, class Config>
concept RoadmapGuide = requires(const G& g, const State& x) {
  { g.local_goal(x) } -> std::convertible_to<std::optional<Config>>;
  { g.cost_to_go(x) } -> std::convertible_to<double>;
};

}  // namespace rogue
