#pragma once
/// \file
/// Plan improvement by free-time trajectory optimisation: the speed profile along the plan as a
/// whole, not only its tail (the `improve<FreeTimeOptimizer<S>>` option of Dirt, Rrt and
/// RogueTree; `improve<ImproveInTurn<...>>` combines it with the others).
///
/// TrajectoryOptimizer keeps the integration step and cuts the plan's tail, so each round must
/// absorb the cut at the end. A plan that is slow everywhere (top speed reached late, dips between
/// controller decisions, a creep into a goal at rest) needs every step a little shorter instead,
/// as optimisers with a time variable do (e.g. Dynoplan's, Ortiz-Haro et al. 2023). A round:
///
/// 1. **Free time.** Step k of the expanded plan lasts tau_k dt, tau_k in [min_time_scale, 1]
///    (never longer than the integration step, so states are at most as far apart as the
///    propagator's). iLQR on the augmented control (u_k, tau_k), x_{k+1} = step(x_k, u_k, tau_k
///    dt), minimises
///        J = sum_k tau_k + goal_weight d(x_N)^2 + track_weight sum_k D(x_k, r_k)^2
///            + control_weight sum_k ||u_k - u0_k||^2
///    (d the goal distance, D the config metric, r_k the plan's k-th state: each step reaches the
///    same place, sooner). The tracking term makes the gains hold the trajectory near the plan,
///    known to be collision-free; with a terminal cost alone the middle of a long plan swings
///    into obstacles. Trials must pass the propagator's state check; they end in the goal region.
/// 2. **Back on the integration step**, through the planner's propagator, for up to m +
///    ceil(pull_in_slack m) steps, m = ceil(sum tau) (at most the plan's steps less one): the
///    free-time control at that time plus the gains on the difference to the free-time
///    trajectory, projected. The gains are the joint (u, tau) Newton gains' control rows, taken
///    before the box's clamping: in a time-optimal trajectory most controls sit on their bounds,
///    and the clamped gains would leave those steps open-loop.
/// 3. **Pull-in.** That rollout ends near the goal, off by the discretisation error; the same
///    iLQR with tau fixed at 1, warm-started from it and tracking the free-time trajectory at the
///    integration step's times (lighter), brings its end into the goal region.
///
/// A result with fewer steps than the plan is kept (and re-propagated by the planner). For every
/// FiniteDifferentiable system whose step() takes any dt up to its time step (the planar vehicles,
/// the car, Dynobench's unicycle). Counting: steps through the propagator (trial steps at
/// tau = 1, stage 2, the pull-in) are the planner's dynamics steps; the other free-time steps and
/// the finite differences count in improvement_derivative_steps; rounds in optimization_rounds /
/// optimizations_accepted (with TrajectoryOptimizer's). Time is never subtracted.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "rogue/base/angles.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/base/random.hpp"
#include "rogue/improvement/shortcut.hpp"
#include "rogue/improvement/time_scaled_ilqr.hpp"
#include "rogue/improvement/trajectory_optimization.hpp"
#include "rogue/problem/budget.hpp"

namespace rogue {

struct FreeTimeOptimizationParams {
  int rounds_on_solution = 1;            ///< rounds each time the tree finds a better solution
  std::uint64_t every_iterations = 500;  ///< and every this many iterations (0: never) ...
  int rounds_periodic = 1;               ///< ... this many
  int iterations = 100;                  ///< iLQR iterations of the free-time stage
  int pull_in_iterations = 100;          ///< and of the pull-in
  double min_time_scale = 0.5;           ///< a step's duration may shrink to this fraction, (0, 1)
  /// Weight of d(x_N)^2 in the free-time stage, in integration steps per squared goal distance:
  /// large, so that the end stays near the goal while the steps shrink. The pull-in uses 100x.
  double goal_weight = 1e4;
  /// Weight of the squared config-metric distance of each state to its reference, per step: in
  /// the free-time stage (reference: the plan) ...
  double track_weight = 1.0;
  /// ... and in the pull-in (reference: the free-time result at the integration step's times),
  /// lighter, so that the end can leave it for the goal.
  double pull_in_track_weight = 0.1;
  /// The pull-in may take this fraction more steps than the free-time result's duration (the
  /// discretisation error mostly needs a little longer to stop in the goal).
  double pull_in_slack = 0.05;
  double control_weight = 1e-4;     ///< of ||u - u0||^2 (u0: the stage's warm start)
  double finite_difference = 1e-6;  ///< central-difference step on states and controls
  double max_regularization = 1e8;  ///< a stage gives up when the Levenberg-Marquardt mu passes it
  /// When > 0, the rounds' own steps (free-time rollouts, finite differences) stay within this
  /// multiple of the propagator's dynamics steps: a round waits while they exceed it, so that
  /// the first plans' costly rounds do not hold back the tree's early improvements (steps, not
  /// seconds: runs capped by iterations stay deterministic). 0, the default, sets no limit: on
  /// Dynobench's bugtrap and park 1 gave better costs at 1 s and worse ones at 20 s
  /// (docs/plan_quality.md).
  double work_share = 0.0;
};

template <class S>
class FreeTimeOptimizer : private RoundSchedule {
  using Ilqr = detail::TimeScaledIlqr<S>;
  static constexpr int nu = S::Control::SizeAtCompileTime;  // t.u[k][nu]: step k's time scale

 public:
  using State = typename Ilqr::State;
  using Control = typename Ilqr::Control;
  /// The policy's `attempts(new_solution, iterations)`: how many to run now, by the params'
  /// counts.
  using RoundSchedule::attempts;

  /// Throws std::invalid_argument for a negative count, a time scale outside (0, 1), or a
  /// weight or finite-difference step out of range.
  explicit FreeTimeOptimizer(const S& system, FreeTimeOptimizationParams params = {})
      : RoundSchedule(detail::optimizer_rounds(params,
                                               {params.iterations, params.pull_in_iterations},
                                               "FreeTimeOptimizationParams: counts must be >= 0")),
        params_(params),
        ilqr_(angle_components_of(system), params.control_weight, params.finite_difference,
              params.max_regularization) {
    const std::string p = "FreeTimeOptimizationParams.";
    checked(params_.min_time_scale,
            {.min = 0, .max = 1, .min_exclusive = true, .max_exclusive = true},
            p + "min_time_scale");
    checked(params_.goal_weight, kPositive, p + "goal_weight");
    checked(params_.track_weight, kNonNegative, p + "track_weight");
    checked(params_.pull_in_track_weight, kNonNegative, p + "pull_in_track_weight");
    checked(params_.pull_in_slack, kNonNegative, p + "pull_in_slack");
    checked(params_.control_weight, kNonNegative, p + "control_weight");
    checked(params_.finite_difference, kPositive, p + "finite_difference");
    checked(params_.work_share, kNonNegative, p + "work_share");
  }

  /// Runs up to `attempts` rounds on `path` (a plan into the goal region), stopping at the first
  /// that keeps nothing; returns whether any made it shorter. Rounds are deterministic: after a
  /// failed one, the next on the same plan pulls in with the next of kPullInVariants (no one
  /// weight wins on every plan), and a plan every variant failed on waits until it changes.
  template <class ProblemT, class PropagatorT>
  bool improve(const ProblemT& problem, PropagatorT& propagator, Rng& /*rng*/,
               PlanPath<State, Control>& path, int attempts, PlannerStats& stats) {
    bool improved = false;
    for (int a = 0; a < attempts; ++a) {
      if (path.segments != failed_plan_) variant_ = 0;
      if (variant_ >= kPullInVariants.size()) break;
      // The tree's own steps: the propagator's, less those of the rounds (trials at tau = 1, the
      // rollout on the integration step and the pull-in go through it).
      const auto tree_steps = static_cast<double>(propagator.dynamics_steps() - round_steps_);
      if (params_.work_share > 0 && static_cast<double>(work_) > params_.work_share * tree_steps)
        break;
      ++stats.optimization_rounds;
      const std::uint64_t derivative0 = stats.improvement_derivative_steps;
      const std::uint64_t propagated0 = propagator.dynamics_steps();
      const bool kept = retime(problem, propagator, path, stats);
      round_steps_ += propagator.dynamics_steps() - propagated0;
      work_ += stats.improvement_derivative_steps - derivative0 +
               (propagator.dynamics_steps() - propagated0);
      if (!kept) {
        failed_plan_ = path.segments;
        // Only the pull-in depends on the variant: a round that failed before it fails again.
        variant_ = reached_pull_in_ ? variant_ + 1 : kPullInVariants.size();
        break;
      }
      ++stats.optimizations_accepted;
      improved = true;
    }
    return improved;
  }

  /// The pull-in's tracking weight is pull_in_track_weight times one of these, in turn.
  static constexpr std::array<double, 4> kPullInVariants{1.0, 0.0, 10.0, 0.1};

  /// One round (the stages above; the current pull-in variant): replaces `path` by a plan into
  /// the goal region with fewer integration steps and returns true, or leaves it.
  template <class ProblemT, class PropagatorT>
  bool retime(const ProblemT& problem, PropagatorT& propagator, PlanPath<State, Control>& path,
              PlannerStats& stats) {
    const auto& system = problem.system;
    const int n = path.total_steps();
    reached_pull_in_ = false;
    if (n < 2) return false;
    Trajectory t = expand(system, path, stats);
    if (!problem.in_goal(t.x.back())) return false;

    // 1. Free time.
    Stage free_stage{.tau_low = params_.min_time_scale,
                     .rho = params_.goal_weight,
                     .track = params_.track_weight,
                     .iterations = params_.iterations,
                     .reference = t.x,
                     .u0 = t.u};
    ilqr_.run(problem, propagator, free_stage, t, stats);
    free_objectives_ = ilqr_.objectives();
    double duration = 0;
    for (const auto& a : t.u) duration += a[nu];
    const int m = std::min(n - 1, static_cast<int>(std::ceil(duration - 1e-9)));
    if (m < 1 || !ilqr_.backward(problem, free_stage, t, 1e-6, stats)) return false;

    // 2. Back on the integration step.
    Trajectory grid;           // tau = 1 throughout
    std::vector<State> timed;  // t's states at the integration step's times
    const int horizon = std::min(n - 1, m + static_cast<int>(std::ceil(params_.pull_in_slack * m)));
    if (!follow_on_grid(problem, propagator, t, horizon, grid, timed)) {
      if (static_cast<int>(grid.u.size()) < horizon) return false;  // a state was invalid
      // 3. Pull-in.
      reached_pull_in_ = true;
      Stage pull{.tau_low = 1.0,
                 .rho = 100 * params_.goal_weight,
                 .track = params_.pull_in_track_weight *
                          kPullInVariants[variant_ % kPullInVariants.size()],
                 .iterations = params_.pull_in_iterations,
                 .reference = timed,
                 .u0 = grid.u,
                 .stop_in_goal = true};
      if (!ilqr_.run(problem, propagator, pull, grid, stats)) return false;
    }
    if (static_cast<int>(grid.u.size()) >= n) return false;
    path = as_path(grid);
    return true;
  }

  const FreeTimeOptimizationParams& params() const { return params_; }
  /// The free-time stage's objective J in the last round: at its warm start, then after every
  /// accepted iLQR step (strictly decreasing).
  const std::vector<double>& last_objectives() const { return free_objectives_; }

 private:
  using Trajectory = typename Ilqr::Trajectory;
  using Stage = typename Ilqr::Stage;
  using AugControl = typename Ilqr::AugControl;

  /// Follows the free-time trajectory t on the integration step through the propagator for at
  /// most `steps` steps: step j holds t's control active at time j dt plus the gains' feedback
  /// on the difference to t's state then (interpolated within its step), projected. Returns
  /// true on entering the goal region; `out` (tau = 1) is the checked part (shorter than `steps`
  /// when a state was invalid).
  template <class ProblemT, class PropagatorT>
  bool follow_on_grid(const ProblemT& problem, PropagatorT& propagator, const Trajectory& t,
                      int steps, Trajectory& out, std::vector<State>& timed) const {
    const auto& system = problem.system;
    auto in_goal = [&](const State& x) { return problem.in_goal(x); };
    out.x.assign(1, t.x.front());
    out.u.clear();
    std::size_t k = 0;
    double begin_k = 0;     // when step k of t begins, in integration steps
    auto at = [&](int j) {  // t's state at time j dt, interpolated within its step
      while (k + 1 < t.u.size() && begin_k + t.u[k][nu] <= j) begin_k += t.u[k++][nu];
      const double s = std::clamp((j - begin_k) / t.u[k][nu], 0.0, 1.0);
      return State(t.x[k] + s * ilqr_.difference(t.x[k + 1], t.x[k]));
    };
    std::vector<std::size_t> active;  // the step of t active at time j dt
    timed.clear();
    for (int j = 0; j <= steps; ++j) {
      timed.push_back(at(j));
      active.push_back(k);
    }
    for (int j = 0; j < steps; ++j) {
      const State& ref = timed[static_cast<std::size_t>(j)];
      k = active[static_cast<std::size_t>(j)];
      const State& x = out.x.back();
      const Control u = project_control(
          system, x,
          Ilqr::control_of(AugControl(t.u[k] + ilqr_.feedback(k) * ilqr_.difference(x, ref))));
      const auto r = propagator.apply_until(x, u, 1, in_goal);
      if (!r.valid || r.steps != 1) return false;
      out.u.push_back(Ilqr::augment(u, 1.0));
      out.x.push_back(r.end);
      if (in_goal(r.end)) return true;
    }
    return false;
  }

  /// One augmented control (tau = 1) per integration step of the path, and the states.
  static Trajectory expand(const S& system, const PlanPath<State, Control>& path,
                           PlannerStats& stats) {
    Trajectory t;
    t.x.push_back(path.states.front());
    for (const auto& seg : path.segments)
      for (int k = 0; k < seg.steps; ++k) {
        t.u.push_back(Ilqr::augment(seg.control, 1.0));
        t.x.push_back(system.step(t.x.back(), seg.control, system.time_step()));
        ++stats.improvement_derivative_steps;
      }
    return t;
  }
  static PlanPath<State, Control> as_path(const Trajectory& t) {
    PlanPath<State, Control> p;
    p.states.push_back(t.x.front());
    p.steps.push_back(0);
    for (std::size_t k = 0; k < t.u.size(); ++k) p.push_step(Ilqr::control_of(t.u[k]), t.x[k + 1]);
    return p;
  }

  FreeTimeOptimizationParams params_;
  Ilqr ilqr_;
  std::vector<double> free_objectives_;
  std::vector<Segment<Control>> failed_plan_;  ///< the plan the last round kept nothing of
  std::size_t variant_ = 0;                    ///< the pull-in variant of the next round
  std::uint64_t work_ = 0;         ///< the rounds' steps so far, all kinds (see work_share)
  std::uint64_t round_steps_ = 0;  ///< ... of which through the propagator
  bool reached_pull_in_ = false;   ///< the last round got to its pull-in
};

}  // namespace rogue
