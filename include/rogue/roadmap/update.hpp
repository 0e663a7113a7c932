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
/// fingerprint that build_roadmap gives in the new world; only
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

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/graph/compressed_sparse_row_graph.hpp>

#include "rogue/environment/geometry.hpp"
#include "rogue/roadmap/builder.hpp"

namespace rogue {

/// What update_roadmap returns: the updated roadmap and how much of it was redone.
template <class Config, class Metric>
struct RoadmapUpdate {
  Roadmap<Config, Metric> roadmap;
  std::size_t sources_redone = 0;  ///< milestones whose rollouts were run again
  std::size_t sources_kept = 0;    ///< milestones whose out-edges were copied
};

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

/// The roadmap build_roadmap(system, validity, controller, old.metric(), grid, params,
/// extra_milestones) would make, from `old` (built by that call in the world before the change)
/// and the boxes where the worlds differ (`changed`, e.g. changed_boxes). `validity` is the new
/// world's; `margin` bounds how far the robot's footprint reaches from its position (its bounding
/// radius, Footprint::bounding_radius()). Throws std::invalid_argument when `old` was not built
/// with this grid, these parameters and extra milestones (its fingerprint says), for a sharded
/// `params`, a thinned roadmap (sparsify_roadmap), or a margin that is not finite and >= 0;
/// BuildCancelled when cancelled.
template <class Propagation = state_check, System S, ValidityChecker<StateOf<S>> V, Controller<S> C,
          AxisDecomposableDistance<ConfigOf<S>> Metric>
RoadmapUpdate<ConfigOf<S>, Metric> update_roadmap(
    const Roadmap<ConfigOf<S>, Metric>& old, const S& system, const V& validity,
    const C& controller, const MilestoneGrid<ConfigOf<S>>& grid, const std::vector<Box>& changed,
    double margin, const RoadmapBuildParams& params = {},
    const std::vector<ConfigOf<S>>& extra_milestones = {}) {
  using Config = ConfigOf<S>;
  checked(margin, kNonNegative, "update_roadmap: margin");
  if (params.shard.count != 1)
    throw std::invalid_argument("update_roadmap: a sharded update is not supported");
  if (old.fingerprint().find("sparse_stretch"))
    throw std::invalid_argument(
        "update_roadmap: the roadmap was thinned (sparsify_roadmap): update the dense roadmap, "
        "then thin the result");
  const Fingerprint expected =
      roadmap_fingerprint(system, old.metric(), grid, params, extra_milestones);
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
  RoadmapUpdate<Config, Metric> out{Roadmap<Config, Metric>(old.metric())};
  Roadmap<Config, Metric>& roadmap = out.roadmap;
  std::vector<std::size_t> old_of_new, new_of_old(old.num_milestones(), npos);
  std::uint64_t rejected = 0;
  std::size_t p = 0;
  for (const Config& q : grid_configurations(grid)) {
    const bool was = p < old_grid && old.milestone(p) == q;
    if (validity.is_valid(system.from_config(q))) {
      if (was) new_of_old[p] = old_of_new.size();
      old_of_new.push_back(was ? p : npos);
      roadmap.add_milestone(q);
    } else {
      ++rejected;
    }
    p += was;
  }
  if (p != old_grid)
    throw std::invalid_argument("update_roadmap: the roadmap's milestones are not this grid's");
  for (std::size_t k = 0; k < extra_milestones.size(); ++k) {
    new_of_old[old_grid + k] = old_of_new.size();
    old_of_new.push_back(old_grid + k);
    roadmap.add_milestone(extra_milestones[k]);
  }

  // Sources that a change can reach are redone; the others keep their (renumbered) edges.
  const double motion =
      max_travel_from_rest(system, detail::rollout_seconds(system, params.rollout));
  const double reach =
      (std::max(motion, reach_radius(system, old.metric(), params)) + margin) * (1.0 + 1e-9);
  const std::size_t n = roadmap.num_milestones();
  std::vector<std::size_t> redo;
  std::vector<std::vector<detail::FoundEdge>> kept(n);
  const auto& g = old.graph();
  for (std::size_t i = 0; i < n; ++i) {
    const Config& q = roadmap.milestone(i);
    const bool near_change = std::any_of(changed.begin(), changed.end(), [&](const Box& b) {
      return detail::distance_to_box(q[0], q[1], b) <= reach;
    });
    if (near_change || old_of_new[i] == npos) {
      redo.push_back(i);
      continue;
    }
    for (auto [e, end] = boost::out_edges(old_of_new[i], g); e != end; ++e) {
      const std::size_t target = new_of_old[boost::target(*e, g)];
      if (target == npos)  // a milestone gone although no changed box is within margin of it
        throw std::invalid_argument(
            "update_roadmap: milestone " + std::to_string(i) +
            ", far from every change, had an edge to a milestone that is gone: is the margin "
            "at least the footprint's bounding radius?");
      kept[i].push_back({target, g[*e].duration});
    }
  }
  out.sources_redone = redo.size();
  out.sources_kept = n - redo.size();
  detail::connect_sources<Propagation>(roadmap, system, validity, controller, params, redo,
                                       std::move(kept));
  roadmap.stats().rejected_milestones = rejected;
  roadmap.fingerprint() = expected;
  return out;
}

}  // namespace rogue
