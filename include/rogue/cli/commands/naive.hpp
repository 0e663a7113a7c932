#pragma once
/// \file
/// `rogue naive`: the roadmap's shortest path executed by the controller alone, milestone by
/// milestone, on every query (cli/naive.hpp), as a Markdown table.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "rogue/cli/commands/common.hpp"
#include "rogue/cli/naive.hpp"
#include "rogue/cli/suite.hpp"

namespace rogue::cli {

/// The naive execution of robot R on every query of sc.
template <class R>
void naive_as(const Scenario& sc, const std::string& system, const SuiteOptions& o,
              std::size_t& total, std::size_t& reached, std::size_t& collided) {
  const typename R::System s = make_system<R>(system, sc);
  with_controller<R>(o.controller, s, [&](const auto& c) {
    RoadmapOptions ro = for_scenario(o.roadmap, sc, R::defaults);
    const auto roadmap = load_or_build_roadmap<R>(
        cached_roadmap_path<R>(o.roadmap_dir, sc, system, s, c, ro), sc, s, c, ro,
        /*upgrade=*/true);
    ro.progress = false;
    for (std::size_t q = 0; q < sc.queries.size(); ++q) {
      const auto problem = R::problem(sc, q, s, {.radius = sc.eps});
      const auto r = execute_roadmap_path(roadmap, problem, c, ro);
      ++total;
      reached += r.reached;
      collided += r.collided;
      std::printf("| %s | %s | %zu | %zu | %zu | %s |\n", sc.name.c_str(), system.c_str(), q,
                  r.milestones, r.legs_done, r.reached ? "reached the goal" : r.failure.c_str());
    }
  });
}

/// The naive alternative: execute the roadmap's shortest path with the controller, every query.
template <class L>
int naive_command(const SuiteOptions& o) {
  std::size_t total = 0, reached = 0, collided = 0;
  std::printf(
      "| scenario | system | query | path milestones | legs done | result "
      "|\n|---|---|---|---|---|---|\n");
  for (const auto& name : o.scenarios) {
    const auto sc = load(name);
    for (const auto& system : o.systems)
      L::with_robot(system, [&](auto robot) {
        naive_as<decltype(robot)>(sc, system, o, total, reached, collided);
      });
  }
  std::printf("\n%zu of %zu executions reached the goal, %zu collided (controller %s)\n", reached,
              total, collided, o.controller.c_str());
  return 0;
}

/// Adds `naive` to `app` for the robots of list L.
template <class L>
CLI::App* add_naive(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<SuiteOptions>();
  SuiteOptions& naive_opt = *o;
  auto* naive = app.add_subcommand(
      "naive", "execute the roadmap's shortest path with the controller, milestone by milestone");
  naive->add_option("--scenarios", naive_opt.scenarios, "scenarios")->delimiter(',');
  naive->add_option("--systems", naive_opt.systems, "vehicles")->delimiter(',');
  naive->add_option("--controller", naive_opt.controller,
                    std::string("controller: ") + controller_names());
  naive->add_option("--roadmap-dir", naive_opt.roadmap_dir, "where roadmaps are cached");
  add_roadmap_options(*naive, naive_opt.roadmap);
  commands.add(naive, [o] { return naive_command<L>(*o); });
  return naive;
}

}  // namespace rogue::cli
