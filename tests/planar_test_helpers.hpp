#pragma once
// Helpers shared by the scenario, writer and site tests.
#include <Eigen/Core>
#include <cstddef>

#include "rogue/environment/planar_world.hpp"

namespace rogue::test {

// A second-order unicycle's shape: state (x, y, heading, speed, turn rate), config (x, y, heading).
struct PlanarTestSystem {
  using State = Eigen::Matrix<double, 5, 1>;
  using Config = Eigen::Vector3d;
  Config to_config(const State& x) const { return x.head<3>(); }
  State from_config(const Config& q) const {
    State x = State::Zero();
    x.head<3>() = q;
    return x;
  }
};

// Same bounds and the same boxes, bit for bit, in the same order.
inline bool same_world(const PlanarWorld& a, const PlanarWorld& b) {
  if (a.min() != b.min() || a.max() != b.max() || a.boxes().size() != b.boxes().size())
    return false;
  for (std::size_t k = 0; k < a.boxes().size(); ++k)
    if (a.boxes()[k].center != b.boxes()[k].center || a.boxes()[k].size != b.boxes()[k].size)
      return false;
  return true;
}

}  // namespace rogue::test
