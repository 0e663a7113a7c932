#pragma once
/// \file
/// The engine of FreeTimeOptimizer (free_time_optimization.hpp): iLQR over the control augmented
/// by a time scale per step, (u_k, tau_k) with x_{k+1} = step(x_k, u_k, tau_k dt), on
///
///     J = sum_k tau_k + rho d(x_N)^2 + track sum_k D(x_k, r_k)^2 + w sum_k ||u_k - u0_k||^2
///
/// (d the problem's goal distance, D the system's config metric, r a reference trajectory), in
/// stages that differ by the box of tau (tau fixed at 1 is the integration step), the weights and
/// the reference. Trials are checked state by state (through the propagator at tau = 1) and end
/// where they enter the goal region. The iteration itself is TrajectoryOptimizer's
/// (detail::IlqrIteration, ilqr.hpp); this supplies the augmented control, its costs and checks.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "rogue/improvement/ilqr.hpp"
#include "rogue/improvement/trajectory_optimization.hpp"
#include "rogue/problem/budget.hpp"

namespace rogue::detail {

template <class S>
class TimeScaledIlqr {
  static constexpr int nu = S::Control::SizeAtCompileTime;

 public:
  using AugControl = Eigen::Matrix<double, nu + 1, 1>;  ///< the control and the step's time scale
  using Iteration = IlqrIteration<S, AugControl>;
  using State = typename Iteration::State;
  using Control = typename S::Control;
  using StateVec = typename Iteration::StateVec;
  using Gain = typename Iteration::Gain;
  using Hessian = Eigen::Matrix<double, Iteration::nx, Iteration::nx>;
  using Trajectory = typename Iteration::Trajectory;  ///< u[k] held tau_k dt
  using Rollout = typename Iteration::Rollout;
  /// One iLQR stage: its time-scale box [tau_low, 1], goal weight rho, tracking weight,
  /// reference and warm start.
  struct Stage {
    double tau_low = 1.0, rho = 1.0, track = 0.0;
    int iterations = 0;
    std::vector<State> reference;
    std::vector<AugControl> u0;
    bool stop_in_goal = false;  ///< the pull-in: a trial entering the goal region ends it
  };

  static AugControl augment(const Control& u, double tau) {
    AugControl a;
    a.template head<nu>() = u;
    a[nu] = tau;
    return a;
  }
  static Control control_of(const AugControl& a) { return Control(a.template head<nu>()); }

  StateVec difference(const State& a, const State& b) const { return iteration_.difference(a, b); }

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
                 Hessian& vxx) const {
    if (!(stage.track > 0)) return;
    auto f = [&](const State& y) { return track(system, stage, y, k); };
    constexpr double h = 1e-4;  // the term is smooth (a weighted squared distance)
    vx += detail::numeric_gradient<Iteration::nx>(f, x, h);
    vxx += detail::numeric_hessian<Iteration::nx>(f, x, h);
  }

  template <class ProblemT>
  double cost(const ProblemT& problem, const Stage& stage, const Trajectory& t) const {
    const double d = problem.goal_distance(t.x.back());
    double c = stage.rho * d * d;
    for (std::size_t k = 0; k < t.u.size(); ++k)
      c += t.u[k][nu] + track(problem.system, stage, t.x[k + 1], k + 1) +
           control_weight_ *
               (t.u[k].template head<nu>() - stage.u0[k].template head<nu>()).squaredNorm();
    return c;
  }

  /// Iterates the stage on t (its warm start); returns whether a trial arrived in the goal
  /// region (only with stop_in_goal; t is then that trial). objectives() records J.
  template <class ProblemT, class PropagatorT>
  bool run(const ProblemT& problem, PropagatorT& propagator, const Stage& stage, Trajectory& t,
           PlannerStats& stats) {
    return iteration_.run(
        t, stage.iterations, stage.stop_in_goal,
        [&](const Trajectory& x) { return cost(problem, stage, x); },
        [&](double mu) { return backward(problem, stage, t, mu, stats); },
        [&](double alpha, Trajectory& trial) {
          return forward(problem, propagator, stage, t, alpha, trial, stats);
        });
  }

  /// The feedback gains of one iLQR step; false when Q_uu is not positive definite.
  template <class ProblemT>
  bool backward(const ProblemT& problem, const Stage& stage, const Trajectory& t, double mu,
                PlannerStats& stats) {
    const auto& system = problem.system;
    const double dt = system.time_step();
    const double w = control_weight_;
    return iteration_.template backward<true>(
        problem, t, stage.rho, 2 * w + mu,
        [&](const State& y, const AugControl& a) {
          return system.step(y, control_of(a), a[nu] * dt);
        },
        [&](std::size_t k, const AugControl& u) {
          AugControl lu;
          lu.template head<nu>() = 2 * w * (control_of(u) - control_of(stage.u0[k]));
          lu[nu] = 1.0;  // d(sum tau)/d tau_k
          return lu;
        },
        [&](const State& x, std::size_t k, StateVec& vx, Hessian& vxx) {
          add_track(system, stage, x, k, vx, vxx);
        },
        [&](const State& x, const AugControl& a) { return project(system, stage, x, a); }, stats,
        &feedback_);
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
    auto advance = [&](const State& x, const AugControl& a, State& next) {
      if (!a.allFinite()) return false;
      if (a[nu] == 1.0) {
        const auto r = propagator.apply_until(x, control_of(a), 1, in_goal);
        if (!r.valid || r.steps != 1) return false;
        next = r.end;
        return true;
      }
      next = system.step(x, control_of(a), a[nu] * dt);
      ++stats.improvement_derivative_steps;
      return static_cast<bool>(propagator.is_valid(next));
    };
    return iteration_.forward(
        t, alpha, [&](const State& x, const AugControl& a) { return project(system, stage, x, a); },
        advance, in_goal, trial);
  }

  /// Throws std::invalid_argument for an angle component outside the state.
  TimeScaledIlqr(std::vector<int> angles, double control_weight, double finite_difference,
                 double max_regularization)
      : iteration_(std::move(angles), finite_difference, max_regularization),
        control_weight_(control_weight) {}

  /// J along the last run: at its warm start, then after every accepted step.
  const std::vector<double>& objectives() const { return iteration_.objectives(); }
  /// The last backward pass's gain at step k before the control box's clamping.
  const Gain& feedback(std::size_t k) const { return feedback_[k]; }

 private:
  Iteration iteration_;
  double control_weight_;
  std::vector<Gain> feedback_;  ///< the gains before the box's clamping, for following
};

}  // namespace rogue::detail
