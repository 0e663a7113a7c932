#pragma once
/// \file
/// `rogue roadmap build` and `rogue roadmap update`: a scenario's roadmap built and saved, or
/// brought up to date with a changed scenario (cli/roadmap_update.hpp), in format version 5
/// (mapped where it lies by the planner) or, with `--format 3`, the format read whole; and
/// `rogue roadmap info FILE`: what a roadmap file says of itself (its format version first).
///
///   rogue roadmap build --scenario narrow --system treaded --controller learned --out FILE
///   rogue roadmap info FILE
///
/// How a roadmap is built is a hook, `Build::build<R>(sc, s, c, o)` returning the roadmap or
/// nullopt (then this process writes nothing): LocalRoadmapBuild builds it in this process;
/// rogue/mpi/cli.hpp's MpiRoadmapBuild shares it out over MPI ranks under mpirun.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "rogue/cli/commands/common.hpp"
#include "rogue/cli/roadmap_update.hpp"
#include "rogue/roadmap/roadmap_info.hpp"

namespace rogue::cli {

/// Whether this process was started by an MPI launcher as one of several ranks (Open MPI's
/// mpirun, or a PMI launcher such as MPICH's or Slurm's).
inline bool launched_as_mpi_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name); v && std::atoi(v) > 1) return true;
  return false;
}

/// The roadmap build of a program without MPI: in this process; refused when started as one of
/// several MPI ranks (each would build the whole roadmap).
struct LocalRoadmapBuild {
  template <class R, class C>
  static std::optional<RoadmapOf<R>> build(const Scenario& sc, const typename R::System& s,
                                           const C& c, const RoadmapOptions& o) {
    if (!launched_as_mpi_ranks()) return build_robot_roadmap<R>(sc, s, c, o);
    throw std::runtime_error(
        "started as one of several MPI ranks, but this rogue was built without MPI: every rank "
        "would build the whole roadmap (install libopenmpi-dev and rebuild, or run it alone)");
  }
};

struct RoadmapCommandOptions {
  RunConfig cfg;
  std::string scenario = "narrow", out;
  std::string before_scenario, from;  ///< update: the scenario the roadmap was built for, its file
  int format = static_cast<int>(RoadmapFormat::mapped_version);  ///< of the file written
  std::string info;                                              ///< info: the file
};

/// `roadmap info`: the file's format version, dimension, size, counts, build statistics and
/// fingerprint, on stdout.
inline int roadmap_info_command(const std::string& file) {
  const RoadmapFileInfo i = read_roadmap_info(file);
  std::printf("%s: rogue roadmap, format version %s\n", file.c_str(),
              i.version_description().c_str());
  std::printf("%u-D milestones: %llu, edges: %llu, %llu bytes\n", i.dimension,
              static_cast<unsigned long long>(i.milestones),
              static_cast<unsigned long long>(i.edges), static_cast<unsigned long long>(i.size));
  std::printf("built with %llu rollouts, %llu dynamics steps (%llu milestones in collision)\n",
              static_cast<unsigned long long>(i.stats.rollouts),
              static_cast<unsigned long long>(i.stats.dynamics_steps),
              static_cast<unsigned long long>(i.stats.rejected_milestones));
  for (const auto& [k, v] : i.fingerprint.entries()) std::printf("  %s=%s\n", k.c_str(), v.c_str());
  return 0;
}

/// `roadmap build` with robot R, its roadmap built by `Build`.
template <class R, class Build>
int roadmap_build_as(const Scenario& sc, const RunConfig& cfg, const std::string& out, int format) {
  const typename R::System s = make_system<R>(cfg.system, sc);
  with_controller<R>(cfg.controller, s, [&](const auto& c) {
    const auto built = Build::template build<R>(sc, s, c, cfg.roadmap);
    if (!built) return;  // another MPI rank writes the file
    const auto& roadmap = *built;
    if (const auto dir = std::filesystem::path(out).parent_path(); !dir.empty())
      std::filesystem::create_directories(dir);
    save_roadmap_as(out, roadmap, roadmap.metric(), format);
    report_written(out);
    const auto& st = roadmap.stats();
    std::printf(
        "%s: %llu milestones (%llu in collision), %llu edges, %llu rollouts, %llu "
        "dynamics steps, %.2f s (%.2f M steps/s)\n",
        sc.name.c_str(), static_cast<unsigned long long>(st.milestones),
        static_cast<unsigned long long>(st.rejected_milestones),
        static_cast<unsigned long long>(st.edges), static_cast<unsigned long long>(st.rollouts),
        static_cast<unsigned long long>(st.dynamics_steps), st.seconds,
        static_cast<double>(st.dynamics_steps) / st.seconds / 1e6);
  });
  return 0;
}

template <class L, class Build>
int roadmap_build_command(RoadmapCommandOptions o) {
  const auto sc = load(o.scenario);
  o.cfg.roadmap = for_scenario<L>(o.cfg.roadmap, sc, o.cfg.system);
  return L::with_robot(o.cfg.system, [&](auto robot) {
    return roadmap_build_as<decltype(robot), Build>(sc, o.cfg, o.out, o.format);
  });
}

/// `roadmap update` with robot R.
template <class R>
int roadmap_update_as(const Scenario& before, const Scenario& after, const RoadmapCommandOptions& o,
                      const RoadmapOptions& built_with) {
  const typename R::System s = make_system<R>(o.cfg.system, after);
  with_controller<R>(o.cfg.controller, s, [&](const auto& c) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto update = update_planar_roadmap<R>(before, after, o.from, s, c, built_with,
                                                 o.cfg.roadmap, o.out, o.format);
    report_written(o.out);
    const auto& st = update.stats;
    std::printf("%s: %llu milestones, %llu edges, %zu milestones redone (%llu rollouts), %.2f s\n",
                after.name.c_str(), static_cast<unsigned long long>(st.milestones),
                static_cast<unsigned long long>(st.edges), update.sources_redone,
                static_cast<unsigned long long>(st.rollouts),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
  return 0;
}

template <class L>
int roadmap_update_command(RoadmapCommandOptions o) {
  const auto after = load(o.scenario);
  const auto before = load(o.before_scenario);
  // Each scenario's own `roadmap:` settings: the file is checked against the first, and
  // update_roadmap_rows refuses settings that differ between them, naming the first that does.
  const RoadmapOptions built_with = for_scenario<L>(o.cfg.roadmap, before, o.cfg.system);
  o.cfg.roadmap = for_scenario<L>(o.cfg.roadmap, after, o.cfg.system);
  return L::with_robot(o.cfg.system, [&](auto robot) {
    return roadmap_update_as<decltype(robot)>(before, after, o, built_with);
  });
}

/// Adds `roadmap build` and `roadmap update` to `app` for the robots of list L, the roadmap built
/// by `Build` (LocalRoadmapBuild, or rogue/mpi/cli.hpp's MpiRoadmapBuild).
template <class L, class Build = LocalRoadmapBuild>
CLI::App* add_roadmap(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<RoadmapCommandOptions>();
  RunConfig& cfg = o->cfg;
  auto* roadmap_cmd =
      app.add_subcommand("roadmap", "build roadmaps with gaps, update them, say what a file holds");
  roadmap_cmd->require_subcommand(1);
  auto* build = roadmap_cmd->add_subcommand("build", "build a roadmap and save it");
  build->add_option("--scenario", o->scenario, "scenario file or built-in name");
  build->add_option("--system", cfg.system, std::string("vehicle: ") + L::names());
  build->add_option("--controller", cfg.controller,
                    std::string("controller: ") + controller_names());
  build->add_option("--out", o->out, "roadmap file to write")
      ->required()
      ->check(output_path_option());
  add_roadmap_options(*build, cfg.roadmap);
  const std::string format_help =
      "file format: 5 (mapped where it lies by the planner) or 3 (read whole, for older builds)";
  build->add_option("--format", o->format, format_help)->check(CLI::IsMember({3, 5}));
  auto* update = roadmap_cmd->add_subcommand(
      "update",
      "update a scenario's roadmap to a changed scenario (obstacles added, moved, removed)");
  update->add_option("--scenario", o->scenario, "the changed scenario (file or name)")->required();
  update->add_option("--before", o->before_scenario, "the scenario the roadmap was built for")
      ->required();
  update->add_option("--roadmap", o->from, "the roadmap file built for --before")->required();
  update->add_option("--system", cfg.system, std::string("vehicle: ") + L::names());
  update->add_option("--controller", cfg.controller,
                     std::string("controller: ") + controller_names());
  update->add_option("--out", o->out, "roadmap file to write")
      ->required()
      ->check(output_path_option());
  add_roadmap_options(*update, cfg.roadmap);
  update->add_option("--format", o->format, format_help)->check(CLI::IsMember({3, 5}));
  auto* info = roadmap_cmd->add_subcommand(
      "info", "what a roadmap file says of itself: its format version, sizes, fingerprint");
  info->add_option("file", o->info, "the roadmap file")->required()->check(CLI::ExistingFile);
  commands.add(info, [o] { return roadmap_info_command(o->info); });
  commands.add(build, [o, build] {
    file_robot<L>(build, o->scenario, o->cfg.system);
    return roadmap_build_command<L, Build>(*o);
  });
  commands.add(update, [o, update] {
    // The robot is the changed scenario's, as for build; a roadmap is one robot's, so a world
    // whose robot changed needs a new one, not an update fingerprinted with the old robot.
    file_robot<L>(update, o->scenario, o->cfg.system);
    if (update->count("--system") == 0) {
      const auto before = load(o->before_scenario);
      const std::string was = L::scenario_robot(before);
      if (L::robot_name(was) != L::robot_name(o->cfg.system))
        throw std::invalid_argument("roadmap update: --before " + before.file + " is for robot '" +
                                    was + "', --scenario " + load(o->scenario).file + " for '" +
                                    o->cfg.system +
                                    "': a roadmap is one robot's (build a new one with roadmap "
                                    "build)");
    }
    return roadmap_update_command<L>(*o);
  });
  return roadmap_cmd;
}

}  // namespace rogue::cli
