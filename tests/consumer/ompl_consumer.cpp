// A consumer of the installed rogue::ompl target: DIRT through OMPL's SimpleSetup on a
// kinematic car in an empty 10 m square, capped at 5000 iterations. Exit 0 on an exact solution
// that OMPL's PathControl::check accepts.
#include <cmath>
#include <cstdio>
#include <memory>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <rogue/ompl/planners.hpp>

namespace ob = ompl::base;
namespace oc = ompl::control;

int main() {
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0.0);
  b.setHigh(10.0);
  space->setBounds(b);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cb(2);
  cb.setLow(-1.0);
  cb.setHigh(1.0);
  controls->setBounds(cb);
  oc::SimpleSetup ss(controls);
  const oc::SpaceInformation* si = ss.getSpaceInformation().get();
  ss.setStateValidityChecker([si](const ob::State* s) { return si->satisfiesBounds(s); });
  ss.setStatePropagator([](const ob::State* s, const oc::Control* c, double t, ob::State* out) {
    const auto* p = s->as<ob::SE2StateSpace::StateType>();
    const double* u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
    auto* q = out->as<ob::SE2StateSpace::StateType>();
    q->setXY(p->getX() + t * u[0] * std::cos(p->getYaw()),
             p->getY() + t * u[0] * std::sin(p->getYaw()));
    q->setYaw(std::remainder(p->getYaw() + t * u[1], 2 * M_PI));
  });
  ss.getSpaceInformation()->setPropagationStepSize(0.1);
  ss.getSpaceInformation()->setMinMaxControlDuration(1, 10);
  ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
  start->setXY(1, 1);
  start->setYaw(0);
  goal->setXY(9, 9);
  goal->setYaw(0);
  ss.setStartAndGoalStates(start, goal, 1.0);
  auto planner = std::make_shared<rogue::ompl::Dirt<3, 2>>(ss.getSpaceInformation());
  planner->params().setParam("seed", "1");
  planner->params().setParam("max_speed", "2.0");
  ss.setPlanner(planner);
  int calls = 0;
  ss.solve(ob::PlannerTerminationCondition([&] { return ++calls > 5000; }));
  const bool ok = ss.haveExactSolutionPath() && ss.getSolutionPath().check();
  std::printf("rogue::ompl consumer: %s\n",
              ok ? "exact solution, PathControl::check passes" : "FAILED");
  return ok ? 0 : 1;
}
