#pragma once
/// \file
/// Plan improvement by local trajectory optimisation of the control sequence, run by the tree
/// planners between growth phases (the `improve<TrajectoryOptimizer>` option of Dirt, Rrt and
/// RogueTree; `improve<ImproveInTurn<A, B>>` runs two improvers, e.g. with ControllerShortcut).
///
/// The plan is first expanded to one control per integration step. A round asks for a plan some
/// steps shorter: it keeps the first M < N controls (a prefix of a valid plan is valid, but ends
/// short of the goal) and runs iterative LQR (Li and Todorov 2004; Tassa, Mansard and Todorov
/// 2014 for the regularisation and the control box) on
///
///     J(u) = d(x_M)^2 + control_weight * sum_k ||u_k - u0_k||^2,
///
/// d the problem's goal distance and u0 the warm start, to pull the end into the goal region.
/// Derivatives are central finite differences of `system.step` (so any System whose State and
/// Control are fixed-size Eigen vectors qualifies: the planar vehicles, the car, Dynobench's
/// unicycle, the MuJoCo robots too, at 2 (n_x + n_u) engine steps per plan step and iteration,
/// which is why the program keeps those to the derivative-free ControllerShortcut). A round runs
/// to its end: it is not interrupted by the planner's budget. Controls are
/// projected onto the system's admissible set (`admissible_control(x, u)` when the system has it,
/// so that velocity constraints hold by construction; else `clamp_control`), and the line search
/// accepts a trial only when every state of it passes the planner's own propagator (collision and
/// the system's state bounds, such as velocity constraints): every iterate is a valid trajectory,
/// the obstacles act as a hard constraint, and no signed distance is needed. The round succeeds
/// when a trial enters the goal region, where it ends (possibly earlier than M); the plan then has
/// fewer steps, hence a lower cost. Its cut adapts: halved after a failed round, grown after a
/// successful one.
///
/// Counting: the propagator's steps (line searches) are the planner's dynamics steps as always;
/// the finite differences (and expanding a plan to its steps) call system.step directly and are
/// counted in PlannerStats::improvement_derivative_steps. Time is never subtracted.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "rogue/base/angles.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/finite_differentiable.hpp"
#include "rogue/improvement/ilqr.hpp"
#include "rogue/improvement/shortcut.hpp"
#include "rogue/problem/budget.hpp"

namespace rogue {

/// The admissible control nearest u at state x: the system's `admissible_control(x, u)` when it
/// has one (controls that also keep the next state within its state bounds), else
/// `clamp_control(u)`.
template <class S>
typename S::Control project_control(const S& s, const typename S::State& x,
                                    const typename S::Control& u) {
  if constexpr (requires { s.admissible_control(x, u); })
    return s.admissible_control(x, u);
  else
    return s.clamp_control(u);
}

/// Which state components are angles (their differences wrap to (-pi, pi]): the system's
/// `angle_components()` when it has one, else none.
template <class S>
std::vector<int> angle_components_of(const S& s) {
  if constexpr (requires { s.angle_components(); }) {
    const auto a = s.angle_components();
    return std::vector<int>(a.begin(), a.end());
  } else {
    (void)s;
    return {};
  }
}

struct TrajectoryOptimizationParams {
  int rounds_on_solution = 3;            ///< rounds each time the tree finds a better solution
  std::uint64_t every_iterations = 500;  ///< and every this many iterations (0: never) ...
  int rounds_periodic = 1;               ///< ... this many
  int iterations = 30;                   ///< iLQR iterations per round
  double shrink = 0.1;  ///< a round's first cut: this fraction of the plan's steps (at least 1)
  /// Weight of the proximal term ||u - u0||^2 (u0: the round's warm start), relative to d^2.
  double control_weight = 1e-4;
  double finite_difference = 1e-6;  ///< central-difference step on states and controls
  double max_regularization = 1e8;  ///< a round gives up when the Levenberg-Marquardt mu passes it
};

namespace detail {
/// The trajectory optimisers' schedule, from their params' round counts; throws
/// std::invalid_argument(message) when one of those or of the params' `other_counts` is negative.
template <class Params>
RoundSchedule optimizer_rounds(const Params& params, std::initializer_list<int> other_counts,
                               const char* message) {
  check_counts({params.rounds_on_solution, params.rounds_periodic}, message);
  check_counts(other_counts, message);
  return {params.rounds_on_solution, params.every_iterations, params.rounds_periodic};
}
}  // namespace detail

template <class S>
class TrajectoryOptimizer : private RoundSchedule {
  using Iteration = detail::IlqrIteration<S, typename S::Control>;
  using Trajectory = typename Iteration::Trajectory;

 public:
  using State = typename Iteration::State;
  using Control = typename S::Control;
  /// The policy's `attempts(new_solution, iterations)`: how many to run now, by the params'
  /// counts.
  using RoundSchedule::attempts;

  /// Throws std::invalid_argument for a negative count, a cut outside (0, 1), or a weight or
  /// finite-difference step out of range.
  explicit TrajectoryOptimizer(const S& system, TrajectoryOptimizationParams params = {})
      : RoundSchedule(detail::optimizer_rounds(
            params, {params.iterations}, "TrajectoryOptimizationParams: counts must be >= 0")),
        params_(params),
        iteration_(angle_components_of(system), params.finite_difference,
                   params.max_regularization),
        cut_(params.shrink) {
    if (!(params_.shrink > 0 && params_.shrink < 1))
      throw std::invalid_argument("TrajectoryOptimizationParams.shrink must be in (0, 1)");
    if (!(params_.control_weight >= 0))
      throw std::invalid_argument("TrajectoryOptimizationParams.control_weight must be >= 0");
    if (!(params_.finite_difference > 0))
      throw std::invalid_argument("TrajectoryOptimizationParams.finite_difference must be > 0");
  }

  /// Runs `attempts` rounds on `path` (a plan into the problem's goal region); returns whether
  /// any made it shorter. The path stays the propagator's, from the start.
  template <class ProblemT, class PropagatorT>
  bool improve(const ProblemT& problem, PropagatorT& propagator, Rng& /*rng*/,
               PlanPath<State, Control>& path, int attempts, PlannerStats& stats) {
    bool improved = false;
    for (int a = 0; a < attempts; ++a) {
      const int n = path.total_steps();
      const int cut = std::max(1, static_cast<int>(std::lround(cut_ * n)));
      if (n - cut < 1) break;
      ++stats.optimization_rounds;
      if (optimize(problem, propagator, path, n - cut, stats)) {
        ++stats.optimizations_accepted;
        improved = true;
        cut_ = std::min(params_.shrink, 2 * cut_);
      } else {
        cut_ /= 2;
        if (cut_ * n < 0.5) {  // not even one step shorter: start over with the full cut next time
          cut_ = params_.shrink;
          break;
        }
      }
    }
    return improved;
  }

  /// One round: iLQR on the first `horizon` controls of `path` toward the goal region; replaces
  /// path when a trial enters the goal (at most `horizon` steps) and returns true.
  template <class ProblemT, class PropagatorT>
  bool optimize(const ProblemT& problem, PropagatorT& propagator, PlanPath<State, Control>& path,
                int horizon, PlannerStats& stats) {
    const auto& system = problem.system;
    const double dt = system.time_step();
    Trajectory t;
    t.x.push_back(path.states.front());
    for (const auto& seg : path.segments)
      for (int k = 0; k < seg.steps && static_cast<int>(t.u.size()) < horizon; ++k) {
        t.u.push_back(seg.control);
        t.x.push_back(system.step(t.x.back(), seg.control, dt));
        ++stats.improvement_derivative_steps;
      }
    const std::vector<Control> u0 = t.u;
    const double w = params_.control_weight;
    auto project = [&](const State& x, const Control& v) { return project_control(system, x, v); };
    auto in_goal = [&](const State& x) { return problem.in_goal(x); };
    // J = d(x_M)^2 + w sum_k ||u_k - u0_k||^2: the goal weight is 1, no state term.
    auto cost = [&](const Trajectory& x) {
      const double d = problem.goal_distance(x.x.back());
      double c = d * d;
      for (std::size_t k = 0; k < x.u.size(); ++k) c += w * (x.u[k] - u0[k]).squaredNorm();
      return c;
    };
    auto backward = [&](double mu) {
      return iteration_.template backward<false>(
          problem, t, 1.0, 2 * w + mu,
          [&](const State& y, const Control& v) { return system.step(y, v, dt); },
          [&](std::size_t k, const Control& u) ->
          typename Iteration::ControlVec { return 2 * w * (u - u0[k]); },
          [](const State&, std::size_t, const auto&, const auto&) {}, project, stats);
    };
    // Every step through the planner's propagator, one integration step at a time.
    auto advance = [&](const State& x, const Control& u, State& next) {
      const auto r = propagator.apply_until(x, u, 1, in_goal);
      next = r.end;
      return r.valid && r.steps == 1;
    };
    auto forward = [&](double alpha, Trajectory& trial) {
      return iteration_.forward(t, alpha, project, advance, in_goal, trial);
    };
    if (!iteration_.run(t, params_.iterations, true, cost, backward, forward)) return false;
    adopt(t, path);
    return true;
  }

  const TrajectoryOptimizationParams& params() const { return params_; }
  /// The objective J of the last round: at its warm start, then after every accepted step (the
  /// last one that of the arrived trial when the round succeeded; that trial, cut where it
  /// entered the goal, has fewer terms).
  const std::vector<double>& last_objectives() const { return iteration_.objectives(); }

 private:
  /// The arrived trial as the new path, runs of equal controls merged into one segment.
  static void adopt(const Trajectory& t, PlanPath<State, Control>& path) {
    PlanPath<State, Control> next;
    next.states.push_back(t.x.front());
    next.steps.push_back(0);
    for (std::size_t k = 0; k < t.u.size(); ++k) next.push_step(t.u[k], t.x[k + 1]);
    next.unchanged_prefix = 0;
    path = std::move(next);
  }

  TrajectoryOptimizationParams params_;
  Iteration iteration_;
  double cut_;
};

/// Two improvers in turn, each with its own schedule: `attempts` asks both, `improve` runs the
/// first's attempts then the second's on the result.
template <class First, class Second>
class ImproveInTurn {
 public:
  ImproveInTurn(First first, Second second)
      : first_(std::move(first)), second_(std::move(second)) {}

  int attempts(bool new_solution, std::uint64_t iterations) {
    a_ = first_.attempts(new_solution, iterations);
    b_ = second_.attempts(new_solution, iterations);
    return a_ + b_;
  }

  template <class ProblemT, class PropagatorT, class Path>
  bool improve(const ProblemT& problem, PropagatorT& propagator, Rng& rng, Path& path,
               int /*attempts*/, PlannerStats& stats) {
    bool improved = a_ > 0 && first_.improve(problem, propagator, rng, path, a_, stats);
    if (b_ > 0) improved = second_.improve(problem, propagator, rng, path, b_, stats) || improved;
    return improved;
  }

  const First& first() const { return first_; }
  const Second& second() const { return second_; }

 private:
  First first_;
  Second second_;
  int a_ = 0, b_ = 0;
};

}  // namespace rogue
