#pragma once
/// \file
/// One planning run as the program does it: build the problem from a scenario query, run the
/// chosen planner and expansion (cli/registry.hpp's lists), and report a result (JSON-ready) with
/// an optional picture.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include "rogue/cli/dynobench.hpp"
#include "rogue/cli/dynobench_run.hpp"
#include "rogue/cli/registry.hpp"
#include "rogue/cli/roadmap_setup.hpp"
#include "rogue/cli/robot.hpp"
#include "rogue/cli/run_config.hpp"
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

namespace rogue::cli {

/// A roadmap of any robot's type, as the suite keeps them (one per scenario and robot): read back
/// with `get<R>()` by the robot it was built for, checked.
class AnyRoadmap {
 public:
  AnyRoadmap() = default;
  template <class Map>
  AnyRoadmap(std::shared_ptr<const Map> p) : p_(std::move(p)), type_(&typeid(Map)) {}  // NOLINT
  explicit operator bool() const { return p_ != nullptr; }
  template <class Map>
  std::shared_ptr<const Map> get() const {
    if (!p_) return nullptr;
    if (*type_ != typeid(Map))
      throw std::logic_error("rogue::cli: a roadmap read back as another robot's");
    return std::static_pointer_cast<const Map>(p_);
  }

 private:
  std::shared_ptr<const void> p_;
  const std::type_info* type_ = nullptr;
};

/// The propagator and plan path of the program's planners over problems of type P (the
/// planners' default propagation, state_check).
template <class P>
using PlannerPropagator =
    typename state_check::template type<typename P::SystemType, typename P::ValidityType>;
template <class P>
using PlannerPath = PlanPath<typename P::State, typename P::Control>;

/// One round of improver part X (a shortcut or an optimiser) on a plan of problem P: X's own
/// improve(), behind a function template of its own so that a program can compile each part in
/// a translation unit of its own (extern template): the trajectory optimisers are most of a
/// planner's code.
template <class X, class P>
bool improve_part(X& part, const P& problem, PlannerPropagator<P>& propagator, Rng& rng,
                  PlannerPath<P>& path, int attempts, PlannerStats& stats) {
  return part.improve(problem, propagator, rng, path, attempts, stats);
}

/// Improver X with its rounds through improve_part: the same rounds as X itself, only compiled
/// elsewhere when a program says so.
template <class X>
class ImproverPart {
 public:
  explicit ImproverPart(X part) : part_(std::move(part)) {}
  int attempts(bool new_solution, std::uint64_t iterations) {
    return part_.attempts(new_solution, iterations);
  }
  template <class P>
  bool improve(const P& problem, PlannerPropagator<P>& propagator, Rng& rng, PlannerPath<P>& path,
               int attempts, PlannerStats& stats) {
    return improve_part<X, P>(part_, problem, propagator, rng, path, attempts, stats);
  }

 private:
  X part_;
};

/// The parts of robot R's improver: shortcuts with its pose controller; free-time and
/// fixed-horizon trajectory optimisation.
template <class R>
using ShortcutOf =
    ControllerShortcut<decltype(R::pose_controller(std::declval<const typename R::System&>()))>;
template <class R>
using FreeTimeOf = FreeTimeOptimizer<typename R::System>;
template <class R>
using TrajectoryOptimizerOf = TrajectoryOptimizer<typename R::System>;

/// The plan improver of every planner the program runs: shortcutting with the robot's pose
/// controller and, for robots whose description allows it (trajectory_optimization: the analytic
/// systems, FiniteDifferentiable, not the MuJoCo robots), free-time and fixed-horizon trajectory
/// optimisation in turn; each part the choice leaves out gets no attempts, so `--improve none` is
/// exactly the planner without the option (see tests/test_shortcut.cpp) and every choice shares
/// one instantiation of each planner.
template <class R>
auto make_improver(const std::string& improve, const typename R::System& s) {
  using S = typename R::System;
  const ImproveParts parts = Improvements::with_entry(
      improve, "plan improvement", [](auto e) { return decltype(e)::parts; }, "--improve: ");
  const bool cut = parts.shortcut;
  const bool opt = parts.optimize;
  ImproverPart<ShortcutOf<R>> shortcut(ShortcutOf<R>(
      R::pose_controller(s),
      cut ? ShortcutParams{} : ShortcutParams{.attempts_on_solution = 0, .attempts_periodic = 0}));
  // The MuJoCo robots' states are fixed-size vectors too, but their finite differences cost
  // 2 (n_x + n_u) engine steps per plan step and iteration, and a round does not stop at the
  // planner's budget: a 10 s friction run took over 100 s. They keep to shortcuts here.
  if constexpr (FiniteDifferentiable<S> && R::trajectory_optimization) {
    // Optimisation is the free-time rounds (the speed profile as a whole), then the
    // fixed-horizon ones (the tail cut), in turn.
    using Optimizer =
        ImproveInTurn<ImproverPart<FreeTimeOf<R>>, ImproverPart<TrajectoryOptimizerOf<R>>>;
    Optimizer optimizer(
        ImproverPart<FreeTimeOf<R>>(FreeTimeOf<R>(
            s, opt ? FreeTimeOptimizationParams{}
                   : FreeTimeOptimizationParams{.rounds_on_solution = 0, .rounds_periodic = 0})),
        ImproverPart<TrajectoryOptimizerOf<R>>(TrajectoryOptimizerOf<R>(
            s, opt ? TrajectoryOptimizationParams{}
                   : TrajectoryOptimizationParams{.rounds_on_solution = 0, .rounds_periodic = 0})));
    return ImproveInTurn<ImproverPart<ShortcutOf<R>>, Optimizer>(std::move(shortcut),
                                                                 std::move(optimizer));
  } else {
    if (opt)
      throw std::invalid_argument("--improve " + improve + ": " + std::string(s.name()) +
                                  " is simulated by MuJoCo, whose finite differences are too "
                                  "costly for the trajectory optimiser; use --improve shortcut");
    return shortcut;
  }
}
template <class R>
using ImproverOf =
    decltype(make_improver<R>(std::string(), std::declval<const typename R::System&>()));

/// Calls f(planner, guide) with a planner of the configured kind over `problem`, growing by `e`;
/// guide is null (no roadmap query). Blossom defaults follow the paper: 5 for DIRT with Random
/// and RLG, 1 for RRT.
template <class R, class E, class P, class F>
void with_planner(const RunConfig& cfg, const P& problem, E e, F&& f) {
  Planners::with_entry(cfg.planner, "planner", [&](auto planner) {
    using Entry = decltype(planner);
    Entry::run(problem, cfg.blossom > 0 ? cfg.blossom : Entry::default_blossom, std::move(e),
               cfg.seed, make_improver<R>(cfg.improve, problem.system),
               [&](auto& p) { f(p, static_cast<const QueryOf<R>*>(nullptr)); });
  });
}

// ---- expansions ---------------------------------------------------------------------------------

/// Random controls (the baseline): no controller, no roadmap.
struct RandomExpansionEntry {
  static constexpr std::string_view name = "random";
  static constexpr std::string_view description = "random controls, the baseline";
  static constexpr bool uses_controller = false;  ///< --controller applies
  static constexpr bool needs_roadmap = false;
  template <class R, class P, class F>
  static void with_planner(const RunConfig& cfg, const P& problem, const AnyRoadmap&, F&& f) {
    cli::with_planner<R>(cfg, problem, RandomExpansion{}, f);
  }
};

/// RLG: the controller handed random local goals.
struct RlgExpansionEntry {
  static constexpr std::string_view name = "rlg";
  static constexpr std::string_view description = "the controller toward random local goals";
  static constexpr bool uses_controller = true;
  static constexpr bool needs_roadmap = false;
  template <class R, class P, class F>
  static void with_planner(const RunConfig& cfg, const P& problem, const AnyRoadmap&, F&& f) {
    with_controller<R>(cfg.controller, problem.system, [&](const auto& c) {
      cli::with_planner<R>(cfg, problem,
                           RlgExpansion(c, {.control_period = cfg.roadmap.control_period}), f);
    });
  }
};

/// RoGuE: the library's RogueTree with the paper's settings (DIRT blossom 1 without pruning, RRT
/// blossom 1), guided by the roadmap.
struct RogueExpansionEntry {
  static constexpr std::string_view name = "rogue";
  static constexpr std::string_view description = "the controller guided by a roadmap with gaps";
  static constexpr bool uses_controller = true;
  static constexpr bool needs_roadmap = true;
  template <class R, class P, class F>
  static void with_planner(const RunConfig& cfg, const P& problem, const AnyRoadmap& any, F&& f) {
    if (!any) throw std::invalid_argument("the rogue expansion needs a roadmap");
    const auto roadmap = any.get<MappedRoadmapOf<R>>();
    with_controller<R>(cfg.controller, problem.system, [&](const auto& c) {
      using C = std::decay_t<decltype(c)>;
      using I = ImproverOf<R>;
      RogueTreeParams params{.connection = build_params(cfg.roadmap),
                             .goal_leg = cfg.goal_leg,
                             .leg = R::defaults.leg};
      params.dirt.front_share = cfg.front_share;
      if (cfg.blossom > 0) params.dirt.blossom = params.rrt.blossom = cfg.blossom;
      Planners::with_entry(cfg.planner, "planner", [&](auto entry) {
        using Tree = typename decltype(entry)::rogue_tree;
        RogueTree<P, C, Tree, improve<I>, roadmap_type<MappedRoadmapOf<R>>> planner(
            problem, c, roadmap, params, cfg.seed, make_improver<R>(cfg.improve, problem.system));
        f(planner, &planner.query());
      });
    });
  }
};

/// The program's expansions.
using Expansions = Registry<RandomExpansionEntry, RlgExpansionEntry, RogueExpansionEntry>;

/// Whether the expansion called `name` needs a roadmap (false for an unknown name: refused later,
/// where it is used).
inline bool needs_roadmap(std::string_view name) {
  bool needs = false;
  if (Expansions::contains(name))
    Expansions::with_entry(name, "expansion", [&](auto e) { needs = decltype(e)::needs_roadmap; });
  return needs;
}

/// The controller a run's record names: none for an expansion that uses none.
inline std::string recorded_controller(const std::string& expansion,
                                       const std::string& controller) {
  bool uses = true;
  if (Expansions::contains(expansion))
    Expansions::with_entry(expansion, "expansion",
                           [&](auto e) { uses = decltype(e)::uses_controller; });
  return uses ? controller : std::string("none");
}

/// The front selection share a run uses: cfg.front_share for a planner with front selection (DIRT)
/// guided by a roadmap (the rogue expansion), the only runs it applies to, 0 otherwise; what its
/// record and suite key say.
inline double effective_front_share(const RunConfig& cfg) {
  bool applies = needs_roadmap(cfg.expansion) && Planners::contains(cfg.planner);
  if (applies)
    Planners::with_entry(cfg.planner, "planner",
                         [&](auto p) { applies = decltype(p)::front_selection; });
  return applies ? cfg.front_share : 0.0;
}

/// The goal-leg a run uses: cfg.goal_leg with a roadmap (the rogue expansion), else 0 (in a run,
/// goal_leg_for has resolved cfg.goal_leg's default).
inline double effective_goal_leg(const RunConfig& cfg) {
  return needs_roadmap(cfg.expansion) ? std::max(cfg.goal_leg, 0.0) : 0.0;
}

inline std::string planner_names() {
  return Planners::names();
}
inline std::string expansion_names() {
  return Expansions::names();
}
inline std::string improve_names() {
  return Improvements::names();
}

/// Runs one configured planning query with robot R's `system` and expansion E (an entry of
/// Expansions); returns its record. `roadmap` is needed by the rogue expansion only; `model` by
/// Dynobench's goal and trajectory files. Throws ScenarioError or std::invalid_argument for bad
/// input.
template <class R, class E>
RunRecord run_query_with(const Scenario& sc, const RunConfig& cfg, const AnyRoadmap& roadmap,
                         const DynobenchModel* model, const typename R::System& system) {
  RunRecord out;
  auto run = [&](const auto& problem, const std::string& goal_test) {
    E::template with_planner<R>(cfg, problem, roadmap, [&](auto& planner, const auto* guide) {
      const auto s = planner.solve(cfg.budget);
      out.scenario = sc.name;
      out.query = cfg.query;
      out.system = cfg.system;
      out.planner = cfg.planner;
      out.expansion = cfg.expansion;
      out.controller = recorded_controller(cfg.expansion, cfg.controller);
      out.improve = cfg.improve;
      out.goal_leg = effective_goal_leg(cfg);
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
        auto canvas = R::canvas(sc, system);
        if (guide) draw_roadmap(canvas, *roadmap.get<MappedRoadmapOf<R>>(), guide, R::ground);
        draw_tree(canvas, system, planner.nodes(),
                  "stroke:#4a90d9;stroke-width:0.7;stroke-opacity:0.6");
        draw_query(canvas, problem.start[0], problem.start[1], problem.goal[0], problem.goal[1],
                   std::max(problem.goal_radius, 0.1));
        draw_trajectory(
            canvas, system, s.trajectory, R::footprint(system),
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
        write_plan_out<R>(sc, cfg, system, s, goal_test, model);
        report_written(cfg.plan_out);
      }
    });
  };
  const double tolerance = dynobench_goal_tolerance<R>(sc, cfg);
  if constexpr (DynobenchGoalOnly<R>) {
    const GoalTest goal{.radius = tolerance};
    run(R::problem(sc, cfg.query, system, goal), R::goal_test(goal));
  } else if (tolerance > 0) {
    if constexpr (requires { R::dynobench_problem(sc, cfg.query, *model, 0.0); }) {
      const auto problem = R::dynobench_problem(sc, cfg.query, *model, tolerance);
      run(problem, problem.describe_goal());
    }
  } else {
    GoalTest goal = cfg.goal;
    if (goal.radius <= 0) goal.radius = sc.eps;
    run(R::problem(sc, cfg.query, system, goal), R::goal_test(goal));
  }
  return out;
}

/// Runs one configured planning query with robot R (called cfg.system): its system made for the
/// scenario, then the configured expansion (run_query_with).
template <class R>
RunRecord run_query_as(const Scenario& sc, RunConfig cfg, const AnyRoadmap& roadmap,
                       const DynobenchModel* model) {
  const typename R::System system = make_system<R>(cfg.system, sc);
  cfg.goal_leg = goal_leg_for<R>(sc, cfg);
  return Expansions::with_entry(cfg.expansion, "expansion", [&](auto e) {
    return run_query_with<R, decltype(e)>(sc, cfg, roadmap, model, system);
  });
}

/// Runs one configured planning query with the robot of list L called cfg.system; returns its
/// record. `roadmap` is needed by the rogue expansion only. Throws ScenarioError or
/// std::invalid_argument for bad input.
template <class L>
RunRecord run_query(const Scenario& sc, const RunConfig& cfg, const AnyRoadmap& roadmap = {}) {
  return L::with_robot(cfg.system, [&](auto robot) {
    using R = decltype(robot);
    // unicycle2's model file (the other Dynobench robots' systems are made from theirs), loaded
    // once, before planning: a missing or bad model file is refused before any work.
    std::optional<DynobenchModel> model;
    // A robot Dynobench does not have is refused a Dynobench trajectory file before any work.
    if constexpr (R::dynobench_model.empty())
      if (is_dynobench_trajectory_path(cfg.plan_out))
        (void)dynobench_robot_type<L>(L::robot_name(cfg.system));
    if constexpr (!R::dynobench_model.empty() && !DynobenchGoalOnly<R>)
      if (is_dynobench_trajectory_path(cfg.plan_out) || dynobench_goal_tolerance<R>(sc, cfg) > 0)
        model = load_dynobench_model(dynobench_model_path<L>(sc, cfg.system, cfg.model));
    return run_query_as<R>(sc, cfg, roadmap, model ? &*model : nullptr);
  });
}

}  // namespace rogue::cli
