#pragma once
/// \file
/// One query over a shared roadmap (RoGuE-Tree, step 3 of DESIGN.md section 1): its start and
/// goal added to an overlay, the wavefront toward the goal, and the guide that hands the RoGuE
/// expansion its local goals.
///
/// Query connection (RoGuE-Tree, step 3): connect_goal adds qG to a QueryGraph overlay with edges
/// from the roadmap milestones whose rollouts reach it; connect_start adds M(x0) with edges to the
/// milestones (roadmap and overlay) that rollouts from the real start state x0 reach. The roadmap
/// is never modified (see QueryGraph in roadmap.hpp); the wavefront (LazyWavefront or
/// compute_wavefront over roadmap and overlay) takes the overlay into account. Both run on the
/// calling thread: a query tries only the few hundred milestones within the reach radius of one
/// configuration. Connect the goal first: connect_start also tries the overlay's goal (a direct
/// start -> goal edge). The cheaper alternative is stand_in_milestone: the nearest roadmap
/// milestone stands in for start or goal.
///
/// Ownership: a RoadmapQuery holds the roadmap by shared_ptr to const and owns its overlay and
/// wavefront (whose lazy search refers to the roadmap the query holds); a WavefrontGuide holds the
/// query by shared_ptr to const. Nothing refers to data the caller must keep alive, copies of a
/// guide share one query read-only, and any number of queries (on any threads) share one roadmap.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <chrono>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "rogue/concepts/planning_roadmap.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/roadmap/roadmap.hpp"
#include "rogue/roadmap/wavefront.hpp"

namespace rogue {

/// Adds qG to `overlay` with an edge from every roadmap milestone whose rollout (from rest at the
/// milestone, same controller, rollout parameters and metric as the build) reaches B(qG, eps)
/// without collision; the roadmap is not modified. Only milestones within the reach radius of qG
/// are tried. Returns the new vertex and the cost.
template <class Propagation = state_check, System S, ValidityChecker<StateOf<S>> V, Controller<S> C,
          PlanningRoadmap Map>
QueryConnection connect_goal(const Map& roadmap, QueryGraph<ConfigOf<S>>& overlay, const S& system,
                             const V& validity, C& controller, const ConfigOf<S>& goal,
                             const RoadmapBuildParams& params = {}) {
  if (overlay.base_milestones() != roadmap.num_milestones())
    throw std::invalid_argument("connect_goal: the overlay was made for another roadmap");
  QueryConnection c;
  c.vertex = overlay.add_milestone(goal);
  const double radius = reach_radius(system, roadmap.metric(), params);
  const double radius2 = radius * radius;
  typename Propagation::template type<S, V> propagator(system, validity);
  for (std::size_t i = 0; i < roadmap.num_milestones(); ++i) {
    const auto& qi = roadmap.milestone(i);
    if (!(detail::squared_position_distance(qi, goal) <= radius2)) continue;
    if (const auto d = detail::try_edge(propagator, controller, system.from_config(qi), goal,
                                        roadmap.metric(), params.rollout, c)) {
      overlay.add_edge(i, c.vertex, *d);
      ++c.edges;
    }
  }
  return c;
}

/// Adds M(x0) to `overlay` with an edge to every milestone (roadmap milestones, then the overlay's
/// own, e.g. a goal added before) whose ball B(q, eps) a rollout from the real start state x0
/// reaches without collision; the roadmap is not modified. x0 need not be at rest: the reach
/// radius bounds any motion. Returns the new vertex and the cost.
template <class Propagation = state_check, System S, ValidityChecker<StateOf<S>> V, Controller<S> C,
          PlanningRoadmap Map>
QueryConnection connect_start(const Map& roadmap, QueryGraph<ConfigOf<S>>& overlay, const S& system,
                              const V& validity, C& controller, const StateOf<S>& x0,
                              const RoadmapBuildParams& params = {}) {
  if (overlay.base_milestones() != roadmap.num_milestones())
    throw std::invalid_argument("connect_start: the overlay was made for another roadmap");
  QueryConnection c;
  const ConfigOf<S> q0 = system.to_config(x0);
  c.vertex = overlay.add_milestone(q0);
  // x0 may be moving: its bound is max_speed x T, not the travel from rest.
  double radius = reach_radius(system, roadmap.metric(), params);
  if (!(params.reach_radius > 0))
    radius = detail::reach_from_travel(
        roadmap.metric(), params,
        static_cast<double>(system.max_speed()) * detail::rollout_seconds(system, params.rollout));
  const double radius2 = radius * radius;
  typename Propagation::template type<S, V> propagator(system, validity);
  for (std::size_t j = 0; j < c.vertex; ++j) {
    const auto& qj = milestone(roadmap, overlay, j);
    if (!(detail::squared_position_distance(q0, qj) <= radius2)) continue;
    if (const auto d =
            detail::try_edge(propagator, controller, x0, qj, roadmap.metric(), params.rollout, c)) {
      overlay.add_edge(c.vertex, j, *d);
      ++c.edges;
    }
  }
  return c;
}

/// The "nearest milestone as stand-in" alternative to connect_start and connect_goal: the
/// roadmap milestone nearest to q under the roadmap's metric answers for q (no rollouts, no
/// overlay; the wavefront is then computed from the goal's stand-in, so the roadmap leads to within
/// the grid resolution of qG rather than into its eps-ball). Throws std::invalid_argument when the
/// roadmap is empty.
template <PlanningRoadmap Map>
std::size_t stand_in_milestone(const Map& roadmap, const typename Map::ConfigType& q) {
  const auto n = roadmap.nearest_milestone(q);
  if (!n) throw std::invalid_argument("stand_in_milestone: the roadmap is empty");
  return n->id;
}

/// How a query's start and goal join the roadmap.
enum class QueryConnect {
  rollouts,  ///< connect_goal and connect_start: controller rollouts, as roadmap edges are made
  stand_in,  ///< the nearest roadmap milestones stand in for start and goal (no rollouts)
};

/// When a query's wavefront is computed.
enum class WavefrontMode {
  /// As the search asks (LazyWavefront): preparation costs what a near query needs. The default:
  /// the answers, hence the tree's decisions, are the eager one's.
  lazy,
  eager,  ///< all of it during preparation (compute_wavefront), as before the lazy one
};

/// A query prepared over a shared roadmap: a Roadmap, or any PlanningRoadmap `Map` (a
/// MappedRoadmap) of the same configurations and metric.
template <class Config, class Metric, PlanningRoadmap Map = Roadmap<Config, Metric>>
struct RoadmapQuery {
  using RoadmapType = Map;
  std::shared_ptr<const Map> roadmap;
  QueryGraph<Config> overlay;
  /// Over roadmap + overlay, toward goal.vertex; settled as it is asked about (wavefront.hpp),
  /// or all of it already (WavefrontMode::eager, or a Wavefront assigned to it).
  LazyWavefront<Config> wavefront;
  QueryConnection start;  ///< start.vertex: the start's milestone (overlay, or its stand-in)
  QueryConnection goal;   ///< goal.vertex: the goal's milestone
  double seconds = 0.0;   ///< wall-clock time of the connection and the wavefront's preparation
  /// Of which the wavefront: all of it when eager; when lazy only its set-up, the rest is done
  /// during the search (and counted in the search's time).
  double wavefront_seconds = 0.0;

  /// The configuration of milestone v of roadmap + overlay.
  const Config& milestone(std::size_t v) const { return rogue::milestone(*roadmap, overlay, v); }
  /// The roadmap's cost-to-go from the start's milestone, s (infinity: the roadmap has no path).
  double start_cost_to_go() const { return wavefront.cost_to_go(start.vertex); }
};

/// Connects `start` and `goal` to `roadmap` (goal first, so that one rollout from the start may
/// reach the goal directly) and sets up the wavefront (computes it, when `wavefront` is eager).
/// The rollouts use `params` (eps, T_max,
/// control period, reach), which should be the roadmap build's. Throws std::invalid_argument for a
/// null or empty roadmap.
template <class Propagation = state_check, System S, ValidityChecker<StateOf<S>> V, Controller<S> C,
          PlanningRoadmap Map>
std::shared_ptr<const RoadmapQuery<ConfigOf<S>, typename Map::MetricType, Map>> prepare_query(
    std::shared_ptr<const Map> roadmap, const S& system, const V& validity, C controller,
    const StateOf<S>& start, const ConfigOf<S>& goal, RoadmapBuildParams params = {},
    QueryConnect how = QueryConnect::rollouts, WavefrontMode wavefront = WavefrontMode::lazy) {
  static_assert(std::is_same_v<typename Map::ConfigType, ConfigOf<S>>,
                "rogue: prepare_query over a roadmap of another system's configurations");
  if (!roadmap || roadmap->empty())
    throw std::invalid_argument("prepare_query: the roadmap has no milestones");
  const auto t0 = std::chrono::steady_clock::now();
  auto q = std::make_shared<RoadmapQuery<ConfigOf<S>, typename Map::MetricType, Map>>();
  q->roadmap = std::move(roadmap);
  q->overlay = QueryGraph<ConfigOf<S>>(*q->roadmap);
  params.progress = nullptr;
  params.on_progress = nullptr;
  if (how == QueryConnect::rollouts) {
    q->goal = connect_goal<Propagation>(*q->roadmap, q->overlay, system, validity, controller, goal,
                                        params);
    q->start = connect_start<Propagation>(*q->roadmap, q->overlay, system, validity, controller,
                                          start, params);
  } else {
    q->goal.vertex = stand_in_milestone(*q->roadmap, goal);
    q->start.vertex = stand_in_milestone(*q->roadmap, system.to_config(start));
  }
  const auto t1 = std::chrono::steady_clock::now();
  q->wavefront = LazyWavefront<ConfigOf<S>>(*q->roadmap, q->overlay, q->goal.vertex);
  if (wavefront == WavefrontMode::eager) q->wavefront.settle_all();
  const auto t2 = std::chrono::steady_clock::now();
  q->seconds = std::chrono::duration<double>(t2 - t0).count();
  q->wavefront_seconds = std::chrono::duration<double>(t2 - t1).count();
  return q;
}

/// The guide RogueExpansion consults (it models RoadmapGuide of controller_expansions.hpp): for a
/// tree state x it finds the milestone nearest to M(x) in roadmap + overlay and answers with that
/// milestone's successor as the local goal (the goal milestone answers with itself) and with its
/// cost-to-go, settling the query's lazy wavefront as far as that milestone. Copies share the
/// query, read-only (the wavefront's search is guarded), so several planner threads may use one.
template <class S, class Metric, PlanningRoadmap Map = Roadmap<typename S::Config, Metric>>
class WavefrontGuide {
 public:
  using Config = typename S::Config;
  using Query = RoadmapQuery<Config, Metric, Map>;

  /// Throws std::invalid_argument for a null query or one whose wavefront is not over its roadmap
  /// and overlay.
  WavefrontGuide(S system, std::shared_ptr<const Query> query)
      : system_(std::move(system)), query_(std::move(query)) {
    if (!query_ || !query_->roadmap)
      throw std::invalid_argument("WavefrontGuide: no query (or a query without a roadmap)");
    if (query_->wavefront.size() != query_->overlay.num_vertices() ||
        query_->overlay.base_milestones() != query_->roadmap->num_milestones())
      throw std::invalid_argument(
          "WavefrontGuide: the wavefront was not computed over this roadmap and overlay");
  }

  /// The local goal for x: the nearest milestone's successor; nullopt where its cost-to-go is
  /// infinite.
  template <class State>
  std::optional<Config> local_goal(const State& x) const {
    const auto v = nearest(x);
    if (!v) return std::nullopt;
    const WavefrontEntry e = query_->wavefront.entry(*v);
    if (e.cost_to_go == std::numeric_limits<double>::infinity()) return std::nullopt;
    const std::size_t target = e.successor == Wavefront::none  // the goal: itself
                                   ? *v
                                   : static_cast<std::size_t>(e.successor);
    return query_->milestone(target);
  }
  /// The cost-to-go of x's nearest milestone, s; infinity where undefined.
  template <class State>
  double cost_to_go(const State& x) const {
    const auto v = nearest(x);
    return v ? query_->wavefront.cost_to_go(*v) : std::numeric_limits<double>::infinity();
  }
  /// The milestone nearest to M(x).
  template <class State>
  std::optional<std::size_t> nearest(const State& x) const {
    const auto n = nearest_milestone(*query_->roadmap, query_->overlay, system_.to_config(x));
    if (!n) return std::nullopt;
    return n->id;
  }
  const LazyWavefront<Config>& wavefront() const { return query_->wavefront; }
  const Query& query() const { return *query_; }
  const std::shared_ptr<const Query>& shared_query() const { return query_; }

 private:
  S system_;
  std::shared_ptr<const Query> query_;
};

}  // namespace rogue
