#pragma once
/// \file
/// Analytic goal-reaching controllers for the MuJoCo robots (the "pose" controller of each):
/// - MushrPoseReaching: the polar pose-reaching law of pose_reaching.hpp, turned into the
///   car's commands: the throttle servo takes the commanded speed directly (m/s) and the
///   steering servo the angle that gives the commanded turn rate at that speed (bicycle model);
/// - X2PositionControl: a geometric controller (Lee, Leok and McClamroch 2010) toward a position
///   at rest: a PD law on position gives the thrust vector, a PD law on the rotation (SO(3)
///   error) the torques, and the rotor thrusts solve the mixing matrix read from the model's
///   thrust sites and yaw gears.
/// Both model rogue::Controller, are stateless and deterministic; copies are independent.

#if ROGUE_HAS_MUJOCO

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "rogue/base/angles.hpp"
#include "rogue/controllers/pose_reaching.hpp"
#include "systems/mujoco_robots.hpp"

namespace rogue::examples {

/// MuSHR-like car: pose law gains, and what the bicycle model needs.
struct MushrPoseReachingParams {
  PoseReachingParams law = [] {
    PoseReachingParams p;
    p.k_rho = 0.8;
    p.k_alpha = 2.5;
    p.k_beta = -0.6;
    p.allow_reverse = true;  // the MuSHR reverses as fast as it drives
    p.lookahead = 0.3;
    return p;
  }();
  double wheelbase = 0.2965;            ///< m
  double min_speed_for_steering = 0.3;  ///< m/s: the turn-rate-to-angle map below this speed
};

class MushrPoseReaching {
 public:
  using System = Mushr;
  explicit MushrPoseReaching(const Mushr& s, MushrPoseReachingParams p = {})
      : lower_(s.control_lower()),
        upper_(s.control_upper()),
        root_(s.layout().root_qpos()),
        root_v_(s.model()->nq + s.layout().root_qvel()),
        p_(std::move(p)) {
    p_.law.validate();
  }

  Mushr::Control control(const Mushr::State& x, const Mushr::Config& q) const {
    const double yaw = mujoco::yaw_of(x.data() + root_ + 3);
    const double vx = x[root_v_], vy = x[root_v_ + 1];
    const double v = vx * std::cos(yaw) + vy * std::sin(yaw);  // forward speed
    const double yaw_rate = x[root_v_ + 5];                    // body z ~ world z when level
    // Evaluate the law where the car will be `lookahead` from now, as PoseReaching does.
    const double t = p_.law.lookahead;
    const double px = x[root_] + vx * t, py = x[root_ + 1] + vy * t;
    const VelocityCommand cmd = polar_law(px, py, wrap_angle(yaw + yaw_rate * t), v, q, p_.law);
    const double speed = std::clamp(cmd.v, lower_[1], upper_[1]);
    const double ref = std::max(std::abs(speed), p_.min_speed_for_steering);
    double steer = std::atan(p_.wheelbase * cmd.omega / ref);
    if (speed < 0) steer = -steer;  // reversing: the same turn needs the opposite wheel angle
    Mushr::Control u(std::clamp(steer, lower_[0], upper_[0]), speed);
    return u;
  }

  std::string describe() const {
    char b[200];
    std::snprintf(b, sizeof b, "mushr_pose(k_rho=%g k_alpha=%g k_beta=%g reverse=%d lookahead=%g)",
                  p_.law.k_rho, p_.law.k_alpha, p_.law.k_beta, p_.law.allow_reverse ? 1 : 0,
                  p_.law.lookahead);
    return b;
  }

 private:
  Mushr::Control lower_, upper_;
  int root_, root_v_;
  MushrPoseReachingParams p_;
};

struct X2PositionControlParams {
  double k_position = 2.0;  ///< 1/s^2: acceleration per metre of error
  double k_velocity = 2.5;  ///< 1/s: acceleration per m/s of velocity
  double max_error = 1.5;   ///< m: the position error is saturated here (limits the speed)
  double max_horizontal_accel = 3.0;  ///< m/s^2: limits the tilt (about 17 deg)
  double max_vertical_accel = 3.0;    ///< m/s^2
  double k_rotation = 60.0;  ///< 1/s^2 (times the inertia): torque per radian of attitude error
  double k_rate = 12.0;      ///< 1/s (times the inertia): torque per rad/s of body rate
  double gravity = 9.81;
};

class X2PositionControl {
 public:
  using System = X2;
  explicit X2PositionControl(const X2& s, X2PositionControlParams p = {})
      : lower_(s.control_lower()), upper_(s.control_upper()), p_(p) {
    const mjModel* m = s.model().get();
    const int body = s.layout().root_body();
    mass_ = m->body_subtreemass[body];
    for (int k = 0; k < 3; ++k) inertia_[k] = m->body_inertia[3 * body + k];
    // Wrench (thrust along body z, torques about body x, y, z) of each rotor per newton, from the
    // thrust sites' positions in the root frame at qpos0 (sites may sit on child bodies).
    mjData* d = mj_makeData(m);
    mj_kinematics(m, d);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> root_rot(d->xmat +
                                                                                  9 * body);
    const Eigen::Map<const Eigen::Vector3d> root_pos(d->xpos + 3 * body);
    Eigen::Matrix4d mix;
    for (int i = 0; i < 4; ++i) {
      if (m->actuator_trntype[i] != mjTRN_SITE)
        throw mujoco::ModelError(
            s.model().label(), "x2: actuator " + std::to_string(i) + " must act on a thrust site");
      const int site = m->actuator_trnid[2 * i];
      const Eigen::Vector3d r =
          root_rot.transpose() *
          (Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site) - root_pos);
      const double* g = m->actuator_gear + 6 * i;
      mix(0, i) = g[2];
      mix(1, i) = r[1] * g[2] + g[3];
      mix(2, i) = -r[0] * g[2] + g[4];
      mix(3, i) = g[5];
    }
    mj_deleteData(d);
    unmix_ = mix.inverse();
    if (!unmix_.allFinite())
      throw mujoco::ModelError(s.model().label(), "x2: the rotors' mixing matrix is singular");
  }

  X2::Control control(const X2::State& x, const X2::Config& goal) const {
    const Eigen::Vector3d pos = x.segment<3>(0), vel = x.segment<3>(7), rate = x.segment<3>(10);
    Eigen::Quaterniond quat(x[3], x[4], x[5], x[6]);
    quat.normalize();
    const Eigen::Matrix3d R = quat.toRotationMatrix();
    Eigen::Vector3d err = goal - pos;
    if (err.norm() > p_.max_error) err *= p_.max_error / err.norm();
    Eigen::Vector3d acc = p_.k_position * err - p_.k_velocity * vel;
    const double h = acc.head<2>().norm();
    if (h > p_.max_horizontal_accel) acc.head<2>() *= p_.max_horizontal_accel / h;
    acc.z() = std::clamp(acc.z(), -p_.max_vertical_accel, p_.max_vertical_accel);
    const Eigen::Vector3d force = mass_ * (acc + Eigen::Vector3d(0, 0, p_.gravity));
    // Desired attitude: body z along the force, heading kept.
    const Eigen::Vector3d b3 = force.normalized();
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
    const Eigen::Vector3d b2 = b3.cross(heading).normalized();
    Eigen::Matrix3d Rd;
    Rd.col(0) = b2.cross(b3);
    Rd.col(1) = b2;
    Rd.col(2) = b3;
    const Eigen::Matrix3d E = 0.5 * (Rd.transpose() * R - R.transpose() * Rd);
    const Eigen::Vector3d e_rot(E(2, 1), E(0, 2), E(1, 0));
    const Eigen::Vector3d torque = inertia_.cwiseProduct(-p_.k_rotation * e_rot - p_.k_rate * rate);
    const double thrust = force.dot(R.col(2));
    Eigen::Vector4d wrench(thrust, torque.x(), torque.y(), torque.z());
    Eigen::Vector4d f = unmix_ * wrench;
    X2::Control u;
    for (int i = 0; i < 4; ++i) u[i] = std::clamp(f[i], lower_[i], upper_[i]);
    return u;
  }

  std::string describe() const {
    char b[200];
    std::snprintf(b, sizeof b, "x2_position(kp=%g kv=%g max_err=%g kR=%g kw=%g)", p_.k_position,
                  p_.k_velocity, p_.max_error, p_.k_rotation, p_.k_rate);
    return b;
  }

 private:
  X2::Control lower_, upper_;
  X2PositionControlParams p_;
  double mass_ = 1.0;
  Eigen::Vector3d inertia_ = Eigen::Vector3d::Ones();
  Eigen::Matrix4d unmix_;
};

}  // namespace rogue::examples

#endif  // ROGUE_HAS_MUJOCO
