// Must NOT compile (ctest compile_fail_wrong_size_controller): a feedback law that returns a
// 3-vector for a system whose control is a 2-vector. The Controller concept wants exactly
// System::Control, so the rollout refuses the law at its constraint, and the diagnostic names
// rogue::Controller, instead of compiling the call and failing deep inside Eigen's assignment.
#include <Eigen/Core>

#include "rogue/concepts/archetypes.hpp"
#include "rogue/propagation/propagator.hpp"

namespace {
/// Named without "Controller", so that the test's search for the concept's name cannot match it.
struct ThreeComponentLaw {
  Eigen::Vector3d control(const rogue::archetype::State&, const rogue::archetype::Config&) const {
    return Eigen::Vector3d::Zero();
  }
};
}  // namespace

int main() {
  namespace archetype = rogue::archetype;
  rogue::StepPropagator<archetype::System, archetype::Validity> propagator({}, {});
  ThreeComponentLaw law;
  const auto r = propagator.rollout(archetype::State(-5, 0, 0, 0), law, archetype::Config(5, 0),
                                    archetype::Distance<archetype::Config>{}, {});
  return r.reached ? 0 : 1;
}
