#pragma once
/// \file
/// The validity role: is a state collision-free and inside the bounds of its environment.
///
/// `v.is_valid(x)` -> bool; must be safe to call concurrently on separate copies of `v`.

#include <concepts>

namespace rogue {

template <class V, class State>
concept ValidityChecker = std::copy_constructible<V> && requires(const V& v, const State& x) {
  { v.is_valid(x) } -> std::same_as<bool>;
};

}  // namespace rogue
