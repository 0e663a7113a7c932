// rogue::ompl::RogueTree on the treaded vehicle written as an OMPL model in Narrow: the roadmap
// built through OMPL's propagator and validity checker on two threads, saved and loaded, then
// RoGuE-guided DIRT through SimpleSetup, its plan replayed with OMPL's propagator.
#include <doctest/doctest.h>

#include <filesystem>
#include <memory>
#include <string>

#include <ompl/control/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/ompl/model.hpp"
#include "rogue/ompl/rogue_tree.hpp"
#include "rogue/roadmap/roadmap_io.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace fs = std::filesystem;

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
