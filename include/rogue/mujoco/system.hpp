#pragma once
/// \file
/// MujocoSystem: a rogue System over a MuJoCo model (MujocoValidity, contact-based validity, is
/// in mujoco/validity.hpp).
///
/// - State: qpos, then qvel, then act (actuator activations, if any): nq + nv + na numbers, fixed
///   at compile time (NX) and checked against the model when the system is made.
/// - Control: one number per actuator (NU), within the actuators' ctrlrange.
/// - step(x, u, dt): copies x and u into this copy's mjData and calls mj_step frame_skip times
///   (time_step() = frame_skip * the model's timestep). The solver's warm start is cleared before
///   every mj_step, so a step is a function of (x, u) alone: the same inputs give the same bits, in
///   any order, in any copy. A step the engine could not complete (MuJoCo's bad-qacc reset) returns
///   a NaN state, which no validity check accepts, instead of the reset state. With frame_skip > 1,
///   contacts between robot and obstacles at intermediate steps make the step return a NaN state
///   too.
/// - Config: (x, y, yaw) of the root body for a ground robot (ConfigMap::planar) or (x, y, z) for
///   a flying one (ConfigMap::spatial). from_config places the robot at rest: the model's qpos0
///   with the root moved there (a ground robot at the ground height under it plus its resting
///   height in qpos0, level), every velocity zero.
/// - engine_steps(): mj_step calls made by this copy, the cost unit the paper reports. The
///   StepPropagator's dynamics_steps() counts step() calls: the two agree when frame_skip is 1.
///
/// Threads: copies share the model and each has its own mjData. Use one copy per thread for step
/// (the planners and the roadmap builder copy their system per thread); a copy stepped by two
/// threads at once throws std::logic_error instead of corrupting its data. The configuration map,
/// sampling and the metrics touch no mjData and are safe from any thread.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rogue/base/angles.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/mujoco/model.hpp"
#include "rogue/spaces/weighted_metric.hpp"

namespace rogue::mujoco {

/// What a configuration is: where the root body is on the ground, or in space.
enum class ConfigMap {
  planar,   ///< (x, y, yaw); at rest on the ground
  spatial,  ///< (x, y, z); at rest, level (the orientation of qpos0)
};

template <int NU>
struct SystemParams {
  using Control = Eigen::Matrix<double, NU, 1>;
  std::string name = "mujoco";
  RobotSpec robot{};
  ConfigMap config = ConfigMap::planar;
  int frame_skip = 1;  ///< mj_step calls per step(); time_step() = frame_skip * model timestep
  /// Upper bound on the root's speed, m/s: admissible time heuristics and the roadmap's reach
  /// radius use it. A physics engine has no hard bound; take the fastest the actuators allow.
  double max_speed = 1.0;
  double max_yaw_rate = 3.0;    ///< rad/s, likewise for heuristics that weigh heading
  double heading_weight = 0.5;  ///< planar config metric: metres per radian of yaw
  /// Tree-metric weight of every state coordinate (NX numbers); empty: root position 1 (not z
  /// for a planar robot), root quaternion 1 (about 0.5 m per radian), root linear velocity 0.5 s,
  /// root angular velocity 0.1 m s, everything else (wheel angles, ...) 0.
  std::vector<double> state_weights{};
  /// Random controls are uniform in [sample_lower, sample_upper]; unset: the ctrlrange.
  std::optional<Control> sample_lower{}, sample_upper{};
  /// A planar robot is rested on the highest ground under its root and under the points this far
  /// ahead, behind and to either side (so it does not start inside a slope), m.
  double ground_probe = 0.15;
};

/// Quaternion (w, x, y, z) to yaw about the world z axis.
inline double yaw_of(const double* q) {
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

/// Angle between the body's z axis and the world's z axis, for quaternion (w, x, y, z).
inline double tilt_of(const double* q) {
  const double zz = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);  // R(2,2)
  return std::acos(std::clamp(zz, -1.0, 1.0));
}

template <int NX, int NU>
class MujocoSystem {
 public:
  using State = Eigen::Matrix<double, NX, 1>;
  using Control = Eigen::Matrix<double, NU, 1>;
  using Config = Eigen::Vector3d;
  using Params = SystemParams<NU>;

  /// Throws ModelError when the model does not match: NX != nq + nv + na, NU != nu, an actuator
  /// without ctrlrange, no root body with a free joint, bad parameters.
  MujocoSystem(Model model, Params p)
      : model_(std::move(model)), p_(std::move(p)), layout_(model_, p_.robot), data_(model_) {
    const mjModel* m = model_.get();
    {
      mjData* d = mj_makeData(m);
      if (!d) throw ModelError(model_.label(), "MuJoCo could not allocate mjData");
      mj_kinematics(m, d);
      statics_ = std::shared_ptr<const mjData>(
          d, [](const mjData* ptr) { mj_deleteData(const_cast<mjData*>(ptr)); });
    }
    const std::string& file = model_.label();
    if (m->nq + m->nv + m->na != NX)
      throw ModelError(file, "the state has nq + nv + na = " + std::to_string(m->nq) + " + " +
                                 std::to_string(m->nv) + " + " + std::to_string(m->na) + " = " +
                                 std::to_string(m->nq + m->nv + m->na) + " numbers, expected " +
                                 std::to_string(NX) + " (MujocoSystem<NX, NU>)");
    if (m->nu != NU)
      throw ModelError(file, "the model has " + std::to_string(m->nu) + " actuators, expected " +
                                 std::to_string(NU) + " (MujocoSystem<NX, NU>)");
    for (int i = 0; i < NU; ++i) {
      const double lo = m->actuator_ctrlrange[2 * i], hi = m->actuator_ctrlrange[2 * i + 1];
      if (!m->actuator_ctrllimited[i] || !(lo < hi))
        throw ModelError(file, "actuator '" + model_.name(mjOBJ_ACTUATOR, i) +
                                   "' needs a ctrlrange (ctrllimited=\"true\" ctrlrange=\"lo hi\", "
                                   "lo < hi): random controls are drawn from it");
      lower_[i] = lo;
      upper_[i] = hi;
    }
    if (p_.frame_skip < 1)
      throw ModelError(file,
                       p_.name + ": frame_skip must be >= 1, got " + std::to_string(p_.frame_skip));
    if (!(p_.max_speed > 0) || !std::isfinite(p_.max_speed))
      throw ModelError(file, p_.name + ": max_speed must be finite and > 0");
    sample_lower_ = p_.sample_lower.value_or(lower_);
    sample_upper_ = p_.sample_upper.value_or(upper_);
    for (int i = 0; i < NU; ++i)
      if (!(lower_[i] <= sample_lower_[i] && sample_lower_[i] <= sample_upper_[i] &&
            sample_upper_[i] <= upper_[i]))
        throw ModelError(file, p_.name + ": sample_lower/sample_upper of actuator '" +
                                   model_.name(mjOBJ_ACTUATOR, i) +
                                   "' must lie within its ctrlrange");
    metric_ = make_state_metric();
    rest_height_ = rest_height_above_ground();
  }

  std::string_view name() const { return p_.name; }
  /// Model hash and parameters, for roadmap fingerprints and reports.
  std::string describe() const {
    char b[256];
    std::snprintf(b, sizeof b, "%s model=%s frame_skip=%d max_speed=%g config=%s", p_.name.c_str(),
                  model_.hash().c_str(), p_.frame_skip, p_.max_speed,
                  p_.config == ConfigMap::planar ? "planar" : "spatial");
    return b;
  }
  const Model& model() const { return model_; }
  const RobotLayout& layout() const { return layout_; }
  const Params& params() const { return p_; }
  double time_step() const { return p_.frame_skip * model_.timestep(); }

  State step(const State& x, const Control& u, double dt) const {
    if (dt == 0.0) return x;
    const double h = time_step();
    const long n = std::lround(dt / h);
    if (n < 1 || std::abs(static_cast<double>(n) * h - dt) > 1e-9 * h)
      throw std::logic_error(p_.name + ": step(dt = " + std::to_string(dt) +
                             ") must be a multiple of time_step() = " + std::to_string(h));
    const mjModel* m = model_.get();
    detail::DataSlot::Use d(data_);
    load(d.get(), x);
    for (int i = 0; i < NU; ++i) d->ctrl[i] = u[i];
    const int bad_before = bad_warnings(d.get());
    bool hit = false;
    const long substeps = n * p_.frame_skip;
    for (long k = 0; k < substeps; ++k) {
      // Without the warm start a step depends on its state alone: k calls of dt and one of k dt
      // (or frame_skip k) agree bit for bit.
      for (int i = 0; i < m->nv; ++i) d->qacc_warmstart[i] = 0;
      mj_step(m, d.get());
      ++engine_steps_;
      // The contacts of every mj_step but the first are those of an intermediate state, which no
      // validity check sees otherwise.
      if (k > 0 && touches_obstacle(d.get())) hit = true;
    }
    if (hit || bad_warnings(d.get()) != bad_before)
      return State::Constant(std::numeric_limits<double>::quiet_NaN());
    return save(d.get());
  }

  Config to_config(const State& x) const {
    const int a = layout_.root_qpos();
    if (p_.config == ConfigMap::spatial) return Config(x[a], x[a + 1], x[a + 2]);
    return Config(x[a], x[a + 1], yaw_of(x.data() + a + 3));
  }

  State from_config(const Config& q) const {
    const mjModel* m = model_.get();
    State x = State::Zero();
    for (int i = 0; i < m->nq; ++i) x[i] = m->qpos0[i];
    const int a = layout_.root_qpos();
    x[a] = q[0];
    x[a + 1] = q[1];
    if (p_.config == ConfigMap::spatial) {
      x[a + 2] = q[2];
      return x;
    }
    // Turn qpos0's orientation about the world z axis so that its yaw becomes q[2].
    const double turn = wrap_angle(q[2] - yaw_of(m->qpos0 + a + 3));
    const mjtNum r[4] = {std::cos(turn / 2), 0, 0, std::sin(turn / 2)};
    mjtNum out[4];
    mju_mulQuat(out, r, m->qpos0 + a + 3);
    for (int i = 0; i < 4; ++i) x[a + 3 + i] = out[i];
    const double g = ground_under(q[0], q[1], q[2]);
    x[a + 2] = std::isfinite(g) ? g + rest_height_ : m->qpos0[a + 2];
    return x;
  }

  Control sample_control(Rng& rng) const {
    Control u;
    for (int i = 0; i < NU; ++i) u[i] = rng.uniform(sample_lower_[i], sample_upper_[i]);
    return u;
  }
  bool control_in_bounds(const Control& u) const {
    constexpr double tol = 1e-9;
    for (int i = 0; i < NU; ++i)
      if (!std::isfinite(u[i]) || u[i] < lower_[i] - tol || u[i] > upper_[i] + tol) return false;
    return true;
  }
  Control clamp_control(const Control& u) const { return u.cwiseMax(lower_).cwiseMin(upper_); }
  const Control& control_lower() const { return lower_; }
  const Control& control_upper() const { return upper_; }

  /// At rest at q, plus a random root velocity: horizontal, up to half of max_speed.
  State sample_state(const Config& q, Rng& rng) const {
    State x = from_config(q);
    const int v = model_->nq + layout_.root_qvel();
    const double speed = rng.uniform(0.0, 0.5 * p_.max_speed);
    const double dir = p_.config == ConfigMap::planar
                           ? q[2] + (rng.uniform(0.0, 1.0) < 0.5 ? 0.0 : std::numbers::pi)
                           : rng.uniform(-std::numbers::pi, std::numbers::pi);
    x[v] = speed * std::cos(dir);
    x[v + 1] = speed * std::sin(dir);
    return x;
  }

  double max_speed() const { return p_.max_speed; }
  /// Upper bound on the yaw rate, rad/s, for goal heuristics that weigh heading.
  double max_turn_rate() const { return p_.max_yaw_rate; }

  WeightedMetric<NX> state_metric() const { return metric_; }
  WeightedMetric<3> config_metric() const {
    if (p_.config == ConfigMap::planar) return se2_metric(1.0, p_.heading_weight);
    return WeightedMetric<3>({1.0, 1.0, 1.0}, {false, false, false});
  }

  /// Hash of what makes the robot move as it does, without its world: the robot's bodies, joints,
  /// geoms, every actuator, tendon and equality constraint, the physics options and frame_skip.
  /// A controller trained in one scene is valid in another with the same robot_hash.
  std::string robot_hash() const {
    const mjModel* m = model_.get();
    Fnv1a h;
    auto add = [&h](const auto* p, int n) {
      if (n > 0)
        h.add_bytes(reinterpret_cast<const unsigned char*>(p),
                    sizeof(*p) * static_cast<std::size_t>(n));
    };
    for (int b = 0; b < m->nbody; ++b) {
      if (!layout_.is_robot_body(m, b)) continue;
      add(m->body_mass + b, 1), add(m->body_inertia + 3 * b, 3), add(m->body_ipos + 3 * b, 3);
      add(m->body_iquat + 4 * b, 4);
      if (b != layout_.root_body()) add(m->body_pos + 3 * b, 3), add(m->body_quat + 4 * b, 4);
      for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
        add(m->jnt_type + j, 1), add(m->jnt_pos + 3 * j, 3), add(m->jnt_axis + 3 * j, 3);
        add(m->jnt_range + 2 * j, 2), add(m->jnt_stiffness + j, 1);
      }
      for (int v = m->body_dofadr[b]; v >= 0 && v < m->body_dofadr[b] + m->body_dofnum[b]; ++v) {
        add(m->dof_damping + v, 1), add(m->dof_armature + v, 1), add(m->dof_frictionloss + v, 1);
      }
      for (int g = m->body_geomadr[b]; g >= 0 && g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
        add(m->geom_type + g, 1), add(m->geom_size + 3 * g, 3), add(m->geom_pos + 3 * g, 3);
        add(m->geom_quat + 4 * g, 4), add(m->geom_friction + 3 * g, 3),
            add(m->geom_solref + 2 * g, 2);
        add(m->geom_solimp + 5 * g, 5), add(m->geom_solmix + g, 1), add(m->geom_priority + g, 1);
        add(m->geom_condim + g, 1), add(m->geom_contype + g, 1), add(m->geom_conaffinity + g, 1);
      }
    }
    add(m->actuator_trntype, m->nu), add(m->actuator_gear, 6 * m->nu),
        add(m->actuator_ctrlrange, 2 * m->nu);
    add(m->actuator_forcerange, 2 * m->nu), add(m->actuator_gainprm, mjNGAIN * m->nu);
    add(m->actuator_biasprm, mjNBIAS * m->nu), add(m->actuator_dyntype, m->nu);
    add(m->actuator_dynprm, mjNDYN * m->nu);
    add(m->tendon_num, m->ntendon), add(m->wrap_prm, m->nwrap);
    add(m->eq_type, m->neq), add(m->eq_data, mjNEQDATA * m->neq);
    add(&m->opt.timestep, 1), add(m->opt.gravity, 3), add(&m->opt.density, 1),
        add(&m->opt.viscosity, 1);
    add(&m->opt.integrator, 1), add(&m->opt.cone, 1), add(&m->opt.impratio, 1);
    h.add_u64(static_cast<std::uint64_t>(p_.frame_skip));
    return h.hex();
  }

  /// mj_step calls made by this copy since it was made (copies start at 0).
  std::uint64_t engine_steps() const { return engine_steps_; }

  /// Ground height under a planar configuration (the highest under its probe points).
  /// Safe from any number of threads: it reads only the static geoms' poses, computed once.
  double ground_under(double x, double y, double yaw) const {
    const mjModel* m = model_.get();
    const mjData* d = statics_.get();
    double g = detail::ground_height(m, d, layout_, x, y);
    if (p_.ground_probe > 0) {
      const double c = std::cos(yaw) * p_.ground_probe, s = std::sin(yaw) * p_.ground_probe;
      const double dx[4] = {c, -c, -s, s}, dy[4] = {s, -s, c, -c};
      for (int k = 0; k < 4; ++k)
        g = std::max(g, detail::ground_height(m, d, layout_, x + dx[k], y + dy[k]));
    }
    return g;
  }

 private:
  WeightedMetric<NX> make_state_metric() const {
    const mjModel* m = model_.get();
    std::array<double, NX> w{};
    std::array<bool, NX> wrapped{};
    if (!p_.state_weights.empty()) {
      if (p_.state_weights.size() != static_cast<std::size_t>(NX))
        throw ModelError(model_.label(), p_.name + ": state_weights has " +
                                             std::to_string(p_.state_weights.size()) +
                                             " numbers, expected " + std::to_string(NX));
      for (int i = 0; i < NX; ++i) {
        if (!(p_.state_weights[i] >= 0) || !std::isfinite(p_.state_weights[i]))
          throw ModelError(model_.label(), p_.name + ": state_weights[" + std::to_string(i) +
                                               "] must be finite and >= 0");
        w[i] = p_.state_weights[i];
      }
    } else {
      const int a = layout_.root_qpos(), v = m->nq + layout_.root_qvel();
      w[a] = w[a + 1] = 1.0;
      w[a + 2] = p_.config == ConfigMap::spatial ? 1.0 : 0.0;
      for (int i = 3; i < 7; ++i) w[a + i] = 1.0;
      for (int i = 0; i < 3; ++i) w[v + i] = 0.5;
      for (int i = 3; i < 6; ++i) w[v + i] = 0.1;
    }
    return WeightedMetric<NX>(w, wrapped);
  }

  // Height of the root above the lowest point of the robot's colliding geoms in qpos0: where the
  // root rests above flat ground (it need not be where qpos0 puts it: a scene may put the origin
  // on a hill).
  double rest_height_above_ground() const {
    const mjModel* m = model_.get();
    detail::DataSlot::Use d(data_);
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
    mj_kinematics(m, d.get());
    double lowest = std::numeric_limits<double>::infinity();
    for (int g = 0; g < m->ngeom; ++g) {
      if (layout_.geom_class(g) != RobotLayout::GeomClass::robot) continue;
      if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // visual only
      const double* R = d->geom_xmat + 9 * g;  // row-major: R[6..8] is the world z row
      const double* size = m->geom_size + 3 * g;
      double down = m->geom_rbound[g];
      switch (m->geom_type[g]) {
        case mjGEOM_SPHERE:
          down = size[0];
          break;
        case mjGEOM_BOX:
          down = std::abs(R[6]) * size[0] + std::abs(R[7]) * size[1] + std::abs(R[8]) * size[2];
          break;
        case mjGEOM_CAPSULE:
          down = std::abs(R[8]) * size[1] + size[0];
          break;
        case mjGEOM_CYLINDER:
          down = std::abs(R[8]) * size[1] + std::sqrt(std::max(0.0, 1.0 - R[8] * R[8])) * size[0];
          break;
        default:
          break;
      }
      lowest = std::min(lowest, d->geom_xpos[3 * g + 2] - down);
    }
    const double z0 = m->qpos0[layout_.root_qpos() + 2];
    return std::isfinite(lowest) ? z0 - lowest : 0.0;
  }

  void load(mjData* d, const State& x) const {
    const mjModel* m = model_.get();
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = x[i];
    for (int i = 0; i < m->nv; ++i) d->qvel[i] = x[m->nq + i];
    for (int i = 0; i < m->na; ++i) d->act[i] = x[m->nq + m->nv + i];
    d->time = 0;
  }
  State save(const mjData* d) const {
    const mjModel* m = model_.get();
    State x;
    for (int i = 0; i < m->nq; ++i) x[i] = d->qpos[i];
    for (int i = 0; i < m->nv; ++i) x[m->nq + i] = d->qvel[i];
    for (int i = 0; i < m->na; ++i) x[m->nq + m->nv + i] = d->act[i];
    return x;
  }
  static int bad_warnings(const mjData* d) {
    return d->warning[mjWARN_BADQACC].number + d->warning[mjWARN_BADQPOS].number +
           d->warning[mjWARN_BADQVEL].number;
  }
  bool touches_obstacle(const mjData* d) const {
    for (int i = 0; i < d->ncon; ++i)
      if (d->contact[i].dist < 0 && layout_.is_collision(d->contact[i].geom1, d->contact[i].geom2))
        return true;
    return false;
  }

  Model model_;
  Params p_;
  RobotLayout layout_;
  detail::DataSlot data_;
  /// Poses of the static geoms (qpos0 kinematics), shared read-only by every copy and thread.
  std::shared_ptr<const mjData> statics_;
  Control lower_, upper_, sample_lower_, sample_upper_;
  WeightedMetric<NX> metric_;
  double rest_height_ = 0.0;
  mutable std::uint64_t engine_steps_ = 0;
};

}  // namespace rogue::mujoco
