#pragma once
/// \file
/// `rogue bound`: per query, a lower bound on any plan's duration
/// (rogue/environment/lower_bound.hpp), one JSON object a line, for normalising costs
/// (tools/plan_quality.py --bounds).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "rogue/cli/commands/common.hpp"
#include "rogue/environment/lower_bound.hpp"

namespace rogue::cli {

struct BoundOptions {
  std::string scenario, system;
};

/// The bounds of every query of sc for robot R (a planar world of boxes only).
template <class R>
int bound_as(const Scenario& sc, const std::string& system) {
  using S = typename R::System;
  const S s = make_system<R>(system, sc);
  if constexpr (!std::is_same_v<decltype(R::validity(sc, s)), PlanarValidity<S>>) {
    throw std::invalid_argument("bound: " + std::string(s.name()) +
                                " does not plan in a planar world of boxes");
  } else {
    const Footprint footprint = R::footprint(s);
    const auto validity = R::validity(sc, s);
    // The checks plan makes (start and goal inside the world and free, states within the
    // system's bounds), for every query before any bound is printed.
    for (std::size_t k = 0; k < sc.queries.size(); ++k) check_query(sc, k, validity, s);
    for (std::size_t k = 0; k < sc.queries.size(); ++k) {
      const auto x0 = start_state(sc, k, s);
      const auto goal = goal_config(sc, k, s);
      const auto q0 = s.to_config(x0);
      const Eigen::Vector2d a(q0[0], q0[1]), b(goal[0], goal[1]);
      const double length = shortest_path_lower_bound(sc.world, inscribed_radius(footprint), a, b);
      // From rest, the system's travel bound; a moving start only its top speed.
      const bool at_rest = (x0 - s.from_config(q0)).cwiseAbs().maxCoeff() == 0.0;
      const double rest = std::max(0.0, length - sc.eps);
      const double bound =
          at_rest ? min_time_to_travel(s, rest) : rest / static_cast<double>(s.max_speed());
      nlohmann::json j{{"scenario", sc.name},     {"system", system},      {"query", k},
                       {"path_length", length},   {"goal_radius", sc.eps}, {"lower_bound", bound},
                       {"start_at_rest", at_rest}};
      std::printf("%s\n", j.dump().c_str());
    }
  }
  return 0;
}

template <class L>
int bound_command(const BoundOptions& o) {
  const auto sc = load(o.scenario);
  const std::string system = o.system.empty() ? L::scenario_robot(sc) : o.system;
  return L::with_robot(system, [&](auto robot) { return bound_as<decltype(robot)>(sc, system); });
}

/// Adds `bound` to `app` for the robots of list L.
template <class L>
CLI::App* add_bound(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<BoundOptions>();
  auto* bound = app.add_subcommand(
      "bound", "a lower bound on any plan's duration for each query of a scenario (JSON lines)");
  bound->add_option("--scenario", o->scenario, "scenario file or built-in name")->required();
  bound->add_option("--system", o->system, "robot (default: the file's robot)");
  commands.add(bound, [o] { return bound_command<L>(*o); });
  return bound;
}

}  // namespace rogue::cli
