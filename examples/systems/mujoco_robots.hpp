#pragma once
/// \file
/// The two physically simulated robots of the paper, over our MuJoCo adapter (compiled only where
/// MuJoCo is installed):
/// - `mushr`: a MuSHR-like car (examples/systems/mujoco/mushr.xml): 27-d state (qpos 14 + qvel
///   13), controls (steering angle target in [-0.38, 0.38] rad, throttle in [-1, 1] m/s),
///   configuration (x, y, yaw), at rest on the ground;
/// - `x2`: an X2-like quadrotor (examples/systems/mujoco/x2.xml): 13-d state (qpos 7 + qvel 6),
///   four rotor thrusts in [0, 5] N, configuration (x, y, z).
/// The robot files are included by the scenes under examples/scenarios/mujoco/, so a system is
/// always made from a scene's model: the robot together with its world.

#if ROGUE_HAS_MUJOCO

#include <string>

#include "rogue/environment/geometry.hpp"
#include "rogue/mujoco/system.hpp"
#include "rogue/mujoco/validity.hpp"

namespace rogue::examples {

using Mushr = mujoco::MujocoSystem<27, 2>;
using X2 = mujoco::MujocoSystem<13, 4>;

inline constexpr double kX2Hover = 1.325 * 9.81 / 4.0;  ///< N per rotor

inline Mushr make_mushr(const mujoco::Model& model) {
  return Mushr(model, {.name = "mushr",
                       .config = mujoco::ConfigMap::planar,
                       .max_speed = 1.2,  // throttle 1 m/s, with margin for downhill and slip
                       .max_yaw_rate = 2.5,
                       .heading_weight = 0.5});
}

/// Random controls for the quadrotor are centred on hover (each rotor uniform in [1.5, 5] N, mean
/// 3.25 N): uniform in [0, 5] N would mostly fall.
inline X2 make_x2(const mujoco::Model& model) {
  using U = X2::Control;
  return X2(model, {.name = "x2",
                    .config = mujoco::ConfigMap::spatial,
                    .max_speed = 2.5,
                    .max_yaw_rate = 3.0,
                    .sample_lower = U::Constant(kX2Hover - 1.75),
                    .sample_upper = U::Constant(kX2Hover + 1.75)});
}

/// Top-view outlines for pictures: the car's chassis, the quadrotor's span.
inline Footprint footprint_of(const Mushr&) {
  return Footprint::rectangle(0.44, 0.27);
}
inline Footprint footprint_of(const X2&) {
  return Footprint::disc(0.3);
}

}  // namespace rogue::examples

#endif  // ROGUE_HAS_MUJOCO
