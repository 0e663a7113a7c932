#pragma once
/// \file
/// One query over a shared roadmap (RoGuE-Tree, step 3 of DESIGN.md section 1): its start and
/// goal added to an overlay, the wavefront toward the goal, and the guide that hands the RoGuE
/// expansion its local goals.
///
/// Ownership: a RoadmapQuery holds the roadmap by shared_ptr to const and owns its overlay and
/// wavefront; a WavefrontGuide holds the query by shared_ptr to const. Nothing refers to data the
/// caller must keep alive, copies of a guide share one query read-only, and any number of queries
/// (on any threads) share one roadmap.

#include <chrono>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "rogue/roadmap/builder.hpp"
#include "rogue/roadmap/roadmap.hpp"
#include "rogue/roadmap/wavefront.hpp"

namespace rogue {

/// How a query's start and goal join the roadmap.
enum class QueryConnect {
  rollouts,  ///< connect_goal and connect_start: controller rollouts, as roadmap edges are made
  stand_in,  ///< the nearest roadmap milestones stand in for start and goal (no rollouts)
};

/// A query prepared over a shared roadmap.
template <class Config, class Metric>
struct RoadmapQuery {
  std::shared_ptr<const Roadmap<Config, Metric>> roadmap;
  QueryGraph<Config> overlay;
  Wavefront wavefront;    ///< over roadmap + overlay, toward goal.vertex
  QueryConnection start;  ///< start.vertex: the start's milestone (overlay, or its stand-in)
  QueryConnection goal;   ///< goal.vertex: the goal's milestone
  double seconds = 0.0;   ///< wall-clock time of the connection and the wavefront

  /// The configuration of milestone v of roadmap + overlay.
  const Config& milestone(std::size_t v) const { return rogue::milestone(*roadmap, overlay, v); }
  /// The roadmap's cost-to-go from the start's milestone, s (infinity: the roadmap has no path).
  double start_cost_to_go() const { return wavefront.cost_to_go[start.vertex]; }
};

/// Connects `start` and `goal` to `roadmap` (goal first, so that one rollout from the start may
/// reach the goal directly) and computes the wavefront. The rollouts use `params` (eps, T_max,
/// control period, reach), which should be the roadmap build's. Throws std::invalid_argument for a
/// null or empty roadmap.
template <class Propagation = state_check, System S, ValidityChecker<StateOf<S>> V, Controller<S> C,
          class Metric>
std::shared_ptr<const RoadmapQuery<ConfigOf<S>, Metric>> prepare_query(
    std::shared_ptr<const Roadmap<ConfigOf<S>, Metric>> roadmap, const S& system, const V& validity,
    C controller, const StateOf<S>& start, const ConfigOf<S>& goal, RoadmapBuildParams params = {},
    QueryConnect how = QueryConnect::rollouts) {
  if (!roadmap || roadmap->empty())
    throw std::invalid_argument("prepare_query: the roadmap has no milestones");
  const auto t0 = std::chrono::steady_clock::now();
  auto q = std::make_shared<RoadmapQuery<ConfigOf<S>, Metric>>();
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
  q->wavefront = compute_wavefront(*q->roadmap, q->overlay, q->goal.vertex);
  q->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return q;
}

/// The guide RogueExpansion consults (it models RoadmapGuide of controller_expansions.hpp): for a
/// tree state x it finds the milestone nearest to M(x) in roadmap + overlay and answers with that
/// milestone's successor as the local goal (the goal milestone answers with itself) and with its
/// cost-to-go. Copies share the query, read-only, so several planner threads may use one.
template <class S, class Metric>
class WavefrontGuide {
 public:
  using Config = typename S::Config;
  using Query = RoadmapQuery<Config, Metric>;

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
    if (!v || !query_->wavefront.reachable(*v)) return std::nullopt;
    const std::size_t target = query_->wavefront.successor_of(*v).value_or(*v);  // goal: itself
    return query_->milestone(target);
  }
  /// The cost-to-go of x's nearest milestone, s; infinity where undefined.
  template <class State>
  double cost_to_go(const State& x) const {
    const auto v = nearest(x);
    return v ? query_->wavefront.cost_to_go[*v] : std::numeric_limits<double>::infinity();
  }
  /// The milestone nearest to M(x).
  template <class State>
  std::optional<std::size_t> nearest(const State& x) const {
    const auto n = nearest_milestone(*query_->roadmap, query_->overlay, system_.to_config(x));
    if (!n) return std::nullopt;
    return n->id;
  }
  const Wavefront& wavefront() const { return query_->wavefront; }
  const Query& query() const { return *query_; }
  const std::shared_ptr<const Query>& shared_query() const { return query_; }

 private:
  S system_;
  std::shared_ptr<const Query> query_;
};

}  // namespace rogue
