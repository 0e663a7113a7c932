// An OMPL user's kinodynamic car, set up the way OMPL's demos do it (RigidBodyPlanningWithControls
// and RigidBodyPlanningWithODESolverAndControls: an SE2 state space, a RealVectorControlSpace, an
// ODE solved by OMPL's ODEBasicSolver, a validity function, SimpleSetup), here a second-order car
// (speed in the state, acceleration and steering angle as controls) between two walls. Of rogue,
// the setup uses only PositionProjection (the (x, y) projection KPIECE1 and EST need); what
// changes is the planner handed to ss.setPlanner(...).
//
//   rogue_ompl_car [planner=rogue_DIRT] [seconds=5] [seed=1]
//   planner: RRT | SST | KPIECE1 | EST | rogue_DIRT | rogue_RRT
// Prints the status, the plan's duration and whether OMPL's PathControl::check accepts it.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/ODESolver.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "rogue/ompl/model.hpp"  // PositionProjection
#include "rogue/ompl/planners.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

constexpr double kWheelbase = 0.5;

// q = (x, y, heading, v), u = (acceleration, steering angle).
void car_ode(const oc::ODESolver::StateType& q, const oc::Control* control,
             oc::ODESolver::StateType& qdot) {
  const double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
  qdot.resize(q.size(), 0);
  qdot[0] = q[3] * std::cos(q[2]);
  qdot[1] = q[3] * std::sin(q[2]);
  qdot[2] = q[3] * std::tan(u[1]) / kWheelbase;
  qdot[3] = u[0];
}

void wrap_heading(const ob::State* /*start*/, const oc::Control* /*control*/, double /*duration*/,
                  ob::State* result) {
  ob::SO2StateSpace so2;
  so2.enforceBounds(result->as<ob::CompoundState>()
                        ->as<ob::SE2StateSpace::StateType>(0)
                        ->as<ob::SO2StateSpace::StateType>(1));
}

bool valid(const oc::SpaceInformation* si, const ob::State* state) {
  const auto* se2 = state->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
  const double x = se2->getX(), y = se2->getY();
  const bool in_wall = (std::abs(x - 4.0) < 0.4 && y < 6.5) || (std::abs(x - 7.0) < 0.4 && y > 3.5);
  return si->satisfiesBounds(state) && !in_wall;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "rogue_DIRT";
  const double seconds = argc > 2 ? std::atof(argv[2]) : 5.0;
  ompl::RNG::setSeed(argc > 3 ? static_cast<std::uint_fast32_t>(std::atoi(argv[3])) : 1u);

  // The robot: SE2 x R (speed), bounded; two controls.
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0.0);
  bounds.setHigh(10.0);
  se2->setBounds(bounds);
  auto speed = std::make_shared<ob::RealVectorStateSpace>(1);
  speed->setBounds(-0.5, 1.0);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(se2, 1.0);
  space->addSubspace(speed, 0.5);
  // KPIECE1 and EST grid the (x, y) projection; a compound space has no default one.
  space->registerDefaultProjection(std::make_shared<rogue::ompl::PositionProjection>(space.get()));
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cbounds(2);
  cbounds.setLow(0, -0.5);
  cbounds.setHigh(0, 0.5);
  cbounds.setLow(1, -0.6);
  cbounds.setHigh(1, 0.6);
  controls->setBounds(cbounds);

  oc::SimpleSetup ss(controls);
  oc::SpaceInformation* si = ss.getSpaceInformation().get();
  ss.setStateValidityChecker([si](const ob::State* s) { return valid(si, s); });
  auto solver = std::make_shared<oc::ODEBasicSolver<>>(ss.getSpaceInformation(), &car_ode);
  ss.setStatePropagator(oc::ODESolver::getStatePropagator(solver, &wrap_heading));
  si->setPropagationStepSize(0.1);
  si->setMinMaxControlDuration(1, 10);

  ob::ScopedState<> start(space), goal(space);
  start[0] = 1.0;  // x, y, heading, v
  start[1] = 1.0;
  start[2] = 0.0;
  start[3] = 0.0;
  goal[0] = 9.0;
  goal[1] = 9.0;
  goal[2] = 0.0;
  goal[3] = 0.0;
  ss.setStartAndGoalStates(start, goal, 1.0);

  // The only rogue line: our planners are ompl::base::Planners over the same SpaceInformation.
  // <4, 2>: the state has 4 real values (x, y, heading, v), the control 2.
  const auto& sip = ss.getSpaceInformation();
  ob::PlannerPtr planner;
  if (name == "RRT")
    planner = std::make_shared<oc::RRT>(sip);
  else if (name == "SST")
    planner = std::make_shared<oc::SST>(sip);
  else if (name == "KPIECE1")
    planner = std::make_shared<oc::KPIECE1>(sip);
  else if (name == "EST")
    planner = std::make_shared<oc::EST>(sip);
  else if (name == "rogue_DIRT")
    planner = std::make_shared<rogue::ompl::Dirt<4, 2>>(sip);
  else if (name == "rogue_RRT")
    planner = std::make_shared<rogue::ompl::Rrt<4, 2>>(sip);
  else {
    std::fprintf(stderr,
                 "rogue_ompl_car: unknown planner '%s'; expected RRT, SST, KPIECE1, EST, "
                 "rogue_DIRT or rogue_RRT\n",
                 name.c_str());
    return 2;
  }
  // DIRT's heuristic is (distance to the goal - threshold) / max_speed; admissible when
  // max_speed bounds how fast OMPL's distance can shrink: |v| 1 + 0.5 (SO2 weight) x turn rate
  // 1.4 + 0.5 (speed weight) x |a| 0.5 < 2.
  if (name.starts_with("rogue_")) planner->params().setParam("max_speed", "2.0");
  ss.setPlanner(planner);

  const ob::PlannerStatus status = ss.solve(seconds);
  std::printf("%s: %s", name.c_str(), status.asString().c_str());
  if (status) {
    oc::PathControl& path = ss.getSolutionPath();
    std::printf(", plan %.1f s in %zu controls, PathControl::check %s", path.length(),
                path.getControlCount(), path.check() ? "passes" : "FAILS");
  }
  std::printf("\n");
  return ss.haveExactSolutionPath() ? 0 : 1;
}
