#pragma once
/// \file
/// The planning benchmark suite behind `rogue bench`: the matrix of runs
/// {planners} x {expansions} x {improvements} x {systems} x {scenarios} x every query x seeds,
/// run in parallel
/// with one roadmap per (scenario, system, controller), each result appended to a JSONL file as
/// the run ends, and a stopped suite resumed where it stopped (runs already in the file are
/// skipped). tools/plot_suite.py turns the file into figures and tables.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "rogue/base/parallel_for.hpp"
#include "rogue/base/progress.hpp"
#include "rogue/cli/results_file.hpp"
#include "rogue/cli/run.hpp"

namespace rogue::cli {

struct SuiteOptions {
  std::vector<std::string> scenarios{"narrow", "indoor", "warehouse"};
  std::vector<std::string> systems{"treaded", "car"};
  std::vector<std::string> planners{"dirt", "rrt"};
  std::vector<std::string> expansions{"rogue", "rlg", "random"};
  std::string controller = "pose";                        ///< of RLG and RoGuE
  std::vector<std::string> improve{RunConfig{}.improve};  ///< plan improvements, side by side
  int seeds = 10;
  double budget = 10.0;              ///< seconds per run
  std::vector<std::size_t> queries;  ///< empty: every query of each scenario
  unsigned jobs = 0;                 ///< parallel runs; 0: one per core
  std::string out = "out/suite.jsonl";
  std::string roadmap_dir = "out/roadmaps";
  RoadmapOptions roadmap;
  int blossom = 0;           ///< 0: the planner's default (DIRT 5 with Random and RLG, 1 otherwise)
  double front_share = 0.0;  ///< DIRT-RoGuE's front selection share (DirtParams::front_share)
};

/// One run of the suite.
struct SuiteRun {
  std::string scenario;
  RunConfig cfg;
  /// What identifies a run in the results file (resume skips a run whose key is there).
  std::string key() const {
    return run_key(scenario, cfg.system, cfg.planner, cfg.expansion,
                   recorded_controller(cfg.expansion, cfg.controller), cfg.improve, cfg.query,
                   cfg.seed, cfg.budget.seconds, effective_front_share(cfg));
  }
  /// A run without improvement (or front selection) keeps the key it had before the option.
  static std::string run_key(const std::string& scenario, const std::string& system,
                             const std::string& planner, const std::string& expansion,
                             const std::string& controller, const std::string& improve,
                             std::size_t query, std::uint64_t seed, double budget,
                             double front_share) {
    return scenario + "/" + system + "/" + planner + "-" + expansion +
           (improve == "none" ? "" : "+" + improve) +
           (front_share > 0 ? "+front" + detail::format_double(front_share) : "") + "/" +
           controller + "/q" + std::to_string(query) + "/s" + std::to_string(seed) + "/" +
           detail::format_double(budget) + "s";
  }
};

/// The keys of the runs already in a results file (missing file: none). A last line cut short
/// by an interruption is removed from the file (its run is redone); any other unreadable line is
/// an error.
inline std::set<std::string> finished_runs(const std::string& path) {
  std::set<std::string> done;
  read_result_lines(path, "bench", [&](const nlohmann::json& line, std::size_t) {
    const RunRecord r = run_record_from_json(line);
    if (!r.budget) throw std::runtime_error("a result line without a budget");
    done.insert(SuiteRun::run_key(r.scenario, r.system, r.planner, r.expansion, r.controller,
                                  r.improve, r.query, r.seed, *r.budget, r.front_share));
  });
  return done;
}

/// Whether a system (of list L) belongs in a scenario: planar systems in planar worlds; in a
/// MuJoCo scene only the robot it was made for (robots[0].type), since the scene includes that
/// robot.
template <class L>
bool suits(const Scenario& sc, const std::string& system) {
  if (sc.mujoco_model.empty()) return !L::needs_scene(system);
  return system == sc.robot_type;
}

/// Every run of the matrix, scenario-major (so the roadmaps of one scenario are used together).
template <class L>
std::vector<SuiteRun> suite_runs(const SuiteOptions& o,
                                 const std::map<std::string, Scenario>& scenarios) {
  std::vector<SuiteRun> runs;
  for (const auto& name : o.scenarios) {
    const Scenario& sc = scenarios.at(name);
    std::vector<std::size_t> qs = o.queries;
    if (qs.empty())
      for (std::size_t q = 0; q < sc.queries.size(); ++q) qs.push_back(q);
    for (const auto& system : o.systems) {
      if (!suits<L>(sc, system)) continue;
      // Once per scenario and system: for_scenario reads the scenario file's `roadmap:` map.
      RoadmapOptions roadmap = for_scenario<L>(o.roadmap, sc, system);
      roadmap.progress = false;
      for (const std::size_t q : qs) {
        if (q >= sc.queries.size())
          throw std::invalid_argument("bench: scenario " + name + " has " +
                                      std::to_string(sc.queries.size()) +
                                      " queries, asked for query " + std::to_string(q));
        for (const auto& planner : o.planners)
          for (const auto& expansion : o.expansions)
            for (int s = 1; s <= o.seeds; ++s)
              for (const auto& improve : o.improve) {
                SuiteRun r{name, {}};
                r.cfg.improve = improve;
                r.cfg.system = system;
                r.cfg.planner = planner;
                r.cfg.expansion = expansion;
                r.cfg.controller = o.controller;
                r.cfg.roadmap = roadmap;
                r.cfg.blossom = o.blossom;
                r.cfg.front_share = o.front_share;
                r.cfg.query = q;
                r.cfg.seed = static_cast<std::uint64_t>(s);
                r.cfg.budget = Budget{.seconds = o.budget};
                runs.push_back(std::move(r));
              }
      }
    }
  }
  return runs;
}

/// What a suite did.
struct SuiteReport {
  std::size_t total = 0, skipped = 0, ran = 0, solved = 0, invalid = 0, failed = 0;
  bool interrupted = false;
};

/// Robot R's roadmap for scenario sc with the controller called `controller`: loaded from its file
/// in the cache `dir` (cached_roadmap_path) when it exists, else built and saved there; its
/// offline cost said on stderr.
template <class R>
AnyRoadmap suite_roadmap_as(const std::string& dir, const Scenario& sc, const std::string& system,
                            const std::string& controller, const RoadmapOptions& ro) {
  const typename R::System s = make_system<R>(system, sc);
  return with_controller<R>(controller, s, [&](const auto& c) {
    const std::string path = cached_roadmap_path<R>(dir, sc, system, s, c, ro);
    std::fprintf(stderr, "bench: roadmap %s\n", path.c_str());
    const bool existed = std::filesystem::exists(path);
    auto rm = load_or_build_roadmap<R>(path, sc, s, c, ro);
    if (!existed) report_written(path);
    // The offline cost of the guide, as the paper's table reports it (engine calls).
    const RoadmapStats& st = rm->stats();
    std::fprintf(stderr,
                 "bench: roadmap %s: %llu milestones, %llu edges, %llu rollouts, %llu "
                 "dynamics steps, built in %.1f s\n",
                 path.c_str(), static_cast<unsigned long long>(st.milestones),
                 static_cast<unsigned long long>(st.edges),
                 static_cast<unsigned long long>(st.rollouts),
                 static_cast<unsigned long long>(st.dynamics_steps), st.seconds);
    return AnyRoadmap(std::move(rm));
  });
}

/// Runs the suite over the robots of list L; `stop` (may be null) is checked between runs.
/// Progress on stderr.
template <class L>
SuiteReport run_suite(const SuiteOptions& o, const std::map<std::string, Scenario>& scenarios,
                      const std::atomic<bool>* stop) {
  const auto all = suite_runs<L>(o, scenarios);
  const auto done = finished_runs(o.out);
  SuiteReport rep;
  rep.total = all.size();
  std::vector<const SuiteRun*> todo;
  for (const auto& r : all)
    if (done.count(r.key()))
      ++rep.skipped;
    else
      todo.push_back(&r);
  // Roadmaps first, one per (scenario, system) that a pending RoGuE run needs; each build uses
  // every core.
  std::map<std::string, AnyRoadmap> roadmaps;
  for (const SuiteRun* r : todo) {
    if (!needs_roadmap(r->cfg.expansion)) continue;
    // One roadmap per (scenario, system): the suite's roadmap options and controller are fixed.
    const std::string key = r->scenario + "\n" + r->cfg.system;
    if (roadmaps.count(key)) continue;
    const Scenario& sc = scenarios.at(r->scenario);
    RoadmapOptions ro = for_scenario<L>(o.roadmap, sc, r->cfg.system);
    ro.progress = true;
    roadmaps.emplace(key, L::with_robot(r->cfg.system, [&](auto robot) {
                       return suite_roadmap_as<decltype(robot)>(o.roadmap_dir, sc, r->cfg.system,
                                                                o.controller, ro);
                     }));
  }
  std::fprintf(stderr, "bench: %zu runs of %s, %zu already in %s, %zu to go\n", rep.total,
               format_duration(o.budget).c_str(), rep.skipped, o.out.c_str(), todo.size());
  if (const auto dir = std::filesystem::path(o.out).parent_path(); !dir.empty())
    std::filesystem::create_directories(dir);
  AppendOnlyLines out(o.out);
  std::mutex io;
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  ParallelOptions parallel{.threads = o.jobs, .cancel = stop};
  parallel_for(todo.size(), parallel, [&](std::size_t i) {
    const SuiteRun& r = *todo[i];
    const Scenario& sc = scenarios.at(r.scenario);
    RunRecord j;
    std::string error;
    try {
      AnyRoadmap rm;
      if (needs_roadmap(r.cfg.expansion)) rm = roadmaps.at(r.scenario + "\n" + r.cfg.system);
      j = run_query<L>(sc, r.cfg, rm);
      j.budget = r.cfg.budget.seconds;
    } catch (const std::exception& e) {
      error = e.what();
    }
    const std::lock_guard lock(io);
    if (!error.empty()) {
      ++rep.failed;
      std::fprintf(stderr, "bench: %s: error: %s\n", r.key().c_str(), error.c_str());
      return;
    }
    ++rep.ran;
    out.append(to_json(j).dump());  // a whole line as the run ends: resume loses nothing
    const bool solved = j.solved, valid = j.valid;
    if (solved) ++rep.solved;
    if (solved && !valid) {
      ++rep.invalid;
      std::fprintf(stderr, "BUG: %s returned a plan that fails re-propagation: %s\n",
                   r.key().c_str(), j.validation.c_str());
    }
    char outcome[96] = "not solved";
    if (solved)
      std::snprintf(outcome, sizeof outcome, "solved, cost %.2f s, first after %.3g s", *j.cost,
                    *j.time_to_first);
    const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
    std::fprintf(
        stderr, "bench: [%s] %s %s\n",
        progress_text(rep.skipped + rep.ran, rep.total, elapsed, "runs", rep.skipped).c_str(),
        r.key().c_str(), outcome);
  });
  rep.interrupted = stop && stop->load() && rep.skipped + rep.ran + rep.failed < rep.total;
  return rep;
}

}  // namespace rogue::cli
