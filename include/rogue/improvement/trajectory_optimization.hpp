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
#include <cstdint>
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

template <class S>
class TrajectoryOptimizer {
 public:
  using State = typename S::State;
  using Control = typename S::Control;
  static constexpr int nx = S::State::SizeAtCompileTime;
  static constexpr int nu = S::Control::SizeAtCompileTime;

  /// Throws std::invalid_argument for a negative count, a cut outside (0, 1), or a weight or
  /// finite-difference step out of range.
  explicit TrajectoryOptimizer(const S& system, TrajectoryOptimizationParams params = {})
      : params_(params), angles_(angle_components_of(system)), cut_(params.shrink) {
    if (params_.rounds_on_solution < 0 || params_.rounds_periodic < 0 || params_.iterations < 0)
      throw std::invalid_argument("TrajectoryOptimizationParams: counts must be >= 0");
    if (!(params_.shrink > 0 && params_.shrink < 1))
      throw std::invalid_argument("TrajectoryOptimizationParams.shrink must be in (0, 1)");
    if (!(params_.control_weight >= 0))
      throw std::invalid_argument("TrajectoryOptimizationParams.control_weight must be >= 0");
    if (!(params_.finite_difference > 0))
      throw std::invalid_argument("TrajectoryOptimizationParams.finite_difference must be > 0");
    for (int a : angles_)
      if (a < 0 || a >= nx) throw std::invalid_argument("angle component out of the state");
  }

  int attempts(bool new_solution, std::uint64_t iterations) const {
    if (new_solution) return params_.rounds_on_solution;
    if (params_.every_iterations > 0 && iterations % params_.every_iterations == 0)
      return params_.rounds_periodic;
    return 0;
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
    t.cost = cost(problem, t, u0);
    objectives_.assign(1, t.cost);
    double mu = 1e-6;
    auto in_goal = [&](const State& x) { return problem.in_goal(x); };
    for (int it = 0; it < params_.iterations; ++it) {
      if (!backward(problem, t, u0, mu, stats)) {
        if ((mu *= 10) > params_.max_regularization) return false;
        continue;
      }
      bool accepted = false;
      for (double alpha = 1.0; alpha > 1e-3; alpha *= 0.5) {
        Trajectory trial;
        const Rollout r = forward(system, propagator, t, alpha, in_goal, trial);
        if (r == Rollout::invalid) continue;
        trial.cost = cost(problem, trial, u0);
        if (r == Rollout::arrived) {
          objectives_.push_back(trial.cost);
          adopt(trial, path);
          return true;
        }
        if (trial.cost < t.cost) {
          objectives_.push_back(trial.cost);
          t = std::move(trial);
          accepted = true;
          break;
        }
      }
      if (accepted) {
        mu = std::max(1e-9, mu / 4);
      } else if ((mu *= 10) > params_.max_regularization) {
        return false;
      }
    }
    return false;
  }

  const TrajectoryOptimizationParams& params() const { return params_; }
  /// The objective J of the last round: at its warm start, then after every accepted step (the
  /// last one that of the arrived trial when the round succeeded; that trial, cut where it
  /// entered the goal, has fewer terms).
  const std::vector<double>& last_objectives() const { return objectives_; }

 private:
  using StateVec = Eigen::Matrix<double, nx, 1>;
  using ControlVec = Eigen::Matrix<double, nu, 1>;
  using A = Eigen::Matrix<double, nx, nx>;
  using B = Eigen::Matrix<double, nx, nu>;
  using Gain = Eigen::Matrix<double, nu, nx>;

  struct Trajectory {
    std::vector<State> x;  ///< x[0] the start, x[k + 1] after u[k]
    std::vector<Control> u;
    double cost = 0;
  };
  enum class Rollout { valid, invalid, arrived };

  StateVec difference(const State& a, const State& b) const {
    return detail::state_difference<nx>(a, b, angles_);
  }

  template <class ProblemT>
  double cost(const ProblemT& problem, const Trajectory& t, const std::vector<Control>& u0) const {
    const double d = problem.goal_distance(t.x.back());
    double c = d * d;
    for (std::size_t k = 0; k < t.u.size(); ++k)
      c += params_.control_weight * (t.u[k] - u0[k]).squaredNorm();
    return c;
  }

  /// The feedback gains of one iLQR step into k_, K_; false when Quu is not positive definite.
  template <class ProblemT>
  bool backward(const ProblemT& problem, const Trajectory& t, const std::vector<Control>& u0,
                double mu, PlannerStats& stats) {
    const auto& system = problem.system;
    const double dt = system.time_step(), h = params_.finite_difference;
    const std::size_t n = t.u.size();
    // Terminal cost d^2: gradient 2 d grad(d), Gauss-Newton Hessian 2 grad(d) grad(d)^T.
    const State& xn = t.x.back();
    const double d = problem.goal_distance(xn);
    const StateVec gd = detail::numeric_gradient<nx>(
        [&](const State& y) { return problem.goal_distance(y); }, xn, h);
    StateVec vx = 2 * d * gd;
    A vxx = 2 * gd * gd.transpose();
    k_.resize(n);
    K_.resize(n);
    const double w = params_.control_weight;
    auto step = [&](const State& y, const Control& v) { return system.step(y, v, dt); };
    auto diff = [&](const State& a, const State& b) { return difference(a, b); };
    for (std::size_t kk = n; kk-- > 0;) {
      const State& x = t.x[kk];
      const Control& u = t.u[kk];
      A fx;
      B fu;
      detail::step_jacobians<nx, nu>(step, diff, x, u, h, fx, fu);
      stats.improvement_derivative_steps += 2 * (nx + nu);
      const ControlVec lu = 2 * w * (u - u0[kk]);
      auto project = [&](const Control& v) { return project_control(system, x, v); };
      if (!detail::riccati_step<nx, nu>(fx, fu, lu, 2 * w + mu, u, project, vx, vxx, k_[kk],
                                        K_[kk]))
        return false;
    }
    return true;
  }

  /// The trial u = clamp(u + alpha k + K dx), through the propagator step by step.
  template <class PropagatorT, class InGoal>
  Rollout forward(const S& system, PropagatorT& propagator, const Trajectory& t, double alpha,
                  InGoal&& in_goal, Trajectory& trial) const {
    trial.x.assign(1, t.x.front());
    trial.u.clear();
    for (std::size_t k = 0; k < t.u.size(); ++k) {
      const StateVec dx = difference(trial.x.back(), t.x[k]);
      const Control u =
          project_control(system, trial.x.back(), Control(t.u[k] + alpha * k_[k] + K_[k] * dx));
      const auto r = propagator.apply_until(trial.x.back(), u, 1, in_goal);
      if (!r.valid || r.steps != 1) return Rollout::invalid;
      trial.u.push_back(u);
      trial.x.push_back(r.end);
      if (in_goal(r.end)) return Rollout::arrived;
    }
    return Rollout::valid;
  }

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
  std::vector<int> angles_;
  double cut_;
  std::vector<double> objectives_;
  std::vector<ControlVec> k_;
  std::vector<Gain> K_;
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
