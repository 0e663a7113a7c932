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
/// 2. **Back on the integration step**, through the planner's propagator, for up to
///    (1 + pull_in_slack) ceil(sum tau) steps: the free-time control at that time plus the gains
///    (before the box's clamping, which in a time-optimal trajectory would leave most steps
///    without feedback) on the difference to the free-time trajectory, projected.
/// 3. **Pull-in.** That rollout ends near the goal, off by the discretisation error; the same
///    iLQR with tau fixed at 1, warm-started from it and tracking the free-time trajectory at the
///    integration step's times (lighter), brings its end into the goal region.
///
/// A result with fewer steps than the plan is kept (and re-propagated by the planner). For every
/// FiniteDifferentiable system whose step() takes any dt up to its time step (the planar vehicles,
/// the car, Dynobench's unicycle). Counting: propagator steps are the planner's dynamics steps;
/// free-time rollouts and finite differences count in improvement_derivative_steps; rounds in
/// optimization_rounds / optimizations_accepted. Time is never subtracted.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "rogue/core/angles.hpp"
#include "rogue/core/finite.hpp"
#include "rogue/core/random.hpp"
#include "rogue/planners/budget.hpp"
#include "rogue/planners/ilqr.hpp"
#include "rogue/planners/shortcut.hpp"
#include "rogue/planners/trajectory_optimization.hpp"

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
};

template <class S>
class FreeTimeOptimizer {
 public:
  using State = typename S::State;
  using Control = typename S::Control;
  static constexpr int nx = S::State::SizeAtCompileTime;
  static constexpr int nu = S::Control::SizeAtCompileTime;

  /// Throws std::invalid_argument for a negative count, a time scale outside (0, 1), or a
  /// weight or finite-difference step out of range.
  explicit FreeTimeOptimizer(const S& system, FreeTimeOptimizationParams params = {})
      : params_(params), angles_(angle_components_of(system)) {
    if (params_.rounds_on_solution < 0 || params_.rounds_periodic < 0 || params_.iterations < 0 ||
        params_.pull_in_iterations < 0)
      throw std::invalid_argument("FreeTimeOptimizationParams: counts must be >= 0");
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
    for (int a : angles_)
      if (a < 0 || a >= nx) throw std::invalid_argument("angle component out of the state");
  }

  int attempts(bool new_solution, std::uint64_t iterations) const {
    if (new_solution) return params_.rounds_on_solution;
    if (params_.every_iterations > 0 && iterations % params_.every_iterations == 0)
      return params_.rounds_periodic;
    return 0;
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
      ++stats.optimization_rounds;
      if (!retime(problem, propagator, path, stats)) {
        failed_plan_ = path.segments;
        ++variant_;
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
    if (n < 2) return false;
    Trajectory t = expand(system, path, stats);
    if (!problem.in_goal(t.x.back())) return false;

    // 1. Free time.
    Stage free{.tau_low = params_.min_time_scale,
               .rho = params_.goal_weight,
               .track = params_.track_weight,
               .iterations = params_.iterations,
               .reference = t.x,
               .u0 = t.u};
    run(problem, propagator, free, t, stats);
    free_objectives_ = objectives_;
    double duration = 0;
    for (const auto& a : t.u) duration += a[nu];
    const int m = std::min(n - 1, static_cast<int>(std::ceil(duration - 1e-9)));
    if (m < 1 || !backward(problem, free, t, 1e-6, stats)) return false;

    // 2. Back on the integration step.
    PlanPath<State, Control> grid;
    std::vector<State> timed;  // t's states at the integration step's times
    const int horizon = std::min(n - 1, m + static_cast<int>(std::ceil(params_.pull_in_slack * m)));
    if (!follow_on_grid(problem, propagator, t, horizon, grid, timed)) {
      if (grid.total_steps() < horizon) return false;  // a state was invalid
      // 3. Pull-in.
      Trajectory g = expand(system, grid, stats);
      Stage pull{.tau_low = 1.0,
                 .rho = 100 * params_.goal_weight,
                 .track = params_.pull_in_track_weight *
                          kPullInVariants[variant_ % kPullInVariants.size()],
                 .iterations = params_.pull_in_iterations,
                 .reference = timed,
                 .u0 = g.u,
                 .stop_in_goal = true};
      if (!run(problem, propagator, pull, g, stats)) return false;
      grid = as_path(g);
    }
    if (grid.total_steps() >= n) return false;
    path = std::move(grid);
    return true;
  }

  const FreeTimeOptimizationParams& params() const { return params_; }
  /// The free-time stage's objective J in the last round: at its warm start, then after every
  /// accepted iLQR step (strictly decreasing).
  const std::vector<double>& last_objectives() const { return free_objectives_; }

 private:
  static constexpr int na = nu + 1;  ///< the control and the step's time scale
  using AugControl = Eigen::Matrix<double, na, 1>;
  using StateVec = Eigen::Matrix<double, nx, 1>;
  using A = Eigen::Matrix<double, nx, nx>;
  using B = Eigen::Matrix<double, nx, na>;
  using Gain = Eigen::Matrix<double, na, nx>;

  struct Trajectory {
    std::vector<State> x;  ///< x[0] the start, x[k + 1] after u[k] held tau_k dt
    std::vector<AugControl> u;
    double cost = 0;
  };
  /// One iLQR stage: its time-scale box [tau_low, 1], goal weight rho, tracking weight,
  /// reference and warm start.
  struct Stage {
    double tau_low = 1.0, rho = 1.0, track = 0.0;
    int iterations = 0;
    std::vector<State> reference;
    std::vector<AugControl> u0;
    bool stop_in_goal = false;  ///< the pull-in: a trial entering the goal region ends it
  };
  enum class Rollout { valid, invalid, arrived };

  static AugControl augment(const Control& u, double tau) {
    AugControl a;
    a.template head<nu>() = u;
    a[nu] = tau;
    return a;
  }
  static Control control_of(const AugControl& a) { return Control(a.template head<nu>()); }

  StateVec difference(const State& a, const State& b) const {
    return detail::state_difference<nx>(a, b, angles_);
  }

  /// The admissible augmented control nearest a at x: the system's projection of the control
  /// (velocity bounds met over a full step are met over a shorter one, which moves the
  /// velocities less), the time scale clamped to the stage's box.
  AugControl project(const S& system, const Stage& stage, const State& x,
                     const AugControl& a) const {
    return augment(project_control(system, x, control_of(a)),
                   std::clamp(a[nu], stage.tau_low, 1.0));
  }

  /// The stage's tracking weight times the squared config distance of x to its reference k.
  double track(const S& system, const Stage& stage, const State& x, std::size_t k) const {
    const double d =
        system.config_metric().distance(system.to_config(x), system.to_config(stage.reference[k]));
    return stage.track * d * d;
  }
  /// Adds the tracking term's gradient and Hessian at state k to a value function's.
  void add_track(const S& system, const Stage& stage, const State& x, std::size_t k, StateVec& vx,
                 A& vxx) const {
    if (!(stage.track > 0)) return;
    auto f = [&](const State& y) { return track(system, stage, y, k); };
    constexpr double h = 1e-4;  // the term is smooth (a weighted squared distance)
    vx += detail::numeric_gradient<nx>(f, x, h);
    vxx += detail::numeric_hessian<nx>(f, x, h);
  }

  template <class ProblemT>
  double cost(const ProblemT& problem, const Stage& stage, const Trajectory& t) const {
    const double d = problem.goal_distance(t.x.back());
    double c = stage.rho * d * d;
    for (std::size_t k = 0; k < t.u.size(); ++k)
      c += t.u[k][nu] + track(problem.system, stage, t.x[k + 1], k + 1) +
           params_.control_weight *
               (t.u[k].template head<nu>() - stage.u0[k].template head<nu>()).squaredNorm();
    return c;
  }

  /// Iterates the stage on t (its warm start); returns whether a trial arrived in the goal
  /// region (only with stop_in_goal; t is then that trial). objectives_ records J.
  template <class ProblemT, class PropagatorT>
  bool run(const ProblemT& problem, PropagatorT& propagator, const Stage& stage, Trajectory& t,
           PlannerStats& stats) {
    t.cost = cost(problem, stage, t);
    objectives_.assign(1, t.cost);
    double mu = 1e-6;
    for (int it = 0; it < stage.iterations; ++it) {
      if (!backward(problem, stage, t, mu, stats)) {
        if ((mu *= 10) > params_.max_regularization) return false;
        continue;
      }
      bool accepted = false;
      for (double alpha = 1.0; alpha > 1e-3; alpha *= 0.5) {
        Trajectory trial;
        const Rollout r = forward(problem, propagator, stage, t, alpha, trial, stats);
        if (r == Rollout::invalid) continue;
        trial.cost = cost(problem, stage, trial);
        if (r == Rollout::arrived && stage.stop_in_goal) {
          t = std::move(trial);
          return true;
        }
        if (trial.cost < t.cost) {
          t = std::move(trial);
          objectives_.push_back(t.cost);
          accepted = true;
          break;
        }
      }
      if (accepted)
        mu = std::max(1e-9, mu / 4);
      else if ((mu *= 10) > params_.max_regularization)
        return false;
    }
    return false;
  }

  /// The feedback gains of one iLQR step into k_, K_; false when Q_uu is not positive definite.
  template <class ProblemT>
  bool backward(const ProblemT& problem, const Stage& stage, const Trajectory& t, double mu,
                PlannerStats& stats) {
    const auto& system = problem.system;
    const double dt = system.time_step(), h = params_.finite_difference;
    const std::size_t n = t.u.size();
    // Terminal cost rho d^2: gradient 2 rho d grad(d), Gauss-Newton Hessian 2 rho grad(d)^2.
    const State& xn = t.x.back();
    const double d = problem.goal_distance(xn);
    const StateVec gd = detail::numeric_gradient<nx>(
        [&](const State& y) { return problem.goal_distance(y); }, xn, h);
    StateVec vx = 2 * stage.rho * d * gd;
    A vxx = 2 * stage.rho * gd * gd.transpose();
    add_track(system, stage, xn, n, vx, vxx);
    k_.resize(n);
    K_.resize(n);
    feedback_.resize(n);
    const double w = params_.control_weight;
    auto step = [&](const State& y, const AugControl& a) {
      return system.step(y, control_of(a), a[nu] * dt);
    };
    auto diff = [&](const State& a, const State& b) { return difference(a, b); };
    for (std::size_t kk = n; kk-- > 0;) {
      const State& x = t.x[kk];
      const AugControl& u = t.u[kk];
      A fx;
      B fu;
      detail::step_jacobians<nx, na>(step, diff, x, u, h, fx, fu);
      stats.improvement_derivative_steps += 2 * (nx + na);
      AugControl lu;
      lu.template head<nu>() = 2 * w * (control_of(u) - control_of(stage.u0[kk]));
      lu[nu] = 1.0;  // d(sum tau)/d tau_k
      auto proj = [&](const AugControl& a) { return project(system, stage, x, a); };
      if (!detail::riccati_step<nx, na, true>(fx, fu, lu, 2 * w + mu, u, proj, vx, vxx, k_[kk],
                                              K_[kk], &feedback_[kk]))
        return false;
      if (kk > 0) add_track(system, stage, x, kk, vx, vxx);
    }
    return true;
  }

  /// The trial (u, tau) = project(u + alpha k + K dx), checked state by state: through the
  /// propagator when tau is 1 (the pull-in: its own checks, motion included), else by its state
  /// check. Ends where it enters the goal region (arrived).
  template <class ProblemT, class PropagatorT>
  Rollout forward(const ProblemT& problem, PropagatorT& propagator, const Stage& stage,
                  const Trajectory& t, double alpha, Trajectory& trial, PlannerStats& stats) const {
    const auto& system = problem.system;
    const double dt = system.time_step();
    auto in_goal = [&](const State& x) { return problem.in_goal(x); };
    trial.x.assign(1, t.x.front());
    trial.u.clear();
    for (std::size_t k = 0; k < t.u.size(); ++k) {
      const State& x = trial.x.back();
      const AugControl a = project(
          system, stage, x, AugControl(t.u[k] + alpha * k_[k] + K_[k] * difference(x, t.x[k])));
      State next;
      if (a[nu] == 1.0) {
        const auto r = propagator.apply_until(x, control_of(a), 1, in_goal);
        if (!r.valid || r.steps != 1) return Rollout::invalid;
        next = r.end;
      } else {
        next = system.step(x, control_of(a), a[nu] * dt);
        ++stats.improvement_derivative_steps;
        if (!propagator.is_valid(next)) return Rollout::invalid;
      }
      trial.u.push_back(a);
      trial.x.push_back(next);
      if (in_goal(next)) return Rollout::arrived;
    }
    return Rollout::valid;
  }

  /// Follows the free-time trajectory t on the integration step through the propagator for at
  /// most `steps` steps: step j holds t's control active at time j dt plus the gains' feedback
  /// on the difference to t's state then (interpolated within its step), projected. Returns
  /// true on entering the goal region; `out` is the checked part (shorter than `steps` when a
  /// state was invalid).
  template <class ProblemT, class PropagatorT>
  bool follow_on_grid(const ProblemT& problem, PropagatorT& propagator, const Trajectory& t,
                      int steps, PlanPath<State, Control>& out, std::vector<State>& timed) const {
    const auto& system = problem.system;
    auto in_goal = [&](const State& x) { return problem.in_goal(x); };
    out.clear();
    out.states.push_back(t.x.front());
    out.steps.push_back(0);
    std::size_t k = 0;
    double begin_k = 0;     // when step k of t begins, in integration steps
    auto at = [&](int j) {  // t's state at time j dt, interpolated within its step
      while (k + 1 < t.u.size() && begin_k + t.u[k][nu] <= j) begin_k += t.u[k++][nu];
      const double s = std::clamp((j - begin_k) / t.u[k][nu], 0.0, 1.0);
      return State(t.x[k] + s * difference(t.x[k + 1], t.x[k]));
    };
    timed.assign(1, t.x.front());
    for (int j = 1; j <= steps; ++j) timed.push_back(at(j));
    k = 0;
    begin_k = 0;
    for (int j = 0; j < steps; ++j) {
      const State ref = at(j);
      const State& x = out.states.back();
      const Control u = project_control(
          system, x, control_of(AugControl(t.u[k] + feedback_[k] * difference(x, ref))));
      const auto r = propagator.apply_until(x, u, 1, in_goal);
      if (!r.valid || r.steps != 1) return false;
      out.push_step(u, r.end);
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
        t.u.push_back(augment(seg.control, 1.0));
        t.x.push_back(system.step(t.x.back(), seg.control, system.time_step()));
        ++stats.improvement_derivative_steps;
      }
    return t;
  }
  static PlanPath<State, Control> as_path(const Trajectory& t) {
    PlanPath<State, Control> p;
    p.states.push_back(t.x.front());
    p.steps.push_back(0);
    for (std::size_t k = 0; k < t.u.size(); ++k) p.push_step(control_of(t.u[k]), t.x[k + 1]);
    return p;
  }

  FreeTimeOptimizationParams params_;
  std::vector<int> angles_;
  std::vector<double> objectives_, free_objectives_;
  std::vector<Segment<Control>> failed_plan_;  ///< the plan the last round kept nothing of
  std::size_t variant_ = 0;                    ///< the pull-in variant of the next round
  std::vector<AugControl> k_;
  std::vector<Gain> K_;
  std::vector<Gain> feedback_;  ///< the gains before the box's clamping, for following
};

}  // namespace rogue
