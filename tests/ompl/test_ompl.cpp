// The OMPL adapter, one translation unit (OMPL's headers are parsed once; CI pays per unit).
// Suite ompl_planners: rogue::ompl::Dirt and Rrt through OMPL's SimpleSetup on a small
// second-order car, each plan checked by propagating it with OMPL's own propagator.
// Suite ompl_rogue_tree: rogue::ompl::RogueTree on the treaded vehicle written as an OMPL model
// in Narrow: the roadmap built through OMPL's propagator and validity checker on two threads,
// saved and loaded, then RoGuE-guided DIRT through SimpleSetup, its plan replayed.
// Runs are capped by a termination condition that counts its calls (the adapter asks it once per
// iteration), never by time.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/ompl/model.hpp"
#include "rogue/ompl/planners.hpp"
#include "rogue/ompl/propagator.hpp"
#include "rogue/ompl/rogue_tree.hpp"
#include "rogue/roadmap/roadmap_io.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace fs = std::filesystem;

namespace {

// State (x, y, heading) in SE2 times the speed v in R; controls (acceleration, steering rate).
// A box obstacle at the middle of a 10 m x 10 m world.
void car_ode(const ob::State* start, const oc::Control* control, double duration,
             ob::State* result) {
  const auto* cs = start->as<ob::CompoundState>();
  const auto* se2 = cs->as<ob::SE2StateSpace::StateType>(0);
  const double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
  double x = se2->getX(), y = se2->getY(), th = se2->getYaw();
  double v = cs->as<ob::RealVectorStateSpace::StateType>(1)->values[0];
  const int substeps = 5;
  const double h = duration / substeps;
  for (int i = 0; i < substeps; ++i) {
    x += h * v * std::cos(th);
    y += h * v * std::sin(th);
    th += h * u[1];
    v += h * u[0];
  }
  auto* rs = result->as<ob::CompoundState>();
  auto* rse2 = rs->as<ob::SE2StateSpace::StateType>(0);
  rse2->setXY(x, y);
  rse2->setYaw(std::remainder(th, 2 * M_PI));
  rs->as<ob::RealVectorStateSpace::StateType>(1)->values[0] = v;
}

bool car_valid(const oc::SpaceInformation* si, const ob::State* s) {
  const auto* se2 = s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
  const bool in_box = std::abs(se2->getX() - 5.0) < 1.5 && std::abs(se2->getY() - 5.0) < 1.5;
  return si->satisfiesBounds(s) && !in_box;
}

std::shared_ptr<oc::SimpleSetup> car_setup(double gx = 9.0, double gy = 9.0) {
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0.0);
  b.setHigh(10.0);
  se2->setBounds(b);
  auto speed = std::make_shared<ob::RealVectorStateSpace>(1);
  speed->setBounds(-1.0, 1.0);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(se2, 1.0);
  space->addSubspace(speed, 0.5);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cb(2);
  cb.setLow(0, -0.5);
  cb.setHigh(0, 0.5);
  cb.setLow(1, -1.0);
  cb.setHigh(1, 1.0);
  controls->setBounds(cb);
  auto ss = std::make_shared<oc::SimpleSetup>(controls);
  oc::SpaceInformation* si = ss->getSpaceInformation().get();
  ss->setStateValidityChecker([si](const ob::State* s) { return car_valid(si, s); });
  ss->setStatePropagator(car_ode);
  si->setPropagationStepSize(0.1);
  si->setMinMaxControlDuration(1, 10);
  ob::ScopedState<> start(space);
  start[0] = 1.0;
  start[1] = 1.0;
  start[2] = 0.0;
  start[3] = 0.0;
  ss->setStartState(start);
  ss->setGoal(std::make_shared<rogue::ompl::PositionGoal>(ss->getSpaceInformation(), gx, gy, 0.5));
  return ss;
}

// A termination condition true after `iterations` calls: the adapter asks once per iteration.
ob::PlannerTerminationCondition iteration_cap(int iterations) {
  auto calls = std::make_shared<int>(0);
  return ob::PlannerTerminationCondition([calls, iterations] { return ++*calls > iterations; });
}

// Propagates the path's controls from its first state with OMPL's propagator (stopping at the
// first invalid state) and returns the end; every segment must stay valid and reproduce the
// path's own states.
ob::ScopedState<> replay(const oc::SimpleSetup& ss, oc::PathControl& path) {
  const auto& si = ss.getSpaceInformation();
  ob::ScopedState<> x(si->getStateSpace());
  x = path.getState(0);
  REQUIRE(si->isValid(x.get()));
  const double dt = si->getPropagationStepSize();
  for (unsigned i = 0; i < path.getControlCount(); ++i) {
    CAPTURE(i);
    const int steps = static_cast<int>(std::lround(path.getControlDuration(i) / dt));
    REQUIRE(std::abs(steps * dt - path.getControlDuration(i)) < 1e-9);
    ob::ScopedState<> next(si->getStateSpace());
    const unsigned valid_steps =
        si->propagateWhileValid(x.get(), path.getControl(i), steps, next.get());
    REQUIRE(valid_steps == static_cast<unsigned>(steps));
    CHECK(si->distance(next.get(), path.getState(i + 1)) < 1e-9);
    x = next;
  }
  return x;
}

template <class Planner>
std::shared_ptr<Planner> make_planner(const oc::SimpleSetup& ss, unsigned seed) {
  auto p = std::make_shared<Planner>(ss.getSpaceInformation());
  p->params().setParam("seed", std::to_string(seed));
  return p;
}

}  // namespace

TEST_SUITE_BEGIN("ompl_planners");

TEST_CASE_TEMPLATE("an adapter planner's PathControl replays with OMPL's propagator into the goal",
                   Planner, rogue::ompl::Dirt<4, 2>, rogue::ompl::Rrt<4, 2>) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  for (unsigned seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    auto ss = car_setup();
    ss->setPlanner(make_planner<Planner>(*ss, seed));
    const ob::PlannerStatus status = ss->solve(iteration_cap(20000));
    REQUIRE(status == ob::PlannerStatus::EXACT_SOLUTION);
    REQUIRE(ss->haveExactSolutionPath());
    oc::PathControl& path = ss->getSolutionPath();
    REQUIRE(path.getControlCount() > 0);
    const auto end = replay(*ss, path);
    CHECK(ss->getGoal()->isSatisfied(end.get()));
    CHECK(path.length() > 0.0);
  }
}

TEST_CASE("rogue::ompl::Dirt is anytime: solving on never raises the reported cost") {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto ss = car_setup();
  auto planner = make_planner<rogue::ompl::Dirt<4, 2>>(*ss, 5);
  ss->setPlanner(planner);
  int improvements = 0;
  double last = std::numeric_limits<double>::infinity();
  ss->getProblemDefinition()->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>& states, const ob::Cost cost) {
        CHECK(states.size() >= 2);
        CHECK(cost.value() < last);
        last = cost.value();
        ++improvements;
      });
  REQUIRE(ss->solve(iteration_cap(20000)) == ob::PlannerStatus::EXACT_SOLUTION);
  const double first = ss->getSolutionPath().length();
  CHECK(first == doctest::Approx(last));
  REQUIRE(ss->solve(iteration_cap(20000)) == ob::PlannerStatus::EXACT_SOLUTION);
  CHECK(ss->getSolutionPath().length() <= first + 1e-9);
  CHECK(improvements >= 1);
  CHECK(ss->getGoal()->isSatisfied(replay(*ss, ss->getSolutionPath()).get()));

  ob::PlannerData data(ss->getSpaceInformation());
  planner->getPlannerData(data);
  CHECK(data.numStartVertices() == 1);
  CHECK(data.numGoalVertices() >= 1);
  CHECK(data.numEdges() == data.numVertices() - 1);  // a tree
}

TEST_CASE("same seed, same plan; an unreachable goal gives OMPL's approximate solution") {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  double costs[2];
  for (double& cost : costs) {
    auto ss = car_setup();
    ss->setPlanner(make_planner<rogue::ompl::Dirt<4, 2>>(*ss, 7));
    REQUIRE(ss->solve(iteration_cap(3000)) == ob::PlannerStatus::EXACT_SOLUTION);
    cost = ss->getSolutionPath().length();
  }
  CHECK(costs[0] == costs[1]);

  auto ss = car_setup(5.0, 5.0);  // the goal is inside the obstacle
  ss->setPlanner(make_planner<rogue::ompl::Dirt<4, 2>>(*ss, 1));
  REQUIRE(ss->solve(iteration_cap(500)) == ob::PlannerStatus::APPROXIMATE_SOLUTION);
  CHECK(ss->haveSolutionPath());
  CHECK_FALSE(ss->haveExactSolutionPath());
  const double difference = ss->getProblemDefinition()->getSolutionDifference();
  CHECK(difference >= 1.5);  // the box's half width: no valid state is closer
  const auto end = replay(*ss, ss->getSolutionPath());
  CHECK(ss->getGoal()->as<ob::GoalRegion>()->distanceGoal(end.get()) ==
        doctest::Approx(difference));
}

TEST_CASE("a SpaceInformation of the wrong dimension is refused with a message, not planned on") {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  auto ss = car_setup();
  ss->setPlanner(std::make_shared<rogue::ompl::Dirt<3, 2>>(ss->getSpaceInformation()));
  CHECK(ss->solve(iteration_cap(10)) == ob::PlannerStatus::ABORT);
  CHECK_THROWS_WITH_AS(rogue::ompl::StateMap<3>(ss->getStateSpace()),
                       doctest::Contains("has 4 real values; the adapter was instantiated for 3"),
                       std::invalid_argument);
  auto dirt = std::make_shared<rogue::ompl::Dirt<4, 2>>(ss->getSpaceInformation());
  CHECK_THROWS_WITH(dirt->params().setParam("blossom", "0"),
                    "rogue_DIRT: blossom must be >= 1, got 0");
}

TEST_CASE("OmplPropagator gives StepPropagator's states, validity and step count on OMPL's model") {
  auto ss = car_setup();
  ss->setup();
  const auto si = ss->getSpaceInformation();
  const auto problem = rogue::ompl::make_problem<4, 2>(
      si, ss->getProblemDefinition()->getStartState(0), ss->getGoal(), {.max_speed = 1.0});
  rogue::StepPropagator<rogue::ompl::OmplSystem<4, 2>, rogue::ompl::OmplValidity<4>> reference(
      problem.system, problem.validity);
  rogue::ompl::OmplPropagator<4, 2> fast(problem.system, problem.validity);
  rogue::Rng rng(3);
  int invalid = 0, stopped = 0;
  for (int i = 0; i < 300; ++i) {
    const auto x = problem.sample_state(rng);
    if (!reference.is_valid(x)) continue;
    const auto u = problem.system.sample_control(rng);
    const int steps = static_cast<int>(rng.uniform_int(1, 40));
    auto near_goal = [&](const auto& y) { return problem.goal_distance(y) < 3.0; };
    std::vector<rogue::ompl::OmplSystem<4, 2>::State> ta, tb;
    const auto a = reference.apply_until(x, u, steps, near_goal, &ta);
    const auto b = fast.apply_until(x, u, steps, near_goal, &tb);
    CHECK(a.end == b.end);
    CHECK(a.steps == b.steps);
    CHECK(a.valid == b.valid);
    CHECK(ta == tb);
    invalid += !a.valid;
    stopped += a.valid && a.steps < steps;
  }
  CHECK(reference.dynamics_steps() == fast.dynamics_steps());
  CHECK(invalid > 0);  // both ways out of a propagation were exercised
  CHECK(stopped > 0);
}

TEST_SUITE_END();

TEST_SUITE_BEGIN("ompl_rogue_tree");

TEST_CASE(
    "rogue::ompl::RogueTree: roadmap built, saved and loaded; its plan replays into the goal") {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const rogue::Scenario sc = rogue::load_scenario(std::string(ROGUE_SCENARIO_DIR) + "/narrow.yaml");
  const rogue::Unicycle treaded(rogue::UnicycleParams::treaded());
  const auto problem = rogue::planar_problem(sc, 0, treaded, {.radius = 0.5});
  const auto si = rogue::ompl::planar_space_information(
      treaded, problem.validity,
      rogue::ompl::unicycle_model_bounds(treaded, sc.world.min(), sc.world.max()));

  // The model's state is the Unicycle's, so our pose-reaching law is the steering callback.
  const rogue::PoseReaching<rogue::Unicycle> law(treaded);
  const rogue::ompl::CallbackController<5, 2, 3> pi(
      [law](const Eigen::Matrix<double, 5, 1>& x, const Eigen::Vector3d& q) {
        auto copy = law;
        return copy.control(x, q);
      });
  const auto grid = rogue::se2_grid(sc.world.min(), sc.world.max(), 2.0);
  const rogue::RoadmapBuildParams build{.threads = 2};
  const auto built = rogue::ompl::build_roadmap(si, pi, grid, build);
  REQUIRE(built.num_milestones() > 0);
  REQUIRE(built.num_edges() > 0);
  const fs::path file = fs::temp_directory_path() / "rogue_ompl_narrow.roadmap";
  rogue::save_roadmap(file, built);
  const rogue::ompl::OmplSystem<5, 2, 3> system(si);
  const auto loaded =
      std::make_shared<const rogue::Roadmap<Eigen::Vector3d>>(rogue::load_roadmap<Eigen::Vector3d>(
          file, rogue::roadmap_fingerprint(system, system.config_metric(), grid, build),
          system.config_metric()));
  fs::remove(file);
  CHECK(loaded->num_edges() == built.num_edges());

  for (unsigned seed : {1u, 2u}) {
    CAPTURE(seed);
    oc::SimpleSetup ss(si);
    ob::ScopedState<> start(si->getStateSpace());
    si->getStateSpace()->copyFromReals(
        start.get(), std::vector<double>(problem.start.data(), problem.start.data() + 5));
    ss.setStartState(start);
    ss.setGoal(
        std::make_shared<rogue::ompl::PositionGoal>(si, problem.goal[0], problem.goal[1], 0.5));
    auto planner = std::make_shared<rogue::ompl::RogueTree<5, 2, 3>>(si, pi, loaded);
    planner->params().setParam("seed", std::to_string(seed));
    planner->params().setParam("max_speed", std::to_string(treaded.max_speed()));
    ss.setPlanner(planner);
    int calls = 0;
    REQUIRE(ss.solve(ob::PlannerTerminationCondition([&] { return ++calls > 3000; })) ==
            ob::PlannerStatus::EXACT_SOLUTION);
    // The roadmap guided the tree: first expansions had a successor to steer toward.
    CHECK(planner->planner()->expansion_strategy().guided_expansions() > 0);
    oc::PathControl& path = ss.getSolutionPath();
    ob::ScopedState<> x(si->getStateSpace());
    x = path.getState(0);
    const double dt = si->getPropagationStepSize();
    for (unsigned i = 0; i < path.getControlCount(); ++i) {
      const int steps = static_cast<int>(std::lround(path.getControlDuration(i) / dt));
      ob::ScopedState<> next(si->getStateSpace());
      REQUIRE(si->propagateWhileValid(x.get(), path.getControl(i), steps, next.get()) ==
              static_cast<unsigned>(steps));
      CHECK(si->distance(next.get(), path.getState(i + 1)) < 1e-9);
      x = next;
    }
    CHECK(ss.getGoal()->isSatisfied(x.get()));
  }
}

TEST_CASE("rogue::ompl::steering_controller refuses a propagator that cannot steer") {
  const rogue::Unicycle treaded(rogue::UnicycleParams::treaded());
  const rogue::Scenario sc = rogue::load_scenario(std::string(ROGUE_SCENARIO_DIR) + "/narrow.yaml");
  const auto si = rogue::ompl::planar_space_information(
      treaded, rogue::planar_validity(sc, treaded),
      rogue::ompl::unicycle_model_bounds(treaded, sc.world.min(), sc.world.max()));
  CHECK_THROWS_WITH_AS((rogue::ompl::steering_controller<5, 2, 3>(si)),
                       doctest::Contains("cannot steer (canSteer() is false)"),
                       std::invalid_argument);
}

TEST_SUITE_END();
