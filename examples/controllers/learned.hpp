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
#include <Eigen/Geometry>
#include <filesystem>
#include <string>

#include "rogue/controllers/planar_observation.hpp"
#include "rogue/controllers/policy.hpp"
#include "rogue/learning/goal_task.hpp"
#include "rogue/learning/sac.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/car.hpp"
#include "rogue/systems/unicycle.hpp"
#include "systems/mujoco_robots.hpp"

namespace rogue::examples {

#if ROGUE_HAS_MUJOCO
/// The goal seen from the MuSHR car, in its frame: goal position (2), sin and cos of the heading
/// error (2), forward and lateral speed (2), yaw rate (1), steering rack angle (1).
class MushrObservation {
 public:
  static constexpr int size = 8;
  using Observation = Eigen::Matrix<float, size, 1>;
  explicit MushrObservation(const Mushr& s)
      : root_(s.layout().root_qpos()),
        root_v_(s.model()->nq + s.layout().root_qvel()),
        rack_(s.model()->jnt_qposadr[s.model().id(mjOBJ_JOINT, "steer_rack")]) {
    if (s.model().id(mjOBJ_JOINT, "steer_rack") < 0)
      throw mujoco::ModelError(s.model().label(), "mushr: no joint named steer_rack");
  }
  Observation observe(const Mushr::State& x, const Mushr::Config& q) const {
    const double yaw = mujoco::yaw_of(x.data() + root_ + 3), c = std::cos(yaw), s = std::sin(yaw);
    const double dx = q[0] - x[root_], dy = q[1] - x[root_ + 1], dh = q[2] - yaw;
    const double vx = x[root_v_], vy = x[root_v_ + 1];
    Observation o;
    o << static_cast<float>(c * dx + s * dy), static_cast<float>(-s * dx + c * dy),
        static_cast<float>(std::sin(dh)), static_cast<float>(std::cos(dh)),
        static_cast<float>(c * vx + s * vy), static_cast<float>(-s * vx + c * vy),
        static_cast<float>(x[root_v_ + 5]), static_cast<float>(x[rack_]);
    return o;
  }
  std::string_view name() const { return "mushr_v1"; }

 private:
  int root_, root_v_, rack_;
};

/// The goal seen from the quadrotor, in its heading frame (the world turned by its yaw): goal
/// position (3), the body's x and z axes (6), linear velocity (3), body angular velocity (3).
class X2Observation {
 public:
  static constexpr int size = 15;
  using Observation = Eigen::Matrix<float, size, 1>;
  explicit X2Observation(const X2&) {}
  Observation observe(const X2::State& x, const X2::Config& q) const {
    Eigen::Quaterniond quat(x[3], x[4], x[5], x[6]);
    quat.normalize();
    const Eigen::Matrix3d R = quat.toRotationMatrix();
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    const Eigen::Matrix3d Rz_t =
        Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d B = Rz_t * R;
    Observation o;
    o.segment<3>(0) = (Rz_t * (q - x.head<3>())).cast<float>();
    o.segment<3>(3) = B.col(0).cast<float>();
    o.segment<3>(6) = B.col(2).cast<float>();
    o.segment<3>(9) = (Rz_t * x.segment<3>(7)).cast<float>();
    o.segment<3>(12) = x.segment<3>(10).cast<float>();
    return o;
  }
  std::string_view name() const { return "x2_v1"; }
};
#endif

/// What a system's policy observes, and how to make one.
template <class S>
struct ObservationFor {
  using type = PlanarObservation<S>;
  static type make(const S&) { return {}; }
};
#if ROGUE_HAS_MUJOCO
template <>
struct ObservationFor<Mushr> {
  using type = MushrObservation;
  static type make(const Mushr& s) { return MushrObservation(s); }
};
template <>
struct ObservationFor<X2> {
  using type = X2Observation;
  static type make(const X2& s) { return X2Observation(s); }
};
#endif

template <class S>
using LearnedController = PolicyController<S, typename ObservationFor<S>::type>;

/// The goals a system's policy is trained on: poses in the plane, or points in space.
template <class S>
struct GoalSamplerFor {
  using type = PlanarGoalSampler;
};
#if ROGUE_HAS_MUJOCO
template <>
struct GoalSamplerFor<X2> {
  using type = SpatialGoalSampler;
};
#endif

/// The goal task the shipped policies were trained and are evaluated on: the paper's setting
/// (each decision held 1 s, T_max 10 s, eps 0.5), goals 1 to 5 m away.
inline GoalTaskParams default_goal_task() {
  return {};
}

/// The goal task of a system by name: the planar vehicles' default_goal_task; for the MuJoCo
/// robots their roadmaps' decision period and T_max (mushr: 0.2 s and 5 s, goals 0.5 to 3 m; x2:
/// 0.05 s and 5 s, goals 1 to 4 m away in space).
inline GoalTaskParams goal_task_for(const std::string& system) {
  if (system == "mushr")
    return {.control_period = 0.2,
            .max_duration = 5.0,
            .goal_radius = 0.5,
            .min_distance = 0.5,
            .max_distance = 3.0};
  if (system == "x2")
    return {.control_period = 0.05,
            .max_duration = 5.0,
            .goal_radius = 0.5,
            .min_distance = 1.0,
            .max_distance = 4.0};
  return default_goal_task();
}

/// The goal metric: the roadmap's (1 m per m, 0.5 m per rad of heading).
inline WeightedMetric<3> learned_goal_metric() {
  return se2_metric(1.0, 0.5);
}

/// The goal metric of a system's policy: learned_goal_metric, or the Euclidean metric in space for
/// the quadrotor.
template <class S>
WeightedMetric<3> goal_metric_for(const S&) {
  return learned_goal_metric();
}
#if ROGUE_HAS_MUJOCO
inline WeightedMetric<3> goal_metric_for(const X2& s) {
  return s.config_metric();
}

/// A MuJoCo robot's policy depends on the robot, not on the scene it was trained in.
template <int NX, int NU>
std::string policy_system_params(const mujoco::MujocoSystem<NX, NU>& s) {
  return std::string(s.name()) + " robot=" + s.robot_hash();
}
#endif
template <class S>
std::string policy_system_params(const S& s) {
  return s.describe();
}

/// What a policy for `s` must have been trained for: the system and its parameters, and the
/// observation. Compared on loading.
template <class S>
Fingerprint policy_fingerprint(const S& s) {
  Fingerprint fp;
  fp.set("system", std::string(s.name()));
  fp.set("system_params", policy_system_params(s));
  fp.set("observation", std::string(ObservationFor<S>::make(s).name()));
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
  return planar_policy(s, task, {p.max_steering, p.max_speed}, {p.max_steering_rate, p.max_accel});
}

#if ROGUE_HAS_MUJOCO
/// A policy template from scales: observation entries divided by `obs_scale`, actions in
/// [low, high].
template <class S>
Policy scaled_policy(const S& s, const Eigen::VectorXd& obs_scale, const Eigen::VectorXd& low,
                     const Eigen::VectorXd& high) {
  Policy pol;
  pol.obs_offset = Eigen::VectorXd::Zero(obs_scale.size());
  pol.obs_scale = obs_scale.cwiseInverse();
  pol.action_low = low;
  pol.action_high = high;
  pol.fingerprint = policy_fingerprint(s);
  return pol;
}

/// MuSHR: positions by the largest goal distance, speeds by 1 m/s, yaw rate by 2.5 rad/s, the
/// rack by its range; actions are the servo targets (steering angle, speed).
inline Policy policy_template(const Mushr& s, const GoalTaskParams& task = goal_task_for("mushr")) {
  Eigen::VectorXd scale(8);
  scale << task.max_distance, task.max_distance, 1, 1, 1, 1, 2.5, 0.38;
  return scaled_policy(s, scale, s.control_lower(), s.control_upper());
}

/// X2: positions by the largest goal distance, speeds by 2.5 m/s, rates by 3 rad/s; each rotor's
/// thrust in [1.5, 5] N, a box centred on hover, so that exploration starts near hovering (the
/// full [0, 5] N box centres on 2.5 N, below hover, and the untrained policy falls and flips).
inline Policy policy_template(const X2& s, const GoalTaskParams& task = goal_task_for("x2")) {
  Eigen::VectorXd scale(15);
  scale << task.max_distance, task.max_distance, task.max_distance, 1, 1, 1, 1, 1, 1, 2.5, 2.5, 2.5,
      3, 3, 3;
  return scaled_policy(s, scale, Eigen::VectorXd::Constant(4, kX2Hover - 1.75),
                       Eigen::VectorXd::Constant(4, kX2Hover + 1.75));
}
#endif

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
