// OMPL's own benchmark harness (ompl::tools::Benchmark) on our treaded vehicle written as an
// OMPL model (rogue/ompl/model.hpp), in two of our worlds: OMPL's RRT, SST, KPIECE1 and EST
// beside rogue::ompl::Dirt, rogue::ompl::Rrt and rogue::ompl::RogueTree, on one SimpleSetup per
// world (the same SpaceInformation, start and goal for every planner). Writes OMPL's benchmark log
// (the format Planner Arena reads), one file per world, with two properties of ours per run: "time
// to first solution REAL" (from the ProblemDefinition's intermediate-solution callback; a planner
// that never calls it and stops at its first solution gets its run time) and "plan duration REAL"
// (the solution's duration in seconds, NaN when unsolved).
//
//   ompl_benchmark OUT_DIR [seconds=5] [runs=10]
// Figures: tools/python.sh tools/plot_ompl_benchmark.py OUT_DIR (docs/ompl.md).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>

#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/ompl/model.hpp"
#include "rogue/ompl/planners.hpp"
#include "rogue/ompl/rogue_tree.hpp"
#include "rogue/roadmap/roadmap_io.hpp"
#include "rogue/systems/unicycle.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

struct World {
  const char* name;
  const char* file;
  std::size_t query;
};

void run_world(const World& world, const std::filesystem::path& out, double seconds, int runs) {
  const rogue::Scenario sc =
      rogue::load_scenario(std::string(ROGUE_SCENARIO_DIR) + "/" + world.file);
  const rogue::Unicycle treaded(rogue::UnicycleParams::treaded());
  const auto problem = rogue::planar_problem(sc, world.query, treaded, {.radius = 0.5});
  const auto si = rogue::ompl::planar_space_information(
      treaded, problem.validity,
      rogue::ompl::unicycle_model_bounds(treaded, sc.world.min(), sc.world.max()));

  // RoGuE's roadmap (the paper's 1 m grid, 4 headings; pose-reaching controller): built once
  // on all cores and kept beside the logs, loaded by later runs (its fingerprint checked).
  const rogue::PoseReaching<rogue::Unicycle> law(treaded);
  const rogue::ompl::CallbackController<5, 2, 3> pi(
      [law](const Eigen::Matrix<double, 5, 1>& x, const Eigen::Vector3d& q) {
        auto copy = law;
        return copy.control(x, q);
      });
  const auto grid = rogue::se2_grid(sc.world.min(), sc.world.max(), 1.0);
  const rogue::ompl::OmplSystem<5, 2, 3> system(si);
  const rogue::RoadmapBuildParams build{};
  const auto roadmap_file = out / (std::string(world.name) + ".roadmap");
  std::shared_ptr<const rogue::Roadmap<Eigen::Vector3d>> roadmap;
  if (std::filesystem::exists(roadmap_file)) {
    roadmap = std::make_shared<const rogue::Roadmap<Eigen::Vector3d>>(
        rogue::load_roadmap<Eigen::Vector3d>(
            roadmap_file, rogue::roadmap_fingerprint(system, system.config_metric(), grid, build),
            system.config_metric()));
  } else {
    const auto t = std::chrono::steady_clock::now();
    roadmap = std::make_shared<const rogue::Roadmap<Eigen::Vector3d>>(
        rogue::ompl::build_roadmap(si, pi, grid, build));
    rogue::save_roadmap(roadmap_file, *roadmap);
    std::printf("built %s: %zu milestones, %zu edges in %.1f s\n", roadmap_file.c_str(),
                roadmap->num_milestones(), roadmap->num_edges(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());
  }

  oc::SimpleSetup ss(si);
  ob::ScopedState<> start(si->getStateSpace());
  si->getStateSpace()->copyFromReals(
      start.get(), std::vector<double>(problem.start.data(), problem.start.data() + 5));
  ss.setStartState(start);
  ss.setGoal(std::make_shared<rogue::ompl::PositionGoal>(si, problem.goal[0], problem.goal[1],
                                                         problem.goal_radius));

  ompl::tools::Benchmark b(ss, world.name);
  b.addPlanner(std::make_shared<oc::RRT>(si));
  b.addPlanner(std::make_shared<oc::SST>(si));
  b.addPlanner(std::make_shared<oc::KPIECE1>(si));
  b.addPlanner(std::make_shared<oc::EST>(si));
  auto dirt = std::make_shared<rogue::ompl::Dirt<5, 2>>(si);
  dirt->params().setParam("max_speed", std::to_string(treaded.max_speed()));
  b.addPlanner(dirt);
  auto rrt = std::make_shared<rogue::ompl::Rrt<5, 2>>(si);
  rrt->params().setParam("max_speed", std::to_string(treaded.max_speed()));
  b.addPlanner(rrt);
  auto rogue_tree = std::make_shared<rogue::ompl::RogueTree<5, 2, 3>>(si, pi, roadmap);
  rogue_tree->params().setParam("max_speed", std::to_string(treaded.max_speed()));
  b.addPlanner(rogue_tree);

  using Clock = std::chrono::steady_clock;
  auto t0 = std::make_shared<Clock::time_point>();
  auto first = std::make_shared<double>(std::numeric_limits<double>::quiet_NaN());
  b.setPreRunEvent([&ss, t0, first](const ob::PlannerPtr&) {
    *first = std::numeric_limits<double>::quiet_NaN();
    ss.getProblemDefinition()->setIntermediateSolutionCallback(
        [t0, first](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost) {
          if (std::isnan(*first))
            *first = std::chrono::duration<double>(Clock::now() - *t0).count();
        });
    *t0 = Clock::now();
  });
  b.setPostRunEvent(
      [&ss, first](const ob::PlannerPtr& planner, ompl::tools::Benchmark::RunProperties& run) {
        const bool exact = ss.haveExactSolutionPath();
        double t = *first;
        if (exact && std::isnan(t)) t = std::stod(run["time REAL"]);
        run["time to first solution REAL"] = exact ? std::to_string(t) : "nan";
        run["plan duration REAL"] =
            exact ? std::to_string(ss.getSolutionPath().length()) : std::string("nan");
        (void)planner;
      });

  ompl::tools::Benchmark::Request request(seconds, 4096.0, static_cast<unsigned>(runs));
  request.displayProgress = false;
  b.benchmark(request);
  const auto file = out / (std::string(world.name) + ".log");
  b.saveResultsToFile(file.c_str());
  std::printf("wrote %s\n", file.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: ompl_benchmark OUT_DIR [seconds=5] [runs=10]\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  const double seconds = argc > 2 ? std::atof(argv[2]) : 5.0;
  const int runs = argc > 3 ? std::atoi(argv[3]) : 10;
  if (!(seconds > 0) || runs < 1) {
    std::fprintf(stderr, "ompl_benchmark: seconds must be > 0 and runs >= 1\n");
    return 2;
  }
  std::filesystem::create_directories(out);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  for (const World& w : {World{"narrow", "narrow.yaml", 0}, World{"indoor", "indoor.yaml", 0}})
    run_world(w, out, seconds, runs);
  return 0;
}
