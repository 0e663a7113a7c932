#pragma once
/// \file
/// `mpirun -np N rogue roadmap build ...`: the program's roadmap build (rogue::cli, cli/commands/
/// roadmap.hpp) shared out over MPI ranks by rogue::mpi::build_roadmap. A program passes
/// `MpiRoadmapBuild` as the roadmap build hook (rogue::cli::run<Robots, MpiRoadmapBuild>); started
/// alone, it builds in its own process as LocalRoadmapBuild does.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <mpi.h>

#include <cstdio>
#include <exception>
#include <optional>

#include "rogue/cli/commands/roadmap.hpp"
#include "rogue/cli/roadmap_setup.hpp"
#include "rogue/mpi/roadmap_build.hpp"

namespace rogue::mpi {

/// build_robot_roadmap over the ranks of `comm`: the whole roadmap on rank 0, nullopt elsewhere.
/// Only rank 0 reports progress.
template <class R, class C>
std::optional<cli::RoadmapOf<R>> build_robot_roadmap(MPI_Comm comm, const Scenario& sc,
                                                     const typename R::System& s,
                                                     const C& controller, cli::RoadmapOptions o) {
  if (rank_and_size(comm).first != 0) o.progress = false;
  const auto extras = cli::extra_milestones_for<R>(sc, s, o);
  auto roadmap =
      mpi::build_roadmap(comm, s, R::validity(sc, s), controller, R::roadmap_metric(s, o),
                         R::milestone_grid(sc, s, o), cli::build_params(o), extras);
  if (!roadmap) return std::nullopt;
  if (o.sparse > 0) roadmap = cli::sparsify(*roadmap, o);
  const Fingerprint expected = cli::expected_fingerprint<R>(sc, s, controller, o, extras);
  for (const auto& [k, v] : expected.entries()) roadmap->fingerprint().set(k, v);
  return roadmap;
}

/// The roadmap build hook of a program built with MPI: over the ranks when started by mpirun
/// (nullopt on the ranks other than 0, which write nothing), else in this process.
struct MpiRoadmapBuild {
  template <class R, class C>
  static std::optional<cli::RoadmapOf<R>> build(const Scenario& sc, const typename R::System& s,
                                                const C& c, const cli::RoadmapOptions& o) {
    if (!cli::launched_as_mpi_ranks()) return cli::build_robot_roadmap<R>(sc, s, c, o);
    MPI_Init(nullptr, nullptr);
    const auto [rank, size] = rank_and_size(MPI_COMM_WORLD);
    std::optional<cli::RoadmapOf<R>> roadmap;
    try {
      if (rank == 0) std::fprintf(stderr, "building over %d MPI ranks\n", size);
      roadmap = build_robot_roadmap<R>(MPI_COMM_WORLD, sc, s, c, o);
    } catch (const std::exception& e) {
      // The other ranks wait for this one: end them all, so that no file is written.
      std::fprintf(stderr, "rogue: rank %d of %d: %s\n", rank, size, e.what());
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
    MPI_Finalize();
    return roadmap;
  }
};

}  // namespace rogue::mpi
