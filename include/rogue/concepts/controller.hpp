#pragma once
/// \file
/// The Controller role: a goal-reaching feedback law u = pi(x, q).
///
/// `c.control(x, q)` -> Control drives the system from state x toward configuration q; the result
/// must be within the system's control bounds. A controller may hold state (gains, weights) and is
/// used from several threads through separate copies, hence copy-constructible.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>

#include "rogue/concepts/system.hpp"

namespace rogue {

template <class C, class S>
concept Controller = System<S> && std::copy_constructible<C> &&
    requires(C& c, const typename S::State& x, const typename S::Config& q) {
  { c.control(x, q) } -> std::convertible_to<typename S::Control>;
};

}  // namespace rogue
