#pragma once
/// \file
/// Plan improvement by free-time trajectory optimisation: the speed profile along the plan as a
/// whole, not only its tail (the `improve<FreeTimeOptimizer<S>>` option of Dirt, Rrt and
/// RogueTree; `improve<ImproveInTurn<...>>` combines it with the others).
///
/// TrajectoryOptimizer keeps the integration step and asks for fewer steps, so each of its rounds
/// must absorb a cut at the plan's end. A plan that is slow everywhere (it reaches top speed late,
/// dips between controller decisions, creeps into a goal at rest) needs every step shortened a
/// little instead. Free time does that, as trajectory optimisers with a time variable do (for
/// example Dynoplan's, Ortiz-Haro et al. 2023). A round has three stages:
///
/// 1. **Free time.** The plan, expanded to one control per integration step, gives each step k
///    its own duration tau_k dt, tau_k in [min_time_scale, 1] (never longer than the integration
///    step, so consecutive states are at most as far apart as the propagator's). iLQR on the
///    augmented control (u_k, tau_k), x_{k+1} = step(x_k, u_k, tau_k dt), minimises
///
///        J = sum_k tau_k + goal_weight d(x_N)^2 + track_weight sum_k D(x_k, r_k)^2
///            + control_weight sum_k ||u_k - u0_k||^2,
///
///    the duration in integration steps, a pull toward the goal (d the problem's goal distance),
///    a tracking term (D the system's config metric, r_k the plan's k-th state: each step should
///    reach the same place, sooner) and a proximal term. The tracking term is what makes the
///    feedback gains hold the trajectory near the plan, which is known to be collision-free;
///    without it a terminal cost leaves the middle of a long plan free to swing into obstacles.
///    A trial counts only when every state passes the propagator's state check; it ends where it
///    enters the goal region.
/// 2. **Back on the integration step.** The result is followed on the integration step through
///    the planner's propagator for up to (1 + pull_in_slack) ceil(sum_k tau_k) steps, with the
///    last iLQR gains (before the control box's clamping, which in a time-optimal trajectory
///    would leave most steps without feedback) acting on the difference to the free-time
///    trajectory at the same time, the control then projected.
/// 3. **Pull-in.** That rollout ends near the goal but, by the discretisation error, usually not
///    in it; the same iLQR with every tau fixed at 1, warm-started from the rollout and tracking
///    the free-time trajectory at the integration step's times (lighter), pulls its end into the
///    goal region through the propagator: a trial that enters it ends the round.
///
/// The round keeps the result when it arrives in fewer integration steps than the plan had. Like
/// every improvement, the planner then re-propagates it from the start before adopting it.
///
/// For every FiniteDifferentiable system whose step() takes any dt up to its time step (the
/// planar vehicles, the car, Dynobench's unicycle). Counting: the propagator's steps (stages 2
/// and 3) are the planner's dynamics steps; the free-time rollouts and the finite differences
/// call system.step directly and are counted in PlannerStats::improvement_derivative_steps;
/// rounds in optimization_rounds and optimizations_accepted, with TrajectoryOptimizer's. Time is
/// never subtracted.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "rogue/core/angles.hpp"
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
    if (!(params_.min_time_scale > 0 && params_.min_time_scale < 1))
      throw std::invalid_argument("FreeTimeOptimizationParams.min_time_scale must be in (0, 1)");
    if (!(params_.goal_weight > 0) || !std::isfinite(params_.goal_weight))
      throw std::invalid_argument("FreeTimeOptimizationParams.goal_weight must be > 0");
    if (!(params_.track_weight >= 0) || !std::isfinite(params_.track_weight))
      throw std::invalid_argument("FreeTimeOptimizationParams.track_weight must be >= 0");
    if (!(params_.pull_in_track_weight >= 0) || !std::isfinite(params_.pull_in_track_weight))
      throw std::invalid_argument("FreeTimeOptimizationParams.pull_in_track_weight must be >= 0");
    if (!(params_.pull_in_slack >= 0) || !std::isfinite(params_.pull_in_slack))
      throw std::invalid_argument("FreeTimeOptimizationParams.pull_in_slack must be >= 0");
    if (!(params_.control_weight >= 0))
      throw std::invalid_argument("FreeTimeOptimizationParams.control_weight must be >= 0");
    if (!(params_.finite_difference > 0))
      throw std::invalid_argument("FreeTimeOptimizationParams.finite_difference must be > 0");
    for (int a : angles_)
      if (a < 0 || a >= nx) throw std::invalid_argument("angle component out of the state");
  }

  int attempts(bool new_solution, std::uint64_t iterations) const {
    if (new_solution) return params_.rounds_on_solution;
    if (params_.every_iterations > 0 && iterations % params_.every_iterations == 0)
      return params_.rounds_periodic;
    return 0;
  }

  /// Runs up to `attempts` rounds on `path` (a plan into the problem's goal region), stopping at
  /// the first that keeps nothing; returns whether any made it shorter. The path stays the
  /// propagator's, from the start. A round is deterministic, so after one kept nothing the next
  /// round on the same plan pulls in with the next of kPullInVariants (whether the pull-in
  /// reaches the goal depends on it, and no one weight wins on every plan), and a plan on which
  /// every variant kept nothing is not tried again until it changes.
  template <class ProblemT, class PropagatorT>
  bool improve(const ProblemT& problem, PropagatorT& propagator, Rng& /*rng*/,
               PlanPath<State, Control>& path, int attempts, PlannerStats& stats) {
    bool improved = false;
    for (int a = 0; a < attempts; ++a) {
      if (!same_plan(path.segments, failed_plan_)) variant_ = 0;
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

  /// One round (the three stages above, the pull-in with the current variant): replaces `path`
  /// by a plan into the goal region with fewer integration steps and returns true, or leaves it
  /// and returns false.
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
      // 3. Pull-in, tracking the rollout.
      Trajectory g = expand(system, grid, stats);
      Stage pull{.tau_low = 1.0,
                 .rho = 100 * params_.goal_weight,
                 .track = params_.pull_in_track_weight * kPullInVariants[variant_],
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
  /// One iLQR stage: its time-scale box [tau_low, 1], goal weight, reference and warm start.
  struct Stage {
    double tau_low = 1.0;
    double rho = 1.0;
    double track = 0.0;  ///< tracking weight
    int iterations = 0;
    std::vector<State> reference;
    std::vector<AugControl> u0;
    /// The pull-in: a trial that enters the goal region ends the stage successfully.
    bool stop_in_goal = false;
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
    StateVec d = a - b;
    for (int i : angles_) d[i] = wrap_angle(d[i]);
    return d;
  }

  /// The admissible augmented control nearest a at x: the system's projection of the control
  /// (velocity bounds met over a full step are met over a shorter one, which moves the
  /// velocities less), the time scale clamped to the stage's box.
  AugControl project(const S& system, const Stage& stage, const State& x,
                     const AugControl& a) const {
    return augment(project_control(system, x, control_of(a)),
                   std::clamp(a[nu], stage.tau_low, 1.0));
  }

  /// track_weight times the squared config-metric distance of x to the stage's reference k.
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
      push_step(out, u, r.end);
      if (in_goal(r.end)) return true;
    }
    return false;
  }

  /// Appends one integration step, merging runs of equal controls into one segment.
  static void push_step(PlanPath<State, Control>& path, const Control& u, const State& end) {
    if (!path.segments.empty() && path.segments.back().control == u) {
      ++path.segments.back().steps;
      ++path.steps.back();
      path.states.back() = end;
    } else {
      path.push({u, 1}, end);
    }
  }
  static bool same_plan(const std::vector<Segment<Control>>& a,
                        const std::vector<Segment<Control>>& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](auto& x, auto& y) {
             return x.steps == y.steps && x.control == y.control;
           });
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
    for (std::size_t k = 0; k < t.u.size(); ++k) push_step(p, control_of(t.u[k]), t.x[k + 1]);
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
