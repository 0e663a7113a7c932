#pragma once
/// \file
/// Analytic goal-reaching controller for Dynobench's 3-D quadrotors, quad3d_v0 (motor forces)
/// and quad3d_omplapp (thrust and body torques), systems/dynobench/quad3d.hpp: a geometric cascade
/// in the manner of Lee, Leok and McClamroch (CDC 2010, "Geometric tracking control of a quadrotor
/// UAV on SE(3)"): position -> velocity -> thrust vector -> desired rotation (body z along the
/// thrust vector, body x toward the goal's yaw) -> body rate -> torque, saturated at every layer
/// (see controllers/rotor_cascade.hpp for why a cascade and the shared gains).
///
/// What "reaching q = (x, y, z, yaw)" means: hovering at rest at (x, y, z), level, with the body x
/// axis at heading yaw: the state Quad3d::from_config(q). Every yaw can be held at rest.
///
/// One decision, per control step (designed to be re-evaluated every dt):
/// 1. Velocity reference per world axis, detail::approach_speed (braking-limited; descending
///    brakes with the thrust's excess over the weight only).
/// 2. Thrust vector f = m (k_v (v_ref - v) + g z): vertical part in [min_lift m g, largest
///    thrust], horizontal part within thrust_fraction of the largest thrust and within max_tilt.
/// 3. Desired body z: along f, or straight up while the body z points below the horizon (level
///    first, as the planar controller). Collective: f projected on the CURRENT body z, >= 0.
/// 4. Attitude error: the rotation vector of q^-1 q_des (body frame, the short way round); body
///    rate reference per body axis, braking-limited by that axis' torque authority and within
///    rate_fraction of max_angular_vel.
/// 5. Torque = J (w_ref - w) / rate_time_constant - (J w) x w (cancelling the gyroscopic term of
///    Dynobench's wdot = J^-1 ((J w) x w + tau)), each axis cut so that the next body rate stays
///    within velocity_guard of its bound.
/// 6. Controls. Motor forces: the torques through the inverse of Dynobench's mixer, roll and pitch
///    scaled down first to what the motors' range allows, then yaw, then the collective moved into
///    what is left (torque before thrust). Thrust and torques: each clamped to its bound. Last, the
///    collective that keeps the next velocity within velocity_guard of its bound, when one does.
///
/// Measured (tests/test_dynobench_controllers.cpp, run with -s; 50 seeded starts at rest,
/// starts and goals uniform in [0, 5]^3 m with uniform yaw, 10 s; every run within 0.1 and 0.03
/// of the target in Dynobench's distance, no control or state outside the bounds):
///
///   model            start              mean / worst time to 0.03
///   quad3d_v0        level              3.4 / 4.5 s
///   quad3d_v0        any attitude       4.1 / 7.2 s
///   quad3d_omplapp   level              2.5 / 3.5 s
///   quad3d_omplapp   any attitude       3.2 / 5.0 s
///
/// Dynobench's six problems' start and goal for each model (empty world): all reached, the
/// upside-down recoveries in 3.8 to 4.7 s.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "rogue/concepts/controller.hpp"
#include "rogue/controllers/rotor_cascade.hpp"
#include "rogue/systems/dynobench/quad3d.hpp"

namespace rogue {

/// The cascade of the file comment for Quad3d (either control mode); models rogue::Controller.
class Quad3dReaching {
 public:
  using System = Quad3d;
  using State = Quad3d::State;
  using Control = Quad3d::Control;
  using Config = Quad3d::Config;

  /// Throws std::invalid_argument for bad parameters, or a model that cannot hover, or whose
  /// torque bounds do not contain 0.
  explicit Quad3dReaching(Quad3d system, RotorCascadeParams p = {})
      : system_(std::move(system)), p_(p) {
    p_.validate();
    const auto& sp = system_.params();
    if (!(p_.rate_time_constant >= system_.time_step()))
      throw std::invalid_argument(
          "RotorCascadeParams.rate_time_constant: expected at least the system's step");
    const double weight = sp.mass * sp.gravity;
    inertia_ = Eigen::Vector3d(sp.inertia.data());
    if (sp.motor_forces()) {
      unit_force_ = weight / 4.0;  // Dynobench's u_nominal: one motor at f = 1
      arm_ = 0.707106781 * sp.arm_length;
      max_total_ = 4.0 * sp.max_motor_force * unit_force_;
      min_total_ = 0.0;
      // Two motors at max_f, two at 0.
      const double pair = 2.0 * sp.max_motor_force * unit_force_;
      max_torque_ = Eigen::Vector3d(arm_ * pair, arm_ * pair, sp.thrust_to_torque * pair);
    } else {
      const auto& lo = system_.control_lower();
      const auto& hi = system_.control_upper();
      min_total_ = lo[0] * weight;
      max_total_ = hi[0] * weight;
      for (int i = 0; i < 3; ++i) {
        if (!(lo[i + 1] <= 0.0 && hi[i + 1] >= 0.0))
          throw std::invalid_argument(std::string(system_.name()) +
                                      ": Quad3dReaching needs torque bounds that contain 0");
        max_torque_[i] = sp.torque_per_unit * std::min(-lo[i + 1], hi[i + 1]);
      }
    }
    if (!(max_total_ > weight))
      throw std::invalid_argument(std::string(system_.name()) +
                                  ": Quad3dReaching needs a largest thrust above the weight");
  }

  /// The target state of goal q: hovering level at q's position with q's yaw, at rest.
  State target(const Config& q) const { return system_.from_config(q); }

  Control control(const State& x, const Config& q) const {
    const auto& sp = system_.params();
    const double g = sp.gravity, m = sp.mass, dt = system_.time_step();
    const Eigen::Vector3d p = x.head<3>(), v = x.segment<3>(7), w = x.segment<3>(10);
    const Eigen::Quaterniond attitude =
        Eigen::Quaterniond(x[6], x[3], x[4], x[5]).normalized();  // (w, x, y, z)
    const Eigen::Matrix3d rotation = attitude.toRotationMatrix();
    const Eigen::Vector3d body_z = rotation.col(2);

    // 1. Velocity reference.
    const double excess = max_total_ / m - g;  // largest upward acceleration when level
    const double horizontal = std::sqrt(std::max(0.0, max_total_ * max_total_ / (m * m) - g * g));
    const double v_limit = p_.speed_fraction * sp.max_vel;
    const Eigen::Vector3d error = q.head<3>() - p;
    Eigen::Vector3d v_ref;
    for (int i = 0; i < 2; ++i)
      v_ref[i] =
          detail::approach_speed(error[i], p_.k_position, p_.brake_fraction * horizontal, v_limit);
    v_ref[2] = detail::approach_speed(error[2], p_.k_position,
                                      p_.brake_fraction * (error[2] > 0 ? g : excess), v_limit);

    // 2. Thrust vector, N.
    Eigen::Vector3d f = m * p_.k_velocity * (v_ref - v);
    f[2] = std::clamp(f[2] + m * g, p_.min_lift_fraction * m * g, max_total_);
    const double f_cap = p_.thrust_fraction * max_total_;
    const double side_cap = std::min(std::sqrt(std::max(0.0, f_cap * f_cap - f[2] * f[2])),
                                     f[2] * std::tan(p_.max_tilt));
    const double side = std::hypot(f[0], f[1]);
    if (side > side_cap) f.head<2>() *= side_cap / side;

    // 3. Desired body z and the collective along the current one.
    const Eigen::Vector3d z_ref = body_z[2] < 0.0 ? Eigen::Vector3d::UnitZ() : f.normalized();
    double collective = std::max(0.0, f.dot(body_z));

    // Desired rotation: body z along z_ref, body x in the vertical plane of the goal heading.
    const Eigen::Vector3d heading(std::cos(q[3]), std::sin(q[3]), 0.0);
    const Eigen::Vector3d y_ref = z_ref.cross(heading).normalized();  // |z_ref . z| > 0: defined
    Eigen::Matrix3d desired;
    desired.col(0) = y_ref.cross(z_ref);
    desired.col(1) = y_ref;
    desired.col(2) = z_ref;
    Eigen::Quaterniond error_rotation = attitude.conjugate() * Eigen::Quaterniond(desired);
    if (error_rotation.w() < 0) error_rotation.coeffs() = -error_rotation.coeffs();
    const Eigen::AngleAxisd angle_axis(error_rotation);
    const Eigen::Vector3d attitude_error = angle_axis.angle() * angle_axis.axis();  // body frame

    // 4-5. Body-rate reference and torque.
    const double w_limit = p_.rate_fraction * sp.max_angular_vel;
    const Eigen::Vector3d momentum = inertia_.cwiseProduct(w);
    const Eigen::Vector3d gyroscopic = momentum.cross(w);  // (J w) x w
    Eigen::Vector3d torque;
    for (int i = 0; i < 3; ++i) {
      const double brake = p_.brake_fraction * max_torque_[i] / inertia_[i];
      const double w_ref = detail::approach_speed(attitude_error[i], p_.k_attitude, brake, w_limit);
      double alpha = (w_ref - w[i]) / p_.rate_time_constant;
      // The next rate within velocity_guard of its bound: w + dt (gyroscopic + torque) / J.
      const double free = gyroscopic[i] / inertia_[i];
      const double w_max = p_.velocity_guard * sp.max_angular_vel;
      alpha = std::clamp(alpha, (-w_max - w[i]) / dt, (w_max - w[i]) / dt);
      torque[i] = inertia_[i] * (alpha - free);
    }

    // 6. Controls.
    const double g_dt_m = dt / m;
    const Eigen::Vector3d v_free = v - Eigen::Vector3d(0.0, 0.0, g * dt);
    const double bound = p_.velocity_guard * sp.max_vel;
    if (!sp.motor_forces()) {
      for (int i = 0; i < 3; ++i)
        torque[i] = std::clamp(torque[i], -max_torque_[i], max_torque_[i]);
      collective = std::clamp(collective, min_total_, max_total_);
      collective = detail::guarded_collective<3>(v_free, body_z * g_dt_m, bound, collective,
                                                 min_total_, max_total_);
      const Control u(collective / (m * g), torque[0] / sp.torque_per_unit,
                      torque[1] / sp.torque_per_unit, torque[2] / sp.torque_per_unit);
      return system_.clamp_control(u);
    }
    // Motor forces, in units of unit_force_, from Dynobench's mixer rows (1, 1, 1, 1),
    // a (-1, -1, 1, 1), a (-1, 1, 1, -1), t2t (-1, 1, -1, 1): orthogonal, so the inverse is each
    // row over its squared norm.
    const double f_max = sp.max_motor_force;
    const Eigen::Vector4d roll(-1, -1, 1, 1), pitch(-1, 1, 1, -1), yaw(-1, 1, -1, 1);
    const Eigen::Vector4d tilt_part =
        (roll * torque[0] + pitch * torque[1]) / (4.0 * arm_ * unit_force_);
    const Eigen::Vector4d yaw_part = yaw * torque[2] / (4.0 * sp.thrust_to_torque * unit_force_);
    auto spread = [](const Eigen::Vector4d& d) { return d.maxCoeff() - d.minCoeff(); };
    Eigen::Vector4d d = tilt_part;
    if (spread(d) > f_max) d *= f_max / spread(d);
    // The largest share of the yaw part that keeps every pair of motors within f_max of each other.
    double yaw_share = 1.0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const double grow = yaw_part[i] - yaw_part[j];
        if (grow > 1e-15) yaw_share = std::min(yaw_share, (f_max - (d[i] - d[j])) / grow);
      }
    d += std::max(0.0, yaw_share) * yaw_part;
    // Collective per motor: b, with every b + d_i in [0, f_max].
    const double lo = -d.minCoeff(), hi = f_max - d.maxCoeff();
    const double total_lo = 4.0 * unit_force_ * lo, total_hi = 4.0 * unit_force_ * std::max(lo, hi);
    collective = std::clamp(collective, total_lo, total_hi);
    collective = detail::guarded_collective<3>(v_free, body_z * g_dt_m, bound, collective, total_lo,
                                               total_hi);
    const Control u = Eigen::Vector4d::Constant(collective / (4.0 * unit_force_)) + d;
    return system_.clamp_control(u);
  }

  static constexpr std::string_view name() { return "quad3d_reaching"; }
  /// Name and every parameter, for fingerprints.
  std::string describe() const { return std::string(name()) + " " + p_.describe(); }
  const RotorCascadeParams& params() const { return p_; }
  const Quad3d& system() const { return system_; }

 private:
  Quad3d system_;
  RotorCascadeParams p_;
  Eigen::Vector3d inertia_ = Eigen::Vector3d::Ones();
  Eigen::Vector3d max_torque_ = Eigen::Vector3d::Zero();  ///< largest |torque| per body axis, N m
  double unit_force_ = 1.0;                               ///< motor forces: N per unit control
  double arm_ = 0.0;                                      ///< motor forces: the roll/pitch lever, m
  double min_total_ = 0.0, max_total_ = 0.0;              ///< range of the total thrust, N
};

static_assert(Controller<Quad3dReaching, Quad3d>);

}  // namespace rogue
