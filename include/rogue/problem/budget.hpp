#pragma once
/// \file
/// Budgets (when a planner stops) and the records a planner keeps while it runs.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "rogue/base/stopwatch.hpp"
#include "rogue/concepts/expansion.hpp"  // BlossomStop: what an expansion checks of the budget

namespace rogue {

/// A planner stops when any limit is reached. The default is unlimited: set at least one.
/// Tests use iterations or dynamics steps, never seconds, so their results do not depend on the
/// machine.
struct Budget {
  double seconds = std::numeric_limits<double>::infinity();
  std::uint64_t iterations = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t dynamics_steps = std::numeric_limits<std::uint64_t>::max();
  bool stop_at_first_solution = false;
  /// Checked once per iteration, when set: true stops the planner. An outside condition (an
  /// OMPL PlannerTerminationCondition, a new best solution to report) without a time limit.
  std::function<bool()> stop_when = nullptr;
};

/// Counters a planner keeps; all cumulative over the planner's lifetime.
struct PlannerStats {
  std::uint64_t iterations = 0;
  std::uint64_t dynamics_steps = 0;  ///< calls to the dynamics by the planner (not by validation)
  std::uint64_t controller_calls = 0;
  std::uint64_t nodes_added = 0;
  std::uint64_t nodes_alive = 0;         ///< in the nearest-neighbour structure (selectable)
  std::uint64_t candidates_invalid = 0;  ///< expansions that collided
  std::uint64_t candidates_bounded = 0;  ///< dropped by branch and bound
  std::uint64_t candidates_pruned = 0;   ///< dropped as dominated (DIRT pruning)
  std::uint64_t shortcut_attempts = 0;   ///< plan improvement (improve<...>): shortcuts tried
  std::uint64_t shortcuts_accepted = 0;  ///< ... and kept
  std::uint64_t improvement_controller_calls = 0;  ///< controller calls made by shortcuts
  std::uint64_t improvements_rejected = 0;   ///< improved plans that failed re-propagation: a bug
  std::uint64_t optimization_rounds = 0;     ///< trajectory optimisation (both kinds) ...
  std::uint64_t optimizations_accepted = 0;  ///< ... rounds, and those that made the plan shorter
  /// system.step calls of the trajectory optimiser outside the propagator (finite differences,
  /// expanding a plan to its steps): not in dynamics_steps.
  std::uint64_t improvement_derivative_steps = 0;
  double seconds = 0.0;              ///< online time: preparation and every solve() call
  double preparation_seconds = 0.0;  ///< of `seconds`, the query's preparation (RogueTree)
};

/// One entry of the anytime record: written each time the best solution improves.
struct Improvement {
  double seconds;
  std::uint64_t iterations;
  std::uint64_t dynamics_steps;
  double cost;
};

/// The anytime record counts a cheaper solution as an improvement only when it is cheaper by more
/// than this fraction of the last recorded cost: plans that differ by rounding (46.5 s and
/// 46.49999999999999 s, one re-propagation apart) are one entry, whose cost follows the best.
inline constexpr double kImprovementRelativeThreshold = 1e-9;

/// Appends `next` to an anytime record, or, when it is within kImprovementRelativeThreshold of the
/// last entry's cost, lowers that entry's cost to next.cost (keeping when it was first reached).
inline void record_improvement(std::vector<Improvement>& record, const Improvement& next) {
  if (!record.empty() &&
      !(next.cost < record.back().cost * (1.0 - kImprovementRelativeThreshold))) {
    record.back().cost = std::min(record.back().cost, next.cost);
    return;
  }
  record.push_back(next);
}

}  // namespace rogue
