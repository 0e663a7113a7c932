#pragma once
/// \file
/// The parts of iterative LQR that the trajectory optimisers share (trajectory_optimization.hpp,
/// free_time_optimization.hpp): central finite-difference derivatives of a step function and of
/// a scalar cost, one step of the Riccati recursion with a control box (Li and Todorov 2004;
/// Tassa, Mansard and Todorov 2014), and IlqrIteration, the iteration itself (backward pass,
/// forward rollout, Levenberg-Marquardt loop with its line search) that both run on their own
/// control vector and costs.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "rogue/base/angles.hpp"
#include "rogue/problem/budget.hpp"

namespace rogue::detail {

/// a - b with the angle components (indices) wrapped to (-pi, pi]: a small difference for nearby
/// states across +-pi.
template <int nx, class X>
Eigen::Matrix<double, nx, 1> state_difference(const X& a, const X& b,
                                              const std::vector<int>& angles) {
  Eigen::Matrix<double, nx, 1> d = a - b;
  for (int i : angles) d[i] = wrap_angle(d[i]);
  return d;
}

/// d(step)/dx and d(step)/du at (x, u) by central differences of step `h`, each column through
/// `difference(a, b)` (a - b with angles wrapped). Costs 2 (nx + nu) calls of step.
template <int nx, int nu, class Step, class Difference, class X, class U>
void step_jacobians(Step&& step, Difference&& difference, const X& x, const U& u, double h,
                    Eigen::Matrix<double, nx, nx>& fx, Eigen::Matrix<double, nx, nu>& fu) {
  for (int i = 0; i < nx; ++i) {
    X p = x, m = x;
    p[i] += h;
    m[i] -= h;
    fx.col(i) = difference(step(p, u), step(m, u)) / (2 * h);
  }
  for (int j = 0; j < nu; ++j) {
    U p = u, m = u;
    p[j] += h;
    m[j] -= h;
    fu.col(j) = difference(step(x, p), step(x, m)) / (2 * h);
  }
}

/// The gradient of a scalar function f at x by central differences of step `h`.
template <int nx, class F, class X>
Eigen::Matrix<double, nx, 1> numeric_gradient(F&& f, const X& x, double h) {
  Eigen::Matrix<double, nx, 1> g;
  for (int i = 0; i < nx; ++i) {
    X p = x, m = x;
    p[i] += h;
    m[i] -= h;
    g[i] = (f(p) - f(m)) / (2 * h);
  }
  return g;
}

/// The Hessian of a scalar function f at x by central differences of its central-difference
/// gradient (steps `h`), symmetrised.
template <int nx, class F, class X>
Eigen::Matrix<double, nx, nx> numeric_hessian(F&& f, const X& x, double h) {
  Eigen::Matrix<double, nx, nx> H;
  for (int i = 0; i < nx; ++i) {
    X p = x, m = x;
    p[i] += h;
    m[i] -= h;
    H.col(i) = (numeric_gradient<nx>(f, p, h) - numeric_gradient<nx>(f, m, h)) / (2 * h);
  }
  return 0.5 * (H + H.transpose());
}

/// One backward step of iLQR at (x, u): from the value function's gradient `vx` and
/// Gauss-Newton Hessian `vxx` after the step, the dynamics' Jacobians, the running cost's
/// control gradient `lu` and `luu_diag`, added to Q_uu's diagonal (the running cost's control
/// Hessian where it is a multiple of the identity, plus the Levenberg-Marquardt mu), computes the
/// feedforward `k` and gain `K` and replaces vx, vxx by their values before the step. Where u + k
/// leaves the admissible set, `project(u + k)` holds that component at its projection with no
/// feedback (a clamped direction, as box-DDP). Returns false when Q_uu is not positive definite.
template <int nx, int nu, bool FreeSubspace = false, class U, class Project>
bool riccati_step(const Eigen::Matrix<double, nx, nx>& fx, const Eigen::Matrix<double, nx, nu>& fu,
                  const Eigen::Matrix<double, nu, 1>& lu, double luu_diag, const U& u,
                  Project&& project, Eigen::Matrix<double, nx, 1>& vx,
                  Eigen::Matrix<double, nx, nx>& vxx, Eigen::Matrix<double, nu, 1>& k,
                  Eigen::Matrix<double, nu, nx>& K,
                  Eigen::Matrix<double, nu, nx>* unclamped_gain = nullptr) {
  using ControlVec = Eigen::Matrix<double, nu, 1>;
  using StateVec = Eigen::Matrix<double, nx, 1>;
  using Quu = Eigen::Matrix<double, nu, nu>;
  using Gain = Eigen::Matrix<double, nu, nx>;
  const ControlVec qu = lu + fu.transpose() * vx;
  const StateVec qx = fx.transpose() * vx;
  Quu quu = fu.transpose() * vxx * fu;
  quu.diagonal().array() += luu_diag;
  const Gain qux = fu.transpose() * vxx * fx;
  const Eigen::LLT<Quu> llt(quu);
  if (llt.info() != Eigen::Success) return false;
  k = -llt.solve(qu);
  K = -llt.solve(qux);
  if (unclamped_gain) *unclamped_gain = K;
  const U target = u + k;
  const U clamped = project(target);
  bool any = false;
  Eigen::Matrix<bool, nu, 1> held;
  for (int j = 0; j < nu; ++j) {
    held[j] = std::abs(clamped[j] - target[j]) > 1e-12;
    if (held[j]) {
      any = true;
      k[j] = clamped[j] - u[j];
      K.row(j).setZero();
    }
  }
  if (FreeSubspace && any) {
    // The free components' Newton step with the held ones fixed at their projection (box-DDP,
    // Tassa et al. 2014): Q_ff k_f = -(q_f + Q_fh k_h), Q_ff K_f = -Q_fx.
    std::vector<int> f;
    for (int j = 0; j < nu; ++j)
      if (!held[j]) f.push_back(j);
    const int nf = static_cast<int>(f.size());
    if (nf > 0) {
      Eigen::MatrixXd qff(nf, nf), rhs(nf, 1 + nx);
      for (int a = 0; a < nf; ++a) {
        for (int b = 0; b < nf; ++b) qff(a, b) = quu(f[a], f[b]);
        double r = qu[f[a]];
        for (int j = 0; j < nu; ++j)
          if (held[j]) r += quu(f[a], j) * k[j];
        rhs(a, 0) = r;
        rhs.block(a, 1, 1, nx) = qux.row(f[a]);
      }
      const Eigen::LLT<Eigen::MatrixXd> lf(qff);
      if (lf.info() != Eigen::Success) return false;
      const Eigen::MatrixXd sol = -lf.solve(rhs);
      for (int a = 0; a < nf; ++a) {
        k[f[a]] = sol(a, 0);
        K.row(f[a]) = sol.block(a, 1, 1, nx);
      }
    }
  }
  vx = qx + K.transpose() * quu * k + K.transpose() * qu + qux.transpose() * k;
  vxx = fx.transpose() * vxx * fx + K.transpose() * quu * K + K.transpose() * qux +
        qux.transpose() * K;
  vxx = 0.5 * (vxx + vxx.transpose()).eval();
  return true;
}

/// The iLQR iteration on trajectories of system S driven by control vectors U (the system's
/// controls for TrajectoryOptimizer, controls augmented by a time scale for TimeScaledIlqr): the
/// owner supplies its costs, dynamics and projection as callables; this keeps the gains of the
/// last backward pass and the objective along the last run, so that both optimisers iterate in
/// one way (the same arithmetic, in the same order).
template <class S, class U>
class IlqrIteration {
 public:
  using State = typename S::State;
  static constexpr int nx = S::State::SizeAtCompileTime;
  static constexpr int nv = U::SizeAtCompileTime;  ///< the iterated control's size
  using StateVec = Eigen::Matrix<double, nx, 1>;
  using ControlVec = Eigen::Matrix<double, nv, 1>;
  using Gain = Eigen::Matrix<double, nv, nx>;

  struct Trajectory {
    std::vector<State> x;  ///< x[0] the start, x[k + 1] after u[k]
    std::vector<U> u;
    double cost = 0;
  };
  enum class Rollout { valid, invalid, arrived };

  /// Throws std::invalid_argument for an angle component outside the state.
  IlqrIteration(std::vector<int> angles, double finite_difference, double max_regularization)
      : angles_(std::move(angles)),
        finite_difference_(finite_difference),
        max_regularization_(max_regularization) {
    for (int a : angles_)
      if (a < 0 || a >= nx) throw std::invalid_argument("angle component out of the state");
  }

  StateVec difference(const State& a, const State& b) const {
    return state_difference<nx>(a, b, angles_);
  }

  /// One backward pass over t into the gains: terminal cost rho d(x_N)^2 (d the problem's goal
  /// distance), running cost with control gradient `control_gradient(k, u_k)` and Hessian
  /// luu_diag times the identity, `add_state_cost(x, k, vx, vxx)` adding a state term at each
  /// state but the first, dynamics `step(x, u)`, projection `project(x, u)`. With FreeSubspace the
  /// Riccati step re-solves the free components (box-DDP) and `unclamped` receives the gains
  /// before the box's clamping. False when Q_uu is not positive definite.
  template <bool FreeSubspace, class ProblemT, class Step, class ControlGradient,
            class AddStateCost, class Project>
  bool backward(const ProblemT& problem, const Trajectory& t, double rho, double luu_diag,
                Step&& step, ControlGradient&& control_gradient, AddStateCost&& add_state_cost,
                Project&& project, PlannerStats& stats, std::vector<Gain>* unclamped = nullptr) {
    using A = Eigen::Matrix<double, nx, nx>;
    using B = Eigen::Matrix<double, nx, nv>;
    const double h = finite_difference_;
    const std::size_t n = t.u.size();
    // Terminal cost rho d^2: gradient 2 rho d grad(d), Gauss-Newton Hessian 2 rho grad(d)^2.
    const State& xn = t.x.back();
    const double d = problem.goal_distance(xn);
    const StateVec gd =
        numeric_gradient<nx>([&](const State& y) { return problem.goal_distance(y); }, xn, h);
    StateVec vx = 2 * rho * d * gd;
    A vxx = 2 * rho * gd * gd.transpose();
    add_state_cost(xn, n, vx, vxx);
    k_.resize(n);
    K_.resize(n);
    if (unclamped) unclamped->resize(n);
    auto diff = [&](const State& a, const State& b) { return difference(a, b); };
    for (std::size_t kk = n; kk-- > 0;) {
      const State& x = t.x[kk];
      const U& u = t.u[kk];
      A fx;
      B fu;
      step_jacobians<nx, nv>(step, diff, x, u, h, fx, fu);
      stats.improvement_derivative_steps += 2 * (nx + nv);
      const ControlVec lu = control_gradient(kk, u);
      auto proj = [&](const U& v) { return project(x, v); };
      if (!riccati_step<nx, nv, FreeSubspace>(fx, fu, lu, luu_diag, u, proj, vx, vxx, k_[kk],
                                              K_[kk], unclamped ? &(*unclamped)[kk] : nullptr))
        return false;
      if (kk > 0) add_state_cost(x, kk, vx, vxx);
    }
    return true;
  }

  /// The trial u = project(x, u_k + alpha k + K (x - x_k)) state by state: `advance(x, u, next)`
  /// takes the step (false: invalid); the trial ends where `in_goal(next)` (arrived).
  template <class Project, class Advance, class InGoal>
  Rollout forward(const Trajectory& t, double alpha, Project&& project, Advance&& advance,
                  InGoal&& in_goal, Trajectory& trial) const {
    trial.x.assign(1, t.x.front());
    trial.u.clear();
    for (std::size_t k = 0; k < t.u.size(); ++k) {
      const State& x = trial.x.back();
      const U u = project(x, U(t.u[k] + alpha * k_[k] + K_[k] * difference(x, t.x[k])));
      State next;
      if (!advance(x, u, next)) return Rollout::invalid;
      trial.u.push_back(u);
      trial.x.push_back(next);
      if (in_goal(next)) return Rollout::arrived;
    }
    return Rollout::valid;
  }

  /// Up to `iterations` Levenberg-Marquardt steps on t (its warm start): `backward(mu)` for the
  /// gains (mu grows tenfold on failure, shrinks fourfold on success; the run gives up past the
  /// maximum regularisation), then a line search over `forward(alpha, trial)` that keeps the
  /// first trial with a lower `cost(trial)`. With stop_in_goal a trial that arrives ends the run:
  /// t becomes it and the result is true. objectives() records J: at the warm start, then after
  /// every kept trial.
  template <class Cost, class Backward, class Forward>
  bool run(Trajectory& t, int iterations, bool stop_in_goal, Cost&& cost, Backward&& backward,
           Forward&& forward) {
    t.cost = cost(t);
    objectives_.assign(1, t.cost);
    double mu = 1e-6;
    for (int it = 0; it < iterations; ++it) {
      if (!backward(mu)) {
        if ((mu *= 10) > max_regularization_) return false;
        continue;
      }
      bool accepted = false;
      for (double alpha = 1.0; alpha > 1e-3; alpha *= 0.5) {
        Trajectory trial;
        const Rollout r = forward(alpha, trial);
        if (r == Rollout::invalid) continue;
        trial.cost = cost(trial);
        const bool arrived = r == Rollout::arrived && stop_in_goal;
        if (arrived || trial.cost < t.cost) {
          t = std::move(trial);
          objectives_.push_back(t.cost);
          if (arrived) return true;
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

  /// J along the last run: at its warm start, then after every kept trial.
  const std::vector<double>& objectives() const { return objectives_; }

 private:
  std::vector<int> angles_;
  double finite_difference_, max_regularization_;
  std::vector<double> objectives_;
  std::vector<ControlVec> k_;
  std::vector<Gain> K_;
};

}  // namespace rogue::detail
