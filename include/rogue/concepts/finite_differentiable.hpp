#pragma once
/// \file
/// The FiniteDifferentiable role: a System the trajectory optimiser can differentiate by central
/// finite differences of its step.
///
/// Notation: `s` a const FiniteDifferentiable system, `x` a State, `u` a Control.
/// Valid expressions and semantics:
/// - `S::State::SizeAtCompileTime`, `S::Control::SizeAtCompileTime` > 0: fixed-size vectors;
/// - `s.step(x, u, dt)` -> State, as for every System;
/// - `s.clamp_control(u)` -> Control: the nearest control within bounds (the optimiser projects
///   every iterate onto the admissible set).
/// Models: the planar vehicles, the car, Dynobench's unicycles, the MuJoCo robots.
/// Users: TrajectoryOptimizer and FreeTimeOptimizer (improvement/).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>

namespace rogue {

template <class S>
concept FiniteDifferentiable = requires(const S& s, const typename S::State& x,
                                        const typename S::Control& u) {
  requires(S::State::SizeAtCompileTime > 0);
  requires(S::Control::SizeAtCompileTime > 0);
  { s.step(x, u, 0.1) } -> std::convertible_to<typename S::State>;
  { s.clamp_control(u) } -> std::convertible_to<typename S::Control>;
};

}  // namespace rogue
