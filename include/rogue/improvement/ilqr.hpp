#pragma once
/// \file
/// The parts of iterative LQR that the trajectory optimisers share (trajectory_optimization.hpp,
/// free_time_optimization.hpp): central finite-difference derivatives of a step function and of
/// a scalar cost, and one step of the Riccati recursion with a control box (Li and Todorov 2004;
/// Tassa, Mansard and Todorov 2014).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cmath>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "rogue/base/angles.hpp"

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

}  // namespace rogue::detail
