#pragma once
/// \file
/// The Controller role: a goal-reaching feedback law u = pi(x, q).
///
/// Notation: `c` a Controller for System S, `x` a State, `q` a Config.
/// Valid expressions and semantics:
/// - `c.control(x, q)` -> exactly S::Control (after removing references and const): drives the
///   system from state x toward configuration q; the result must be within the system's control
///   bounds. The type is exact, not merely convertible, so that a control of the wrong size
///   (Vector3d for a Vector2d control) is refused here, with the concept's name, rather than deep
///   inside Eigen when the propagator assigns it; return a `typename S::Control`, never an Eigen
///   expression.
/// A controller may hold state (gains, weights) and is used from several threads through separate
/// copies, hence copy-constructible.
/// Models: PoseReaching (controllers/pose_reaching.hpp), the policy controller
/// (controllers/policy.hpp), archetype::Controller (concepts/archetypes.hpp).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <type_traits>

#include "rogue/concepts/system.hpp"

namespace rogue {

namespace detail {
/// T is U once references and const are removed: a return type checked exactly, whether the
/// value is returned by value or by reference.
template <class T, class U>
concept DecaysTo = std::same_as<std::remove_cvref_t<T>, U>;
}  // namespace detail

template <class C, class S>
concept Controller = System<S> && std::copy_constructible<C> &&
    requires(C& c, const typename S::State& x, const typename S::Config& q) {
  { c.control(x, q) } -> detail::DecaysTo<typename S::Control>;
};

}  // namespace rogue
