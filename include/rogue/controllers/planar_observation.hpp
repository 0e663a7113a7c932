#pragma once
/// \file
/// The goal seen from a planar robot, in the robot's frame: the GoalObservation for any System
/// whose state starts with (x, y, heading) and whose configuration is (x, y, heading).
///
///   [ goal position in the robot frame (2), sin and cos of the heading error (2),
///     the rest of the state (velocities, steering angle, ...) ]
///
/// Nothing depends on where the robot is or which way the world is turned, so a policy trained
/// at the origin of an empty world works anywhere.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <cmath>
#include <string_view>

#include "rogue/concepts/system.hpp"

namespace rogue {

template <System S>
requires(S::State::SizeAtCompileTime >= 3 &&
         S::Config::SizeAtCompileTime == 3) struct PlanarObservation {
  static constexpr int size = 4 + static_cast<int>(S::State::SizeAtCompileTime) - 3;
  using Observation = Eigen::Matrix<float, size, 1>;

  Observation observe(const typename S::State& x, const typename S::Config& q) const {
    const double c = std::cos(x[2]), s = std::sin(x[2]);
    const double dx = q[0] - x[0], dy = q[1] - x[1], dh = q[2] - x[2];
    Observation o;
    o[0] = static_cast<float>(c * dx + s * dy);
    o[1] = static_cast<float>(-s * dx + c * dy);
    o[2] = static_cast<float>(std::sin(dh));
    o[3] = static_cast<float>(std::cos(dh));
    for (int i = 3; i < static_cast<int>(S::State::SizeAtCompileTime); ++i)
      o[i + 1] = static_cast<float>(x[i]);
    return o;
  }
  std::string_view name() const { return "planar_v1"; }
};

}  // namespace rogue
