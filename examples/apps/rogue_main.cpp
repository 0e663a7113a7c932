// The `rogue` command-line program: plan queries of a scenario, build roadmaps, train and
// evaluate learned controllers, and the demo.
//
//   rogue plan --scenario narrow --system treaded --planner dirt --seed 1 --time 10 --svg out.svg
//   rogue roadmap build --scenario narrow --system treaded --controller learned --out FILE
//   rogue train --system treaded --out examples/controllers/treaded.weights
//   rogue controller eval --system treaded --controller learned
//   rogue demo
//   rogue world generate --kind warehouse --size 200 --seed 1 --queries 4 --out site.yaml
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "option_checks.hpp"
#include "planning/baseline.hpp"
#include "planning/mpi_roadmap.hpp"
#include "planning/naive.hpp"
#include "planning/roadmap_update.hpp"
#include "planning/run.hpp"
#include "planning/suite.hpp"
#include "planning/world_command.hpp"
#include "rogue/base/parallel_for.hpp"
#include "rogue/base/progress.hpp"
#include "rogue/environment/lower_bound.hpp"
#include "rogue/learning/sac_her.hpp"
#include "rogue/version.hpp"

namespace ex = rogue::examples;
using ex::number_option;
using ex::whole_option;

namespace {

rogue::Scenario load(const std::string& name_or_path) {
  return rogue::load_scenario(rogue::resolve_scenario(name_or_path, ex::scenario_dir()));
}

void add_budget_options(CLI::App& app, ex::RunConfig& cfg) {
  app.add_option("--time", cfg.budget.seconds, "wall-clock budget per run, seconds (inf: none)")
      ->check(number_option(rogue::kPositiveOrUnlimited));
  app.add_option("--iterations", cfg.budget.iterations, "iteration budget per run")
      ->check(whole_option(1));
  app.add_option("--steps", cfg.budget.dynamics_steps, "dynamics-step budget per run")
      ->check(whole_option(1));
  app.add_flag("--first", cfg.budget.stop_at_first_solution, "stop at the first solution");
}

void add_roadmap_options(CLI::App& app, ex::RoadmapOptions& o) {
  // Unset flags take the system's and scenario's defaults (ex::for_scenario); `given` records
  // which ones the user set.
  auto mark = [&o](unsigned field) {
    return [&o, field](const std::string&) { o.given |= field; };
  };
  app.add_option("--spacing", o.spacing, "roadmap grid spacing in x and y, m (default 1, x2 2)")
      ->check(number_option(rogue::kPositive))
      ->each(mark(ex::RoadmapOptions::kSpacing));
  app.add_option("--headings", o.headings, "roadmap headings per grid point (default 4)")
      ->check(whole_option(1, ex::kIntMax))
      ->each(mark(ex::RoadmapOptions::kHeadings));
  app.add_option("--tmax", o.t_max,
                 "T_max of a roadmap edge rollout, s (default 10, MuJoCo robots 5)")
      ->check(number_option(rogue::kPositive))
      ->each(mark(ex::RoadmapOptions::kTmax));
  app.add_option("--eps", o.eps, "roadmap edge goal radius (default 0.5)")
      ->check(number_option(rogue::kPositive))
      ->each(mark(ex::RoadmapOptions::kEps));
  app.add_option("--control-period", o.control_period,
                 "seconds each controller decision is held (default 1, mushr 0.2, x2 0.05)")
      ->check(number_option(rogue::kPositive))
      ->each(mark(ex::RoadmapOptions::kControlPeriod));
  app.add_option("--reach", o.reach_radius,
                 "roadmap pairs further apart are not tried, m (default: every pair that could "
                 "connect; mushr 3)")
      ->check(number_option(rogue::kPositiveOrUnlimited))
      ->each(mark(ex::RoadmapOptions::kReach));
  app.add_option("--z-spacing", o.z_spacing, "height between a flying robot's milestone levels, m")
      ->check(number_option(rogue::kPositive))
      ->each(mark(ex::RoadmapOptions::kZSpacing));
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
      ->check(whole_option(0, ex::kUnsignedMax));
}

/// The roadmap a run needs: loaded from `path` when it exists (and matches), else built (and
/// saved to `path` when one is given).
std::shared_ptr<const ex::PlanarRoadmap> roadmap_for(const rogue::Scenario& sc,
                                                     const ex::RunConfig& cfg,
                                                     const std::string& path) {
  if (cfg.expansion != "rogue") return nullptr;
  return ex::with_system(cfg.system, sc, [&](const auto& s) {
    return ex::with_controller(cfg.controller, s, [&](const auto& c) {
      if (path.empty() || !std::filesystem::exists(path))
        std::fprintf(stderr, "building the %s roadmap for %s (%s)%s\n", sc.name.c_str(),
                     cfg.system.c_str(), cfg.controller.c_str(),
                     path.empty() ? "" : (", saving to " + path).c_str());
      const bool existed = !path.empty() && std::filesystem::exists(path);
      const auto t0 = std::chrono::steady_clock::now();
      auto roadmap = ex::load_or_build_roadmap(path, sc, s, c, cfg.roadmap);
      if (!path.empty() && !existed) ex::report_written(path);
      if (existed)  // loading is online time for a one-shot query: say what it cost
        std::fprintf(stderr, "loaded %s (%zu milestones, %zu edges, %.1f MB) in %.3g s\n",
                     path.c_str(), roadmap->num_milestones(), roadmap->num_edges(),
                     static_cast<double>(std::filesystem::file_size(path)) / 1e6,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      return roadmap;
    });
  });
}

/// The roadmap build of `rogue roadmap build`: in this process, or shared out over MPI ranks when
/// started by mpirun (nullopt on the ranks other than 0).
template <class S, class C>
std::optional<ex::PlanarRoadmap> build_for_command(const rogue::Scenario& sc, const S& s,
                                                   const C& c, const ex::RoadmapOptions& o) {
  if (!ex::launched_as_mpi_ranks()) return ex::build_planar_roadmap(sc, s, c, o);
#if ROGUE_HAS_MPI
  MPI_Init(nullptr, nullptr);
  const auto [rank, size] = rogue::mpi::rank_and_size(MPI_COMM_WORLD);
  std::optional<ex::PlanarRoadmap> roadmap;
  try {
    if (rank == 0) std::fprintf(stderr, "building over %d MPI ranks\n", size);
    roadmap = ex::build_planar_roadmap_mpi(MPI_COMM_WORLD, sc, s, c, o);
  } catch (const std::exception& e) {
    // The other ranks wait for this one: end them all, so that no file is written.
    std::fprintf(stderr, "rogue: rank %d of %d: %s\n", rank, size, e.what());
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  MPI_Finalize();
  return roadmap;
#else
  throw std::runtime_error(
      "started as one of several MPI ranks, but this rogue was built without MPI: every rank "
      "would build the whole roadmap (install libopenmpi-dev and rebuild, or run it alone)");
#endif
}

int roadmap_build_command(const std::string& scenario, ex::RunConfig cfg, const std::string& out) {
  const auto sc = load(scenario);
  cfg.roadmap = ex::for_scenario(cfg.roadmap, sc, cfg.system);
  ex::with_system(cfg.system, sc, [&](const auto& s) {
    ex::with_controller(cfg.controller, s, [&](const auto& c) {
      const auto built = build_for_command(sc, s, c, cfg.roadmap);
      if (!built) return;  // another MPI rank writes the file
      const auto& roadmap = *built;
      if (const auto dir = std::filesystem::path(out).parent_path(); !dir.empty())
        std::filesystem::create_directories(dir);
      rogue::save_roadmap(out, roadmap);
      ex::report_written(out);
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
  });
  return 0;
}

int roadmap_update_command(const std::string& scenario, const std::string& before_scenario,
                           const std::string& from, ex::RunConfig cfg, const std::string& out) {
  const auto after = load(scenario);
  const auto before = load(before_scenario);
  // Each scenario's own `roadmap:` settings: the file is checked against the first, and
  // update_roadmap_rows refuses settings that differ between them, naming the first that does.
  const ex::RoadmapOptions built_with = ex::for_scenario(cfg.roadmap, before, cfg.system);
  cfg.roadmap = ex::for_scenario(cfg.roadmap, after, cfg.system);
  ex::with_system(cfg.system, after, [&](const auto& s) {
    ex::with_controller(cfg.controller, s, [&](const auto& c) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto update =
          ex::update_planar_roadmap(before, after, from, s, c, built_with, cfg.roadmap, out);
      ex::report_written(out);
      const auto& st = update.stats;
      std::printf(
          "%s: %llu milestones, %llu edges, %zu milestones redone (%llu rollouts), %.2f s\n",
          after.name.c_str(), static_cast<unsigned long long>(st.milestones),
          static_cast<unsigned long long>(st.edges), update.sources_redone,
          static_cast<unsigned long long>(st.rollouts),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    });
  });
  return 0;
}

void add_common_options(CLI::App& app, ex::RunConfig& cfg) {
  app.add_option("--controller", cfg.controller,
                 std::string("controller for rlg and rogue: ") + ex::controller_names());
  app.add_option("--system", cfg.system, std::string("vehicle: ") + ex::system_names());
  app.add_option("--planner", cfg.planner, std::string("planner: ") + ex::planner_names());
  app.add_option("--expansion", cfg.expansion, std::string("expansion: ") + ex::expansion_names());
  app.add_option("--blossom", cfg.blossom, "candidates at a node's first expansion (0: default)")
      ->check(whole_option(0, ex::kIntMax));
  app.add_option("--improve", cfg.improve,
                 std::string("plan improvement between growth phases: ") + ex::improve_names())
      ->check(CLI::IsMember({"shortcut", "optimize", "both", "none"}));
  app.add_option("--goal-leg", cfg.goal_leg,
                 "s; rogue expansion: a node whose milestone leads straight to the goal hands the "
                 "controller the goal for up to this long (0: one decision, the paper's)")
      ->check(number_option(rogue::kNonNegative));
  app.add_option("--front", cfg.front_share,
                 "DIRT with the rogue expansion: share of the selections that take the tree's node "
                 "nearest the goal along the roadmap (its cost-to-go plus 1 s per try it had) "
                 "instead of sampling; 0: DIRT's sampling alone, the paper's")
      ->check(number_option({.min = 0.0, .max = 1.0}));
  app.add_option("--goal-radius", cfg.goal.radius, "goal radius (default: the scenario's eps)")
      ->check(number_option(rogue::kPositive));
  app.add_option("--goal-heading-weight", cfg.goal.heading_weight,
                 "metres per radian of heading error in the goal test (0: position only)")
      ->check(number_option(rogue::kNonNegative));
}

int plan_command(const std::string& scenario, ex::RunConfig cfg, bool json,
                 const std::string& roadmap_path) {
  const auto sc = load(scenario);
  cfg.roadmap = ex::for_scenario(cfg.roadmap, sc, cfg.system);
  const auto roadmap = roadmap_for(sc, cfg, roadmap_path);
  const rogue::RunRecord out = ex::run_query(sc, cfg, roadmap);
  if (json) {
    std::cout << rogue::to_json(out).dump() << '\n';
  } else {
    std::printf("%s query %zu, %s %s-%s seed %llu (goal test: %s)\n", sc.name.c_str(), cfg.query,
                cfg.system.c_str(), cfg.planner.c_str(), cfg.expansion.c_str(),
                static_cast<unsigned long long>(cfg.seed), out.goal_test.c_str());
    if (out.solved)
      std::printf("solved: cost %.2f s, first solution after %.3f s\n", *out.cost,
                  *out.time_to_first);
    else
      std::printf("not solved: closest approach %.2f m from the goal\n", out.goal_distance);
    std::printf("%llu iterations, %llu dynamics steps, %.2f s, plan re-propagation: %s\n",
                static_cast<unsigned long long>(out.iterations),
                static_cast<unsigned long long>(out.dynamics_steps), out.seconds,
                out.validation.c_str());
  }
  if (out.solved && !out.valid) {
    std::cerr << "BUG: the planner returned a plan that fails re-propagation: " << out.validation
              << '\n';
    return 3;
  }
  return 0;
}

/// `rogue check`: Dynobench's feasibility rules on a trajectory file, each broken rule on a line.
int check_command(const std::string& scenario, const std::string& plan, std::size_t query,
                  std::string system, const std::string& model_path) {
  const auto sc = load(scenario);
  if (system.empty()) system = ex::scenario_robot(sc);
  if (query >= sc.queries.size())
    throw std::invalid_argument("--query " + std::to_string(query) + ": " + sc.file + " has " +
                                std::to_string(sc.queries.size()) + " queries");
  const auto model = rogue::load_dynobench_model(ex::dynobench_model_path(sc, system, model_path));
  const auto t = rogue::load_dynobench_trajectory(plan);
  const auto report = rogue::check_dynobench_trajectory(model, sc, query, t);
  std::printf("%s on %s query %zu (model %s): %s%s", plan.c_str(), sc.name.c_str(), query,
              model.file.c_str(), report.feasible() ? "" : "infeasible\n", report.str().c_str());
  if (report.feasible()) std::printf("\n");
  return report.feasible() ? 0 : 1;
}

/// `rogue bound`: per query, a lower bound on any plan's duration
/// (rogue/environment/lower_bound.hpp), one JSON object a line, for normalising costs
/// (tools/plan_quality.py --bounds).
int bound_command(const std::string& scenario, std::string system) {
  const auto sc = load(scenario);
  if (system.empty()) system = ex::scenario_robot(sc);
  ex::with_system(system, sc, [&](const auto& s) {
    using S = std::decay_t<decltype(s)>;
    if constexpr (!std::is_same_v<decltype(ex::validity_for(sc, s)), rogue::PlanarValidity<S>>) {
      throw std::invalid_argument("bound: " + std::string(s.name()) +
                                  " does not plan in a planar world of boxes");
    } else {
      const rogue::Footprint footprint = rogue::footprint_of(s);
      for (std::size_t k = 0; k < sc.queries.size(); ++k) {
        const auto x0 = rogue::start_state(sc, k, s);
        const auto goal = rogue::goal_config(sc, k, s);
        const auto q0 = s.to_config(x0);
        const Eigen::Vector2d a(q0[0], q0[1]), b(goal[0], goal[1]);
        const double length =
            rogue::shortest_path_lower_bound(sc.world, rogue::inscribed_radius(footprint), a, b);
        // From rest, the system's travel bound; a moving start only its top speed.
        const bool at_rest = (x0 - s.from_config(q0)).cwiseAbs().maxCoeff() == 0.0;
        const double rest = std::max(0.0, length - sc.eps);
        const double bound = at_rest ? rogue::min_time_to_travel(s, rest)
                                     : rest / static_cast<double>(s.max_speed());
        nlohmann::json j{{"scenario", sc.name},     {"system", system},      {"query", k},
                         {"path_length", length},   {"goal_radius", sc.eps}, {"lower_bound", bound},
                         {"start_at_rest", at_rest}};
        std::printf("%s\n", j.dump().c_str());
      }
    }
  });
  return 0;
}

int demo_command(const std::string& scenario, ex::RunConfig base, int seeds,
                 const std::string& out_dir) {
  const auto sc = load(scenario);
  base.roadmap = ex::for_scenario(base.roadmap, sc, base.system);
  std::filesystem::create_directories(out_dir);
  ex::RunConfig guided = base;
  guided.expansion = "rogue";
  const auto roadmap =
      roadmap_for(sc, guided, out_dir + "/" + sc.name + "_" + base.system + ".roadmap");
  std::vector<ex::RunConfig> runs;
  for (const char* planner : {"dirt", "rrt"})
    for (const char* expansion : {"rogue", "rlg", "random"})
      for (int s = 1; s <= seeds; ++s) {
        ex::RunConfig c = base;
        c.planner = planner;
        c.expansion = expansion;
        c.seed = static_cast<std::uint64_t>(s);
        if (s == 1) c.svg = out_dir + "/" + sc.name + "_" + planner + "_" + c.expansion + ".svg";
        runs.push_back(c);
      }
  std::vector<rogue::RunRecord> results(runs.size());
  std::mutex io;
  std::fprintf(stderr, "demo: %zu runs of %s on %s query %zu, %u threads\n", runs.size(),
               rogue::format_duration(base.budget.seconds).c_str(), sc.name.c_str(), base.query,
               std::max(1u, std::thread::hardware_concurrency()));
  const auto started = std::chrono::steady_clock::now();
  std::size_t finished = 0;
  rogue::parallel_for(runs.size(), {}, [&](std::size_t i) {
    results[i] = ex::run_query(sc, runs[i], roadmap);
    const std::lock_guard lock(io);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::fprintf(stderr, "demo: [%s] %s-%s seed %llu\n",
                 rogue::progress_text(++finished, runs.size(), elapsed, "runs").c_str(),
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

/// Set by SIGINT/SIGTERM: long commands stop cleanly (training saves its checkpoint first).
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) {
  g_interrupted = true;
}

struct TrainOptions {
  std::string system = "treaded";
  std::string out;
  std::string checkpoint;  ///< default: <out>.ckpt, removed when training completes
  std::uint64_t checkpoint_every = rogue::HerTrainParams{}.checkpoint_every;
  std::string curve;  ///< default: <out>.curve.csv
  std::vector<int> hidden{64, 64};
  std::uint64_t decisions = 200'000;
  std::uint64_t seed = 1;
  std::uint64_t eval_every = 10'000;
  int eval_episodes = 200;
  rogue::GoalTaskParams task = ex::default_goal_task();
  double gamma = 0.95;
  double learning_rate = 3e-4;
  int batch = 256;
};

/// Draws <curve>.png from the CSV with tools/plot_learning_curve.py (matplotlib), run by
/// tools/python.sh (which finds a python3 that has it); the CSV is the record, the picture a
/// convenience.
void draw_learning_curve(const std::string& csv) {
  const std::string tools = ex::tools_dir();
  const std::string script = tools + "/plot_learning_curve.py";
  if (!std::filesystem::exists(script)) {
    std::fprintf(stderr, "train: no %s: learning curve left as CSV\n", script.c_str());
    return;
  }
  const std::string png = std::filesystem::path(csv).replace_extension(".png").string();
  // The configured interpreter goes first; python.sh falls back to its own search without it.
  const std::string python = ex::python_interpreter();
  const std::string cmd = (python.empty() ? "" : "ROGUE_PYTHON='" + python + "' ") + "bash '" +
                          tools + "/python.sh' '" + script + "' '" + png + "' '" + csv +
                          "' >/dev/null";
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "train: drawing %s failed (the CSV is complete)\n", png.c_str());
  else
    ex::report_written(png);
}

int train_command(const TrainOptions& o) {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const std::string ckpt = o.checkpoint.empty() ? o.out + ".ckpt" : o.checkpoint;
  const std::string curve = o.curve.empty() ? o.out + ".curve.csv" : o.curve;
  if (const auto dir = std::filesystem::path(o.out).parent_path(); !dir.empty())
    std::filesystem::create_directories(dir);
  return ex::with_system(o.system, [&](const auto& s) -> int {
    using S = std::decay_t<decltype(s)>;
    if constexpr (!requires { ex::policy_template(s, o.task); }) {
      throw std::invalid_argument("train: no policy template for system '" + o.system + "' yet");
    } else {
      rogue::SacParams sac{.hidden = o.hidden,
                           .gamma = o.gamma,
                           .actor_learning_rate = o.learning_rate,
                           .critic_learning_rate = o.learning_rate,
                           .alpha_learning_rate = o.learning_rate};
      rogue::HerTrainParams hp{.decisions = o.decisions,
                               .batch_size = o.batch,
                               .seed = o.seed,
                               .eval_every = o.eval_every,
                               .eval_episodes = o.eval_episodes,
                               .checkpoint = ckpt,
                               .checkpoint_every = o.checkpoint_every,
                               .progress = true,
                               .cancel = &g_interrupted};
      if (std::filesystem::exists(ckpt))
        std::fprintf(stderr, "train: resuming from %s\n", ckpt.c_str());
      using O = typename ex::ObservationFor<S>::type;
      using Sampler = typename ex::GoalSamplerFor<S>::type;
      rogue::HerTrainer<S, O, rogue::WeightedMetric<3>, Sampler> trainer(
          s, ex::ObservationFor<S>::make(s), ex::goal_metric_for(s), ex::policy_template(s, o.task),
          sac, o.task, hp);
      const bool done = trainer.train();
      rogue::write_learning_curve_csv(curve, trainer.curve());
      ex::report_written(curve);
      draw_learning_curve(curve);
      if (!done) {
        if (std::filesystem::exists(ckpt)) ex::report_written(ckpt);
        std::fprintf(stderr,
                     "train: interrupted after %llu decisions; checkpoint %s (run the same "
                     "command to resume); curve %s\n",
                     static_cast<unsigned long long>(trainer.decisions()), ckpt.c_str(),
                     curve.c_str());
        return 130;
      }
      rogue::Policy policy = trainer.policy();
      std::string hidden;
      for (int h : o.hidden) hidden += (hidden.empty() ? "" : ",") + std::to_string(h);
      policy.fingerprint.set("trained_with", "rogue train --system " + o.system + " --decisions " +
                                                 std::to_string(o.decisions) + " --hidden " +
                                                 hidden + " --seed " + std::to_string(o.seed));
      rogue::save_policy(o.out, policy);
      ex::report_written(o.out);
      const auto e = trainer.evaluate(1000, 1);
      std::printf(
          "trained %s for %llu decisions (%llu episodes) in %.0f s; deterministic policy "
          "reaches %.1f%% of 1000 random goals (median %.2f s)\n",
          o.system.c_str(), static_cast<unsigned long long>(trainer.decisions()),
          static_cast<unsigned long long>(trainer.episodes()),
          trainer.curve().empty() ? 0.0 : trainer.curve().back().seconds, 100 * e.success_rate(),
          e.median_time_to_reach);
      std::filesystem::remove(ckpt);
      return 0;
    }
  });
}

int baseline_command(ex::BaselineOptions o) {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  o.cancel = &g_interrupted;
  const auto sc = load(o.scenario_name);
  const ex::BaselineSummary s = ex::baseline_command(sc, o);
  if (s.interrupted) {
    std::fprintf(stderr,
                 "baseline: interrupted; checkpoint %s.ckpt (run the same command to "
                 "resume)\n",
                 o.out.c_str());
    return 130;
  }
  std::printf("%s on %s: %d of %d queries reached", o.kind.c_str(), sc.name.c_str(), s.reached,
              s.queries);
  const bool trained_here = o.kind != "controller" && o.load.empty();
  if (trained_here && s.best_success == 0)
    std::printf("; trained with %llu engine calls, never reached a query at an evaluation",
                static_cast<unsigned long long>(s.training_steps));
  else if (trained_here)
    std::printf(
        "; trained with %llu engine calls, best success %.0f%% first reached after %llu "
        "(%s)",
        static_cast<unsigned long long>(s.training_steps), 100 * s.best_success,
        static_cast<unsigned long long>(s.plateau_steps),
        s.still_improving ? "at the last evaluation: still improving at the cap"
                          : "stopped improving there");
  std::printf("\n");
  if (s.bugs) {
    std::fprintf(stderr,
                 "BUG: %d plans reached the goal in training's environment but failed "
                 "re-propagation\n",
                 s.bugs);
    return 3;
  }
  return 0;
}

struct EvalOptions {
  std::string system = "treaded";
  std::string controller = "learned";
  int episodes = 1000;
  std::uint64_t seed = 1;
  rogue::GoalTaskParams task = ex::default_goal_task();
  bool json = false;
};

int controller_eval_command(const EvalOptions& o) {
  return ex::with_system(o.system, [&](const auto& s) {
    nlohmann::json rows = nlohmann::json::array();
    std::vector<std::string> names{o.controller};
    if (o.controller != "pose") names.push_back("pose");
    for (const std::string& name : names)
      ex::with_controller(name, s, [&](const auto& c) {
        const auto t0 = std::chrono::steady_clock::now();
        // A flying robot's goals are points in space, a ground robot's poses.
        const auto e = ex::is_spatial(s)
                           ? rogue::evaluate_controller(s, c, s.config_metric(), o.task, o.episodes,
                                                        o.seed, rogue::SpatialGoalSampler{})
                           : rogue::evaluate_controller(s, c, ex::goal_metric_for(s), o.task,
                                                        o.episodes, o.seed);
        const double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        rows.push_back({{"controller", name},
                        {"episodes", e.episodes},
                        {"reached", e.reached},
                        {"success_rate", e.success_rate()},
                        {"median_time_to_reach", e.median_time_to_reach},
                        {"seconds", secs}});
      });
    if (o.json) {
      std::cout << nlohmann::json{{"system", o.system},
                                  {"max_duration", o.task.max_duration},
                                  {"control_period", o.task.control_period},
                                  {"eps", o.task.goal_radius},
                                  {"seed", o.seed},
                                  {"results", rows}}
                       .dump()
                << '\n';
      return 0;
    }
    std::printf(
        "%s: %d random goals %g to %g m away, %s, empty world, T_max %g s, "
        "eps %.2f in the goal metric, decisions held %g s, seed %llu\n\n",
        o.system.c_str(), o.episodes, o.task.min_distance, o.task.max_distance,
        ex::is_spatial(s) ? "random directions in space" : "random headings", o.task.max_duration,
        o.task.goal_radius, o.task.control_period, static_cast<unsigned long long>(o.seed));
    std::printf("%-40s %8s %14s\n", "controller", "reached", "median time");
    for (const auto& r : rows)
      std::printf("%-40s %7.1f%% %12.2f s\n", r["controller"].get<std::string>().c_str(),
                  100 * r["success_rate"].get<double>(), r["median_time_to_reach"].get<double>());
    return 0;
  });
}

int bench_command(ex::SuiteOptions o, bool quick) {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  if (quick) {
    // A handful of short runs: checks the pipeline (roadmaps, every planner-expansion pair, the
    // results file, resume), not the planners' quality.
    o.scenarios = {"narrow", "indoor"};
    o.queries = {0};
    o.seeds = 1;
    o.budget = 0.5;
  }
  std::map<std::string, rogue::Scenario> scenarios;
  for (const auto& name : o.scenarios) {
    auto sc = load(name);
    scenarios.emplace(name, std::move(sc));
  }
  const auto rep = ex::run_suite(o, scenarios, &g_interrupted);
  std::fprintf(
      stderr,
      "bench: %zu runs in the matrix: %zu already done, %zu run now (%zu solved, %zu invalid, "
      "%zu errors)%s; results in %s\n",
      rep.total, rep.skipped, rep.ran, rep.solved, rep.invalid, rep.failed,
      rep.interrupted ? ", INTERRUPTED: run the same command to resume" : "", o.out.c_str());
  if (rep.ran > 0) ex::report_written(o.out);
  const std::string tools = ex::tools_dir();
  std::fprintf(stderr, "bench: figures: %s/python.sh %s/plot_suite.py --out %s %s\n", tools.c_str(),
               tools.c_str(),
               (std::filesystem::path(o.out).parent_path() / "suite").string().c_str(),
               o.out.c_str());
  if (rep.invalid) return 3;
  if (rep.failed) return 2;
  return rep.interrupted ? 130 : 0;
}

/// The naive alternative: execute the roadmap's shortest path with the controller, every query.
int naive_command(const ex::SuiteOptions& o) {
  std::size_t total = 0, reached = 0, collided = 0;
  std::printf(
      "| scenario | system | query | path milestones | legs done | result "
      "|\n|---|---|---|---|---|---|\n");
  for (const auto& name : o.scenarios) {
    const auto sc = load(name);
    for (const auto& system : o.systems)
      ex::with_system(system, sc, [&](const auto& s) {
        ex::with_controller(o.controller, s, [&](const auto& c) {
          ex::RoadmapOptions ro = ex::for_scenario(o.roadmap, sc, system);
          const auto roadmap =
              ex::load_or_build_roadmap(ex::suite_roadmap_path(o, sc.name, system), sc, s, c, ro);
          ro.progress = false;
          for (std::size_t q = 0; q < sc.queries.size(); ++q) {
            const auto problem = ex::make_problem(sc, q, s, {.radius = sc.eps});
            const auto r = ex::execute_roadmap_path(roadmap, problem, c, ro);
            ++total;
            reached += r.reached;
            collided += r.collided;
            std::printf("| %s | %s | %zu | %zu | %zu | %s |\n", sc.name.c_str(), system.c_str(), q,
                        r.milestones, r.legs_done,
                        r.reached ? "reached the goal" : r.failure.c_str());
          }
        });
      });
  }
  std::printf("\n%zu of %zu executions reached the goal, %zu collided (controller %s)\n", reached,
              total, collided, o.controller.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rogue: kinodynamic planning with Roadmaps with Gaps over Controllers"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rogue " ROGUE_VERSION);

  ex::RunConfig plan_cfg;
  std::string plan_scenario = "narrow";
  bool json = false;
  auto* plan = app.add_subcommand("plan", "plan one query of a scenario");
  plan->add_option("--scenario", plan_scenario, "scenario file or built-in name (narrow, ...)");
  plan->add_option("--query", plan_cfg.query, "query index in the scenario")
      ->check(whole_option(0));
  plan->add_option("--seed", plan_cfg.seed, "random seed")->check(whole_option(0));
  add_common_options(*plan, plan_cfg);
  add_budget_options(*plan, plan_cfg);
  plan->add_option("--svg", plan_cfg.svg, "write a picture of the tree and the plan");
  plan->add_option("--plan-out", plan_cfg.plan_out,
                   "write the plan (.json, .csv, or .yaml: Dynobench's trajectory layout)");
  plan->add_option("--goal-state-tolerance", plan_cfg.goal_state_tolerance,
                   "Dynobench's goal: the full goal state (at rest) within this weighted state "
                   "distance (the model's distance_weights; Dynobench: 0.03)")
      ->check(number_option(rogue::kPositive));
  plan->add_option("--model", plan_cfg.model,
                   "Dynobench model file (default: models/<robot>.yaml beside the scenario, "
                   "Dynobench's tree, or the shipped one)");
  auto* json_flag =
      plan->add_flag("--json", json, "print one JSON object instead of text (docs/run_record.md)");
  plan->add_flag("--with-plan", plan_cfg.record_plan,
                 "with --json: the record carries the plan (docs/plan.schema.json)")
      ->needs(json_flag);
  std::string plan_roadmap;
  plan->add_option("--roadmap", plan_roadmap,
                   "roadmap file for --expansion rogue (built and saved there if missing; "
                   "without it, built in memory)");
  add_roadmap_options(*plan, plan_cfg.roadmap);

  std::string check_scenario, check_plan, check_model, check_system;
  std::size_t check_query = 0;
  auto* check = app.add_subcommand(
      "check", "apply Dynobench's feasibility rules to a trajectory (exit 0: feasible, 1: not)");
  check->add_option("--scenario", check_scenario, "scenario file or built-in name")->required();
  check->add_option("--plan", check_plan, "Dynobench trajectory (YAML states:, actions:)")
      ->required();
  check->add_option("--query", check_query, "query index in the scenario")->check(whole_option(0));
  check->add_option("--system", check_system, "robot (default: the file's robot)");
  check->add_option("--model", check_model, "Dynobench model file (default: found as for plan)");

  std::string bound_scenario, bound_system;
  auto* bound = app.add_subcommand(
      "bound", "a lower bound on any plan's duration for each query of a scenario (JSON lines)");
  bound->add_option("--scenario", bound_scenario, "scenario file or built-in name")->required();
  bound->add_option("--system", bound_system, "robot (default: the file's robot)");

  ex::RunConfig demo_cfg;
  demo_cfg.budget.seconds = 3.0;
  std::string demo_scenario = "narrow", demo_out = "out";
  int demo_seeds = 3;
  auto* demo = app.add_subcommand(
      "demo", "DIRT and RRT with the RoGuE, RLG and Random expansions on Narrow");
  demo->add_option("--scenario", demo_scenario, "scenario file or built-in name");
  demo->add_option("--query", demo_cfg.query, "query index")->check(whole_option(0));
  demo->add_option("--seeds", demo_seeds, "seeds per planner")->check(whole_option(1, ex::kIntMax));
  demo->add_option("--out", demo_out, "directory for the pictures");
  add_common_options(*demo, demo_cfg);
  add_budget_options(*demo, demo_cfg);
  add_roadmap_options(*demo, demo_cfg.roadmap);

  ex::RunConfig build_cfg;
  std::string build_scenario = "narrow", build_out;
  auto* roadmap_cmd = app.add_subcommand("roadmap", "build roadmaps with gaps");
  roadmap_cmd->require_subcommand(1);
  auto* build = roadmap_cmd->add_subcommand("build", "build a roadmap and save it");
  build->add_option("--scenario", build_scenario, "scenario file or built-in name");
  build->add_option("--system", build_cfg.system, std::string("vehicle: ") + ex::system_names());
  build->add_option("--controller", build_cfg.controller,
                    std::string("controller: ") + ex::controller_names());
  build->add_option("--out", build_out, "roadmap file to write")->required();
  add_roadmap_options(*build, build_cfg.roadmap);
  std::string update_from_scenario, update_from;
  auto* update = roadmap_cmd->add_subcommand(
      "update",
      "update a scenario's roadmap to a changed scenario (obstacles added, moved, removed)");
  update->add_option("--scenario", build_scenario, "the changed scenario (file or name)")
      ->required();
  update->add_option("--before", update_from_scenario, "the scenario the roadmap was built for")
      ->required();
  update->add_option("--roadmap", update_from, "the roadmap file built for --before")->required();
  update->add_option("--system", build_cfg.system, std::string("vehicle: ") + ex::system_names());
  update->add_option("--controller", build_cfg.controller,
                     std::string("controller: ") + ex::controller_names());
  update->add_option("--out", build_out, "roadmap file to write")->required();
  add_roadmap_options(*update, build_cfg.roadmap);

  TrainOptions train_opt;
  auto* train = app.add_subcommand("train", "train a goal-reaching policy with SAC + HER");
  train->add_option("--system", train_opt.system, std::string("vehicle: ") + ex::system_names());
  train->add_option("--out", train_opt.out, "weights file to write (also <out>.curve.csv and .png)")
      ->required();
  train->add_option("--decisions", train_opt.decisions, "environment decisions in all")
      ->check(whole_option(1));
  train->add_option("--hidden", train_opt.hidden, "hidden layer widths, e.g. 64,64")
      ->delimiter(',')
      ->check(whole_option(1, 4096));
  train->add_option("--seed", train_opt.seed, "random seed")->check(whole_option(0));
  train->add_option("--batch", train_opt.batch, "batch size")->check(whole_option(1, ex::kIntMax));
  train->add_option("--gamma", train_opt.gamma, "discount")
      ->check(number_option({.min = 0, .max = 0.9999}));
  train->add_option("--lr", train_opt.learning_rate, "learning rate (actor, critics, temperature)")
      ->check(number_option(rogue::kPositive));
  train->add_option("--eval-every", train_opt.eval_every, "decisions between evaluations")
      ->check(whole_option(1));
  train->add_option("--eval-episodes", train_opt.eval_episodes, "goals per evaluation")
      ->check(whole_option(1, ex::kIntMax));
  train->add_option("--checkpoint", train_opt.checkpoint, "checkpoint file (default <out>.ckpt)");
  train
      ->add_option("--checkpoint-every", train_opt.checkpoint_every,
                   "decisions between checkpoints (default 25000)")
      ->check(whole_option(1));
  train->add_option("--curve", train_opt.curve, "learning curve CSV (default <out>.curve.csv)");
  train->add_option("--tmax", train_opt.task.max_duration, "T_max of an episode, s")
      ->check(number_option(rogue::kPositive));
  train->add_option("--control-period", train_opt.task.control_period, "seconds per decision")
      ->check(number_option(rogue::kPositive));
  train->add_option("--eps", train_opt.task.goal_radius, "goal radius")
      ->check(number_option(rogue::kPositive));

  ex::BaselineOptions base_opt;
  auto* baseline = app.add_subcommand(
      "baseline",
      "the paper's learned baselines: train a policy in the scene, then drive its "
      "queries with it alone (or, `controller`, the empty-world controller alone)");
  baseline->add_option("kind", base_opt.kind, std::string("baseline: ") + ex::baseline_names())
      ->required()
      ->check(CLI::IsMember({"sac-her", "h-sac-her", "controller"}));
  baseline->add_option("--scenario", base_opt.scenario_name, "scenario (file or name)")->required();
  baseline->add_option("--out", base_opt.out,
                       "weights file to train (also <out>.ckpt while training, <out>.curve.csv)");
  baseline->add_option("--load", base_opt.load, "a trained weights file: run the queries only");
  baseline->add_option(
      "--controller", base_opt.controller,
      std::string("h-sac-her's low-level controller, and the one `controller` drives: ") +
          ex::controller_names());
  baseline->add_option("--decisions", base_opt.decisions, "training decisions in all")
      ->check(whole_option(1));
  baseline
      ->add_option("--engine-calls", base_opt.engine_calls,
                   "stop training at this many engine calls too (0: no cap)")
      ->check(whole_option(0));
  baseline->add_option("--eval-every", base_opt.eval_every, "decisions between evaluations")
      ->check(whole_option(1));
  baseline->add_option("--hidden", base_opt.hidden, "hidden layer widths, e.g. 64,64")
      ->delimiter(',')
      ->check(whole_option(1, 4096));
  baseline->add_option("--seed", base_opt.seed, "random seed")->check(whole_option(0));
  baseline->add_option("--gamma", base_opt.gamma, "discount")
      ->check(number_option({.min = 0, .max = 0.9999}));
  baseline->add_option("--batch", base_opt.batch, "batch size")
      ->check(whole_option(1, ex::kIntMax));
  baseline
      ->add_option("--tmax", base_opt.tmax,
                   "s, longest episode and drive (default 6x the robot's T_max)")
      ->check(number_option(rogue::kPositive));
  baseline->add_option("--records", base_opt.records, "append the queries' run records (JSONL)");

  EvalOptions eval_opt;
  auto* controller_cmd = app.add_subcommand("controller", "evaluate goal-reaching controllers");
  controller_cmd->require_subcommand(1);
  auto* eval = controller_cmd->add_subcommand(
      "eval", "success rate and median time to random goals, beside the pose-reaching law");
  eval->add_option("--system", eval_opt.system, std::string("vehicle: ") + ex::system_names());
  eval->add_option("--controller", eval_opt.controller,
                   std::string("controller: ") + ex::controller_names());
  eval->add_option("--episodes", eval_opt.episodes, "random goals")
      ->check(whole_option(1, ex::kIntMax));
  eval->add_option("--seed", eval_opt.seed, "seed of the goals")->check(whole_option(0));
  eval->add_option("--tmax", eval_opt.task.max_duration, "T_max, s")
      ->check(number_option(rogue::kPositive));
  eval->add_option("--control-period", eval_opt.task.control_period, "seconds per decision")
      ->check(number_option(rogue::kPositive));
  eval->add_option("--eps", eval_opt.task.goal_radius, "goal radius")
      ->check(number_option(rogue::kPositive));
  eval->add_flag("--json", eval_opt.json, "print one JSON object");

  ex::SuiteOptions bench_opt;
  bool bench_quick = false;
  auto* bench = app.add_subcommand(
      "bench", "the planning suite: planners x expansions x systems x scenarios x queries x seeds");
  auto* bench_scenarios =
      bench->add_option("--scenarios", bench_opt.scenarios, "scenarios (names or files)")
          ->delimiter(',');
  bench->add_option("--systems", bench_opt.systems, "vehicles")->delimiter(',');
  bench->add_option("--planners", bench_opt.planners, "planners")->delimiter(',');
  bench->add_option("--expansions", bench_opt.expansions, "expansions")->delimiter(',');
  bench
      ->add_option("--improve", bench_opt.improve,
                   std::string("plan improvements, run side by side: ") + ex::improve_names())
      ->delimiter(',')
      ->check(CLI::IsMember({"shortcut", "optimize", "both", "none"}));
  auto* bench_queries =
      bench->add_option("--queries", bench_opt.queries, "query indices (default: all)")
          ->delimiter(',')
          ->check(whole_option(0));
  bench->add_option("--controller", bench_opt.controller,
                    std::string("controller of rlg and rogue: ") + ex::controller_names());
  auto* bench_seeds = bench->add_option("--seeds", bench_opt.seeds, "seeds 1..N per run")
                          ->check(whole_option(1, ex::kIntMax));
  auto* bench_time = bench->add_option("--time", bench_opt.budget, "budget per run, s")
                         ->check(number_option(rogue::kPositive));
  bench->add_option("--jobs", bench_opt.jobs, "parallel runs (0: one per core)")
      ->check(whole_option(0, ex::kUnsignedMax));
  bench
      ->add_option("--blossom", bench_opt.blossom,
                   "candidates at a node's first expansion (0: DIRT 5 with random and rlg, else 1)")
      ->check(whole_option(0, ex::kIntMax));
  bench
      ->add_option("--front", bench_opt.front_share,
                   "DIRT with the rogue expansion: share of front selections (as for plan)")
      ->check(number_option({.min = 0.0, .max = 1.0}));
  bench->add_option("--out", bench_opt.out, "results file (JSONL, appended; resumed)");
  bench->add_option("--roadmap-dir", bench_opt.roadmap_dir, "where roadmaps are cached");
  // --quick picks its own scenarios, queries, seeds and budget: asking for both is an error, not
  // a silent override.
  bench->add_flag("--quick", bench_quick, "a handful of 0.5 s runs that check the pipeline")
      ->excludes(bench_scenarios)
      ->excludes(bench_queries)
      ->excludes(bench_seeds)
      ->excludes(bench_time);
  add_roadmap_options(*bench, bench_opt.roadmap);

  ex::SuiteOptions naive_opt;
  auto* naive = app.add_subcommand(
      "naive", "execute the roadmap's shortest path with the controller, milestone by milestone");
  naive->add_option("--scenarios", naive_opt.scenarios, "scenarios")->delimiter(',');
  naive->add_option("--systems", naive_opt.systems, "vehicles")->delimiter(',');
  naive->add_option("--controller", naive_opt.controller,
                    std::string("controller: ") + ex::controller_names());
  naive->add_option("--roadmap-dir", naive_opt.roadmap_dir, "where roadmaps are cached");
  add_roadmap_options(*naive, naive_opt.roadmap);

  ex::WorldGenerateOptions world_opt;
  auto* world_generate = ex::add_world_generate(app, world_opt);

  CLI11_PARSE(app, argc, argv);
  try {
    // Plan, demo and roadmap build use the scenario file's robot (robots[0].type); --system
    // replaces it, and says so.
    auto file_robot = [](CLI::App* sub, const std::string& scenario, std::string& system) {
      const auto sc = load(scenario);
      if (sub->count("--system") == 0)
        system = ex::scenario_robot(sc);
      else if (!ex::is_known_robot(sc.robot_type) ||
               ex::robot_name(system) != ex::robot_name(sc.robot_type))
        std::fprintf(stderr, "%s: planning with --system %s instead of the file's robot %s\n",
                     sub->get_name().c_str(), system.c_str(), sc.robot_type.c_str());
    };
    if (*plan) file_robot(plan, plan_scenario, plan_cfg.system);
    if (*demo) file_robot(demo, demo_scenario, demo_cfg.system);
    if (*build) file_robot(build, build_scenario, build_cfg.system);
    // Without --tmax / --control-period / --eps, train and eval use the system's goal task.
    auto task_defaults = [](CLI::App* sub, const std::string& system, rogue::GoalTaskParams& t) {
      const rogue::GoalTaskParams d = ex::goal_task_for(system);
      if (sub->count("--tmax") == 0) t.max_duration = d.max_duration;
      if (sub->count("--control-period") == 0) t.control_period = d.control_period;
      if (sub->count("--eps") == 0) t.goal_radius = d.goal_radius;
      t.min_distance = d.min_distance;
      t.max_distance = d.max_distance;
    };
    if (*train) task_defaults(train, train_opt.system, train_opt.task);
    if (*eval) task_defaults(eval, eval_opt.system, eval_opt.task);
    if (*plan) return plan_command(plan_scenario, plan_cfg, json, plan_roadmap);
    if (*check)
      return check_command(check_scenario, check_plan, check_query, check_system, check_model);
    if (*bound) return bound_command(bound_scenario, bound_system);
    if (*build) return roadmap_build_command(build_scenario, build_cfg, build_out);
    if (*update)
      return roadmap_update_command(build_scenario, update_from_scenario, update_from, build_cfg,
                                    build_out);
    if (*demo) return demo_command(demo_scenario, demo_cfg, demo_seeds, demo_out);
    if (*train) return train_command(train_opt);
    if (*bench) return bench_command(bench_opt, bench_quick);
    if (*naive) return naive_command(naive_opt);
    if (*eval) return controller_eval_command(eval_opt);
    if (*world_generate) return ex::world_generate_command(world_opt);
    if (*baseline) return baseline_command(base_opt);
  } catch (const std::exception& e) {
    std::cerr << "rogue: error: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
