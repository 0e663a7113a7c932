#pragma once
/// \file
/// One planning run as the example programs do it: build the problem from a scenario query, run
/// the chosen planner and expansion, and report a result (JSON-ready) with an optional picture.

#include <nlohmann/json.hpp>
#include <cstdint>
#include <fstream>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "planning/draw.hpp"
#include "planning/setup.hpp"
#include "rogue/expansions/random.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/planners/rrt.hpp"

namespace rogue::examples {

struct RunConfig {
  std::string system = "treaded";
  std::string planner = "dirt";     ///< dirt | rrt
  std::string expansion = "random"; ///< random
  std::uint64_t seed = 1;
  std::size_t query = 0;
  Budget budget{.seconds = 10.0};
  GoalTest goal{.radius = 0.0};    ///< radius 0: the scenario's eps
  int blossom = 0;                  ///< 0: the planner's default (DIRT 5, RRT 1)
  std::string svg;                  ///< picture of tree and plan, when not empty
  std::string plan_out;             ///< time-stamped controls and states (.json or .csv)
};

inline const char* planner_names() { return "dirt, rrt"; }
inline const char* expansion_names() { return "random"; }

/// Calls f(planner) with a planner of the configured kind over `problem`.
template <class P, class F>
void with_planner(const RunConfig& cfg, const P& problem, F&& f) {
  if (cfg.expansion != "random")
    throw std::invalid_argument("unknown expansion '" + cfg.expansion + "' (expected one of: " +
                                expansion_names() + ")");
  if (cfg.planner == "dirt") {
    Dirt<P> planner(problem, {.blossom = cfg.blossom > 0 ? cfg.blossom : 5}, RandomExpansion{},
                    cfg.seed);
    f(planner);
  } else if (cfg.planner == "rrt") {
    Rrt<P> planner(problem, {.blossom = cfg.blossom > 0 ? cfg.blossom : 1}, RandomExpansion{},
                   cfg.seed);
    f(planner);
  } else {
    throw std::invalid_argument("unknown planner '" + cfg.planner + "' (expected one of: " +
                                planner_names() + ")");
  }
}

/// Writes the plan as time-stamped controls and the states they produce; .csv or .json by the
/// file's extension. Atomic: a temporary file renamed into place.
template <class Sol>
void write_plan(const std::string& path, const Sol& s, const std::string& goal_test) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw std::runtime_error(path + ": cannot open for writing");
    const double dt = s.time_step;
    if (std::filesystem::path(path).extension() == ".csv") {
      f << "# solved=" << s.solved << " approximate=" << s.approximate << " valid=" << s.valid
        << " goal_test=" << goal_test << "\n";
      f << "t";
      for (int i = 0; i < s.trajectory.front().size(); ++i) f << ",x" << i;
      for (int i = 0; i < (s.plan.empty() ? 0 : s.plan.front().control.size()); ++i) f << ",u" << i;
      f << "\n";
      std::size_t k = 0;
      for (const auto& seg : s.plan)
        for (int j = 0; j < seg.steps; ++j, ++k) {
          f << static_cast<double>(k) * dt;
          for (int i = 0; i < s.trajectory[k].size(); ++i) f << ',' << s.trajectory[k][i];
          for (int i = 0; i < seg.control.size(); ++i) f << ',' << seg.control[i];
          f << '\n';
        }
      f << static_cast<double>(k) * dt;
      for (int i = 0; i < s.trajectory[k].size(); ++i) f << ',' << s.trajectory[k][i];
      f << '\n';
    } else {
      nlohmann::json j;
      j["solved"] = s.solved;
      j["approximate"] = s.approximate;
      j["valid"] = s.valid;
      j["goal_test"] = goal_test;
      j["time_step"] = dt;
      j["duration"] = s.cost;
      double t = 0;
      for (const auto& seg : s.plan) {
        j["controls"].push_back({{"t", t},
                                 {"u", std::vector<double>(seg.control.data(),
                                                           seg.control.data() + seg.control.size())},
                                 {"duration", seg.steps * dt}});
        t += seg.steps * dt;
      }
      for (std::size_t k = 0; k < s.trajectory.size(); ++k)
        j["states"].push_back(
            {{"t", static_cast<double>(k) * dt},
             {"x", std::vector<double>(s.trajectory[k].data(),
                                       s.trajectory[k].data() + s.trajectory[k].size())}});
      f << j.dump(1) << '\n';
    }
    if (!f) throw std::runtime_error(path + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

/// Runs one configured planning query; returns the JSON summary. Throws ScenarioError or
/// std::invalid_argument for bad input.
inline nlohmann::json run_query(const Scenario& sc, const RunConfig& cfg) {
  return with_system(cfg.system, [&](const auto& system) {
    GoalTest goal = cfg.goal;
    if (goal.radius <= 0) goal.radius = sc.eps;
    const auto problem = make_problem(sc, cfg.query, system, goal);
    nlohmann::json out;
    with_planner(cfg, problem, [&](auto& planner) {
      const auto s = planner.solve(cfg.budget);
      out = {{"scenario", sc.name},
             {"query", cfg.query},
             {"system", cfg.system},
             {"planner", cfg.planner},
             {"expansion", cfg.expansion},
             {"seed", cfg.seed},
             {"goal_test", goal.describe()},
             {"solved", s.solved},
             {"approximate", s.approximate},
             {"valid", s.valid},
             {"validation", s.validation_message},
             {"cost", s.solved ? nlohmann::json(s.cost) : nlohmann::json(nullptr)},
             {"goal_distance", s.goal_distance},
             {"time_to_first", s.solved ? nlohmann::json(s.time_to_first_solution())
                                        : nlohmann::json(nullptr)},
             {"seconds", s.stats.seconds},
             {"iterations", s.stats.iterations},
             {"dynamics_steps", s.stats.dynamics_steps},
             {"nodes", s.stats.nodes_added},
             {"nodes_alive", s.stats.nodes_alive}};
      for (const auto& imp : s.improvements)
        out["anytime"].push_back({{"seconds", imp.seconds},
                                  {"iterations", imp.iterations},
                                  {"dynamics_steps", imp.dynamics_steps},
                                  {"cost", imp.cost}});
      if (!cfg.svg.empty()) {
        auto canvas = world_canvas(sc.world);
        draw_tree(canvas, planner.nodes(), "stroke:#4a90d9;stroke-width:0.7;stroke-opacity:0.6");
        draw_query(canvas, problem.start[0], problem.start[1], problem.goal[0], problem.goal[1],
                   problem.goal_radius);
        draw_trajectory(canvas, s.trajectory, footprint_of(system),
                        s.solved ? "stroke:#d62728;stroke-width:3" : "stroke:#ff7f0e;stroke-width:3",
                        "fill:none;stroke:#d62728;stroke-width:1");
        canvas.text(problem.sample_lower[0] + 0.2, problem.sample_upper[1] - 0.5,
                    cfg.planner + "-" + cfg.expansion + " seed " + std::to_string(cfg.seed) +
                        (s.solved ? ", cost " + std::to_string(s.cost) + " s" : ", not solved"));
        canvas.save(cfg.svg);
      }
      if (!cfg.plan_out.empty()) write_plan(cfg.plan_out, s, goal.describe());
    });
    return out;
  });
}

}  // namespace rogue::examples
