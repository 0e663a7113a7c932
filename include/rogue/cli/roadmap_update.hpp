#pragma once
/// \file
/// `rogue roadmap update`: a scenario's roadmap brought up to date with a changed scenario (its
/// obstacles added, moved or removed) by redoing only the rollouts the change can reach
/// (rogue/roadmap/update.hpp); the result is the roadmap `rogue roadmap build` makes for the
/// changed scenario.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "rogue/cli/roadmap_setup.hpp"
#include "rogue/roadmap/roadmap_io.hpp"
#include "rogue/roadmap/update.hpp"

namespace rogue::cli {

/// What an update wrote: the new roadmap's statistics and how much of it was redone.
struct UpdateSummary {
  RoadmapStats stats;
  std::size_t sources_redone = 0;
  std::size_t sources_kept = 0;
};

/// The roadmap of `before` (read from `from`, checked against `before` and the options it was
/// built with, `built_with`) updated to `after` and its options `o`, with the fingerprint a build
/// for `after` has, written to `out`. The old roadmap is read and the new one written in rows,
/// without building either graph (a large roadmap's update is mostly that memory). Planar worlds
/// only: the worlds must have the same bounds.
template <class R, class C>
UpdateSummary update_planar_roadmap(const Scenario& before, const Scenario& after,
                                    const std::string& from, const typename R::System& s,
                                    const C& controller, const RoadmapOptions& built_with,
                                    const RoadmapOptions& o, const std::string& out,
                                    int format = 5) {
  using S = typename R::System;
  if constexpr (!std::is_same_v<decltype(R::validity(after, s)), PlanarValidity<S>>) {
    throw std::invalid_argument("roadmap update: " + std::string(s.name()) +
                                " does not plan in a planar world of boxes; build afresh");
  } else {
    if (built_with.passages || o.passages)
      throw std::invalid_argument(
          "roadmap update: passage milestones (--passages) depend on the whole world; build "
          "afresh");
    if (!(before.world.min() == after.world.min()) || !(before.world.max() == after.world.max()))
      throw std::invalid_argument("roadmap update: " + after.file +
                                  ": the world's bounds differ from " + before.file +
                                  "'s; only obstacles may change (build afresh)");
    const auto metric = R::roadmap_metric(s, built_with);
    const auto old = load_roadmap_rows<typename R::Config>(
        from, expected_fingerprint<R>(before, s, controller, built_with), metric);
    const auto changed = changed_boxes(before.world.boxes(), after.world.boxes());
    auto update = update_roadmap_rows(old, s, R::validity(after, s), controller,
                                      R::roadmap_metric(s, o), R::milestone_grid(after, s, o),
                                      changed, R::footprint(s).bounding_radius(), build_params(o));
    const Fingerprint expected = expected_fingerprint<R>(after, s, controller, o);
    for (const auto& [k, v] : expected.entries()) update.fingerprint().set(k, v);
    std::fprintf(stderr, "roadmap update: %zu boxes changed, %zu of %zu milestones redone\n",
                 changed.size(), update.sources_redone(), update.num_milestones());
    if (const auto dir = std::filesystem::path(out).parent_path(); !dir.empty())
      std::filesystem::create_directories(dir);
    save_roadmap_as(out, update, R::roadmap_metric(s, o), format);
    return {update.stats(), update.sources_redone(), update.sources_kept()};
  }
}

}  // namespace rogue::cli
