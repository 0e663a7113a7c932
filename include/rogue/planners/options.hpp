#pragma once
/// \file
/// Compile-time planner options, given as tags in any order:
///
///   rogue::Dirt<MyProblem, rogue::expansion<rogue::RandomExpansion>,
///   rogue::nearest<rogue::linear_scan>>
///
/// - `expansion<E>`: how nodes grow (default RandomExpansion);
/// - `nearest<Strategy>`: nearest-neighbour structure for the tree (default kd_tree);
/// - `propagator<Strategy>`: how propagations are checked, for the tree and the re-validation of
///   its plans (default state_check; swept_check also checks the motion between states);
/// - `improve<Policy>`: plan improvement between growth phases (default no_improvement;
///   ControllerShortcut<C>, improvement/shortcut.hpp).
/// An unknown tag, or the same option twice, is rejected by a static_assert that says so.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cstdint>
#include <type_traits>

#include "rogue/concepts/nearest_neighbors.hpp"
#include "rogue/expansions/random.hpp"
#include "rogue/nn/kd_tree.hpp"
#include "rogue/nn/linear_scan.hpp"
#include "rogue/propagation/propagator.hpp"

namespace rogue {

/// What every option tag holds: its argument.
template <class T>
struct option_tag {
  using type = T;
};
template <class E>
struct expansion : option_tag<E> {};
template <class Strategy>
struct nearest : option_tag<Strategy> {};
template <class Strategy>
struct propagator : option_tag<Strategy> {};
template <class Policy>
struct improve : option_tag<Policy> {};

/// The default plan improvement policy: never improve (the improvers are in improvement/).
struct no_improvement {
  static constexpr int attempts(bool /*new_solution*/, std::uint64_t /*iterations*/) { return 0; }
};

/// Nearest-neighbour strategies.
struct kd_tree : nearest_strategy<KdTree> {};
struct linear_scan : nearest_strategy<LinearScan> {};

namespace detail {

template <template <class> class Tag, class T>
struct is_option : std::false_type {};
template <template <class> class Tag, class X>
struct is_option<Tag, Tag<X>> : std::true_type {};

/// The argument X of the first Tag<X> among Options, or Default.
template <template <class> class Tag, class Default, class... Options>
struct find_option {
  using type = Default;
};
template <template <class> class Tag, class Default, class O, class... Rest>
struct find_option<Tag, Default, O, Rest...> : find_option<Tag, Default, Rest...> {};
template <template <class> class Tag, class Default, class X, class... Rest>
struct find_option<Tag, Default, Tag<X>, Rest...> {
  using type = X;
};

template <template <class> class Tag, class Default, class... Options>
struct select_option {
  static_assert((0 + ... + (is_option<Tag, Options>::value ? 1 : 0)) <= 1,
                "rogue: the same planner option is given more than once");
  using type = typename find_option<Tag, Default, Options...>::type;
};

template <class O>
inline constexpr bool is_known_option =
    is_option<expansion, O>::value || is_option<nearest, O>::value ||
    is_option<propagator, O>::value || is_option<improve, O>::value;

template <class... Options>
struct check_options {
  static_assert((... && is_known_option<Options>),
                "rogue: unknown planner option; expected rogue::expansion<E>, rogue::nearest<S>, "
                "rogue::propagator<P> or rogue::improve<I>");
  static constexpr bool value = true;
};

}  // namespace detail

/// The resolved options of a planner.
template <class... Options>
struct PlannerOptions {
  static_assert(detail::check_options<Options...>::value);
  using Expansion = typename detail::select_option<expansion, RandomExpansion, Options...>::type;
  using NearestStrategy = typename detail::select_option<nearest, kd_tree, Options...>::type;
  using Propagation = typename detail::select_option<propagator, state_check, Options...>::type;
  using Improver = typename detail::select_option<improve, no_improvement, Options...>::type;
};

}  // namespace rogue
