#pragma once
// `mpirun -np N rogue roadmap build ...`: the program's roadmap build shared out over MPI ranks
// (rogue/mpi/roadmap_build.hpp), when rogue was built with MPI.

#include <cstdlib>
#include <optional>

#include "planning/roadmap_setup.hpp"

#if ROGUE_HAS_MPI
#include "rogue/mpi/roadmap_build.hpp"
#endif

namespace rogue::examples {

/// Whether this process was started by an MPI launcher as one of several ranks (Open MPI's
/// mpirun, or a PMI launcher such as MPICH's or Slurm's).
inline bool launched_as_mpi_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name); v && std::atoi(v) > 1) return true;
  return false;
}

#if ROGUE_HAS_MPI
/// build_planar_roadmap over the ranks of `comm`: the whole roadmap on rank 0, nullopt elsewhere.
/// Only rank 0 reports progress.
template <class S, class C>
std::optional<PlanarRoadmap> build_planar_roadmap_mpi(MPI_Comm comm, const Scenario& sc, const S& s,
                                                      const C& controller, RoadmapOptions o) {
  if (rogue::mpi::rank_and_size(comm).first != 0) o.progress = false;
  const auto extras = extra_milestones_for(sc, s, o);
  auto roadmap =
      rogue::mpi::build_roadmap(comm, s, validity_for(sc, s), controller, roadmap_metric(s, o),
                                grid_for(sc, s, o), build_params(o), extras);
  if (!roadmap) return std::nullopt;
  if (o.sparse > 0) roadmap = sparsify(*roadmap, o);
  const Fingerprint expected = expected_fingerprint(sc, s, controller, o, extras);
  for (const auto& [k, v] : expected.entries()) roadmap->fingerprint().set(k, v);
  return roadmap;
}
#endif

}  // namespace rogue::examples
