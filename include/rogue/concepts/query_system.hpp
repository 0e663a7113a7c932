#pragma once
/// \file
/// The QuerySystem role: what reading a query's start and goal from a file needs of a System.
///
/// Notation: `s` a const QuerySystem, `x` a State, `q` a Config.
/// Valid expressions and semantics:
/// - `S::State::SizeAtCompileTime`, `S::Config::SizeAtCompileTime` > 0: fixed-size vectors, so a
///   file's vector of 3 numbers (a configuration) can be told from one of n (a full state);
/// - `s.to_config(x)` -> Config (M) and `s.from_config(q)` -> State (M^-1, at rest).
/// Users: start_state, goal_config and check_query (io/scenario.hpp). Every System whose State
/// and Config are fixed-size Eigen vectors models it.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>

namespace rogue {

template <class S>
concept QuerySystem = requires(const S& s, const typename S::State& x,
                               const typename S::Config& q) {
  { s.to_config(x) } -> std::convertible_to<typename S::Config>;
  { s.from_config(q) } -> std::convertible_to<typename S::State>;
}
&&(S::State::SizeAtCompileTime > 0) && (S::Config::SizeAtCompileTime > 0);

}  // namespace rogue
