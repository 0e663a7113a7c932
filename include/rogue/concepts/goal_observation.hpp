#pragma once
/// \file
/// The GoalObservation role: what a learned policy sees of the robot and its goal.
///
/// Notation: `o` a const GoalObservation for System S, `x` a State, `q` a Config.
/// Valid expressions and semantics:
/// - `O::size` -> int: the length of an observation;
/// - `o.observe(x, q)` -> Eigen::Matrix<float, O::size, 1>: the goal seen from the robot.
///   Observations should be in the robot's frame, so that a policy trained at the origin works
///   anywhere;
/// - `o.name()` -> something convertible to std::string_view: recorded with a trained policy.
/// Models: PlanarObservation (controllers/planar_observation.hpp), SceneObservation
/// (learning/scene_task.hpp). Users: the policy controller (controllers/policy.hpp), SacHer.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <concepts>
#include <string_view>

#include "rogue/concepts/system.hpp"

namespace rogue {

template <class O, class S>
concept GoalObservation = System<S> &&
    requires(const O& o, const typename S::State& x, const typename S::Config& q) {
  { O::size } -> std::convertible_to<int>;
  { o.observe(x, q) } -> std::convertible_to<Eigen::Matrix<float, O::size, 1>>;
  { o.name() } -> std::convertible_to<std::string_view>;
};

}  // namespace rogue
