#pragma once
/// \file
/// The planning benchmark suite behind `rogue bench`: the matrix of runs
/// {planners} x {expansions} x {improvements} x {systems} x {scenarios} x every query x seeds,
/// run in parallel
/// with one roadmap per (scenario, system, controller), each result appended to a JSONL file as
/// the run ends, and a stopped suite resumed where it stopped (runs already in the file are
/// skipped: each run is known by its run key, suite_run_key; one bench at a time writes a results
/// file, ResultsFileLock). tools/plot_suite.py turns the file into figures and tables.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "rogue/base/fingerprint.hpp"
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
  double budget = 10.0;  ///< seconds per run
  /// Iterations per run (none: the time budget alone); capped runs are repeatable.
  std::uint64_t iterations = std::numeric_limits<std::uint64_t>::max();
  std::vector<std::size_t> queries;  ///< empty: every query of each scenario
  unsigned jobs = 0;                 ///< parallel runs; 0: one per core
  std::string out = "out/suite.jsonl";
  std::string roadmap_dir = "out/roadmaps";
  RoadmapOptions roadmap;
  int blossom = 0;           ///< 0: the planner's default (DIRT 5 with Random and RLG, 1 otherwise)
  double front_share = 0.0;  ///< DIRT-RoGuE's front selection share (DirtParams::front_share)
};

/// A scenario's identity in a run key: its name and the hash (FNV-1a, 12 hex digits) of its
/// file's bytes, so that the same file given by name or by path is one scenario and an edited file
/// is a new one. "NAME@nofile" for a scenario not read from a file.
inline std::string scenario_identity(const Scenario& sc) {
  std::string hash = "nofile";
  if (!sc.file.empty() && std::filesystem::is_regular_file(sc.file))
    hash = Fnv1a().add_string(detail::read_whole_file(sc.file, "scenario")).hex().substr(2, 12);
  return sc.name + "@" + hash;
}

/// The key of a run in a results file: every choice that changes the run's outcome, resolved
/// (the goal radius the scenario's eps when none is given; the roadmap options after the robot's
/// and the scenario file's defaults; the controller and roadmap only for an expansion that uses
/// them), as space-separated `name=value` items after the scenario identity. A resume skips a run
/// whose key is in the file; the record stores it as `run_key` (docs/run_record.md).
inline std::string suite_run_key(const std::string& scenario_id, const Scenario& sc,
                                 const RunConfig& cfg) {
  using detail::format_double;
  const auto count = [](std::uint64_t v) {
    return v == std::numeric_limits<std::uint64_t>::max() ? std::string("none") : std::to_string(v);
  };
  const double goal_radius = cfg.goal.radius > 0 ? cfg.goal.radius : sc.eps;
  std::string key =
      scenario_id + " system=" + cfg.system + " planner=" + cfg.planner +
      " expansion=" + cfg.expansion +
      " controller=" + recorded_controller(cfg.expansion, cfg.controller) +
      " improve=" + cfg.improve + " query=" + std::to_string(cfg.query) +
      " seed=" + std::to_string(cfg.seed) + " time=" + format_double(cfg.budget.seconds) +
      " iterations=" + count(cfg.budget.iterations) + " steps=" + count(cfg.budget.dynamics_steps) +
      (cfg.budget.stop_at_first_solution ? " first" : "") +
      " blossom=" + std::to_string(cfg.blossom) + " goal_radius=" + format_double(goal_radius) +
      " goal_heading_weight=" + format_double(cfg.goal.heading_weight) +
      " goal_state=" + format_double(cfg.goal_state_tolerance) +
      " goal_leg=" + format_double(effective_goal_leg(cfg)) +
      " front=" + format_double(effective_front_share(cfg));
  if (needs_roadmap(cfg.expansion)) {
    const RoadmapOptions& o = cfg.roadmap;
    key += " roadmap=(spacing=" + format_double(o.spacing) +
           " headings=" + std::to_string(o.headings) + " tmax=" + format_double(o.t_max) +
           " eps=" + format_double(o.eps) + " period=" + format_double(o.control_period) +
           " heading_weight=" + format_double(o.heading_weight) +
           " z_spacing=" + format_double(o.z_spacing) + " reach=" + format_double(o.reach_radius) +
           " sparse=" + format_double(o.sparse) + " passages=" + (o.passages ? "1" : "0") + ")";
  }
  return key;
}

/// One run of the suite.
struct SuiteRun {
  std::string scenario;  ///< as --scenarios gave it (a name or a file): the loaded map's key
  RunConfig cfg;
  std::string key;  ///< suite_run_key: what identifies the run in the results file
  /// The run in a few words, for progress lines (the key is long).
  std::string label() const {
    return scenario + "/" + cfg.system + "/" + cfg.planner + "-" + cfg.expansion +
           (cfg.improve == "none" ? "" : "+" + cfg.improve) + "/q" + std::to_string(cfg.query) +
           "/s" + std::to_string(cfg.seed);
  }
};

/// What a resume finds in a results file.
struct FinishedRuns {
  std::set<std::string> keys;             ///< of the runs recorded
  std::set<std::size_t> duplicate_lines;  ///< lines whose key an earlier line has (1-based)
};

/// The runs already in a results file (missing file: none). A last line cut short by an
/// interruption is removed from the file (its run is redone); any other unreadable line, or one
/// without a run key (written before run keys: which options it ran with is unknown), is an error
/// naming the file and the line.
inline FinishedRuns finished_runs(const std::string& path) {
  FinishedRuns done;
  read_result_lines(path, "bench", [&](const nlohmann::json& line, std::size_t number) {
    const RunRecord r = run_record_from_json(line);
    if (r.run_key.empty())
      throw std::runtime_error(
          "a result line without 'run_key' (written by a rogue from before run keys): which "
          "options its run had is unknown, so bench cannot resume this file; give --out a new "
          "file (this one still reads with tools/plot_suite.py)");
    if (!done.keys.insert(r.run_key).second) done.duplicate_lines.insert(number);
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

/// The most runs one bench takes (each a few hundred bytes before it runs, and at 0.5 s each 14
/// hours of one core): more is refused before the matrix is made.
inline constexpr std::size_t kMaxSuiteRuns = 100'000;

/// Every run of the matrix, scenario-major (so the roadmaps of one scenario are used together).
template <class L>
std::vector<SuiteRun> suite_runs(const SuiteOptions& o,
                                 const std::map<std::string, Scenario>& scenarios) {
  // The matrix's size first, from the counts alone: --seeds 2147483647 is refused here, not by
  // std::bad_alloc after gigabytes of runs.
  double total = 0;
  for (const auto& name : o.scenarios) {
    const double queries = o.queries.empty()
                               ? static_cast<double>(scenarios.at(name).queries.size())
                               : static_cast<double>(o.queries.size());
    total += queries * static_cast<double>(o.systems.size()) *
             static_cast<double>(o.planners.size()) * static_cast<double>(o.expansions.size()) *
             static_cast<double>(o.improve.size()) * o.seeds;
  }
  if (total > static_cast<double>(kMaxSuiteRuns))
    throw std::invalid_argument(
        "bench: the matrix has " + std::to_string(static_cast<unsigned long long>(total)) +
        " runs (--seeds " + std::to_string(o.seeds) +
        " x queries x systems x planners x expansions x improvements "
        "over the scenarios), more than " +
        std::to_string(kMaxSuiteRuns) +
        ": split it into several benches (by --scenarios, --queries or --systems)");
  std::vector<SuiteRun> runs;
  std::set<std::string> keys;  // a scenario given twice (by name and by file) is run once
  for (const auto& name : o.scenarios) {
    const Scenario& sc = scenarios.at(name);
    const std::string scenario_id = scenario_identity(sc);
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
                SuiteRun r{name, {}, {}};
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
                r.cfg.budget = Budget{.seconds = o.budget, .iterations = o.iterations};
                r.key = suite_run_key(scenario_id, sc, r.cfg);
                if (keys.insert(r.key).second) runs.push_back(std::move(r));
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
    auto rm = load_or_build_roadmap<R>(path, sc, s, c, ro, /*upgrade=*/true);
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
  SuiteReport rep;
  rep.total = all.size();
  if (const auto dir = std::filesystem::path(o.out).parent_path(); !dir.empty())
    std::filesystem::create_directories(dir);
  // One writer per results file, from reading what is done to the last append: two benches on
  // one file would both run what neither had recorded yet.
  const ResultsFileLock lock(o.out, "bench", stop);
  if (!lock.held()) {
    rep.interrupted = true;
    return rep;
  }
  const FinishedRuns done = finished_runs(o.out);
  if (!done.duplicate_lines.empty()) {
    remove_result_lines(o.out, done.duplicate_lines);
    std::fprintf(stderr,
                 "bench: %s: removed %zu duplicate line(s), runs recorded more than once (each "
                 "run's first line kept)\n",
                 o.out.c_str(), done.duplicate_lines.size());
  }
  std::vector<const SuiteRun*> todo;
  for (const auto& r : all)
    if (done.keys.count(r.key))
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
      j.run_key = r.key;
    } catch (const std::exception& e) {
      error = e.what();
    }
    const std::lock_guard lock(io);
    if (!error.empty()) {
      ++rep.failed;
      std::fprintf(stderr, "bench: %s: error: %s\n", r.label().c_str(), error.c_str());
      return;
    }
    ++rep.ran;
    out.append(to_json(j).dump());  // a whole line as the run ends: resume loses nothing
    const bool solved = j.solved, valid = j.valid;
    if (solved) ++rep.solved;
    if (solved && !valid) {
      ++rep.invalid;
      std::fprintf(stderr, "BUG: %s returned a plan that fails re-propagation: %s\n", r.key.c_str(),
                   j.validation.c_str());
    }
    char outcome[96] = "not solved";
    if (solved)
      std::snprintf(outcome, sizeof outcome, "solved, cost %.2f s, first after %.3g s", *j.cost,
                    *j.time_to_first);
    const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
    std::fprintf(
        stderr, "bench: [%s] %s %s\n",
        progress_text(rep.skipped + rep.ran, rep.total, elapsed, "runs", rep.skipped).c_str(),
        r.label().c_str(), outcome);
  });
  rep.interrupted = stop && stop->load() && rep.skipped + rep.ran + rep.failed < rep.total;
  return rep;
}

}  // namespace rogue::cli
