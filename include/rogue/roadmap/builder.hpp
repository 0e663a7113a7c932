#pragma once
/// \file
/// Building a Roadmap with Gaps from a controller, and connecting a query's start and goal to it.
///
/// build_roadmap (RoGuE, step 2 of DESIGN.md section 1):
/// - Milestones: a MilestoneGrid (milestone_grid.hpp, any number of axes), each configuration
///   kept only when `validity.is_valid(system.from_config(q))`, then the caller's extra milestones
///   (query starts and goals, say) in the order given; or an explicit list. Axes 0 and 1 are
///   positions: the reach radius that prunes pairs is measured in them.
/// - Edges: q_i -> q_j exists when the propagator's rollout (default state_check) from
///   `system.from_config(q_i)` toward q_j with the controller, RolloutParams{control_period,
///   max_duration = T_max, goal_radius = eps} and the metric reaches B(q_j, eps) without
///   collision; its duration is the rollout's. Only pairs within the reach radius are tried
///   (reach_radius()), and a rollout that can no longer arrive in time stops (try_edge).
/// - Threads: sources are shared out dynamically by parallel_for, each worker with its own
///   propagator and controller copy. Results are inserted source by source, targets ascending, so
///   the roadmap is identical for any thread count, provided the controller's output depends only
///   on (x, q) and its construction (true of every controller in rogue: no memory between calls).
/// - Progress goes to an ostream and/or a callback at most every `progress_interval`; a set
///   `*cancel` stops the build at the next rollout and build_roadmap throws BuildCancelled once
///   every thread has joined. A worker's exception stops the others and is rethrown the same way.
///
/// A query's start and goal join the roadmap the same way, by rollouts: connect_goal and
/// connect_start in roadmap/query.hpp.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "rogue/base/parallel_for.hpp"
#include "rogue/base/progress.hpp"
#include "rogue/base/steps.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/concepts/validity.hpp"
#include "rogue/nn/kd_tree.hpp"
#include "rogue/propagation/propagator.hpp"
#include "rogue/roadmap/milestone_grid.hpp"
#include "rogue/roadmap/roadmap.hpp"
#include "rogue/spaces/weighted_metric.hpp"

namespace rogue {

/// A snapshot of a running build, for progress reports.
struct BuildProgress {
  std::size_t done = 0;   ///< source milestones whose rollouts are all done
  std::size_t total = 0;  ///< source milestones
  std::uint64_t edges = 0;
  std::uint64_t rollouts = 0;
  double elapsed = 0.0;                                   ///< s
  double eta = std::numeric_limits<double>::quiet_NaN();  ///< s; NaN until a milestone is done
};

/// One part of a build shared out over processes: the sources i with i % count == index.
struct RoadmapShard {
  std::size_t index = 0;
  std::size_t count = 1;  ///< 1: the whole build
};

/// Runtime knobs of build_roadmap and of the query connection functions.
struct RoadmapBuildParams {
  /// control_period (1 s), max_duration = T_max (10 s), goal_radius = eps (0.5).
  RolloutParams rollout{};
  /// Position distance beyond which no pair is tried; <= 0 (the default) computes the exact
  /// bound of reach_radius(). A smaller value prunes edges that could exist (and is recorded in
  /// the fingerprint); a larger one only costs time. NaN is refused.
  double reach_radius = 0.0;
  /// Worker threads; 0: std::thread::hardware_concurrency(). Does not change the result.
  unsigned threads = 0;
  /// Where progress lines go (e.g. &std::cerr); nullptr: nowhere.
  std::ostream* progress = nullptr;
  /// Called with each progress snapshot, from the calling thread.
  std::function<void(const BuildProgress&)> on_progress{};
  /// Seconds between progress reports (at least 0.1).
  double progress_interval = 0.5;
  /// When set and it becomes true, the build stops and throws BuildCancelled.
  std::atomic<bool>* cancel = nullptr;
  /// Build only this shard's out-edges (every milestone is still there), e.g. one MPI rank's
  /// part (rogue/mpi/roadmap_build.hpp); merge_roadmap_shards (roadmap/shards.hpp) joins the
  /// parts into exactly the roadmap a whole build makes. Interleaved rather than in blocks, so
  /// that each part gets its share of the world's cluttered and open regions. Not in the
  /// fingerprint: the joined result does not depend on it.
  RoadmapShard shard{};
};

/// Thrown by build_roadmap when `*params.cancel` became true; no roadmap is returned.
class BuildCancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a connect_start or connect_goal call added and what it cost.
struct QueryConnection {
  std::size_t vertex = 0;  ///< the new overlay milestone
  std::size_t edges = 0;   ///< overlay edges added
  std::uint64_t rollouts = 0;
  std::uint64_t dynamics_steps = 0;
  std::uint64_t controller_calls = 0;
};

namespace detail {

template <class Config>
constexpr void check_planar_config() {
  static_assert(Config::RowsAtCompileTime >= 2,
                "rogue: roadmap building needs configurations whose axes 0 and 1 are a position");
}

template <class Config>
double squared_position_distance(const Config& a, const Config& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1];
  return dx * dx + dy * dy;
}

/// "3 0x..." : a count and a hash of the milestones, for the fingerprint.
template <class Config>
std::string describe_milestones(const std::vector<Config>& milestones) {
  Fnv1a h;
  for (const Config& q : milestones) h.add_vector(q);
  return std::to_string(milestones.size()) + " " + h.hex();
}

inline std::string describe_progress(const BuildProgress& p) {
  return "roadmap: " + progress_text(p.done, p.total, p.elapsed, "milestones") + ", " +
         std::to_string(p.edges) + " edges";
}

/// The metric's smaller position weight (1 for a metric without weights()): a configuration
/// distance below eps implies a position distance below eps / w.
template <class Metric>
double position_weight(const Metric& metric) {
  if constexpr (requires { metric.weights(); })
    return std::min(metric.weights()[0], metric.weights()[1]);
  else
    return 1.0;
}

/// T_max rounded to whole integration steps, as the rollout counts it.
template <class S>
double rollout_seconds(const S& system, const RolloutParams& p) {
  const double dt = system.time_step();
  return duration_steps(p.max_duration, dt, "RolloutParams.max_duration") * dt;
}

/// A reach bound from a travel bound: travel + eps / w, infinite for a zero position weight.
template <class Metric>
double reach_from_travel(const Metric& metric, const RoadmapBuildParams& params, double travel) {
  const double w = position_weight(metric);
  if (!(w > 0)) return std::numeric_limits<double>::infinity();
  return (travel + params.rollout.goal_radius / w) * (1.0 + 1e-9);  // rounding must not drop a pair
}

}  // namespace detail

/// The position distance beyond which a rollout from rest of at most T_max cannot reach
/// B(q_j, eps), so the builder does not try the pair. Why: within T = round(T_max / dt) steps the
/// position moves at most max_travel_from_rest(system, T) (the planar vehicles' speed and
/// acceleration bound, else max_speed() x T); the rollout ends with metric distance below eps,
/// whose position term alone is at least w |p - p_j| (w: the smaller position weight, 1 without
/// weights()), so |p_end - p_j| < eps / w, and |p_i - p_j| < travel + eps / w. A zero position
/// weight gives an infinite radius. A positive `params.reach_radius` overrides the bound. Every
/// build and query connection asks for it first: it refuses NaN and non-positive knobs.
template <System S, class Metric>
double reach_radius(const S& system, const Metric& metric, const RoadmapBuildParams& params) {
  params.rollout.validate("RoadmapBuildParams.rollout");
  // T_max in whole steps of this system, before any work (under one step or over 1e8 refused).
  duration_steps(params.rollout.max_duration, system.time_step(),
                 "RoadmapBuildParams.rollout.max_duration");
  checked(params.reach_radius, {.allow_infinity = true}, "RoadmapBuildParams.reach_radius");
  if (params.reach_radius > 0) return params.reach_radius;
  return detail::reach_from_travel(
      metric, params,
      max_travel_from_rest(system, detail::rollout_seconds(system, params.rollout)));
}

namespace detail {

template <class S, class Metric>
Fingerprint base_fingerprint(const S& system, const Metric& metric,
                             const RoadmapBuildParams& params) {
  Fingerprint fp;
  fp.set("system", std::string(std::string_view(system.name())));
  fp.set("time_step", static_cast<double>(system.time_step()));
  if (const auto m = describe_metric(metric)) fp.set("metric", *m);
  fp.set("eps", params.rollout.goal_radius);
  fp.set("T_max", params.rollout.max_duration);
  fp.set("control_period", params.rollout.control_period);
  if (params.reach_radius > 0) fp.set("reach_radius", params.reach_radius);
  return fp;
}

}  // namespace detail

/// The fingerprint build_roadmap records for a build from an explicit milestone list: system,
/// time_step, metric (when describable), eps, T_max, control_period, reach_radius (only when set
/// by hand) and milestones ("count hash"). Make load_roadmap's `expected` fingerprint with it,
/// then add your own keys (scenario, world, controller, system parameters).
template <System S, class Metric>
Fingerprint roadmap_fingerprint(const S& system, const Metric& metric,
                                const std::vector<ConfigOf<S>>& milestones,
                                const RoadmapBuildParams& params) {
  Fingerprint fp = detail::base_fingerprint(system, metric, params);
  fp.set("milestones", detail::describe_milestones(milestones));
  return fp;
}

/// The fingerprint build_roadmap records for a grid build: as above but, instead of
/// `milestones`, grid (MilestoneGrid::describe) and extra_milestones ("count hash").
template <System S, class Metric>
Fingerprint roadmap_fingerprint(const S& system, const Metric& metric,
                                const MilestoneGrid<ConfigOf<S>>& grid,
                                const RoadmapBuildParams& params,
                                const std::vector<ConfigOf<S>>& extra_milestones = {}) {
  Fingerprint fp = detail::base_fingerprint(system, metric, params);
  fp.set("grid", grid.describe());
  fp.set("extra_milestones", detail::describe_milestones(extra_milestones));
  return fp;
}

namespace detail {

/// The rollout that decides one edge. For a system with hard motion bounds (HasTravelBound) it
/// also stops, unreached, once it can no longer arrive in time: at position distance d from q
/// after k of N steps, arriving needs d - eps / w <= max_speed x (N - k) dt. That never drops an
/// edge, so the roadmap is the same; it saves the doomed rollouts' remaining steps.
template <class Prop, class C, class Metric, class State, class Config>
std::optional<double> try_edge(Prop& propagator, C& controller, const State& x, const Config& q,
                               const Metric& metric, const RolloutParams& p,
                               QueryConnection& cost) {
  const std::uint64_t steps_before = propagator.dynamics_steps();
  const auto& system = propagator.system();
  using S = std::decay_t<decltype(system)>;
  auto rollout = [&] {
    if constexpr (HasTravelBound<S>) {
      const double dt = system.time_step();
      const double w = position_weight(metric);
      const double steps = duration_steps(p.max_duration, dt, "RolloutParams.max_duration");
      const double speed_step = static_cast<double>(system.max_speed()) * dt;
      // A relative margin (and the eps / w slack) keeps rounding from stopping a rollout that
      // would arrive exactly at the bound.
      const double slack = w > 0 ? p.goal_radius / w : std::numeric_limits<double>::infinity();
      double k = 0;
      return propagator.rollout(x, controller, q, metric, p, [&](const State& y) {
        ++k;
        const auto c = system.to_config(y);
        const double d = std::sqrt(squared_position_distance(c, q));
        return d - slack > (steps - k) * speed_step * (1.0 + 1e-9) + 1e-9;
      });
    } else {
      return propagator.rollout(x, controller, q, metric, p);
    }
  };
  const auto r = rollout();
  ++cost.rollouts;
  cost.controller_calls += static_cast<std::uint64_t>(r.controller_calls);
  cost.dynamics_steps += propagator.dynamics_steps() - steps_before;
  if (r.valid && r.reached) return r.duration;
  return std::nullopt;
}

/// The out-edges of the milestones in `source_ids` to the targets within the reach radius, found
/// in parallel into found[i] (found is resized to a row per milestone, the sources' rows empty;
/// the roadmap's milestones are in place); returns what the rollouts cost. Progress goes to
/// params' reporters.
template <class Propagation, class S, class V, class C, class Metric>
QueryConnection find_out_edges(const Roadmap<ConfigOf<S>, Metric>& roadmap, const S& system,
                               const V& validity, const C& controller,
                               const RoadmapBuildParams& params,
                               const std::vector<std::size_t>& source_ids,
                               std::vector<std::vector<OutEdge>>& found) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = roadmap.num_milestones();
  const double radius = reach_radius(system, roadmap.metric(), params);
  const std::size_t sources = source_ids.size();
  found.resize(n);

  // Candidate targets come from a position-only tree: the reach bound is in position.
  KdTree<Eigen::Vector2d, EuclideanMetric<2>> positions;
  positions.reserve(n);
  for (std::size_t v = 0; v < n; ++v)
    positions.insert(Eigen::Vector2d(roadmap.milestone(v)[0], roadmap.milestone(v)[1]));

  std::atomic<std::uint64_t> edges{0}, rollouts{0};
  // Each worker: its own propagator and controller copy, and what its rollouts cost.
  struct Worker {
    typename Propagation::template type<S, V> propagator;
    C controller;
    QueryConnection cost;
    std::vector<Neighbor> near;
  };
  const bool reporting = params.progress || params.on_progress;
  auto report = [&](std::size_t done, double elapsed) {
    BuildProgress p{done, sources, edges.load(), rollouts.load(), elapsed};
    if (done > 0) p.eta = elapsed * static_cast<double>(sources - done) / static_cast<double>(done);
    if (params.progress) *params.progress << detail::describe_progress(p) << '\n' << std::flush;
    if (params.on_progress) params.on_progress(p);
  };
  ParallelOptions options{.threads = params.threads,
                          .cancel = params.cancel,
                          .progress_interval = std::max(0.1, params.progress_interval)};
  if (reporting)
    options.on_progress = [&](std::size_t done, std::size_t total, double elapsed) {
      if (done < total) report(done, elapsed);  // the final report follows below
    };
  auto result = parallel_for(
      sources, options,
      [&] {
        return Worker{{system, validity}, controller, {}, {}};
      },
      [&](Worker& w, std::size_t k, const ParallelStop& stop) {
        const std::size_t i = source_ids[k];
        const auto& qi = roadmap.milestone(i);
        const auto x = system.from_config(qi);
        positions.within(Eigen::Vector2d(qi[0], qi[1]), radius, w.near);
        std::sort(w.near.begin(), w.near.end(),
                  [](const Neighbor& a, const Neighbor& b) { return a.id < b.id; });
        const std::uint64_t rollouts_before = w.cost.rollouts;
        for (const Neighbor& nb : w.near) {
          if (nb.id == i) continue;
          if (stop.requested()) return;
          if (const auto d = try_edge(w.propagator, w.controller, x, roadmap.milestone(nb.id),
                                      roadmap.metric(), params.rollout, w.cost))
            found[i].push_back(OutEdge{nb.id, *d});
        }
        // The shared progress counters move once per source, not per rollout, so that the
        // workers do not fight over their cache line.
        rollouts += w.cost.rollouts - rollouts_before;
        edges += found[i].size();
      });
  if (result.cancelled || (params.cancel && params.cancel->load()))
    throw BuildCancelled("build_roadmap: cancelled after " + std::to_string(result.done) + " of " +
                         std::to_string(sources) + " milestones");
  QueryConnection cost;
  for (const Worker& w : result.locals) {
    cost.rollouts += w.cost.rollouts;
    cost.dynamics_steps += w.cost.dynamics_steps;
    cost.controller_calls += w.cost.controller_calls;
  }
  if (reporting)
    report(sources, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return cost;
}

/// Edges of every source milestone of the build's shard (all of them for a whole build).
template <class Propagation, class S, class V, class C, class Metric>
void connect_milestones(Roadmap<ConfigOf<S>, Metric>& roadmap, const S& system, const V& validity,
                        const C& controller, const RoadmapBuildParams& params) {
  const RoadmapShard shard = params.shard;
  if (shard.count == 0 || shard.index >= shard.count)
    throw std::invalid_argument("build_roadmap: shard " + std::to_string(shard.index) + " of " +
                                std::to_string(shard.count) + ", expected index < count");
  std::vector<std::size_t> sources;
  for (std::size_t i = shard.index; i < roadmap.num_milestones(); i += shard.count)
    sources.push_back(i);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::vector<OutEdge>> found;
  const QueryConnection cost =
      find_out_edges<Propagation>(roadmap, system, validity, controller, params, sources, found);
  roadmap.assign_rows([&](std::size_t v) { return found[v].size(); },
                      [&](std::size_t v, std::size_t j) { return found[v][j]; });
  RoadmapStats& st = roadmap.stats();
  st.milestones = roadmap.num_milestones();
  st.edges = roadmap.num_edges();
  st.rollouts = cost.rollouts;
  st.dynamics_steps = cost.dynamics_steps;
  st.controller_calls = cost.controller_calls;
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class S, class V, class Config>
void require_valid_milestones(const S& system, const V& validity,
                              const std::vector<Config>& milestones, const char* what) {
  for (std::size_t i = 0; i < milestones.size(); ++i) {
    if (!all_finite(milestones[i]))
      throw std::invalid_argument(std::string("build_roadmap: ") + what + " " + std::to_string(i) +
                                  " " + format_values(milestones[i]) + " is not finite");
    if (!validity.is_valid(system.from_config(milestones[i])))
      throw std::invalid_argument(std::string("build_roadmap: ") + what + " " + std::to_string(i) +
                                  " " + format_values(milestones[i]) + " is in collision");
  }
}

}  // namespace detail

/// Builds the roadmap over the given milestones, in that order (milestone i is vertex i). Every
/// milestone must be valid at rest; throws std::invalid_argument naming the first that is not.
/// Throws BuildCancelled when cancelled. The fingerprint is roadmap_fingerprint(system, metric,
/// milestones, params).
template <class Propagation = state_check, System S, ValidityChecker<StateOf<S>> V, Controller<S> C,
          AxisDecomposableDistance<ConfigOf<S>> Metric>
Roadmap<ConfigOf<S>, Metric> build_roadmap(const S& system, const V& validity, const C& controller,
                                           const Metric& metric,
                                           const std::vector<ConfigOf<S>>& milestones,
                                           const RoadmapBuildParams& params = {}) {
  detail::check_planar_config<ConfigOf<S>>();
  detail::require_valid_milestones(system, validity, milestones, "milestone");
  Roadmap<ConfigOf<S>, Metric> roadmap(metric);
  for (const auto& q : milestones) roadmap.add_milestone(q);
  detail::connect_milestones<Propagation>(roadmap, system, validity, controller, params);
  roadmap.fingerprint() = roadmap_fingerprint(system, metric, milestones, params);
  return roadmap;
}

/// Builds the roadmap over the valid configurations of `grid` (in grid_configurations order)
/// followed by `extra_milestones` (which must be valid; throws std::invalid_argument otherwise),
/// so extra milestone k is vertex num_milestones() - extra_milestones.size() + k. Throws
/// BuildCancelled when cancelled. The fingerprint is roadmap_fingerprint(system, metric, grid,
/// params, extra_milestones); stats().rejected_milestones counts the grid points in collision.
template <class Propagation = state_check, System S, ValidityChecker<StateOf<S>> V, Controller<S> C,
          AxisDecomposableDistance<ConfigOf<S>> Metric>
Roadmap<ConfigOf<S>, Metric> build_roadmap(const S& system, const V& validity, const C& controller,
                                           const Metric& metric,
                                           const MilestoneGrid<ConfigOf<S>>& grid,
                                           const RoadmapBuildParams& params = {},
                                           const std::vector<ConfigOf<S>>& extra_milestones = {}) {
  detail::require_valid_milestones(system, validity, extra_milestones, "extra milestone");
  Roadmap<ConfigOf<S>, Metric> roadmap(metric);
  std::uint64_t rejected = 0;
  for (const auto& q : grid_configurations(grid)) {
    if (validity.is_valid(system.from_config(q)))
      roadmap.add_milestone(q);
    else
      ++rejected;
  }
  for (const auto& q : extra_milestones) roadmap.add_milestone(q);
  detail::connect_milestones<Propagation>(roadmap, system, validity, controller, params);
  roadmap.stats().rejected_milestones = rejected;
  roadmap.fingerprint() = roadmap_fingerprint(system, metric, grid, params, extra_milestones);
  return roadmap;
}

}  // namespace rogue
