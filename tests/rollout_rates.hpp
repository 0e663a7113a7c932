#pragma once
// Closed-loop reach rates of a goal-reaching controller with its own system's step, shared by
// the controller tests (test_dynobench_controllers.cpp, test_quad2d_recovery.cpp): a rollout
// toward a goal from a start, stopped inside Dynobench's goal tolerance of the target state,
// with every control and every visited state checked against the system's bounds, and the rates
// over a set of rollouts as one printable line.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "rogue/systems/dynobench/acrobot.hpp"
#include "rogue/systems/dynobench/quad2d.hpp"
#include "rogue/systems/dynobench/quad2dpole.hpp"
#include "rogue/systems/dynobench/quad3d.hpp"

namespace rogue::test {

inline constexpr double kLoose = 0.1;  ///< the looser tolerance, in Dynobench's distance
inline constexpr double kGoal = 0.03;  ///< Dynobench's goal tolerance

/// What one rollout from rest did.
struct Rollout {
  double loose_time = -1;  ///< first time within kLoose of the target, s (-1: never)
  double goal_time = -1;   ///< first time within kGoal (the rollout stops there), s
  bool controls_in_bounds = true;
  bool states_in_bounds = true;  ///< every state visited up to the end
  /// The largest |velocity or rate component| / its bound over the states visited (1 = at it).
  double peak_share = 0;
};

/// |component| / bound, largest over the velocity-like components each system bounds.
inline double velocity_share(const Quad2d& s, const Quad2d::State& x) {
  const auto& p = s.params();
  return std::max(
      {std::abs(x[3]) / p.max_vel, std::abs(x[4]) / p.max_vel, std::abs(x[5]) / p.max_angular_vel});
}
inline double velocity_share(const Quad3d& s, const Quad3d::State& x) {
  const auto& p = s.params();
  return std::max(x.segment<3>(7).cwiseAbs().maxCoeff() / p.max_vel,
                  x.segment<3>(10).cwiseAbs().maxCoeff() / p.max_angular_vel);
}
inline double velocity_share(const Quad2dPole& s, const Quad2dPole::State& x) {
  const auto& p = s.params();
  return std::max({std::abs(x[4]) / p.max_vel, std::abs(x[5]) / p.max_vel,
                   std::abs(x[6]) / p.max_angular_vel, std::abs(x[7]) / p.max_angular_vel});
}
inline double velocity_share(const Acrobot& s, const Acrobot::State& x) {
  return std::max(std::abs(x[2]), std::abs(x[3])) / s.params().max_angular_vel;
}

/// Runs controller c toward q from x for at most t_max, stopping inside kGoal of `target` in
/// the system's Dynobench distance. A time counts only while every state so far was within the
/// bounds: a plan through an out-of-bounds state is not a plan.
template <class S, class C>
Rollout roll(const S& s, const C& c, typename S::State x, const typename S::Config& q,
             const typename S::State& target, double t_max) {
  const auto d = s.dynobench_distance();
  const double dt = s.time_step();
  const int steps = static_cast<int>(std::lround(t_max / dt));
  Rollout r;
  for (int k = 1; k <= steps; ++k) {
    const typename S::Control u = c.control(x, q);
    if (!s.control_in_bounds(u)) r.controls_in_bounds = false;
    x = s.step(x, u, dt);
    r.peak_share = std::max(r.peak_share, velocity_share(s, x));
    if (!s.state_in_bounds(x)) r.states_in_bounds = false;
    if (!r.states_in_bounds) continue;
    const double e = d.distance(x, target);
    if (r.loose_time < 0 && e < kLoose) r.loose_time = k * dt;
    if (e < kGoal) {
      r.goal_time = k * dt;
      break;
    }
  }
  return r;
}

/// Rates over a set of rollouts.
struct Rates {
  int runs = 0, loose = 0, goal = 0, control_violations = 0, state_violations = 0;
  double worst_goal_time = 0, total_goal_time = 0;
  double peak_share = 0;  ///< over the runs that stayed within the bounds
  void add(const Rollout& r) {
    ++runs;
    if (r.states_in_bounds) peak_share = std::max(peak_share, r.peak_share);
    loose += r.loose_time >= 0;
    goal += r.goal_time >= 0;
    control_violations += !r.controls_in_bounds;
    state_violations += !r.states_in_bounds;
    if (r.goal_time >= 0) {
      worst_goal_time = std::max(worst_goal_time, r.goal_time);
      total_goal_time += r.goal_time;
    }
  }
  double loose_rate() const { return static_cast<double>(loose) / runs; }
  double goal_rate() const { return static_cast<double>(goal) / runs; }
  std::string line(const char* what) const {
    char b[320];
    std::snprintf(b, sizeof b,
                  "%-44s within %.2f: %2d/%d  within %.2f: %2d/%d  (mean %.2f s, worst %.2f s)  "
                  "runs leaving the state bounds: %d; peak velocity / bound in the others %.2f",
                  what, kLoose, loose, runs, kGoal, goal, runs, goal ? total_goal_time / goal : 0.0,
                  worst_goal_time, state_violations, peak_share);
    return b;
  }
};

}  // namespace rogue::test
