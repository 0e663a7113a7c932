#pragma once
/// \file
/// The validity role: is a state collision-free and inside the bounds of its environment.
///
/// `v.is_valid(x)` -> bool; must be safe to call concurrently on separate copies of `v`.
///
/// Refinement MotionValidityChecker adds `v.is_valid_motion(a, b)` -> bool: the motion between
/// two consecutive integration states a and b (their poses interpolated linearly) stays valid.
/// It must be conservative: true only when every interpolated state is valid, so that a thin
/// obstacle cannot be jumped over between two states. SweptPropagator calls it at every step.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>

namespace rogue {

template <class V, class State>
concept ValidityChecker = std::copy_constructible<V> && requires(const V& v, const State& x) {
  { v.is_valid(x) } -> std::same_as<bool>;
};

template <class V, class State>
concept MotionValidityChecker = ValidityChecker<V, State> &&
    requires(const V& v, const State& a, const State& b) {
  { v.is_valid_motion(a, b) } -> std::same_as<bool>;
};

}  // namespace rogue
