#pragma once
/// \file
/// What the learned policies of the MuJoCo robots observe (their descriptions in
/// systems/robots.hpp name these).

#if ROGUE_HAS_MUJOCO

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string_view>

#include "systems/mujoco_robots.hpp"

namespace rogue::examples {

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

}  // namespace rogue::examples

#endif  // ROGUE_HAS_MUJOCO
