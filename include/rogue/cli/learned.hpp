#pragma once
/// \file
/// Learned goal-reaching controllers for the program's robots: what a policy for each robot
/// observes and how its actions map to controls (the "policy template" the trainer starts from,
/// given by the robot's description, cli/robot.hpp), and loading a shipped or user-trained
/// weights file as a Controller.
///
/// Observation: PlanarObservation for the planar vehicles (goal in the robot frame, sin/cos of the
/// heading error, the velocities; the car also its steering angle), scaled so each entry is about
/// unit size (positions by the largest goal distance, velocities by their bounds). Action: a box
/// in the system's own control units, then the system's clamp_control (for the treaded vehicle the
/// box holds the wheel-acceleration diamond, which clamp_control projects onto).
///
/// Shipped policies are in examples/controllers/, each with the command that trained it in
/// examples/controllers/README.md.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <filesystem>
#include <string>

#include "rogue/cli/robot.hpp"
#include "rogue/controllers/policy.hpp"

namespace rogue::cli {

/// The controller a policy for robot R's system is.
template <class R>
using LearnedController = PolicyController<typename R::System, typename R::Observation>;

/// The goal task the shipped planar policies were trained and are evaluated on: the paper's
/// setting (each decision held 1 s, T_max 10 s, eps 0.5), goals 1 to 5 m away.
inline GoalTaskParams default_goal_task() {
  return {};
}

/// The goal metric of the planar policies: the roadmap's (1 m per m, 0.5 m per rad of heading).
inline WeightedMetric<3> learned_goal_metric() {
  return se2_metric(1.0, 0.5);
}

/// True when robot R has a learned controller (its description gives a policy template).
template <class R>
concept HasPolicy = requires(const typename R::System& s, const GoalTaskParams& t) {
  R::policy_template(s, t);
};

/// What a policy for `s` must have been trained for: the system and its parameters, and the
/// observation. Compared on loading.
template <class R>
Fingerprint policy_fingerprint(const typename R::System& s) {
  Fingerprint fp;
  fp.set("system", std::string(s.name()));
  fp.set("system_params", R::policy_system_params(s));
  fp.set("observation", std::string(R::observation(s).name()));
  return fp;
}

/// The policy the trainer starts from for robot R's system s, on goal task `task` (the robot's by
/// default).
template <class R>
requires HasPolicy<R> Policy policy_template(const typename R::System& s,
                                             const GoalTaskParams& task = goal_task(R::defaults)) {
  Policy pol = R::policy_template(s, task);
  pol.fingerprint = policy_fingerprint<R>(s);
  return pol;
}

/// Loads a weights file for robot R's system `s`, refusing one trained for another system, other
/// parameters or another observation (PolicyFileError names what differs).
template <class R>
LearnedController<R> load_learned_controller(const std::filesystem::path& path,
                                             const typename R::System& s) {
  using S = typename R::System;
  using O = typename R::Observation;
  Policy p = load_policy(path, {.fingerprint = policy_fingerprint<R>(s),
                                .observation_size = O::size,
                                .action_size = static_cast<int>(S::Control::SizeAtCompileTime)});
  return LearnedController<R>(s, R::observation(s), std::move(p));
}

/// Where the shipped policy for a system is, when it exists: <controllers>/<name>.weights.
inline std::filesystem::path shipped_policy_path(const std::string& controllers_dir,
                                                 const std::string& system_name) {
  return std::filesystem::path(controllers_dir) / (system_name + ".weights");
}

}  // namespace rogue::cli
