#pragma once
/// \file
/// MujocoValidity: a state of a MujocoSystem is valid when it is finite, inside the root bounds,
/// not tilted over, and no robot geom penetrates an obstacle geom.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "rogue/base/finite.hpp"
#include "rogue/concepts/validity.hpp"
#include "rogue/mujoco/model.hpp"
#include "rogue/mujoco/system.hpp"

namespace rogue::mujoco {

/// Where a MuJoCo robot may be.
struct ValidityParams {
  /// Root position bounds (x, y, z); infinite by default. A planar scene bounds x and y only.
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector3d upper = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  /// Largest angle between the root's z axis and the vertical, rad (a car on its side or roof,
  /// a flipped drone); pi: no limit.
  double max_tilt = std::numbers::pi;
};

/// Contact-based validity: a state is valid when it is finite, its root is inside the bounds and
/// not tilted beyond max_tilt, and no robot geom penetrates an obstacle geom (contacts with ground
/// geoms are allowed). Runs MuJoCo's kinematics and collision detection on its own mjData.
template <int NX>
class MujocoValidity {
 public:
  using State = Eigen::Matrix<double, NX, 1>;

  MujocoValidity(Model model, const RobotSpec& robot, ValidityParams p = {})
      : model_(std::move(model)), layout_(model_, robot), p_(std::move(p)), data_(model_) {
    const mjModel* m = model_.get();
    if (m->nq + m->nv + m->na != NX)
      throw ModelError(model_.label(), "MujocoValidity<" + std::to_string(NX) +
                                           ">: the model's state has " +
                                           std::to_string(m->nq + m->nv + m->na) + " numbers");
  }

  bool is_valid(const State& x) const { return !violation(x).has_value(); }

  /// Why x is invalid ("robot geom 'chassis' touches obstacle 'wall_3' (0.012 m deep)", ...), or
  /// nullopt when it is valid.
  std::optional<std::string> violation(const State& x) const {
    if (!all_finite(x)) return "the state is not finite";
    const int a = layout_.root_qpos();
    for (int k = 0; k < 3; ++k)
      if (x[a + k] < p_.lower[k] || x[a + k] > p_.upper[k])
        return std::string("the root's ") + "xyz"[k] + " = " + std::to_string(x[a + k]) +
               " is outside [" + std::to_string(p_.lower[k]) + ", " + std::to_string(p_.upper[k]) +
               "]";
    if (p_.max_tilt < std::numbers::pi) {
      const double t = tilt_of(x.data() + a + 3);
      if (t > p_.max_tilt)
        return "tilted " + std::to_string(t) + " rad > max_tilt " + std::to_string(p_.max_tilt);
    }
    const mjModel* m = model_.get();
    detail::DataSlot::Use d(data_);
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = x[i];
    mj_kinematics(m, d.get());
    mj_collision(m, d.get());
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      if (c.dist < 0 && layout_.is_collision(c.geom1, c.geom2)) {
        const bool first_is_robot = layout_.geom_class(c.geom1) == RobotLayout::GeomClass::robot;
        return "robot geom '" + model_.name(mjOBJ_GEOM, first_is_robot ? c.geom1 : c.geom2) +
               "' touches obstacle '" +
               model_.name(mjOBJ_GEOM, first_is_robot ? c.geom2 : c.geom1) + "' (" +
               std::to_string(-c.dist) + " m deep)";
      }
    }
    return std::nullopt;
  }

  const ValidityParams& params() const { return p_; }
  const RobotLayout& layout() const { return layout_; }

 private:
  Model model_;
  RobotLayout layout_;
  ValidityParams p_;
  detail::DataSlot data_;
};

}  // namespace rogue::mujoco
