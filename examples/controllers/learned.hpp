#pragma once
/// \file
/// Learned goal-reaching controllers for the example robots: what a policy for each system
/// observes and how its actions map to controls (the "policy template" the trainer starts from,
/// given by the robot's description in systems/robots.hpp), and loading a shipped or
/// user-trained weights file as a Controller.
///
/// Observation: PlanarObservation for the planar vehicles (goal in the robot frame, sin/cos of the
/// heading error, the velocities; the car also its steering angle), scaled so each entry is about
/// unit size (positions by the largest goal distance, velocities by their bounds). Action: a box
/// in the system's own control units, then the system's clamp_control (for the treaded vehicle the
/// box holds the wheel-acceleration diamond, which clamp_control projects onto).
///
/// Shipped policies are in examples/controllers/, each with the command that trained it in
/// examples/controllers/README.md.

#include <filesystem>
#include <string>

#include "rogue/controllers/policy.hpp"
#include "systems/robots.hpp"

namespace rogue::examples {

/// What a system's policy observes, and how to make one (from the robot's description).
template <class S>
struct ObservationFor {
  using type = typename RobotOf<S>::Observation;
  static type make(const S& s) { return RobotOf<S>::observation(s); }
};

template <class S>
using LearnedController = PolicyController<S, typename ObservationFor<S>::type>;

/// The goals a system's policy is trained on: poses in the plane, or points in space.
template <class S>
struct GoalSamplerFor {
  using type = typename RobotOf<S>::GoalSampler;
};

/// The goal task the shipped planar policies were trained and are evaluated on: the paper's
/// setting (each decision held 1 s, T_max 10 s, eps 0.5), goals 1 to 5 m away.
inline GoalTaskParams default_goal_task() {
  return {};
}

/// The goal metric of the planar policies: the roadmap's (1 m per m, 0.5 m per rad of heading).
inline WeightedMetric<3> learned_goal_metric() {
  return se2_metric(1.0, 0.5);
}

/// The goal metric of a system's policy.
template <class S>
WeightedMetric<3> goal_metric_for(const S& s) {
  return RobotOf<S>::goal_metric(s);
}

/// What a policy for `s` must have been trained for: the system and its parameters, and the
/// observation. Compared on loading.
template <class S>
Fingerprint policy_fingerprint(const S& s) {
  Fingerprint fp;
  fp.set("system", std::string(s.name()));
  fp.set("system_params", RobotOf<S>::policy_system_params(s));
  fp.set("observation", std::string(ObservationFor<S>::make(s).name()));
  return fp;
}

/// The policy the trainer starts from for system s, on goal task `task` (the robot's by default).
template <class S>
requires requires(const S& s, const GoalTaskParams& t) {
  RobotOf<S>::policy_template(s, t);
}
Policy policy_template(const S& s, const GoalTaskParams& task = goal_task(RobotOf<S>::defaults)) {
  Policy pol = RobotOf<S>::policy_template(s, task);
  pol.fingerprint = policy_fingerprint(s);
  return pol;
}

/// Loads a weights file for system `s`, refusing one trained for another system, other
/// parameters or another observation (PolicyFileError names what differs).
template <class S>
LearnedController<S> load_learned_controller(const std::filesystem::path& path, const S& s) {
  using O = typename ObservationFor<S>::type;
  Policy p = load_policy(path, {.fingerprint = policy_fingerprint(s),
                                .observation_size = O::size,
                                .action_size = static_cast<int>(S::Control::SizeAtCompileTime)});
  return LearnedController<S>(s, ObservationFor<S>::make(s), std::move(p));
}

/// Where the shipped policy for a system is, when it exists: examples/controllers/<name>.weights.
inline std::filesystem::path shipped_policy_path(const std::string& controllers_dir,
                                                 const std::string& system_name) {
  return std::filesystem::path(controllers_dir) / (system_name + ".weights");
}

}  // namespace rogue::examples
