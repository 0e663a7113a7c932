// The OMPL adapter's overhead: DIRT-Random on Narrow with the treaded vehicle, run
//   (a) header-only: rogue::Dirt on our PlanarProblem<Unicycle>;
//   (b) rogue::Dirt on the OMPL adapters (OmplProblem over the same vehicle written as an OMPL
//       model, rogue/ompl/model.hpp): the cost of going through OMPL's states, propagator,
//       validity checker and goal;
//   (b') as (b), propagated by rogue::ompl::OmplPropagator (no round trip per step);
//   (c) rogue::ompl::Dirt through ompl::base::Planner::solve with an iteration-counting
//       termination condition: (b) plus the planner wrapper and its reports.
// Same iterations and seeds for each, in the same process, interleaved per seed. Prints
// iterations per second and dynamics steps per second, and each as a ratio to (a).
//
//   ompl_overhead [iterations=20000] [seeds=3] [query=0]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Console.h>

#include "rogue/io/scenario_problem.hpp"
#include "rogue/ompl/model.hpp"
#include "rogue/ompl/planners.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/systems/unicycle.hpp"

namespace {

struct Rate {
  double seconds = 0;
  double iterations = 0;
  double steps = 0;
  int solved = 0;
};

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::uint64_t iterations = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 20000;
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 3;
  const std::size_t query = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 0;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const rogue::Scenario sc = rogue::load_scenario(std::string(ROGUE_SCENARIO_DIR) + "/narrow.yaml");
  const rogue::Unicycle treaded(rogue::UnicycleParams::treaded());
  const auto problem = rogue::planar_problem(sc, query, treaded, {.radius = 0.5});

  const auto si = rogue::ompl::planar_space_information(
      treaded, problem.validity,
      rogue::ompl::unicycle_model_bounds(treaded, sc.world.min(), sc.world.max()));
  ompl::base::ScopedState<> start(si->getStateSpace());
  si->getStateSpace()->copyFromReals(
      start.get(), std::vector<double>(problem.start.data(), problem.start.data() + 5));
  auto goal = std::make_shared<rogue::ompl::PositionGoal>(si, problem.goal[0], problem.goal[1],
                                                          problem.goal_radius);

  Rate header, adapters, adapters_fast, planner;
  for (int seed = 1; seed <= seeds; ++seed) {
    {
      rogue::Dirt<rogue::PlanarProblem<rogue::Unicycle>> dirt(problem, {.blossom = 5}, {},
                                                              static_cast<std::uint64_t>(seed));
      const double t0 = now();
      const auto s = dirt.solve({.iterations = iterations});
      header.seconds += now() - t0;
      header.iterations += static_cast<double>(s.stats.iterations);
      header.steps += static_cast<double>(s.stats.dynamics_steps);
      header.solved += s.solved;
    }
    {
      const auto op = rogue::ompl::make_problem<5, 2>(si, start.get(), goal,
                                                      {.max_speed = treaded.max_speed()});
      rogue::RandomExpansion random({.min_duration = 0.1, .max_duration = 1.0});
      rogue::Dirt<rogue::ompl::OmplProblem<5, 2>> dirt(op, {.blossom = 5}, random,
                                                       static_cast<std::uint64_t>(seed));
      const double t0 = now();
      const auto s = dirt.solve({.iterations = iterations});
      adapters.seconds += now() - t0;
      adapters.iterations += static_cast<double>(s.stats.iterations);
      adapters.steps += static_cast<double>(s.stats.dynamics_steps);
      adapters.solved += s.solved;
    }
    {
      const auto op = rogue::ompl::make_problem<5, 2>(si, start.get(), goal,
                                                      {.max_speed = treaded.max_speed()});
      rogue::RandomExpansion random({.min_duration = 0.1, .max_duration = 1.0});
      rogue::Dirt<rogue::ompl::OmplProblem<5, 2>, rogue::propagator<rogue::ompl::ompl_check>> dirt(
          op, {.blossom = 5}, random, static_cast<std::uint64_t>(seed));
      const double t0 = now();
      const auto s = dirt.solve({.iterations = iterations});
      adapters_fast.seconds += now() - t0;
      adapters_fast.iterations += static_cast<double>(s.stats.iterations);
      adapters_fast.steps += static_cast<double>(s.stats.dynamics_steps);
      adapters_fast.solved += s.solved;
    }
    {
      auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
      pdef->addStartState(start);
      pdef->setGoal(goal);
      rogue::ompl::Dirt<5, 2> dirt(si);
      dirt.params().setParam("seed", std::to_string(seed));
      dirt.params().setParam("max_speed", std::to_string(treaded.max_speed()));
      dirt.setProblemDefinition(pdef);
      dirt.setup();
      std::uint64_t calls = 0;
      const double t0 = now();
      const auto status =
          dirt.solve(ompl::base::PlannerTerminationCondition([&] { return ++calls > iterations; }));
      planner.seconds += now() - t0;
      const auto& stats = dirt.planner()->stats();
      planner.iterations += static_cast<double>(stats.iterations);
      planner.steps += static_cast<double>(stats.dynamics_steps);
      planner.solved += status == ompl::base::PlannerStatus::EXACT_SOLUTION;
    }
  }
  std::printf("DIRT-Random, Narrow query %zu, treaded, %llu iterations x %d seeds\n", query,
              static_cast<unsigned long long>(iterations), seeds);
  std::printf("| run | solved | iterations/s | ratio | dynamics steps/s | ratio |\n");
  std::printf("|---|---|---|---|---|---|\n");
  auto row = [&](const char* name, const Rate& r) {
    std::printf("| %s | %d/%d | %.0f | %.2f | %.0f | %.2f |\n", name, r.solved, seeds,
                r.iterations / r.seconds,
                (r.iterations / r.seconds) / (header.iterations / header.seconds),
                r.steps / r.seconds, (r.steps / r.seconds) / (header.steps / header.seconds));
  };
  row("header-only rogue::Dirt", header);
  row("rogue::Dirt on the OMPL adapters", adapters);
  row("rogue::Dirt on the OMPL adapters, OmplPropagator", adapters_fast);
  row("rogue::ompl::Dirt (ompl::base::Planner)", planner);
  return 0;
}
