#pragma once
/// \file
/// What the program's subcommands share: the list of commands a program has (`Commands`: each
/// add_NAME function of cli/commands/ adds its subcommand to a CLI::App and its action here),
/// the options several of them take (budget, roadmap, planner choice), scenario loading, the
/// interrupt flag, and the roadmap a planning run needs.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rogue/cli/options.hpp"
#include "rogue/cli/roadmap_setup.hpp"
#include "rogue/cli/run.hpp"
#include "rogue/io/scenario.hpp"

namespace rogue::cli {

/// The subcommands of a program and what each does once parsed: `run()` calls the action of the
/// one the command line chose. An action's options live as long as the action (add_NAME keeps
/// them in a shared_ptr the action holds), so a CLI::App and its Commands go together.
class Commands {
 public:
  /// `sub` runs `action` when it is the parsed subcommand (nested ones included).
  void add(CLI::App* sub, std::function<int()> action) {
    list_.emplace_back(sub, std::move(action));
  }
  /// Runs the chosen subcommand's action (0 when none was chosen).
  int run() const {
    for (const auto& [sub, action] : list_)
      if (sub->parsed()) return action();
    return 0;
  }

 private:
  std::vector<std::pair<CLI::App*, std::function<int()>>> list_;
};

/// A built-in scenario name or a scenario file, loaded.
inline Scenario load(const std::string& name_or_path) {
  return load_scenario(resolve_scenario(name_or_path, scenario_dir()));
}

/// Set by SIGINT/SIGTERM: long commands stop cleanly (training saves its checkpoint first).
inline std::atomic<bool> g_interrupted{false};
extern "C" inline void on_interrupt(int) {
  g_interrupted = true;
}
/// Long commands (train, baseline, bench) stop cleanly on SIGINT and SIGTERM.
inline void stop_on_interrupt() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

inline void add_budget_options(CLI::App& app, RunConfig& cfg) {
  app.add_option("--time", cfg.budget.seconds, "wall-clock budget per run, seconds (inf: none)")
      ->check(number_option(kPositiveOrUnlimited));
  // No limit is the default: said as such, not as 18446744073709551615.
  app.add_option("--iterations", cfg.budget.iterations, "iteration budget per run")
      ->check(whole_option(1))
      ->default_str("none");
  app.add_option("--steps", cfg.budget.dynamics_steps, "dynamics-step budget per run")
      ->check(whole_option(1))
      ->default_str("none");
  app.add_flag("--first", cfg.budget.stop_at_first_solution, "stop at the first solution");
}

inline void add_roadmap_options(CLI::App& app, RoadmapOptions& o) {
  // Unset flags take the system's and scenario's defaults (for_scenario); `given` records which
  // ones the user set.
  auto mark = [&o](unsigned field) {
    return [&o, field](const std::string&) { o.given |= field; };
  };
  app.add_option("--spacing", o.spacing, "roadmap grid spacing in x and y, m (default 1, x2 2)")
      ->check(number_option(kPositive))
      ->each(mark(RoadmapOptions::kSpacing));
  app.add_option("--headings", o.headings, "roadmap headings per grid point (default 4)")
      ->check(whole_option(1, kIntMax))
      ->each(mark(RoadmapOptions::kHeadings));
  app.add_option("--tmax", o.t_max,
                 "T_max of a roadmap edge rollout, s (default 10, MuJoCo robots 5)")
      ->check(number_option(kPositive))
      ->each(mark(RoadmapOptions::kTmax));
  app.add_option("--eps", o.eps, "roadmap edge goal radius (default 0.5)")
      ->check(number_option(kPositive))
      ->each(mark(RoadmapOptions::kEps));
  app.add_option("--control-period", o.control_period,
                 "seconds each controller decision is held (default 1, mushr 0.2, x2 0.05)")
      ->check(number_option(kPositive))
      ->each(mark(RoadmapOptions::kControlPeriod));
  app.add_option("--reach", o.reach_radius,
                 "roadmap pairs further apart are not tried, m (default: every pair that could "
                 "connect; mushr 3)")
      ->check(number_option(kPositiveOrUnlimited))
      ->each(mark(RoadmapOptions::kReach));
  app.add_option("--z-spacing", o.z_spacing, "height between a flying robot's milestone levels, m")
      ->check(number_option(kPositive))
      ->each(mark(RoadmapOptions::kZSpacing));
  app.add_option("--sparse", o.sparse,
                 "thin the roadmap: keep an edge only if no kept path is within this factor of "
                 "it (every cost-to-go within the factor; 0: dense)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            double v = 0;
            if (!CLI::detail::lexical_cast(text, v) || !(v == 0 || (v >= 1 && std::isfinite(v))))
              return "expected 0 (dense) or a stretch >= 1, got " + text;
            return "";
          },
          "0 or >= 1"));
  app.add_flag("--passages", o.passages,
               "add roadmap milestones in passages narrower than the grid (the bridge test)");
  app.add_option("--threads", o.threads, "roadmap build threads (0: all cores)")
      ->check(whole_option(0, kUnsignedMax));
}

/// A controller name (with_controller's): checked when given, also where the expansion uses none
/// (a misspelt name or a missing weights file is a mistake either way).
inline CLI::Validator controller_option() {
  return CLI::Validator(
      [](std::string& name) -> std::string {
        if (name == "pose" || name == "pose_reaching" || name == "learned") return "";
        if (name.rfind("learned:", 0) == 0) {
          const std::string file = name.substr(8);
          if (!std::filesystem::is_regular_file(file))
            return "learned:FILE: no weights file '" + file + "'";
          return "";
        }
        return std::string("expected one of: ") + controller_names() + ", got '" + name + "'";
      },
      "CONTROLLER");
}

/// The options of plan and demo that choose the robot, planner, expansion and goal.
template <class L>
void add_common_options(CLI::App& app, RunConfig& cfg) {
  app.add_option("--controller", cfg.controller,
                 std::string("controller for rlg and rogue: ") + controller_names())
      ->check(controller_option());
  app.add_option("--system", cfg.system, std::string("vehicle: ") + L::names());
  app.add_option("--planner", cfg.planner, std::string("planner: ") + planner_names());
  app.add_option("--expansion", cfg.expansion, std::string("expansion: ") + expansion_names());
  app.add_option("--blossom", cfg.blossom,
                 "candidates at a node's first expansion (0: the planner's default)")
      ->check(whole_option(0, kIntMax))
      ->default_str("0: DIRT 5 with random and rlg, else 1");
  app.add_option("--improve", cfg.improve,
                 std::string("plan improvement between growth phases: ") + improve_names())
      ->check(CLI::IsMember(Improvements::name_list()));
  app.add_option("--goal-leg", cfg.goal_leg,
                 "s; rogue expansion: a node whose milestone leads straight to the goal hands the "
                 "controller the goal for up to this long (0: one decision, the paper's)")
      ->check(number_option(kNonNegative))
      ->default_str("10 with Dynobench's goal, else 0");
  app.add_option("--front", cfg.front_share,
                 "DIRT with the rogue expansion: share of the selections that take the tree's node "
                 "nearest the goal along the roadmap (its cost-to-go plus 1 s per try it had) "
                 "instead of sampling; 0: DIRT's sampling alone, the paper's")
      ->check(number_option({.min = 0.0, .max = 1.0}));
  app.add_option("--goal-radius", cfg.goal.radius, "goal radius")
      ->check(number_option(kPositive))
      ->default_str("the scenario's eps");
  app.add_option("--goal-heading-weight", cfg.goal.heading_weight,
                 "metres per radian of heading error in the goal test (0: position only)")
      ->check(number_option(kNonNegative));
}

/// Plan, demo and roadmap build use the scenario file's robot (robots[0].type); --system
/// replaces it, and says so.
template <class L>
void file_robot(CLI::App* sub, const std::string& scenario, std::string& system) {
  const auto sc = load(scenario);
  if (sub->count("--system") == 0)
    system = L::scenario_robot(sc);
  else if (!L::is_known(sc.robot_type) || L::robot_name(system) != L::robot_name(sc.robot_type))
    std::fprintf(stderr, "%s: planning with --system %s instead of the file's robot %s\n",
                 sub->get_name().c_str(), system.c_str(), sc.robot_type.c_str());
}

/// Robot R's roadmap for a run: loaded from `path` when it exists (and matches), else built (and
/// saved to `path` when one is given).
template <class R>
AnyRoadmap roadmap_for_as(const Scenario& sc, const RunConfig& cfg, const std::string& file,
                          const std::string& cache_dir) {
  const typename R::System s = make_system<R>(cfg.system, sc);
  return with_controller<R>(cfg.controller, s, [&](const auto& c) {
    const std::string path =
        cache_dir.empty() ? file
                          : cached_roadmap_path<R>(cache_dir, sc, cfg.system, s, c, cfg.roadmap);
    if (path.empty() || !std::filesystem::exists(path))
      std::fprintf(stderr, "building the %s roadmap for %s (%s)%s\n", sc.name.c_str(),
                   cfg.system.c_str(), cfg.controller.c_str(),
                   path.empty() ? "" : (", saving to " + path).c_str());
    const bool existed = !path.empty() && std::filesystem::exists(path);
    const std::uint32_t version = existed ? roadmap_file_version(path) : 0;
    const auto t0 = std::chrono::steady_clock::now();
    // A cache file of an older format is rewritten in format 5; a file the user named is not.
    auto roadmap = load_or_build_roadmap<R>(path, sc, s, c, cfg.roadmap, !cache_dir.empty());
    if (!path.empty() && !existed) report_written(path);
    if (existed)  // loading is online time for a one-shot query: say what it cost
      std::fprintf(stderr, "loaded %s (format %s; %zu milestones, %zu edges, %.1f MB) in %.3g s\n",
                   path.c_str(),
                   version == RoadmapFormat::mapped_version
                       ? "5, mapped"
                       : (std::to_string(version) + ", read and made mappable in memory").c_str(),
                   roadmap->num_milestones(), roadmap->num_edges(),
                   static_cast<double>(std::filesystem::file_size(path)) / 1e6,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return AnyRoadmap(std::move(roadmap));
  });
}

/// The roadmap a run needs (none unless its expansion needs one), for the robot of list L: the
/// file `file`, or with `cache_dir` the cache file of its fingerprint (cached_roadmap_path).
template <class L>
AnyRoadmap roadmap_for(const Scenario& sc, const RunConfig& cfg, const std::string& file,
                       const std::string& cache_dir = "") {
  if (!needs_roadmap(cfg.expansion)) return {};
  return L::with_robot(cfg.system, [&](auto robot) {
    return roadmap_for_as<decltype(robot)>(sc, cfg, file, cache_dir);
  });
}

}  // namespace rogue::cli
