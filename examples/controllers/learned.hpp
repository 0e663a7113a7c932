#pragma once
/// \file
/// Learned goal-reaching controllers for the example vehicles: what a policy for each system
/// observes and how its actions map to controls (the "policy template" the trainer starts from),
/// the training setup, and loading a shipped or user-trained weights file as a Controller.
///
/// Observation: PlanarObservation (goal in the robot frame, sin/cos of the heading error, the
/// velocities; the car also its steering angle), scaled so each entry is about unit size
/// (positions by the largest goal distance, velocities by their bounds). Action: a box in the
/// system's own control units, then the system's clamp_control (for the treaded vehicle the box
/// holds the wheel-acceleration diamond, which clamp_control projects onto).
///
/// Shipped policies are in this directory, each with the command that trained it in
/// examples/controllers/README.md.

#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "rogue/controllers/planar_observation.hpp"
#include "rogue/controllers/policy.hpp"
#include "rogue/learning/goal_task.hpp"
#include "rogue/learning/sac.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "systems/car.hpp"
#include "systems/unicycle.hpp"

namespace rogue::examples {

template <class S>
using LearnedController = PolicyController<S, PlanarObservation<S>>;

/// The goal task the shipped policies were trained and are evaluated on: the paper's setting
/// (each decision held 1 s, T_max 10 s, eps 0.5), goals 1 to 5 m away.
inline GoalTaskParams default_goal_task() { return {}; }

/// The goal task of a system by name: the planar vehicles' default_goal_task; for the MuJoCo
/// robots their roadmaps' decision period and T_max (mushr: 0.2 s and 5 s, goals 0.5 to 3 m; x2:
/// 0.05 s and 5 s, goals 1 to 4 m away in space).
inline GoalTaskParams goal_task_for(const std::string& system) {
  if (system == "mushr")
    return {.control_period = 0.2, .max_duration = 5.0, .goal_radius = 0.5, .min_distance = 0.5,
            .max_distance = 3.0};
  if (system == "x2")
    return {.control_period = 0.05, .max_duration = 5.0, .goal_radius = 0.5, .min_distance = 1.0,
            .max_distance = 4.0};
  return default_goal_task();
}

/// The goal metric: the roadmap's (1 m per m, 0.5 m per rad of heading).
inline WeightedMetric<3> learned_goal_metric() { return se2_metric(1.0, 0.5); }

/// What a policy for `s` must have been trained for: the system and its parameters, and the
/// observation. Compared on loading.
template <class S>
Fingerprint policy_fingerprint(const S& s) {
  Fingerprint fp;
  fp.set("system", std::string(s.name()));
  fp.set("system_params", s.describe());
  fp.set("observation", std::string(PlanarObservation<S>{}.name()));
  return fp;
}

/// A PlanarObservation policy for s: positions scaled by the largest goal distance, sin/cos as
/// they are, the two other state entries by `rest_bounds`; actions in +-`action_bounds`.
template <class S>
Policy planar_policy(const S& s, const GoalTaskParams& task, const Eigen::Vector2d& rest_bounds,
                     const Eigen::Vector2d& action_bounds) {
  Policy pol;
  pol.obs_offset = Eigen::VectorXd::Zero(6);
  pol.obs_scale.resize(6);
  pol.obs_scale << 1.0 / task.max_distance, 1.0 / task.max_distance, 1.0, 1.0, 1.0 / rest_bounds[0],
      1.0 / rest_bounds[1];
  pol.action_low = -action_bounds;
  pol.action_high = action_bounds;
  pol.fingerprint = policy_fingerprint(s);
  return pol;
}

/// Observation (x, y, heading error, v, omega); actions (a, alpha) in the body bounds, or for the
/// wheel model the box around the wheel-acceleration diamond.
inline Policy policy_template(const Unicycle& s, const GoalTaskParams& task = default_goal_task()) {
  const auto& p = s.params();
  const bool wheels = p.limits == UnicycleParams::LimitModel::wheels;
  const double a = wheels ? p.max_wheel_accel : p.max_accel;
  const double alpha = wheels ? 2.0 * p.max_wheel_accel / p.track_width : p.max_turn_accel;
  return planar_policy(s, task, {s.max_speed(), s.max_turn_rate()}, {a, alpha});
}

/// Observation (x, y, heading error, phi, v); actions (steering rate, acceleration).
inline Policy policy_template(const Car& s, const GoalTaskParams& task = default_goal_task()) {
  const auto& p = s.params();
  return planar_policy(s, task, {p.max_steering, p.max_speed},
                               {p.max_steering_rate, p.max_accel});
}

/// Loads a weights file for system `s`, refusing one trained for another system, other
/// parameters or another observation (PolicyFileError names what differs).
template <class S>
LearnedController<S> load_learned_controller(const std::filesystem::path& path, const S& s) {
  Policy p = load_policy(path, {.fingerprint = policy_fingerprint(s),
                                .observation_size = PlanarObservation<S>::size,
                                .action_size = static_cast<int>(S::Control::SizeAtCompileTime)});
  return LearnedController<S>(s, PlanarObservation<S>{}, std::move(p));
}

/// Where the shipped policy for a system is, when it exists: examples/controllers/<name>.weights.
inline std::filesystem::path shipped_policy_path(const std::string& controllers_dir,
                                                 const std::string& system_name) {
  return std::filesystem::path(controllers_dir) / (system_name + ".weights");
}

}  // namespace rogue::examples
