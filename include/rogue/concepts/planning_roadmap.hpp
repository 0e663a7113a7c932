#pragma once
/// \file
/// The PlanningRoadmap role: what a query and RoGuE-Tree read of a roadmap (roadmap/query.hpp,
/// roadmap/wavefront.hpp, rogue_tree.hpp), read-only, so that a roadmap built in memory and one
/// mapped from its file serve alike.
///
/// Refinement of RoadmapInRows. Notation: `r` a const PlanningRoadmap, `v` a milestone, `j` an
/// in-edge index of v, `q` a configuration. Associated types: `R::ConfigType` (a fixed-size
/// Eigen vector), `R::MetricType`. Valid expressions and semantics, besides RoadmapInRows':
/// - `r.empty()` -> bool: no milestones;
/// - `r.milestone(v)` -> const ConfigType&, valid as long as r;
/// - `r.metric()` -> const MetricType&: the metric of the nearest-milestone lookup and of the
///   query's rollouts;
/// - `r.nearest_milestone(q)` -> std::optional<Neighbor>: the milestone of smallest (distance,
///   id) under the metric, distance = metric.distance; nullopt when empty. O(log n) expected;
/// - `r.in_degree(v)` -> std::size_t and `r.in_edge(v, j)` -> InEdge for j < in_degree(v): the
///   edges into v, by source, then in each source's out-edge order (the order in which the
///   wavefront relaxes them, so that every model gives the same wavefront, ties included).
/// Models: Roadmap (roadmap/roadmap.hpp: Boost's CSR graph and a KdTree, what builds make),
/// MappedRoadmap (roadmap/mapped_roadmap.hpp: a version-5 file's arrays where they lie).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <cstddef>
#include <optional>

#include "rogue/concepts/nearest_neighbors.hpp"
#include "rogue/concepts/roadmap_in_rows.hpp"

namespace rogue {

/// One in-edge of a milestone: its source and the rollout's duration in seconds.
struct InEdge {
  std::size_t source = 0;
  double duration = 0.0;
};

template <class R>
concept PlanningRoadmap = RoadmapInRows<R> &&
    requires(const R& r, std::size_t v, const typename R::ConfigType& q) {
  typename R::MetricType;
  { r.empty() } -> std::convertible_to<bool>;
  { r.milestone(v) } -> std::convertible_to<const typename R::ConfigType&>;
  { r.metric() } -> std::convertible_to<const typename R::MetricType&>;
  { r.nearest_milestone(q) } -> std::convertible_to<std::optional<Neighbor>>;
  { r.in_degree(v) } -> std::convertible_to<std::size_t>;
  { r.in_edge(v, v) } -> std::convertible_to<InEdge>;
};

}  // namespace rogue
