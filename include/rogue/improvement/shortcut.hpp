#pragma once
/// \file
/// Plan improvement by shortcutting with the goal-reaching controller, run by the tree planners
/// between growth phases (the `improve<...>` option of Dirt, Rrt and RogueTree).
///
/// A shortcut picks two states a, b of the plan (b later than a), hands the controller the
/// configuration of b as a local goal from a, and rolls it out with the planner's own propagator
/// (every state checked like every tree edge). When the rollout stays valid and arrives within
/// `local_goal_radius` of b (or enters the goal region on its way), the plan's remaining controls
/// after b are re-propagated from where the rollout ended (the full state, so a MuJoCo robot's
/// simulator state carries over exactly); a segment that passes through the goal region ends
/// there. The splice is kept when the remainder stays valid, ends in the goal region and the
/// whole plan takes fewer integration steps. Randomised shortcutting of this kind is the classic
/// path post-processing of sampling planners (e.g. Geraerts and Overmars, "Creating high-quality
/// paths for motion planning", IJRR 2007), here with the controller as the steering function, so
/// it needs no derivatives and works for every System, MuJoCo robots included.
///
/// Policies for `improve<P>`:
/// - `no_improvement` (the default): the tree planners as published, at no cost;
/// - `ControllerShortcut<C>`: the above with controller type C. Its attempts are counted in the
///   planner's dynamics steps and seconds (nothing is subtracted).
/// A policy provides `attempts(new_solution, iterations)` (how many shortcuts to try now; 0:
/// none) and `improve(problem, propagator, rng, path, attempts, stats)` (see ControllerShortcut).
/// The improvers here answer `attempts` by one RoundSchedule, made of their params' counts.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <utility>
#include <vector>

#include "rogue/base/random.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/concepts/propagator.hpp"
#include "rogue/problem/budget.hpp"
#include "rogue/problem/plan_path.hpp"
#include "rogue/problem/solution.hpp"

namespace rogue {

/// When an improver runs: `on_solution` attempts each time the tree finds a better solution,
/// else `periodic` every `every_iterations` iterations (0: never). The improvers' params name
/// these counts for what an attempt is (a shortcut, an optimisation round).
struct RoundSchedule {
  int on_solution;
  std::uint64_t every_iterations;
  int periodic;

  int attempts(bool new_solution, std::uint64_t iterations) const {
    if (new_solution) return on_solution;
    if (every_iterations > 0 && iterations % every_iterations == 0) return periodic;
    return 0;
  }
};

namespace detail {
/// The improvers' check of their params' counts: std::invalid_argument(message) unless every
/// one is >= 0.
inline void check_counts(std::initializer_list<int> counts, const char* message) {
  for (const int c : counts)
    if (c < 0) throw std::invalid_argument(message);
}
}  // namespace detail

/// When and how ControllerShortcut tries shortcuts.
struct ShortcutParams {
  int attempts_on_solution = 40;         ///< tried each time the tree finds a better solution
  std::uint64_t every_iterations = 500;  ///< and every this many iterations (0: never) ...
  int attempts_periodic = 10;            ///< ... this many
  /// A rollout toward b counts as arrived within this distance of b's configuration (the system's
  /// config metric): small, so that the re-propagated remainder stays close to the original.
  double local_goal_radius = 0.05;
  double control_period = 0.2;  ///< the controller is queried this often during a shortcut, s
  /// Probability that a shortcut heads for the plan's last state (the goal region) directly.
  double toward_goal = 0.25;
};

template <class ControllerT>
class ControllerShortcut : private RoundSchedule {
 public:
  using ControllerType = ControllerT;
  /// The policy's `attempts(new_solution, iterations)`: how many to run now, by the params'
  /// counts.
  using RoundSchedule::attempts;

  /// Throws std::invalid_argument for a negative count, a radius or control period <= 0 or a
  /// probability outside [0, 1].
  explicit ControllerShortcut(ControllerT controller, ShortcutParams params = {})
      : RoundSchedule{params.attempts_on_solution, params.every_iterations,
                      params.attempts_periodic},
        controller_(std::move(controller)),
        params_(params) {
    detail::check_counts({params_.attempts_on_solution, params_.attempts_periodic},
                         "ShortcutParams: attempts must be >= 0");
    if (!(params_.local_goal_radius > 0))
      throw std::invalid_argument("ShortcutParams.local_goal_radius must be > 0");
    if (!(params_.control_period > 0))
      throw std::invalid_argument("ShortcutParams.control_period must be > 0");
    if (!(params_.toward_goal >= 0 && params_.toward_goal <= 1))
      throw std::invalid_argument("ShortcutParams.toward_goal must be in [0, 1]");
  }

  /// Tries `attempts` shortcuts on `path` (a plan into the problem's goal region), keeping each
  /// one that makes it shorter; returns whether any did. The path stays consistent: its states
  /// are the propagator's, from the start, through the kept segments.
  template <class ProblemT, class PropagatorT>
  bool improve(const ProblemT& problem, PropagatorT& propagator, Rng& rng,
               PlanPath<typename ProblemT::State, typename ProblemT::Control>& path, int attempts,
               PlannerStats& stats) {
    bool improved = false;
    for (int a = 0; a < attempts; ++a) {
      const auto n = static_cast<std::int64_t>(path.segments.size());
      if (n < 2) break;  // nothing between two states to cut
      const auto i = static_cast<std::size_t>(rng.uniform_int(0, n - 2));
      const auto j =
          rng.uniform01() < params_.toward_goal
              ? static_cast<std::size_t>(n)
              : static_cast<std::size_t>(rng.uniform_int(static_cast<std::int64_t>(i) + 2, n));
      ++stats.shortcut_attempts;
      if (try_shortcut(problem, propagator, path, i, j, stats)) {
        ++stats.shortcuts_accepted;
        improved = true;
      }
    }
    return improved;
  }

  const ShortcutParams& params() const { return params_; }
  const ControllerT& controller() const { return controller_; }

  /// Replaces the part of `path` between boundaries i < j by a controller rollout from
  /// path.states[i] toward the configuration of path.states[j], when the rollout is valid and
  /// arrives (or enters the goal region), and the re-propagated rest of the plan stays valid and
  /// ends in the goal region in fewer steps; returns whether it did (path unchanged otherwise).
  template <class ProblemT, class PropagatorT>
  bool try_shortcut(const ProblemT& problem, PropagatorT& propagator,
                    PlanPath<typename ProblemT::State, typename ProblemT::Control>& path,
                    std::size_t i, std::size_t j, PlannerStats& stats) {
    using State = typename ProblemT::State;
    const auto& system = problem.system;
    const double dt = system.time_step();
    // A rollout longer than the part it replaces cannot make the plan shorter unless the
    // remainder shrinks; capping it there bounds the work of a failed attempt.
    const int budget = path.steps[j] - path.steps[i] - 1;
    if (budget < 1) return false;
    const RolloutParams rp{.control_period = params_.control_period,
                           .max_duration = budget * dt,
                           .goal_radius = params_.local_goal_radius};
    auto in_goal = [&](const State& x) { return problem.in_goal(x); };
    std::vector<State> trajectory;  // the rollout's states: the boundaries of its segments
    const auto r = propagator.rollout(path.states[i], controller_, system.to_config(path.states[j]),
                                      system.config_metric(), rp, in_goal, &trajectory);
    stats.improvement_controller_calls += static_cast<std::uint64_t>(r.controller_calls);
    if (!r.valid || r.steps == 0) return false;
    const bool done = problem.in_goal(r.end);
    if (!done && !r.reached) return false;

    PlanPath<State, typename ProblemT::Control> next;
    next.states.assign(path.states.begin(), path.states.begin() + static_cast<long>(i) + 1);
    next.steps.assign(path.steps.begin(), path.steps.begin() + static_cast<long>(i) + 1);
    next.segments.assign(path.segments.begin(), path.segments.begin() + static_cast<long>(i));
    next.unchanged_prefix = std::min(path.unchanged_prefix, i);
    int reached_steps = 0;
    for (const auto& [control, steps] : r.segments) {
      reached_steps += steps;
      next.push({control, steps}, trajectory[static_cast<std::size_t>(reached_steps) - 1]);
    }
    State x = r.end;
    if (!done) {
      for (std::size_t k = j; k < path.segments.size(); ++k) {
        const auto& seg = path.segments[k];
        const auto p = propagator.apply_until(x, seg.control, seg.steps, in_goal);
        if (!p.valid) return false;
        x = p.end;
        if (p.steps > 0) next.push({seg.control, p.steps}, x);
        if (problem.in_goal(x)) break;
        if (next.total_steps() >= path.total_steps()) return false;
      }
      if (!problem.in_goal(x)) return false;
    }
    if (next.total_steps() >= path.total_steps()) return false;
    path = std::move(next);
    return true;
  }

 private:
  ControllerT controller_;
  ShortcutParams params_;
};

}  // namespace rogue
