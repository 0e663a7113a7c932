#pragma once
// The Narrow scenario, the paper's treaded vehicle and its roadmap (1 m grid, 4 headings, the
// pose-reaching controller, T_max 10 s, eps 0.5), built once per test program.
#include <memory>
#include <string>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/systems/unicycle.hpp"

namespace fixture {

inline const rogue::Scenario& narrow() {
  static const rogue::Scenario sc =
      rogue::load_scenario(std::string(ROGUE_SCENARIO_DIR) + "/narrow.yaml");
  return sc;
}
inline const rogue::Unicycle& treaded() {
  static const rogue::Unicycle s(rogue::UnicycleParams::treaded());
  return s;
}
inline const std::shared_ptr<const rogue::Roadmap<Eigen::Vector3d>>& narrow_roadmap() {
  static const auto r =
      std::make_shared<const rogue::Roadmap<Eigen::Vector3d>>(rogue::build_roadmap(
          treaded(), rogue::planar_validity(narrow(), treaded()),
          rogue::PoseReaching<rogue::Unicycle>(treaded()), rogue::se2_metric(1.0, 0.5),
          rogue::se2_grid(narrow().world.min(), narrow().world.max(), 1.0)));
  return r;
}

}  // namespace fixture
