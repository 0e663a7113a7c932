#pragma once
/// \file
/// Updating a grid roadmap when the map changes (obstacles added, moved or removed), redoing
/// only the rollouts the change can affect.
///
/// Why it is exact: an edge's rollout starts at rest at its source milestone p_i and lasts at
/// most T_max, so the robot's position stays within max_travel_from_rest(system, T_max) of p_i
/// (max_speed * T_max without the system's own bound) and its footprint
/// within that plus the footprint's bounding radius (`margin`): if no changed box comes that
/// close, every rollout from i sees the same world step for step and ends the same way. The
/// targets a source tries are the milestones within the reach radius of p_i (reach_radius()), and
/// a milestone that appeared or disappeared lies within `margin` of a changed box. So a source
/// farther than max(that travel, reach radius) + margin from every changed box tries the
/// same targets with the same rollouts, and keeps its out-edges; the others are redone.
/// update_roadmap therefore returns the milestones, the edges (in the same order) and the
/// fingerprint that build_roadmap gives in the new world (update_roadmap_rows the same in rows,
/// which save_roadmap writes to a file without building the graph); only
/// the statistics differ: rollouts, dynamics_steps and controller_calls count the update's own
/// work (which is the point). The controller must be deterministic, as for build_roadmap, and
/// the world's bounds must stay the same (they are not boxes: build afresh when they change).
/// With propagator<swept_check>, add the sweep resolution to the margin.
///
/// Costs: a source near a change is redone whole (all its targets), so a change redoes the
/// sources within about (reach radius + margin) of it: a small share of a large world's.
///
/// changed_boxes(before, after) gives the boxes to pass for two obstacle lists: those in one list
/// and not the other (a moved box is both its old and its new place).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "rogue/environment/geometry.hpp"
#include "rogue/roadmap/builder.hpp"

namespace rogue {

/// The boxes that are in one list and not in the other (compared exactly, as multisets): the
/// places where two worlds can differ.
inline std::vector<Box> changed_boxes(const std::vector<Box>& before,
                                      const std::vector<Box>& after) {
  auto key = [](const Box& b) {
    return std::vector<double>{b.center.x(), b.center.y(), b.size.x(), b.size.y()};
  };
  auto less = [&](const Box& a, const Box& b) { return key(a) < key(b); };
  std::vector<Box> a = before, b = after, out;
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out),
                                less);
  return out;
}

namespace detail {

inline double distance_to_box(double x, double y, const Box& b) {
  const Eigen::Vector2d lo = b.lo(), hi = b.hi();
  const double dx = std::max({lo.x() - x, 0.0, x - hi.x()});
  const double dy = std::max({lo.y() - y, 0.0, y - hi.y()});
  return std::hypot(dx, dy);
}

}  // namespace detail

/// An update's result before it becomes a graph, in rows (RoadmapInRows): the new world's
/// milestones; each milestone's out-edges, found again for the sources near a change and read
/// from the old roadmap (renumbered) for the others; the statistics and the fingerprint. A large
/// roadmap's update is mostly memory (a 200 m warehouse's graph is 260 MB, its rollouts after a
/// rack a fraction of a second), so save_roadmap writes this straight to a file, and to_roadmap()
/// builds the graph only when one is wanted. It reads the old roadmap, which must outlive it.
template <class Old, class Metric>
class UpdatedRoadmapRows {
 public:
  using Config = std::decay_t<decltype(std::declval<const Old&>().milestone(0))>;
  static constexpr int dimension = Old::dimension;

  std::size_t num_milestones() const { return p_.milestones.num_milestones(); }
  const Config& milestone(std::size_t v) const { return p_.milestones.milestone(v); }
  std::size_t num_edges() const { return static_cast<std::size_t>(p_.stats.edges); }
  std::size_t out_degree(std::size_t v) const {
    return p_.row_of[v] != kKept ? p_.rows[p_.row_of[v]].size()
                                 : old_->out_degree(p_.old_of_new[v]);
  }
  OutEdge out_edge(std::size_t v, std::size_t j) const {
    if (p_.row_of[v] != kKept) return p_.rows[p_.row_of[v]][j];
    const OutEdge e = old_->out_edge(p_.old_of_new[v], j);
    return {p_.new_of_old[e.target], e.duration};
  }
  /// Of the new roadmap; rollouts, dynamics_steps and controller_calls count the update's own.
  const RoadmapStats& stats() const { return p_.stats; }
  const Fingerprint& fingerprint() const { return p_.fingerprint; }
  Fingerprint& fingerprint() { return p_.fingerprint; }
  std::size_t sources_redone() const { return p_.sources_redone; }  ///< rollouts run again
  std::size_t sources_kept() const { return num_milestones() - p_.sources_redone; }

  /// The updated roadmap, looked up with the update's metric.
  Roadmap<Config, Metric> to_roadmap() const {
    return roadmap_from_rows<Metric>(*this, p_.milestones.metric());
  }

  /// What update_roadmap_rows found, which this reads.
  struct Parts {
    explicit Parts(Roadmap<Config, Metric> m) : milestones(std::move(m)) {}
    Roadmap<Config, Metric> milestones;  // the new milestones, without edges
    std::vector<std::size_t> old_of_new, new_of_old;
    std::vector<std::vector<OutEdge>> rows;  // the redone sources' out-edges
    std::vector<std::size_t> row_of;         // per milestone: its row in rows, or kKept
    std::size_t sources_redone = 0;
    RoadmapStats stats;
    Fingerprint fingerprint;
  };
  static constexpr std::size_t kKept = std::numeric_limits<std::size_t>::max();
  UpdatedRoadmapRows(const Old& old, Parts parts) : old_(&old), p_(std::move(parts)) {}

 private:
  const Old* old_;
  Parts p_;
};

/// The roadmap build_roadmap(system, validity, controller, metric, grid, params, extra_milestones)
/// would make, in rows, from `old` (built by that call in the world before the change: a Roadmap,
/// or the RoadmapRows of its file, load_roadmap_rows) and the boxes where the worlds differ
/// (`changed`, e.g. changed_boxes). `validity` is the new world's; `margin` bounds how far the
/// robot's footprint reaches from its position (its bounding radius,
/// Footprint::bounding_radius()). Throws std::invalid_argument when `old` was not built with this
/// metric, grid, these parameters and extra milestones (its fingerprint says), for a sharded
/// `params`, a thinned roadmap (sparsify_roadmap), or a margin that is not finite and >= 0;
/// BuildCancelled when cancelled.
template <class Propagation = state_check, RoadmapInRows Old, System S,
          ValidityChecker<StateOf<S>> V, Controller<S> C,
          AxisDecomposableDistance<ConfigOf<S>> Metric>
UpdatedRoadmapRows<Old, Metric> update_roadmap_rows(
    const Old& old, const S& system, const V& validity, const C& controller, const Metric& metric,
    const MilestoneGrid<ConfigOf<S>>& grid, const std::vector<Box>& changed, double margin,
    const RoadmapBuildParams& params = {}, const std::vector<ConfigOf<S>>& extra_milestones = {}) {
  using Config = ConfigOf<S>;
  static_assert(std::is_same_v<typename UpdatedRoadmapRows<Old, Metric>::Config, Config>);
  checked(margin, kNonNegative, "update_roadmap: margin");
  if (params.shard.count != 1)
    throw std::invalid_argument("update_roadmap: a sharded update is not supported");
  if (old.fingerprint().find("sparse_stretch"))
    throw std::invalid_argument(
        "update_roadmap: the roadmap was thinned (sparsify_roadmap): update the dense roadmap, "
        "then thin the result");
  const Fingerprint expected = roadmap_fingerprint(system, metric, grid, params, extra_milestones);
  for (const auto& [key, value] : expected.entries()) {
    const std::string* had = old.fingerprint().find(key);
    if (!had || *had != value)
      throw std::invalid_argument(
          "update_roadmap: the roadmap was not built with these settings: " + key + " is " +
          (had ? *had : std::string("missing")) + ", expected " + value);
  }
  detail::require_valid_milestones(system, validity, extra_milestones, "extra milestone");

  // The new world's milestones, and each one's id in the old roadmap (npos: new).
  constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
  const std::size_t old_grid = old.num_milestones() - extra_milestones.size();
  using Out = UpdatedRoadmapRows<Old, Metric>;
  typename Out::Parts out{Roadmap<Config, Metric>(metric)};
  out.new_of_old.assign(old.num_milestones(), npos);
  std::uint64_t rejected = 0;
  std::size_t p = 0;
  for (const Config& q : grid_configurations(grid)) {
    const bool was = p < old_grid && old.milestone(p) == q;
    if (validity.is_valid(system.from_config(q))) {
      if (was) out.new_of_old[p] = out.old_of_new.size();
      out.old_of_new.push_back(was ? p : npos);
      out.milestones.add_milestone(q);
    } else {
      ++rejected;
    }
    p += was;
  }
  if (p != old_grid)
    throw std::invalid_argument("update_roadmap: the roadmap's milestones are not this grid's");
  for (std::size_t k = 0; k < extra_milestones.size(); ++k) {
    out.new_of_old[old_grid + k] = out.old_of_new.size();
    out.old_of_new.push_back(old_grid + k);
    out.milestones.add_milestone(extra_milestones[k]);
  }

  // Sources that a change can reach are redone; the others keep their (renumbered) edges.
  const double motion =
      max_travel_from_rest(system, detail::rollout_seconds(system, params.rollout));
  const double reach =
      (std::max(motion, reach_radius(system, metric, params)) + margin) * (1.0 + 1e-9);
  const std::size_t n = out.milestones.num_milestones();
  std::vector<std::size_t> redo;
  std::uint64_t kept_edges = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Config& q = out.milestones.milestone(i);
    const bool near_change = std::any_of(changed.begin(), changed.end(), [&](const Box& b) {
      return detail::distance_to_box(q[0], q[1], b) <= reach;
    });
    if (near_change || out.old_of_new[i] == npos) {
      redo.push_back(i);
      continue;
    }
    const std::size_t was = out.old_of_new[i], degree = old.out_degree(was);
    for (std::size_t j = 0; j < degree; ++j)
      if (out.new_of_old[old.out_edge(was, j).target] == npos)
        // a milestone gone although no changed box is within margin of it
        throw std::invalid_argument(
            "update_roadmap: milestone " + std::to_string(i) +
            ", far from every change, had an edge to a milestone that is gone: is the margin "
            "at least the footprint's bounding radius?");
    kept_edges += degree;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::vector<OutEdge>> found;
  const QueryConnection cost = detail::find_out_edges<Propagation>(out.milestones, system, validity,
                                                                   controller, params, redo, found);
  out.row_of.assign(n, Out::kKept);
  out.rows.resize(redo.size());
  std::uint64_t found_edges = 0;
  for (std::size_t k = 0; k < redo.size(); ++k) {
    out.rows[k] = std::move(found[redo[k]]);
    out.row_of[redo[k]] = k;
    found_edges += out.rows[k].size();
  }
  out.sources_redone = redo.size();
  RoadmapStats& st = out.stats;
  st.milestones = n;
  st.rejected_milestones = rejected;
  st.edges = kept_edges + found_edges;
  st.rollouts = cost.rollouts;
  st.dynamics_steps = cost.dynamics_steps;
  st.controller_calls = cost.controller_calls;
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.fingerprint = expected;
  return Out(old, std::move(out));
}

/// The result would read a temporary roadmap that dies with the call: keep `old` alive.
template <class Propagation = state_check, RoadmapInRows Old, System S,
          ValidityChecker<StateOf<S>> V, Controller<S> C,
          AxisDecomposableDistance<ConfigOf<S>> Metric>
UpdatedRoadmapRows<Old, Metric> update_roadmap_rows(
    const Old&& old, const S& system, const V& validity, const C& controller, const Metric& metric,
    const MilestoneGrid<ConfigOf<S>>& grid, const std::vector<Box>& changed, double margin,
    const RoadmapBuildParams& params = {},
    const std::vector<ConfigOf<S>>& extra_milestones = {}) = delete;

/// What update_roadmap returns: the updated roadmap and how much of it was redone.
template <class Config, class Metric>
struct RoadmapUpdate {
  Roadmap<Config, Metric> roadmap;
  std::size_t sources_redone = 0;  ///< milestones whose rollouts were run again
  std::size_t sources_kept = 0;    ///< milestones whose out-edges were copied
};

/// update_roadmap_rows(old, ..., old.metric(), ...) as a Roadmap: the milestones, the edges (in
/// the same order) and the fingerprint build_roadmap gives in the new world; only the statistics
/// differ (they count the update's own rollouts). Throws like update_roadmap_rows.
template <class Propagation = state_check, System S, ValidityChecker<StateOf<S>> V, Controller<S> C,
          AxisDecomposableDistance<ConfigOf<S>> Metric>
RoadmapUpdate<ConfigOf<S>, Metric> update_roadmap(
    const Roadmap<ConfigOf<S>, Metric>& old, const S& system, const V& validity,
    const C& controller, const MilestoneGrid<ConfigOf<S>>& grid, const std::vector<Box>& changed,
    double margin, const RoadmapBuildParams& params = {},
    const std::vector<ConfigOf<S>>& extra_milestones = {}) {
  const auto rows =
      update_roadmap_rows<Propagation>(old, system, validity, controller, old.metric(), grid,
                                       changed, margin, params, extra_milestones);
  return {rows.to_roadmap(), rows.sources_redone(), rows.sources_kept()};
}

}  // namespace rogue
