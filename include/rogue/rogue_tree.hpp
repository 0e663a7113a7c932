#pragma once
/// \file
/// RogueTree: the whole RoGuE-Tree planner as one type.
/// "Roadmaps with Gaps over Controllers: Achieving Efficiency in Planning under Dynamics",
/// A. Sivaramakrishnan, S. Tangirala, E. Granados, N. R. Carver, K. E. Bekris, IROS 2024.
///
/// Given a shared, read-only Roadmap with Gaps (built once with build_roadmap, or loaded), a
/// problem and the goal-reaching controller the roadmap was built with, a RogueTree
/// 1. connects the query's goal and start to the roadmap (or lets their nearest milestones stand
///    in) and sets up the wavefront toward the goal (prepare_query, roadmap/query.hpp), settled
///    as the tree asks about milestones (RogueTreeParams::wavefront), owning the result;
/// 2. grows a tree with DIRT (default) or RRT whose nodes are expanded by RogueExpansion: the
///    first expansion of a node hands the controller the successor of its nearest milestone as a
///    local goal, later ones apply random controls;
/// 3. solves anytime, like every planner: call solve() again to keep improving.
/// The paper's settings are the defaults: DIRT with blossom 1 and no pruning (as the authors'
/// implementation runs it), rollouts of eps 0.5 and T_max 10 s with each decision held 1 s.
///
/// Compile-time options, tags in any order (an unknown or repeated one is a static_assert):
/// - `tree<dirt>` (default) or `tree<rrt>`: the tree algorithm;
/// - `nearest<kd_tree>` (default) or `nearest<linear_scan>`: the tree's nearest-neighbour
/// structure;
/// - `propagator<state_check>` (default) or `propagator<swept_check>`: used for the tree, the
///   query's connection and the re-validation of plans;
/// - `roadmap_metric<M>`: the roadmap's configuration metric type (default WeightedMetric<N>);
/// - `roadmap_type<R>`: the roadmap's type (default Roadmap<Config, M>), e.g. MappedRoadmap to
///   plan on a roadmap file where it lies (roadmap/mapped_roadmap.hpp);
/// - `improve<I>`: plan improvement between growth phases (default no_improvement, or
///   ControllerShortcut<C>: improvement/shortcut.hpp), given to the constructor.
///
/// Threads: one RogueTree per query and thread; many may share one roadmap.
///
/// Usage:
///   auto roadmap = std::make_shared<const rogue::Roadmap<Config>>(rogue::build_roadmap(...));
///   rogue::RogueTree<MyProblem, MyController> planner(problem, controller, roadmap);
///   auto solution = planner.solve({.seconds = 1});

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "rogue/base/finite.hpp"
#include "rogue/expansions/controller_expansions.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/planners/rrt.hpp"
#include "rogue/roadmap/query.hpp"

namespace rogue {

/// Tree algorithms for `tree<...>`.
struct dirt {};
struct rrt {};

template <class Algorithm>
struct tree : option_tag<Algorithm> {};
template <class Metric>
struct roadmap_metric : option_tag<Metric> {};
/// The roadmap's type, a PlanningRoadmap over the problem's configurations: Roadmap<Config,
/// Metric> by default, or a MappedRoadmap (a file's arrays where they lie).
template <class Map>
struct roadmap_type : option_tag<Map> {};

namespace detail {

template <class O>
inline constexpr bool is_rogue_tree_option =
    is_option<tree, O>::value || is_option<roadmap_metric, O>::value ||
    is_option<roadmap_type, O>::value || is_option<nearest, O>::value ||
    is_option<propagator, O>::value || is_option<improve, O>::value;

template <class Config, class... Options>
struct RogueTreeOptions {
  static constexpr int N = Config::RowsAtCompileTime;
  static_assert((... && !is_option<expansion, Options>::value),
                "rogue: RogueTree always expands with RoGuE; use Dirt or Rrt for other expansions");
  static_assert((... && is_rogue_tree_option<Options>),
                "rogue: unknown RogueTree option; expected rogue::tree<A>, rogue::nearest<S>, "
                "rogue::propagator<P>, rogue::roadmap_metric<M>, rogue::roadmap_type<R> or "
                "rogue::improve<I>");
  using Algorithm = typename select_option<tree, dirt, Options...>::type;
  static_assert(std::is_same_v<Algorithm, dirt> || std::is_same_v<Algorithm, rrt>,
                "rogue: tree<A> takes rogue::dirt or rogue::rrt");
  using Nearest = typename select_option<nearest, kd_tree, Options...>::type;
  using Propagation = typename select_option<propagator, state_check, Options...>::type;
  using Map = typename select_option<
      roadmap_type,
      Roadmap<Config, typename select_option<roadmap_metric, WeightedMetric<N>, Options...>::type>,
      Options...>::type;
  static_assert(PlanningRoadmap<Map> && std::is_same_v<typename Map::ConfigType, Config>,
                "rogue: roadmap_type<R> takes a PlanningRoadmap over the problem's Config");
  using Metric = typename Map::MetricType;
  static_assert(
      std::is_same_v<Metric, typename select_option<roadmap_metric, Metric, Options...>::type>,
      "rogue: roadmap_metric<M> and roadmap_type<R> name different metrics");
  using Improver = typename select_option<improve, no_improvement, Options...>::type;
};

}  // namespace detail

/// Runtime knobs of RogueTree; the defaults are the paper's.
struct RogueTreeParams {
  /// How start and goal are connected: the rollout (control period, T_max, eps) and reach must
  /// be the roadmap's; RogueTree refuses a rollout that its roadmap's fingerprint contradicts.
  /// The control period is also how long each RoGuE expansion holds a controller decision.
  RoadmapBuildParams connection{};
  QueryConnect connect = QueryConnect::rollouts;
  /// lazy: the wavefront is settled as the tree asks (the same decisions, a cheaper preparation);
  /// eager: all of it during preparation.
  WavefrontMode wavefront = WavefrontMode::lazy;
  RandomExpansionParams random{};  ///< the random controls of a node's later expansions
  /// s; > 0: a node whose milestone leads straight to the goal hands the controller the goal for
  /// up to this long in one candidate (ControllerExpansionParams::goal_leg); 0: the paper's
  /// single decision. Worth it for small goal regions over the full state (docs/dynobench.md).
  double goal_leg = 0.0;
  /// s; > 0: every guided expansion runs the controller decision after decision toward its local
  /// goal, up to this long, until the guide names another (ControllerExpansionParams::leg): for
  /// controllers re-evaluated every step (decisions of one step); 0: one decision, the paper's.
  double leg = 0.0;
  DirtParams dirt{.blossom = 1, .pruning = false};
  RrtParams rrt{};
};

template <class ProblemT, class ControllerT, class... Options>
class RogueTree {
  using Config = typename ProblemT::Config;
  using Opts = detail::RogueTreeOptions<Config, Options...>;

 public:
  using S = typename ProblemT::SystemType;
  using Metric = typename Opts::Metric;
  using RoadmapType = typename Opts::Map;
  using Query = RoadmapQuery<Config, Metric, RoadmapType>;
  using Guide = WavefrontGuide<S, Metric, RoadmapType>;
  using ExpansionType = RogueExpansion<ControllerT, Guide>;
  using Propagation = typename Opts::Propagation;
  using ImproverType = typename Opts::Improver;
  template <template <class, class...> class Planner>
  using PlannerOver = Planner<ProblemT, expansion<ExpansionType>, nearest<typename Opts::Nearest>,
                              propagator<Propagation>, improve<ImproverType>>;
  using TreePlanner = std::conditional_t<std::is_same_v<typename Opts::Algorithm, dirt>,
                                         PlannerOver<Dirt>, PlannerOver<Rrt>>;
  using SolutionType = typename TreePlanner::SolutionType;
  static_assert(Controller<ControllerT, S>,
                "rogue: RogueTree's controller does not model rogue::Controller for the system");

  /// Prepares the query (connection and wavefront) and the tree. Throws std::invalid_argument
  /// for a bad problem (see Problem::check), a null or empty roadmap, or connection parameters
  /// that contradict the roadmap's fingerprint.
  RogueTree(ProblemT problem, ControllerT controller, std::shared_ptr<const RoadmapType> roadmap,
            RogueTreeParams params = {}, std::uint64_t seed = 1, ImproverType improver = {})
      : query_(prepare(problem, controller, std::move(roadmap), params)),
        planner_(make_planner(std::move(problem), std::move(controller), query_, params, seed,
                              std::move(improver))) {
    planner_.count_preparation(query_->seconds);
  }

  /// Grows the tree until the budget is spent; returns the best plan so far, re-propagated.
  /// The query's preparation is online time: the first call's wall-clock budget is charged with
  /// it, and the solution's stats.seconds and anytime record (time_to_first_solution) include it
  /// (stats.preparation_seconds says how much it was).
  SolutionType solve(const Budget& budget) { return planner_.solve(budget); }

  /// The prepared query: overlay, wavefront, connection costs, preparation time.
  const Query& query() const { return *query_; }
  const std::shared_ptr<const Query>& shared_query() const { return query_; }
  const TreePlanner& planner() const { return planner_; }
  const ProblemT& problem() const { return planner_.problem(); }
  const auto& nodes() const { return planner_.nodes(); }
  const PlannerStats& stats() const { return planner_.stats(); }
  const ExpansionType& expansion_strategy() const { return planner_.expansion_strategy(); }

 private:
  /// The fingerprint records how the roadmap's edges were made; a query connected differently
  /// would join it with edges of another kind.
  static void check_connection(const RoadmapType& roadmap, const RolloutParams& r) {
    const Fingerprint& fp = roadmap.fingerprint();
    auto same = [&](const char* key, double value) {
      const std::string* recorded = fp.find(key);
      if (recorded && *recorded != detail::format_double(value))
        throw std::invalid_argument(std::string("RogueTree: connection ") + key + " is " +
                                    detail::format_double(value) +
                                    " but the roadmap was built "
                                    "with " +
                                    *recorded);
    };
    same("eps", r.goal_radius);
    same("T_max", r.max_duration);
    same("control_period", r.control_period);
  }

  static std::shared_ptr<const Query> prepare(const ProblemT& problem,
                                              const ControllerT& controller,
                                              std::shared_ptr<const RoadmapType> roadmap,
                                              const RogueTreeParams& params) {
    problem.check();
    checked(params.goal_leg, kNonNegative, "RogueTreeParams.goal_leg");
    checked(params.leg, kNonNegative, "RogueTreeParams.leg");
    if (!roadmap || roadmap->empty())
      throw std::invalid_argument("RogueTree: the roadmap has no milestones");
    check_connection(*roadmap, params.connection.rollout);
    return prepare_query<Propagation>(std::move(roadmap), problem.system, problem.validity,
                                      controller, problem.start, problem.goal, params.connection,
                                      params.connect, params.wavefront);
  }

  static TreePlanner make_planner(ProblemT problem, ControllerT controller,
                                  const std::shared_ptr<const Query>& query,
                                  const RogueTreeParams& params, std::uint64_t seed,
                                  ImproverType improver) {
    Guide guide(problem.system, query);
    ExpansionType e(std::move(controller), std::move(guide),
                    {.control_period = params.connection.rollout.control_period,
                     .goal_leg = params.goal_leg,
                     .leg = params.leg},
                    params.random);
    if constexpr (std::is_same_v<typename Opts::Algorithm, dirt>)
      return TreePlanner(std::move(problem), params.dirt, std::move(e), seed, std::move(improver));
    else
      return TreePlanner(std::move(problem), params.rrt, std::move(e), seed, std::move(improver));
  }

  std::shared_ptr<const Query> query_;
  TreePlanner planner_;
};

}  // namespace rogue
