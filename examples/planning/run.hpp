#pragma once
/// \file
/// One planning run as the example programs do it: build the problem from a scenario query, run
/// the chosen planner and expansion, and report a result (JSON-ready) with an optional picture.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include "planning/draw_mujoco.hpp"
#include "planning/dynobench.hpp"
#include "planning/roadmap_setup.hpp"
#include "planning/setup.hpp"
#include "rogue/draw/planar.hpp"
#include "rogue/draw/roadmap.hpp"
#include "rogue/expansions/controller_expansions.hpp"
#include "rogue/expansions/random.hpp"
#include "rogue/improvement/free_time_optimization.hpp"
#include "rogue/improvement/shortcut.hpp"
#include "rogue/improvement/trajectory_optimization.hpp"
#include "rogue/io/plan_writer.hpp"
#include "rogue/io/run_record.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/planners/rrt.hpp"
#include "rogue/rogue_tree.hpp"

namespace rogue::examples {

struct RunConfig {
  std::string system = "treaded";
  std::string planner = "dirt";      ///< dirt | rrt
  std::string expansion = "random";  ///< random | rlg | rogue
  std::string controller = "pose";   ///< the controller RLG and RoGuE hand local goals to
  /// Plan improvement between growth phases: shortcut (with the system's pose controller) |
  /// optimize (free-time, then fixed-horizon trajectory optimisation) | both (in turn) | none.
  std::string improve = "shortcut";
  RoadmapOptions roadmap;  ///< how the roadmap is (or was) built
  std::uint64_t seed = 1;
  std::size_t query = 0;
  Budget budget{.seconds = 10.0};
  GoalTest goal{.radius = 0.0};  ///< radius 0: the scenario's eps
  int blossom = 0;               ///< 0: the planner's default (DIRT 5, RRT 1)
  std::string svg;               ///< picture of tree and plan, when not empty
  std::string plan_out;  ///< time-stamped controls and states (.json, .csv, or .yaml: Dynobench's)
  bool record_plan = false;  ///< put the plan (rogue::plan_to_json) into the run record
  /// > 0: Dynobench's goal, the full state (at rest) within this distance in the model's weighted
  /// state distance, instead of `goal`.
  double goal_state_tolerance = 0.0;
  std::string model;         ///< Dynobench model file (default: found by dynobench_model_path)
  double goal_leg = 0.0;     ///< s; RogueTreeParams::goal_leg (the rogue expansion only)
  double front_share = 0.0;  ///< DirtParams::front_share of DIRT with the rogue expansion
};

/// The front selection share a run uses: cfg.front_share for DIRT with the rogue expansion (the
/// only planner it applies to), 0 otherwise; what its record and suite key say.
inline double effective_front_share(const RunConfig& cfg) {
  return cfg.expansion == "rogue" && cfg.planner == "dirt" ? cfg.front_share : 0.0;
}

inline const char* planner_names() {
  return "dirt, rrt";
}
inline const char* expansion_names() {
  return "random, rlg, rogue";
}
inline const char* improve_names() {
  return "shortcut, optimize, both, none";
}

/// The plan improver of every planner the program runs: shortcutting with the system's pose
/// controller and, for the analytic systems (FiniteDifferentiable, not the MuJoCo robots),
/// free-time and fixed-horizon trajectory optimisation in turn; each part the choice leaves out
/// gets no attempts, so `--improve none` is exactly the planner without the option (see
/// tests/test_shortcut.cpp) and every choice shares one instantiation of each planner.
template <class S>
auto make_improver(const std::string& improve, const S& s) {
  using C = decltype(RobotOf<S>::pose_controller(s));
  const bool known =
      improve == "shortcut" || improve == "optimize" || improve == "both" || improve == "none";
  if (!known)
    throw std::invalid_argument("--improve: unknown plan improvement '" + improve +
                                "' (expected one of: " + improve_names() + ")");
  const bool cut = improve == "shortcut" || improve == "both";
  const bool opt = improve == "optimize" || improve == "both";
  ControllerShortcut<C> shortcut(
      RobotOf<S>::pose_controller(s),
      cut ? ShortcutParams{} : ShortcutParams{.attempts_on_solution = 0, .attempts_periodic = 0});
  // The MuJoCo robots' states are fixed-size vectors too, but their finite differences cost
  // 2 (n_x + n_u) engine steps per plan step and iteration, and a round does not stop at the
  // planner's budget: a 10 s friction run took over 100 s. They keep to shortcuts here.
  if constexpr (FiniteDifferentiable<S> && !RobotOf<S>::mujoco_scene) {
    // Optimisation is the free-time rounds (the speed profile as a whole), then the
    // fixed-horizon ones (the tail cut), in turn.
    using Optimizer = ImproveInTurn<FreeTimeOptimizer<S>, TrajectoryOptimizer<S>>;
    Optimizer optimizer(
        FreeTimeOptimizer<S>(
            s, opt ? FreeTimeOptimizationParams{}
                   : FreeTimeOptimizationParams{.rounds_on_solution = 0, .rounds_periodic = 0}),
        TrajectoryOptimizer<S>(
            s, opt ? TrajectoryOptimizationParams{}
                   : TrajectoryOptimizationParams{.rounds_on_solution = 0, .rounds_periodic = 0}));
    return ImproveInTurn<ControllerShortcut<C>, Optimizer>(std::move(shortcut),
                                                           std::move(optimizer));
  } else {
    if (opt)
      throw std::invalid_argument("--improve " + improve + ": " + std::string(s.name()) +
                                  " is simulated by MuJoCo, whose finite differences are too "
                                  "costly for the trajectory optimiser; use --improve shortcut");
    return shortcut;
  }
}
template <class S>
using ImproverOf = decltype(make_improver(std::string(), std::declval<const S&>()));

/// Says on stderr that the program wrote `path` ("wrote PATH"): every file the program writes is
/// announced once, after it is complete. One fprintf, so lines from parallel runs do not mix.
inline void report_written(const std::string& path) {
  std::fprintf(stderr, "wrote %s\n", path.c_str());
}

/// Calls f(planner) with a planner of the configured kind over `problem`, growing by `e`.
/// Blossom defaults follow the paper: 5 for DIRT with Random and RLG, 1 for RRT.
template <class E, class P, class F>
void with_planner(const RunConfig& cfg, const P& problem, E e, F&& f) {
  using I = ImproverOf<typename P::SystemType>;
  if (cfg.planner == "dirt") {
    Dirt<P, expansion<E>, improve<I>> planner(
        problem, {.blossom = cfg.blossom > 0 ? cfg.blossom : 5}, std::move(e), cfg.seed,
        make_improver(cfg.improve, problem.system));
    f(planner, static_cast<const PlanarQuery*>(nullptr));
  } else if (cfg.planner == "rrt") {
    Rrt<P, expansion<E>, improve<I>> planner(
        problem, {.blossom = cfg.blossom > 0 ? cfg.blossom : 1}, std::move(e), cfg.seed,
        make_improver(cfg.improve, problem.system));
    f(planner, static_cast<const PlanarQuery*>(nullptr));
  } else {
    throw std::invalid_argument("unknown planner '" + cfg.planner +
                                "' (expected one of: " + planner_names() + ")");
  }
}

/// Calls f(planner, query) with the configured planner and expansion for this problem; query is
/// the RoGuE query (overlay and wavefront) or null for the other expansions. RoGuE is the
/// library's RogueTree with the paper's settings (DIRT blossom 1 without pruning, RRT blossom 1).
template <class P, class F>
void with_configured_planner(const RunConfig& cfg, const P& problem,
                             const std::shared_ptr<const PlanarRoadmap>& roadmap, F&& f) {
  if (cfg.expansion == "random") {
    with_planner(cfg, problem, RandomExpansion{}, f);
  } else if (cfg.expansion == "rlg") {
    with_controller(cfg.controller, problem.system, [&](const auto& c) {
      with_planner(cfg, problem, RlgExpansion(c, {.control_period = cfg.roadmap.control_period}),
                   f);
    });
  } else if (cfg.expansion == "rogue") {
    if (!roadmap) throw std::invalid_argument("the rogue expansion needs a roadmap");
    with_controller(cfg.controller, problem.system, [&](const auto& c) {
      using C = std::decay_t<decltype(c)>;
      using I = ImproverOf<typename P::SystemType>;
      RogueTreeParams params{.connection = build_params(cfg.roadmap), .goal_leg = cfg.goal_leg};
      params.dirt.front_share = cfg.front_share;
      if (cfg.blossom > 0) params.dirt.blossom = params.rrt.blossom = cfg.blossom;
      auto run = [&](auto& planner) { f(planner, &planner.query()); };
      if (cfg.planner == "dirt") {
        RogueTree<P, C, tree<dirt>, improve<I>> planner(problem, c, roadmap, params, cfg.seed,
                                                        make_improver(cfg.improve, problem.system));
        run(planner);
      } else if (cfg.planner == "rrt") {
        RogueTree<P, C, tree<rrt>, improve<I>> planner(problem, c, roadmap, params, cfg.seed,
                                                       make_improver(cfg.improve, problem.system));
        run(planner);
      } else {
        throw std::invalid_argument("unknown planner '" + cfg.planner +
                                    "' (expected one of: " + planner_names() + ")");
      }
    });
  } else {
    throw std::invalid_argument("unknown expansion '" + cfg.expansion +
                                "' (expected one of: " + expansion_names() + ")");
  }
}

/// The top view of scenario sc for system s: boxes of a planar world, or a MuJoCo scene's geoms.
template <class S>
SvgCanvas scene_canvas(const Scenario& sc, const S& s) {
#if ROGUE_HAS_MUJOCO
  if constexpr (requires { s.layout(); }) return mujoco_scene_canvas(sc, s.model(), s.layout());
#endif
  (void)s;
  return world_canvas(sc.world);
}

/// Writes plan `s` to cfg.plan_out: JSON or CSV by the library's writer, or (.yaml, `model` given)
/// Dynobench's trajectory layout with the outcome of Dynobench's feasibility rules in it, printed
/// on stderr.
template <class S, class Sol>
void write_plan_out(const Scenario& sc, const RunConfig& cfg, const S& system, const Sol& s,
                    const std::string& goal_test, const DynobenchModel* model) {
  if (!is_dynobench_trajectory_path(cfg.plan_out)) {
    write_plan(cfg.plan_out, system, s, goal_test, PlanOrigin{sc.name, cfg.query});
    return;
  }
  if constexpr (std::is_same_v<S, Unicycle>) {
    const auto t = to_dynobench_trajectory(s);
    const auto report = check_dynobench_trajectory(*model, sc, cfg.query, t);
    write_dynobench_trajectory(cfg.plan_out, t, system.time_step(), report.yaml_flags());
    std::fprintf(stderr, "%s: Dynobench's rules: %s%s", cfg.plan_out.c_str(), report.str().c_str(),
                 report.feasible() ? "\n" : "");
  } else {
    throw std::invalid_argument("--plan-out " + cfg.plan_out +
                                ": the Dynobench trajectory layout is for Dynobench's robots "
                                "(unicycle2), not '" +
                                cfg.system + "' (write .json or .csv)");
  }
}

/// Runs one configured planning query; returns its record. `roadmap` is needed by the rogue
/// expansion only. Throws ScenarioError or std::invalid_argument for bad input.
inline RunRecord run_query(const Scenario& sc, const RunConfig& cfg,
                           const std::shared_ptr<const PlanarRoadmap>& roadmap = nullptr) {
  // Loaded once, before planning: a missing or bad model file is refused before any work.
  std::optional<DynobenchModel> model;
  if (is_dynobench_trajectory_path(cfg.plan_out) || cfg.goal_state_tolerance > 0)
    model = load_dynobench_model(dynobench_model_path(sc, cfg.system, cfg.model));
  return with_system(cfg.system, sc, [&](const auto& system) {
    RunRecord out;
    auto run = [&](const auto& problem, const std::string& goal_test) {
      with_configured_planner(cfg, problem, roadmap, [&](auto& planner, const PlanarQuery* guide) {
        const auto s = planner.solve(cfg.budget);
        out.scenario = sc.name;
        out.query = cfg.query;
        out.system = cfg.system;
        out.planner = cfg.planner;
        out.expansion = cfg.expansion;
        out.controller = cfg.expansion == "random" ? std::string("none") : cfg.controller;
        out.improve = cfg.improve;
        out.goal_leg = cfg.expansion == "rogue" ? cfg.goal_leg : 0.0;
        out.front_share = effective_front_share(cfg);
        out.seed = cfg.seed;
        out.goal_test = goal_test;
        out.set_outcome(s);
        if (cfg.record_plan) out.plan = plan_to_json(system, s, goal_test, {sc.name, cfg.query});
        if (guide)
          out.query_connection =
              QueryConnectionRecord{guide->start.edges,
                                    guide->goal.edges,
                                    guide->start.dynamics_steps + guide->goal.dynamics_steps,
                                    guide->start_cost_to_go(),
                                    guide->seconds,
                                    guide->wavefront_seconds};
        if (!cfg.svg.empty()) {
          auto canvas = scene_canvas(sc, system);
          if (roadmap && cfg.expansion == "rogue")
            draw_roadmap(canvas, *roadmap, guide, !is_spatial(system));
          draw_tree(canvas, system, planner.nodes(),
                    "stroke:#4a90d9;stroke-width:0.7;stroke-opacity:0.6");
          draw_query(canvas, problem.start[0], problem.start[1], problem.goal[0], problem.goal[1],
                     std::max(problem.goal_radius, 0.1));
          draw_trajectory(
              canvas, system, s.trajectory, footprint_of(system),
              s.solved ? "stroke:#d62728;stroke-width:3" : "stroke:#ff7f0e;stroke-width:3",
              "fill:none;stroke:#d62728;stroke-width:1");
          char title[200];
          std::snprintf(title, sizeof title, "%s, query %zu: %s-%s, seed %llu: ", sc.name.c_str(),
                        cfg.query, cfg.planner.c_str(), cfg.expansion.c_str(),
                        static_cast<unsigned long long>(cfg.seed));
          char outcome[120] = "not solved";
          if (s.solved)
            std::snprintf(outcome, sizeof outcome, "cost %.2f s, first plan after %.3g s", s.cost,
                          s.time_to_first_solution());
          canvas.title(std::string(title) + outcome);
          canvas.save(cfg.svg);
          report_written(cfg.svg);
        }
        if (!cfg.plan_out.empty()) {
          write_plan_out(sc, cfg, system, s, goal_test, model ? &*model : nullptr);
          report_written(cfg.plan_out);
        }
      });
    };
    using S = std::decay_t<decltype(system)>;
    if (cfg.goal_state_tolerance > 0) {
      if constexpr (std::is_same_v<S, Unicycle>) {
        const auto problem = dynobench_problem(sc, cfg.query, *model, cfg.goal_state_tolerance);
        run(problem, problem.describe_goal());
      }
    } else {
      GoalTest goal = cfg.goal;
      if (goal.radius <= 0) goal.radius = sc.eps;
      const std::string goal_test =
          is_spatial(system) ? "||p - p_goal|| < " + detail::format_double(goal.radius) + " m (3-D)"
                             : goal.describe();
      run(make_problem(sc, cfg.query, system, goal), goal_test);
    }
    return out;
  });
}

}  // namespace rogue::examples
