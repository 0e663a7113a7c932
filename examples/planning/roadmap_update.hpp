#pragma once
/// \file
/// `rogue roadmap update`: a scenario's roadmap brought up to date with a changed scenario (its
/// obstacles added, moved or removed) by redoing only the rollouts the change can reach
/// (rogue/roadmap/update.hpp); the result is the roadmap `rogue roadmap build` makes for the
/// changed scenario.

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "planning/roadmap_setup.hpp"
#include "rogue/roadmap/roadmap_io.hpp"
#include "rogue/roadmap/update.hpp"

namespace rogue::examples {

/// The roadmap of `before` (loaded from `from`, checked against `before` and the options it was
/// built with, `built_with`) updated to `after` and its options `o`, with the fingerprint a build
/// for `after` has. Planar worlds only: the worlds must have the same bounds.
template <class S, class C>
RoadmapUpdate<Eigen::Vector3d, WeightedMetric<3>> update_planar_roadmap(
    const Scenario& before, const Scenario& after, const std::string& from, const S& s,
    const C& controller, const RoadmapOptions& built_with, const RoadmapOptions& o) {
  if constexpr (!std::is_same_v<decltype(validity_for(after, s)), PlanarValidity<S>>) {
    throw std::invalid_argument("roadmap update: " + std::string(s.name()) +
                                " does not plan in a planar world of boxes; build afresh");
  } else {
    if (!(before.world.min() == after.world.min()) || !(before.world.max() == after.world.max()))
      throw std::invalid_argument("roadmap update: " + after.file +
                                  ": the world's bounds differ from " + before.file +
                                  "'s; only obstacles may change (build afresh)");
    const PlanarRoadmap old =
        load_roadmap<Eigen::Vector3d>(from, expected_fingerprint(before, s, controller, built_with),
                                      roadmap_metric(s, built_with));
    const auto changed = changed_boxes(before.world.boxes(), after.world.boxes());
    auto update = update_roadmap(old, s, validity_for(after, s), controller, grid_for(after, s, o),
                                 changed, footprint_of(s).bounding_radius(), build_params(o));
    const Fingerprint expected = expected_fingerprint(after, s, controller, o);
    for (const auto& [k, v] : expected.entries()) update.roadmap.fingerprint().set(k, v);
    std::fprintf(stderr, "roadmap update: %zu boxes changed, %zu of %zu milestones redone\n",
                 changed.size(), update.sources_redone,
                 update.sources_redone + update.sources_kept);
    return update;
  }
}

}  // namespace rogue::examples
