#pragma once
/// \file
/// `rogue demo`: DIRT and RRT with the RoGuE, RLG and Random expansions on one query (Narrow by
/// default), a table of the runs and a picture of each pair's first seed.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rogue/base/parallel_for.hpp"
#include "rogue/base/progress.hpp"
#include "rogue/cli/commands/common.hpp"

namespace rogue::cli {

struct DemoOptions {
  RunConfig cfg = [] {
    RunConfig c;
    c.budget.seconds = 3.0;
    return c;
  }();
  std::string scenario = "narrow", out = "out";
  std::string roadmap_dir = "out/roadmaps";  ///< the cache bench uses by default too
  int seeds = 3;
};

template <class L>
int demo_command(DemoOptions o) {
  RunConfig& base = o.cfg;
  const auto sc = load(o.scenario);
  base.roadmap = for_scenario<L>(base.roadmap, sc, base.system);
  std::filesystem::create_directories(o.out);
  RunConfig guided = base;
  guided.expansion = RogueExpansionEntry::name;
  // The roadmap cache bench uses too (--roadmap-dir), keyed by the roadmap's fingerprint.
  const auto roadmap = roadmap_for<L>(sc, guided, "", o.roadmap_dir);
  std::vector<RunConfig> runs;
  for (const auto& planner : Planners::name_list())
    for (const auto& expansion :
         {RogueExpansionEntry::name, RlgExpansionEntry::name, RandomExpansionEntry::name})
      for (int s = 1; s <= o.seeds; ++s) {
        RunConfig c = base;
        c.planner = planner;
        c.expansion = expansion;
        c.seed = static_cast<std::uint64_t>(s);
        if (s == 1)  // the scenario's name made safe: `name: ../x` stays inside --out
          c.svg =
              o.out + "/" + file_name_part(sc.name) + "_" + planner + "_" + c.expansion + ".svg";
        runs.push_back(c);
      }
  std::vector<RunRecord> results(runs.size());
  std::mutex io;
  std::fprintf(stderr, "demo: %zu runs of %s on %s query %zu, %u threads\n", runs.size(),
               format_duration(base.budget.seconds).c_str(), sc.name.c_str(), base.query,
               std::max(1u, std::thread::hardware_concurrency()));
  const auto started = std::chrono::steady_clock::now();
  std::size_t finished = 0;
  parallel_for(runs.size(), {}, [&](std::size_t i) {
    results[i] = run_query<L>(sc, runs[i], roadmap);
    const std::lock_guard lock(io);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::fprintf(stderr, "demo: [%s] %s-%s seed %llu\n",
                 progress_text(++finished, runs.size(), elapsed, "runs").c_str(),
                 runs[i].planner.c_str(), runs[i].expansion.c_str(),
                 static_cast<unsigned long long>(runs[i].seed));
  });

  std::printf("\n%s, query %zu, %s, goal test: %s, budget %.1f s per run\n\n", sc.name.c_str(),
              base.query, base.system.c_str(), results[0].goal_test.c_str(), base.budget.seconds);
  std::printf("%-14s %4s %6s %6s %9s %8s %10s %12s\n", "planner", "seed", "solved", "valid",
              "first [s]", "cost [s]", "iterations", "dyn. steps");
  bool bug = false;
  auto fixed = [](double v, int digits) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return std::string(b);
  };
  for (const auto& r : results) {
    bug |= r.solved && !r.valid;
    std::printf(
        "%-14s %4llu %6s %6s %9s %8s %10llu %12llu\n", (r.planner + "-" + r.expansion).c_str(),
        static_cast<unsigned long long>(r.seed), r.solved ? "yes" : "no", r.valid ? "yes" : "NO",
        r.solved ? fixed(*r.time_to_first, 3).c_str() : "-",
        r.solved ? fixed(*r.cost, 2).c_str() : "-", static_cast<unsigned long long>(r.iterations),
        static_cast<unsigned long long>(r.dynamics_steps));
  }
  std::printf("\npictures:");
  for (const auto& r : runs)
    if (!r.svg.empty()) std::printf(" %s", r.svg.c_str());
  std::printf("\n");
  return bug ? 3 : 0;
}

/// Adds `demo` to `app` for the robots of list L.
template <class L>
CLI::App* add_demo(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<DemoOptions>();
  auto* demo = app.add_subcommand(
      "demo", "DIRT and RRT with the RoGuE, RLG and Random expansions on Narrow");
  demo->add_option("--scenario", o->scenario, "scenario file or built-in name");
  demo->add_option("--query", o->cfg.query, "query index")->check(whole_option(0));
  demo->add_option("--seeds", o->seeds, "seeds per planner")->check(whole_option(1, kIntMax));
  demo->add_option("--out", o->out, "directory for the pictures");
  demo->add_option("--roadmap-dir", o->roadmap_dir,
                   "roadmap cache, shared with bench (one file per roadmap fingerprint)");
  add_common_options<L>(*demo, o->cfg);
  add_budget_options(*demo, o->cfg);
  add_roadmap_options(*demo, o->cfg.roadmap);
  commands.add(demo, [o, demo] {
    file_robot<L>(demo, o->scenario, o->cfg.system);
    return demo_command<L>(*o);
  });
  return demo;
}

}  // namespace rogue::cli
