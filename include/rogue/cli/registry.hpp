#pragma once
/// \file
/// The program's planners, expansions and plan improvements as typed lists, like its robots
/// (cli/robot.hpp): a type per entry with its `name`, a `description` and how to make it, found
/// by name with `Registry<...>::with_entry`, which refuses an unknown name with the list of known
/// ones. The lists the program uses are `Planners`, `Expansions` (cli/run.hpp, since an
/// expansion is made with the run's configuration) and `Improvements`.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "rogue/planners/dirt.hpp"
#include "rogue/planners/rrt.hpp"
#include "rogue/rogue_tree.hpp"

namespace rogue::cli {

/// A list of named entries (types with a static `name` and `description`).
template <class... Es>
struct Registry {
  using Tuple = std::tuple<Es...>;

  /// "dirt, rrt": the names, in the list's order.
  static std::string names() {
    std::string s;
    ((s += (s.empty() ? "" : ", ") + std::string(Es::name)), ...);
    return s;
  }
  /// The names one by one (for CLI11's IsMember).
  static std::vector<std::string> name_list() { return {std::string(Es::name)...}; }
  /// True when an entry is called `name`.
  static bool contains(std::string_view name) { return ((name == Es::name) || ...); }

  /// Calls f with the entry (a value of its type) called `name`; for an unknown name throws
  /// std::invalid_argument "<prefix>unknown <what> 'name' (expected one of: <names>)".
  template <class F, std::size_t I = 0>
  static decltype(auto) with_entry(std::string_view name, std::string_view what, F&& f,
                                   std::string_view prefix = "") {
    if constexpr (I == sizeof...(Es)) {
      throw std::invalid_argument(std::string(prefix) + "unknown " + std::string(what) + " '" +
                                  std::string(name) + "' (expected one of: " + names() + ")");
      return f(std::tuple_element_t<0, Tuple>{});  // unreachable: gives the return type
    } else {
      using E = std::tuple_element_t<I, Tuple>;
      if (name == E::name) return f(E{});
      return with_entry<F, I + 1>(name, what, std::forward<F>(f), prefix);
    }
  }
};

// ---- planners -----------------------------------------------------------------------------------

/// DIRT: dominance-informed region trees; blossom 5 by default (the paper's).
struct DirtPlanner {
  static constexpr std::string_view name = "dirt";
  static constexpr std::string_view description = "DIRT, dominance-informed region trees";
  static constexpr int default_blossom = 5;
  /// Whether --front (the selection of the node nearest the goal along the roadmap) applies.
  static constexpr bool front_selection = true;
  using rogue_tree = tree<dirt>;  ///< RogueTree's tree option for the rogue expansion
  /// Calls f(planner) with the planner over `problem`, growing by `e`, improving with `improver`.
  template <class P, class E, class I, class F>
  static void run(const P& problem, int blossom, E e, std::uint64_t seed, I improver, F&& f) {
    Dirt<P, expansion<E>, improve<I>> planner(problem, {.blossom = blossom}, std::move(e), seed,
                                              std::move(improver));
    f(planner);
  }
};

/// RRT with a controller's or random expansions; blossom 1 by default.
struct RrtPlanner {
  static constexpr std::string_view name = "rrt";
  static constexpr std::string_view description = "RRT, rapidly-exploring random trees";
  static constexpr int default_blossom = 1;
  static constexpr bool front_selection = false;
  using rogue_tree = tree<rrt>;
  template <class P, class E, class I, class F>
  static void run(const P& problem, int blossom, E e, std::uint64_t seed, I improver, F&& f) {
    Rrt<P, expansion<E>, improve<I>> planner(problem, {.blossom = blossom}, std::move(e), seed,
                                             std::move(improver));
    f(planner);
  }
};

/// The program's planners.
using Planners = Registry<DirtPlanner, RrtPlanner>;

// ---- plan improvements -------------------------------------------------------------------------

/// Which parts of the plan improver run (make_improver, cli/run.hpp): every choice makes the same
/// improver type with the parts it leaves out given no attempts, so the planners are instantiated
/// once for all of them.
struct ImproveParts {
  bool shortcut = false;  ///< shortcutting with the robot's pose controller
  bool optimize = false;  ///< free-time, then fixed-horizon trajectory optimisation
};

struct ShortcutImprovement {
  static constexpr std::string_view name = "shortcut";
  static constexpr std::string_view description = "shortcut with the robot's pose controller";
  static constexpr ImproveParts parts{.shortcut = true};
};
struct OptimizeImprovement {
  static constexpr std::string_view name = "optimize";
  static constexpr std::string_view description =
      "free-time, then fixed-horizon trajectory optimisation";
  static constexpr ImproveParts parts{.optimize = true};
};
struct BothImprovement {
  static constexpr std::string_view name = "both";
  static constexpr std::string_view description = "shortcut and optimise in turn";
  static constexpr ImproveParts parts{.shortcut = true, .optimize = true};
};
struct NoImprovement {
  static constexpr std::string_view name = "none";
  static constexpr std::string_view description = "the planner alone";
  static constexpr ImproveParts parts{};
};

/// The program's plan improvements (--improve).
using Improvements =
    Registry<ShortcutImprovement, OptimizeImprovement, BothImprovement, NoImprovement>;

}  // namespace rogue::cli
