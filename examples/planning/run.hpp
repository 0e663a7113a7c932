#pragma once
/// \file
/// One planning run as the example programs do it: build the problem from a scenario query, run
/// the chosen planner and expansion, and report a result (JSON-ready) with an optional picture.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "planning/draw_mujoco.hpp"
#include "planning/roadmap_setup.hpp"
#include "planning/setup.hpp"
#include "rogue/draw/planar.hpp"
#include "rogue/expansions/controller_expansions.hpp"
#include "rogue/expansions/random.hpp"
#include "rogue/io/plan_writer.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/planners/rrt.hpp"

namespace rogue::examples {

struct RunConfig {
  std::string system = "treaded";
  std::string planner = "dirt";      ///< dirt | rrt
  std::string expansion = "random";  ///< random | rlg | rogue
  std::string controller = "pose";   ///< the controller RLG and RoGuE hand local goals to
  RoadmapOptions roadmap;            ///< how the roadmap is (or was) built
  std::uint64_t seed = 1;
  std::size_t query = 0;
  Budget budget{.seconds = 10.0};
  GoalTest goal{.radius = 0.0};  ///< radius 0: the scenario's eps
  int blossom = 0;               ///< 0: the planner's default (DIRT 5, RRT 1)
  std::string svg;               ///< picture of tree and plan, when not empty
  std::string plan_out;          ///< time-stamped controls and states (.json or .csv)
};

inline const char* planner_names() {
  return "dirt, rrt";
}
inline const char* expansion_names() {
  return "random, rlg, rogue";
}

/// Calls f(planner) with a planner of the configured kind over `problem`, growing by `e`.
/// Blossom defaults follow the paper: 5 for DIRT with Random and RLG, 1 for RoGuE and for RRT.
/// RoGuE runs DIRT without pruning, as the authors' implementation does.
template <class E, class P, class F>
void with_planner(const RunConfig& cfg, const P& problem, E e, bool guided, F&& f) {
  if (cfg.planner == "dirt") {
    const int blossom = cfg.blossom > 0 ? cfg.blossom : (guided ? 1 : 5);
    Dirt<P, expansion<E>> planner(problem, {.blossom = blossom, .pruning = !guided}, std::move(e),
                                  cfg.seed);
    f(planner);
  } else if (cfg.planner == "rrt") {
    Rrt<P, expansion<E>> planner(problem, {.blossom = cfg.blossom > 0 ? cfg.blossom : 1},
                                 std::move(e), cfg.seed);
    f(planner);
  } else {
    throw std::invalid_argument("unknown planner '" + cfg.planner +
                                "' (expected one of: " + planner_names() + ")");
  }
}

/// Calls f(expansion, guided, guide_data) with the configured expansion for this problem; the
/// RoGuE guide needs the roadmap and connects the query's start and goal to it first.
template <class P, class F>
void with_expansion(const RunConfig& cfg, const P& problem, const PlanarRoadmap* roadmap, F&& f) {
  const ControllerExpansionParams cp{.control_period = cfg.roadmap.control_period};
  if (cfg.expansion == "random") {
    f(RandomExpansion{}, false, static_cast<const QueryGuideData*>(nullptr));
  } else if (cfg.expansion == "rlg") {
    with_controller(cfg.controller, problem.system, [&](const auto& c) {
      f(RlgExpansion(c, cp), false, static_cast<const QueryGuideData*>(nullptr));
    });
  } else if (cfg.expansion == "rogue") {
    if (!roadmap) throw std::invalid_argument("the rogue expansion needs a roadmap");
    with_controller(cfg.controller, problem.system, [&](const auto& c) {
      const auto data = prepare_query(*roadmap, problem, c, cfg.roadmap);
      using S = typename P::SystemType;
      WavefrontGuide<S, WeightedMetric<3>> guide(problem.system, *roadmap, data->overlay,
                                                 data->wavefront);
      f(RogueExpansion(c, guide, cp), true, data.get());
    });
  } else {
    throw std::invalid_argument("unknown expansion '" + cfg.expansion +
                                "' (expected one of: " + expansion_names() + ")");
  }
}

/// Draws the roadmap's edges, the milestones coloured by the wavefront (blue near the goal, red
/// far, grey where the goal is unreachable) and the successor path from the start.
inline void draw_roadmap(SvgCanvas& canvas, const PlanarRoadmap& roadmap,
                         const QueryGuideData* guide, bool headings = true) {
  std::vector<std::array<double, 4>> segs;
  const auto& g = roadmap.graph();
  for (auto [e, end] = boost::edges(g); e != end; ++e) {
    const auto& a = roadmap.milestone(boost::source(*e, g));
    const auto& b = roadmap.milestone(boost::target(*e, g));
    segs.push_back({a[0], a[1], b[0], b[1]});
  }
  canvas.segments(segs, "stroke:#999;stroke-width:0.3;stroke-opacity:0.25");
  if (!guide) return;
  double worst = 0;
  for (double c : guide->wavefront.cost_to_go)
    if (std::isfinite(c)) worst = std::max(worst, c);
  for (std::size_t v = 0; v < roadmap.num_milestones(); ++v) {
    const auto& q = roadmap.milestone(v);
    const double c = guide->wavefront.cost_to_go[v];
    char style[96];
    if (!std::isfinite(c)) {
      std::snprintf(style, sizeof style, "fill:#bbbbbb");
    } else {
      const double t = worst > 0 ? c / worst : 0;
      std::snprintf(style, sizeof style, "fill:rgb(%d,%d,%d)", static_cast<int>(40 + 200 * t),
                    static_cast<int>(90 + 40 * (1 - t)), static_cast<int>(230 - 200 * t));
    }
    // A milestone's heading shows as an offset of its dot (flying robots' milestones have none).
    const double off = headings ? 0.12 : 0.0;
    canvas.circle(q[0] + off * std::cos(q[2]), q[1] + off * std::sin(q[2]), 0.06, style);
  }
  std::vector<std::pair<double, double>> path;
  for (const std::size_t v : wavefront_path(guide->wavefront, guide->start.vertex)) {
    const auto& q = milestone(roadmap, guide->overlay, v);
    path.emplace_back(q[0], q[1]);
  }
  canvas.polyline(path, "stroke:#9467bd;stroke-width:2;stroke-dasharray:6,4");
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

/// Runs one configured planning query; returns the JSON summary. `roadmap` is needed by the
/// rogue expansion only. Throws ScenarioError or std::invalid_argument for bad input.
inline nlohmann::json run_query(const Scenario& sc, const RunConfig& cfg,
                                const PlanarRoadmap* roadmap = nullptr) {
  return with_system(cfg.system, sc, [&](const auto& system) {
    GoalTest goal = cfg.goal;
    if (goal.radius <= 0) goal.radius = sc.eps;
    const auto problem = make_problem(sc, cfg.query, system, goal);
    const std::string goal_test =
        is_spatial(system) ? "||p - p_goal|| < " + detail::format_double(goal.radius) + " m (3-D)"
                           : goal.describe();
    nlohmann::json out;
    with_expansion(cfg, problem, roadmap, [&](auto e, bool guided, const QueryGuideData* guide) {
      with_planner(cfg, problem, std::move(e), guided, [&](auto& planner) {
        const auto s = planner.solve(cfg.budget);
        out = {{"scenario", sc.name},
               {"query", cfg.query},
               {"system", cfg.system},
               {"planner", cfg.planner},
               {"expansion", cfg.expansion},
               {"controller", cfg.expansion == "random" ? std::string("none") : cfg.controller},
               {"seed", cfg.seed},
               {"goal_test", goal_test},
               {"solved", s.solved},
               {"approximate", s.approximate},
               {"valid", s.valid},
               {"validation", s.validation_message},
               {"cost", s.solved ? nlohmann::json(s.cost) : nlohmann::json(nullptr)},
               {"goal_distance", s.goal_distance},
               {"time_to_first",
                s.solved ? nlohmann::json(s.time_to_first_solution()) : nlohmann::json(nullptr)},
               {"seconds", s.stats.seconds},
               {"iterations", s.stats.iterations},
               {"dynamics_steps", s.stats.dynamics_steps},
               {"controller_calls", s.stats.controller_calls},
               {"nodes", s.stats.nodes_added},
               {"nodes_alive", s.stats.nodes_alive}};
        if (guide) {
          out["query_connection"] = {
              {"start_edges", guide->start.edges},
              {"goal_edges", guide->goal.edges},
              {"dynamics_steps", guide->start.dynamics_steps + guide->goal.dynamics_steps},
              {"start_cost_to_go", guide->wavefront.cost_to_go[guide->start.vertex]}};
        }
        for (const auto& imp : s.improvements)
          out["anytime"].push_back({{"seconds", imp.seconds},
                                    {"iterations", imp.iterations},
                                    {"dynamics_steps", imp.dynamics_steps},
                                    {"cost", imp.cost}});
        if (!cfg.svg.empty()) {
          auto canvas = scene_canvas(sc, system);
          if (roadmap && cfg.expansion == "rogue")
            draw_roadmap(canvas, *roadmap, guide, !is_spatial(system));
          draw_tree(canvas, system, planner.nodes(),
                    "stroke:#4a90d9;stroke-width:0.7;stroke-opacity:0.6");
          draw_query(canvas, problem.start[0], problem.start[1], problem.goal[0], problem.goal[1],
                     problem.goal_radius);
          draw_trajectory(
              canvas, system, s.trajectory, footprint_of(system),
              s.solved ? "stroke:#d62728;stroke-width:3" : "stroke:#ff7f0e;stroke-width:3",
              "fill:none;stroke:#d62728;stroke-width:1");
          char title[200];
          std::snprintf(title, sizeof title, "%s-%s seed %llu: %s", cfg.planner.c_str(),
                        cfg.expansion.c_str(), static_cast<unsigned long long>(cfg.seed),
                        s.solved
                            ? ("cost " + std::to_string(s.cost).substr(0, 5) + " s, first after " +
                               std::to_string(s.time_to_first_solution()).substr(0, 5) + " s")
                                  .c_str()
                            : "not solved");
          canvas.text(problem.sample_lower[0] + 0.2, problem.sample_upper[1] - 0.5, title);
          canvas.save(cfg.svg);
        }
        if (!cfg.plan_out.empty()) write_plan(cfg.plan_out, system, s, goal_test);
      });
    });
    return out;
  });
}

}  // namespace rogue::examples
