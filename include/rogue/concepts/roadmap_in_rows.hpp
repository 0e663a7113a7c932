#pragma once
/// \file
/// The RoadmapInRows role: a roadmap read row by row, each milestone's out-edges in order, as a
/// file stores them (12 bytes an edge) and as the CSR graph is built from them.
///
/// Notation: `r` a const RoadmapInRows, `v` a milestone index, `j` an out-edge index of v.
/// Valid expressions and semantics:
/// - `R::dimension` -> int: the number of axes of a milestone;
/// - `r.num_milestones()`, `r.num_edges()` -> std::size_t;
/// - `r.milestone(v)[a]` -> double: axis a of milestone v;
/// - `r.out_degree(v)` -> std::size_t and `r.out_edge(v, j)` -> OutEdge for j < out_degree(v):
///   milestone v's out-edges, in the order they were added;
/// - `r.stats()` -> const RoadmapStats& (what building it cost) and `r.fingerprint()` -> const
///   Fingerprint& (how it was built): saved with it.
/// Models: Roadmap, RoadmapRows (a file's, read in place: roadmap_io.hpp), an update's result
/// (UpdatedRoadmapRows, update.hpp); save_roadmap writes any of them.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <cstddef>
#include <cstdint>

#include "rogue/base/fingerprint.hpp"

namespace rogue {

/// One out-edge of a milestone given in rows (Roadmap::assign_rows): its target and the
/// rollout's duration in seconds.
struct OutEdge {
  std::size_t target = 0;
  double duration = 0.0;
};

/// What building a roadmap cost. Filled by build_roadmap, saved and loaded with the roadmap.
struct RoadmapStats {
  std::uint64_t milestones = 0;           ///< milestones kept
  std::uint64_t rejected_milestones = 0;  ///< grid configurations in collision, not kept
  std::uint64_t edges = 0;                ///< edges found
  std::uint64_t rollouts = 0;             ///< controller rollouts tried
  std::uint64_t dynamics_steps = 0;       ///< calls to the dynamics over all rollouts
  std::uint64_t controller_calls = 0;     ///< controller queries over all rollouts
  double seconds = 0.0;                   ///< wall-clock build time
  friend bool operator==(const RoadmapStats&, const RoadmapStats&) = default;
};

template <class R>
concept RoadmapInRows = requires(const R& r, std::size_t v) {
  { R::dimension } -> std::convertible_to<int>;
  { r.num_milestones() } -> std::convertible_to<std::size_t>;
  { r.num_edges() } -> std::convertible_to<std::size_t>;
  { r.milestone(v)[0] } -> std::convertible_to<double>;
  { r.out_degree(v) } -> std::convertible_to<std::size_t>;
  { r.out_edge(v, v) } -> std::convertible_to<OutEdge>;
  { r.stats() } -> std::convertible_to<const RoadmapStats&>;
  { r.fingerprint() } -> std::convertible_to<const Fingerprint&>;
};

}  // namespace rogue
