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
/// where they enter the goal region.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "rogue/improvement/ilqr.hpp"
#include "rogue/improvement/trajectory_optimization.hpp"
#include "rogue/problem/budget.hpp"

namespace rogue::detail {

template <class S>
class TimeScaledIlqr {
 public:
  using State = typename S::State;
  using Control = typename S::Control;
  static constexpr int nx = S::State::SizeAtCompileTime;
  static constexpr int nu = S::Control::SizeAtCompileTime;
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
           control_weight_ *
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
        if ((mu *= 10) > max_regularization_) return false;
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
      else if ((mu *= 10) > max_regularization_)
        return false;
    }
    return false;
  }

  /// The feedback gains of one iLQR step into k_, K_; false when Q_uu is not positive definite.
  template <class ProblemT>
  bool backward(const ProblemT& problem, const Stage& stage, const Trajectory& t, double mu,
                PlannerStats& stats) {
    const auto& system = problem.system;
    const double dt = system.time_step(), h = finite_difference_;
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
    const double w = control_weight_;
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
      if (!a.allFinite()) return Rollout::invalid;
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

  /// Throws std::invalid_argument for an angle component outside the state.
  TimeScaledIlqr(std::vector<int> angles, double control_weight, double finite_difference,
                 double max_regularization)
      : angles_(std::move(angles)),
        control_weight_(control_weight),
        finite_difference_(finite_difference),
        max_regularization_(max_regularization) {
    for (int a : angles_)
      if (a < 0 || a >= nx) throw std::invalid_argument("angle component out of the state");
  }

  /// J along the last run: at its warm start, then after every accepted step.
  const std::vector<double>& objectives() const { return objectives_; }
  /// The last backward pass's gain at step k before the control box's clamping.
  const Gain& feedback(std::size_t k) const { return feedback_[k]; }

 private:
  std::vector<int> angles_;
  double control_weight_, finite_difference_, max_regularization_;
  std::vector<double> objectives_;
  std::vector<AugControl> k_;
  std::vector<Gain> K_;
  std::vector<Gain> feedback_;  ///< the gains before the box's clamping, for following
};

}  // namespace rogue::detail
