#pragma once
/// \file
/// Dynobench's 3-D quadrotor, both of its models: `quad3d_v0` (a Crazyflie, controls the four
/// motor forces) and `quad3d_omplapp` (OMPL.app's quadrotor, controls thrust and three body
/// torques). Follows quimortiz/dynobench src/quadrotor.cpp and include/dynobench/quadrotor.hpp
/// (Model_quad3d, Quad3d_params) and include/dynobench/math_utils.hpp (the quaternion helpers),
/// at commit 4ddf7520b9a724f707e45200a0065d61fe8848d5; parameters from models/quad3d_v0.yaml and
/// models/quad3d_omplapp.yaml.
///
/// State (13): position p (m, world frame), orientation quaternion q stored as (qx, qy, qz, qw)
/// (Eigen's coefficient order; identity = (0, 0, 0, 1)), linear velocity v (m/s, world frame),
/// angular velocity w (rad/s, body frame). Control (4): see Quad3dParams::ControlMode.
///
/// One step of length dt, explicit Euler on the old state, as Model_quad3d::step:
///   q_n   = q / |q|                                   (the stored q is normalised on entry)
///   (T, tau) = B0 u                                    (thrust along body z, body torques)
///   a     = (1/m) ((0, 0, -m g) + R(q_n) (0, 0, T))
///   wdot  = J^-1 ((J w) x w + tau)                     (J diagonal)
///   p'    = p + dt v
///   v'    = v + dt a
///   q'    = q_n (x) exp(w dt)                          (Hamilton product, xyzw; not renormalised)
///   w'    = w + dt wdot
/// where exp(phi) = (phi/|phi| sin(|phi|/2), cos(|phi|/2)), or (phi (1/2 - |phi|^2/48),
/// cos(|phi|/2)) when |phi| < 1e-6 (Dynobench's series, which also avoids 0/0).
///
/// B0 (Dynobench's names; u_nominal = m g / 4, the hover force of one motor):
/// - motor forces: T = u_nominal (f1 + f2 + f3 + f4), tau_x = a u_nominal (-f1 - f2 + f3 + f4),
///   tau_y = a u_nominal (-f1 + f2 + f3 - f4), tau_z = t2t u_nominal (-f1 + f2 - f3 + f4) with
///   a = 0.707106781 arm_length (Dynobench's constant, to 9 digits, not sqrt(1/2)); f = (1, 1,
///   1, 1) hovers.
/// - thrust and torques: T = 4 u_nominal u0 = m g u0, tau_i = 20 u_i (N m; Dynobench's hard-coded
///   "nominal angular acceleration"); u = (1, 0, 0, 0) hovers.
///
/// Bounds, as Dynobench's u_lb/u_ub and x_lb/x_ub: each motor force in [0, max_f] (or the thrust
/// and torques in [u_lb, u_ub]); each component of v within +-max_vel and of w within
/// +-max_angular_vel, as constraints, never clamped (state_in_bounds). Positions are bounded by
/// the world (environment/box_world_3d.hpp), the quaternion by nothing but its norm.
///
/// Dynobench's state distance (Model_quad3d::distance, Quad3dDistance here) is the weighted sum
/// w0 |p - p'| + w1 so3(q, q') + w2 |v - v'| + w3 |w - w'|, with so3(q, q') = acos(|q . q'|),
/// half the rotation angle between them, taken as 0 when |q . q'| > 1 - 1e-5 (Dynobench's
/// so3_distance). Its checker uses it for the start, the goal (0.03) and each step's "jump"
/// (0.01).
///
/// The collision shape (Model_quad3d's collision_geometries): one sphere of radius size[0] at the
/// position. Dynobench rotates it by Eigen::Quaterniond(x3, x4, x5, x6), whose four-number
/// constructor reads (w, x, y, z), so not by the state's rotation; for a sphere that is harmless.
/// A box shape would be rotated wrongly, which is why only the sphere, the shape of both model
/// files, is modelled.
///
/// The configuration (for the roadmap) is (x, y, z, yaw); from_config is the hover attitude with
/// that yaw, at rest.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rogue/base/angles.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/concepts/validity.hpp"
#include "rogue/environment/box_world_3d.hpp"
#include "rogue/spaces/weighted_metric.hpp"

namespace rogue {

/// A quad3d model's parameters; the defaults are models/quad3d_v0.yaml's values.
struct Quad3dParams {
  /// What the four controls are (Dynobench's `motor_control`: true, false).
  enum class ControlMode {
    motor_forces,        ///< f1..f4, each in units of the hover force of one motor, m g / 4
    thrust_and_torques,  ///< u0 thrust in units of m g, u1..u3 body torques in units of 20 N m
  };

  std::string name = "quad3d_v0";
  ControlMode control = ControlMode::motor_forces;
  double mass = 0.034;  ///< m, kg
  /// g, m/s^2. Dynobench's model uses its own constant 9.81 whatever its file says (its reader
  /// reads `g` into parameters the model never looks at).
  double gravity = 9.81;
  /// J_v: the diagonal of the inertia matrix, kg m^2.
  std::array<double, 3> inertia{16.571710e-6, 16.655602e-6, 29.261652e-6};
  double arm_length = 0.046;        ///< m (motor forces)
  double thrust_to_torque = 0.006;  ///< t2t, m: yaw torque per unit motor force (motor forces)
  double max_motor_force = 1.3;     ///< max_f, in hover forces of one motor (motor forces)
  /// u_lb and u_ub (thrust and torques; unused with motor forces).
  std::array<double, 4> control_lower{0.0, -2.0, -2.0, -2.0};
  std::array<double, 4> control_upper{1.5, 2.0, 2.0, 2.0};
  /// N m per unit torque control (thrust and torques): Dynobench hard-codes 20.
  double torque_per_unit = 20.0;
  double max_vel = 4.0;          ///< |v_i| bound, m/s, each world axis
  double max_angular_vel = 8.0;  ///< |w_i| bound, rad/s, each body axis
  /// max_acc and max_angular_acc: Dynobench uses them only in its time lower bounds
  /// (Model_quad3d::lower_bound_time), not in the dynamics or the bounds.
  double max_acc = 25.0;
  double max_angular_acc = 20.0;
  double radius = 0.25;     ///< the collision sphere's radius, m (size[0])
  double time_step = 0.01;  ///< dt, s
  /// Dynobench's distance weights: position, orientation, velocity, angular velocity.
  std::array<double, 4> distance_weights{1.0, 0.5, 0.1, 0.05};

  /// models/quad3d_v0.yaml: the Crazyflie, motor forces in [0, 1.3] hover forces.
  static Quad3dParams quad3d_v0() { return Quad3dParams{}; }
  /// models/quad3d_omplapp.yaml: m = 1 kg, J = I, thrust in [0, 1.5] m g, torques in [-2, 2]
  /// x 20 N m. The file's other keys are Dynobench's defaults, unused in this mode.
  static Quad3dParams quad3d_omplapp() {
    Quad3dParams p;
    p.name = "quad3d_omplapp";
    p.control = ControlMode::thrust_and_torques;
    p.mass = 1.0;
    p.inertia = {1.0, 1.0, 1.0};
    return p;
  }

  bool motor_forces() const { return control == ControlMode::motor_forces; }

  /// Throws std::invalid_argument naming the first bad value.
  void validate() const {
    auto positive = [&](double v, const std::string& what) {
      checked(v, kPositive, name + ": " + what);
    };
    positive(mass, "mass");
    positive(gravity, "gravity");
    for (int i = 0; i < 3; ++i) positive(inertia[i], "inertia[" + std::to_string(i) + "]");
    if (motor_forces()) {
      positive(arm_length, "arm_length");
      positive(thrust_to_torque, "thrust_to_torque");
      positive(max_motor_force, "max_motor_force");
    } else {
      positive(torque_per_unit, "torque_per_unit");
      for (int i = 0; i < 4; ++i) {
        const std::string k = "[" + std::to_string(i) + "]";
        checked(control_lower[i], kFinite, name + ": control_lower" + k);
        checked(control_upper[i], kFinite, name + ": control_upper" + k);
        if (!(control_lower[i] <= control_upper[i]))
          throw std::invalid_argument(name + ": control_lower" + k + " must be <= control_upper" +
                                      k);
      }
    }
    positive(max_vel, "max_vel");
    positive(max_angular_vel, "max_angular_vel");
    positive(max_acc, "max_acc");
    positive(max_angular_acc, "max_angular_acc");
    positive(radius, "radius");
    positive(time_step, "time_step");
    for (int i = 0; i < 4; ++i)
      checked(distance_weights[i], kNonNegative,
              name + ": distance_weights[" + std::to_string(i) + "]");
  }
};

/// Dynobench's quad3d state distance (see the file comment); models rogue::Distance. Not quite
/// a metric: orientations closer than acos(1 - 1e-5) ~ 0.0045 rad (half angle) count as equal.
class Quad3dDistance {
 public:
  using State = Eigen::Matrix<double, 13, 1>;

  Quad3dDistance() = default;
  /// Throws std::invalid_argument for a negative or non-finite weight.
  explicit Quad3dDistance(const std::array<double, 4>& weights) : w_(weights) {
    for (double w : w_)
      if (!(w >= 0) || !std::isfinite(w))
        throw std::invalid_argument("Quad3dDistance: weights must be finite and >= 0");
  }

  /// acos(|a . b|), 0 when |a . b| > 1 - 1e-5 (Dynobench's so3_distance, which also refuses
  /// quaternions whose norm is more than 1e-5 from 1; here they are taken as they are).
  static double orientation_distance(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
    constexpr double snap = 1e-5;
    const double dq = std::abs(a.dot(b));
    return dq > 1.0 - snap ? 0.0 : std::acos(dq);
  }

  double distance(const State& a, const State& b) const {
    return w_[0] * (a.head<3>() - b.head<3>()).norm() +
           w_[1] * orientation_distance(a.segment<4>(3), b.segment<4>(3)) +
           w_[2] * (a.segment<3>(7) - b.segment<3>(7)).norm() +
           w_[3] * (a.segment<3>(10) - b.segment<3>(10)).norm();
  }
  const std::array<double, 4>& weights() const { return w_; }

 private:
  std::array<double, 4> w_{1.0, 0.5, 0.1, 0.05};
};

static_assert(Distance<Quad3dDistance, Quad3dDistance::State>);

/// Dynobench's quad3d (see the file comment): a System, with Dynobench's bounds, distance and
/// collision sphere.
class Quad3d {
 public:
  using State = Eigen::Matrix<double, 13, 1>;  ///< p (3), q xyzw (4), v (3), w body (3)
  using Control = Eigen::Vector4d;             ///< f1..f4, or thrust and three torques
  using Config = Eigen::Vector4d;              ///< x, y, z, yaw

  explicit Quad3d(Quad3dParams p = Quad3dParams::quad3d_v0()) : p_(std::move(p)) {
    p_.validate();
    // Model_quad3d's constructor, in its order of operations.
    const double u_nominal = p_.mass * p_.gravity / 4.0;
    if (p_.motor_forces()) {
      const double arm = 0.707106781 * p_.arm_length;
      const double t2t = p_.thrust_to_torque;
      mixer_ << 1, 1, 1, 1, -arm, -arm, arm, arm, -arm, arm, arm, -arm, -t2t, t2t, -t2t, t2t;
      mixer_ *= u_nominal;
      lower_.setZero();
      upper_.setConstant(p_.max_motor_force);
    } else {
      mixer_.setIdentity();
      mixer_(0, 0) *= u_nominal * 4;
      for (int i = 1; i < 4; ++i) mixer_(i, i) *= p_.torque_per_unit;
      lower_ = Control(p_.control_lower.data());
      upper_ = Control(p_.control_upper.data());
    }
    inertia_ = Eigen::Vector3d(p_.inertia.data());
    inverse_inertia_ = inertia_.cwiseInverse();
    inverse_mass_ = 1.0 / p_.mass;
    weight_ = Eigen::Vector3d(0.0, 0.0, -p_.mass * p_.gravity);
  }

  const Quad3dParams& params() const { return p_; }
  std::string_view name() const { return p_.name; }
  /// Every parameter that changes the dynamics, bounds or shape, for fingerprints and reports.
  std::string describe() const {
    char b[480];
    if (p_.motor_forces())
      std::snprintf(b, sizeof b,
                    "%s motor_forces m=%g g=%g J=(%g,%g,%g) arm=%g t2t=%g max_f=%g v=%g w=%g r=%g "
                    "dt=%g",
                    p_.name.c_str(), p_.mass, p_.gravity, p_.inertia[0], p_.inertia[1],
                    p_.inertia[2], p_.arm_length, p_.thrust_to_torque, p_.max_motor_force,
                    p_.max_vel, p_.max_angular_vel, p_.radius, p_.time_step);
    else
      std::snprintf(b, sizeof b,
                    "%s thrust_and_torques m=%g g=%g J=(%g,%g,%g) torque=%g u=[%g,%g,%g,%g]..[%g,"
                    "%g,%g,%g] v=%g w=%g r=%g dt=%g",
                    p_.name.c_str(), p_.mass, p_.gravity, p_.inertia[0], p_.inertia[1],
                    p_.inertia[2], p_.torque_per_unit, lower_[0], lower_[1], lower_[2], lower_[3],
                    upper_[0], upper_[1], upper_[2], upper_[3], p_.max_vel, p_.max_angular_vel,
                    p_.radius, p_.time_step);
    return b;
  }
  double time_step() const { return p_.time_step; }

  /// One explicit Euler step (see the file comment). dt = 0 returns x itself: Dynobench would
  /// still renormalise q, which may change its last bit.
  State step(const State& x, const Control& u, double dt) const {
    if (dt == 0.0) return x;
    const Eigen::Vector4d eta = mixer_ * u;
    const Eigen::Vector3d thrust(0.0, 0.0, eta[0]);
    const Eigen::Vector3d torque = eta.tail<3>();

    const Eigen::Vector4d q = x.segment<4>(3).normalized();
    const Eigen::Vector3d vel = x.segment<3>(7);
    const Eigen::Vector3d w = x.segment<3>(10);

    const Eigen::Vector3d accel = inverse_mass_ * (weight_ + rotate(q, thrust));
    const Eigen::Vector3d angular_accel =
        inverse_inertia_.cwiseProduct(cross(inertia_.cwiseProduct(w), w) + torque);

    State n;
    n.head<3>() = x.head<3>() + dt * vel;
    n.segment<3>(7) = vel + dt * accel;
    n.segment<4>(3) = quaternion_product(q, exp_map(w * dt));
    n.segment<3>(10) = w + dt * angular_accel;
    return n;
  }

  /// Velocities within Dynobench's x_lb/x_ub (up to 1e-9, rounding only) and a quaternion whose
  /// norm is within 1e-5 of 1 (Dynobench's distance refuses others). Positions are the world's.
  bool state_in_bounds(const State& x) const {
    constexpr double tol = 1e-9;
    if (!all_finite(x)) return false;
    if (!(x.segment<3>(7).cwiseAbs().maxCoeff() <= p_.max_vel + tol)) return false;
    if (!(x.segment<3>(10).cwiseAbs().maxCoeff() <= p_.max_angular_vel + tol)) return false;
    return std::abs(x.segment<4>(3).norm() - 1.0) <= 1e-5;
  }

  /// Position and yaw (the heading of the body x axis projected on the horizontal plane; any
  /// value when the body x axis is vertical).
  Config to_config(const State& x) const {
    const double qx = x[3], qy = x[4], qz = x[5], qw = x[6];
    // Both arguments scale with |q|^2, so a slightly unnormalised q gives the same yaw.
    const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), qw * qw + qx * qx - qy * qy - qz * qz);
    return Config(x[0], x[1], x[2], yaw);
  }
  /// Hovering attitude (level, yaw q[3]) at rest.
  State from_config(const Config& q) const {
    State x = State::Zero();
    x.head<3>() = q.head<3>();
    const double half = 0.5 * wrap_angle(q[3]);
    x[5] = std::sin(half);
    x[6] = std::cos(half);
    return x;
  }
  /// The hover attitude with q's yaw, velocities uniform within their bounds.
  State sample_state(const Config& q, Rng& rng) const {
    State x = from_config(q);
    for (int i = 7; i < 10; ++i) x[i] = rng.uniform(-p_.max_vel, p_.max_vel);
    for (int i = 10; i < 13; ++i) x[i] = rng.uniform(-p_.max_angular_vel, p_.max_angular_vel);
    return x;
  }

  /// The control that holds a level, resting quadrotor still (Dynobench's u_0).
  Control hover_control() const {
    return p_.motor_forces() ? Control(1.0, 1.0, 1.0, 1.0) : Control(1.0, 0.0, 0.0, 0.0);
  }
  const Control& control_lower() const { return lower_; }
  const Control& control_upper() const { return upper_; }
  Control sample_control(Rng& rng) const {
    Control u;
    for (int i = 0; i < 4; ++i) u[i] = rng.uniform(lower_[i], upper_[i]);
    return u;
  }
  bool control_in_bounds(const Control& u) const {
    constexpr double tol = 1e-9;
    return u.allFinite() && (u.array() >= lower_.array() - tol).all() &&
           (u.array() <= upper_.array() + tol).all();
  }
  Control clamp_control(const Control& u) const { return u.cwiseMax(lower_).cwiseMin(upper_); }

  /// The collision shape at x: one sphere at the position.
  std::array<Sphere, 1> collision_shapes(const State& x) const {
    return {Sphere{x.head<3>(), p_.radius}};
  }

  /// Largest speed, m/s, while the velocity bounds hold: every component at max_vel.
  double max_speed() const { return std::sqrt(3.0) * p_.max_vel; }
  /// The largest |a|: full thrust adds to gravity at worst (upside down), m/s^2.
  double max_accel() const {
    const double thrust = p_.motor_forces() ? p_.max_motor_force  // x 4 motors x m g / 4, over m
                                            : std::max(std::abs(lower_[0]), std::abs(upper_[0]));
    return (thrust + 1.0) * p_.gravity;
  }
  /// The farthest the position moves within t seconds from rest (explicit Euler, speed at most
  /// max_speed() while the velocity bounds hold, changed by at most max_accel() dt a step).
  double max_travel_from_rest(double t) const {
    return euler_travel_from_rest(max_speed(), max_accel(), p_.time_step, t);
  }

  /// Tree metric: position 1, quaternion entries 0.5 (|dq| is about half the angle, as
  /// Dynobench's so3 term), velocity 0.1 s, angular velocity 0.05 m s/rad: Dynobench's weights
  /// on a Euclidean norm. q and -q, one attitude, are far apart in it.
  WeightedMetric<13> state_metric() const {
    const auto& w = p_.distance_weights;
    std::array<double, 13> weights{};
    for (int i = 0; i < 13; ++i) weights[i] = w[i < 3 ? 0 : i < 7 ? 1 : i < 10 ? 2 : 3];
    std::array<bool, 13> wrapped{};
    return WeightedMetric<13>(weights, wrapped);
  }
  /// Configuration metric: position in m, yaw 0.25 m/rad (Dynobench's orientation weight 0.5 on
  /// its half-angle term), yaw wrapped.
  WeightedMetric<4> config_metric() const {
    return WeightedMetric<4>({1.0, 1.0, 1.0, 0.25}, {false, false, false, true});
  }
  /// Dynobench's own distance with the model's weights.
  Quad3dDistance dynobench_distance() const { return Quad3dDistance(p_.distance_weights); }

  static constexpr std::array<Component, 13> state_components() {
    return {{{"x", "m"},
             {"y", "m"},
             {"z", "m"},
             {"qx", "1"},
             {"qy", "1"},
             {"qz", "1"},
             {"qw", "1"},
             {"vx", "m/s"},
             {"vy", "m/s"},
             {"vz", "m/s"},
             {"wx", "rad/s"},
             {"wy", "rad/s"},
             {"wz", "rad/s"}}};
  }
  std::array<Component, 4> control_components() const {
    if (p_.motor_forces())
      return {{{"f1", "m*g/4"}, {"f2", "m*g/4"}, {"f3", "m*g/4"}, {"f4", "m*g/4"}}};
    return {{{"thrust", "m*g"}, {"tau_x", "20 N*m"}, {"tau_y", "20 N*m"}, {"tau_z", "20 N*m"}}};
  }

  /// R(q) v for a unit quaternion q = (x, y, z, w), as Eigen's Quaternion::_transformVector:
  /// v + w t + (x, y, z) x t with t = 2 (x, y, z) x v.
  static Eigen::Vector3d rotate(const Eigen::Vector4d& q, const Eigen::Vector3d& v) {
    const Eigen::Vector3d axis = q.head<3>();
    Eigen::Vector3d t = cross(axis, v);
    t += t;
    return v + q[3] * t + cross(axis, t);
  }
  /// The Hamilton product p q, both in (x, y, z, w) order (Dynobench's quat_product).
  static Eigen::Vector4d quaternion_product(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
    const double px = p[0], py = p[1], pz = p[2], pw = p[3];
    const double qx = q[0], qy = q[1], qz = q[2], qw = q[3];
    return Eigen::Vector4d(
        pw * qx + px * qw + py * qz - pz * qy, pw * qy - px * qz + py * qw + pz * qx,
        pw * qz + px * qy - py * qx + pz * qw, pw * qw - px * qx - py * qy - pz * qz);
  }
  /// The unit quaternion of the rotation vector phi (Dynobench's __get_quat_from_ang_vel_time).
  static Eigen::Vector4d exp_map(const Eigen::Vector3d& phi) {
    const double theta = phi.norm();
    Eigen::Vector4d q;
    if (theta < 1e-6) {
      q.head<3>() = phi * (0.5 - theta * theta / 48.0);
    } else {
      const Eigen::Vector3d axis = phi / theta;
      q.head<3>() = axis * std::sin(0.5 * theta);
    }
    q[3] = std::cos(0.5 * theta);
    return q;
  }

 private:
  static Eigen::Vector3d cross(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return Eigen::Vector3d(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                           a[0] * b[1] - a[1] * b[0]);
  }

  Quad3dParams p_;
  Eigen::Matrix4d mixer_;  // Dynobench's B0: controls to (thrust, torques)
  Control lower_, upper_;
  Eigen::Vector3d inertia_, inverse_inertia_, weight_;
  double inverse_mass_ = 1.0;
};

static_assert(System<Quad3d>);
static_assert(SphereShapedSystem<Quad3d>);
static_assert(MotionValidityChecker<BoxWorld3dValidity<Quad3d>, Quad3d::State>);

}  // namespace rogue
