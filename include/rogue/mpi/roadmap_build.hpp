#pragma once
/// \file
/// A roadmap build shared out over the ranks of an MPI communicator (target rogue::mpi, built
/// when MPI is found).
///
/// Every rank builds its shard of the sources (RoadmapBuildParams::shard = {rank, size}) with its
/// own threads; ranks 1.. send their part to rank 0 as a roadmap file image (roadmap_io.hpp, so
/// it is checked on arrival like a file), and rank 0 joins the parts (merge_roadmap_shards).
/// The result is the roadmap a single-process build makes, and saved it is the same file byte for
/// byte: nothing in the file depends on how the work was shared out.
///
/// Failure: a rank that throws should call MPI_Abort (the `rogue` program does), and a rank that
/// dies ends an mpirun job (Open MPI terminates the others). Either way rank 0 never reaches its
/// save, so no file is written, and save_roadmap replaces a file atomically in any case.
///
///   MPI_Init(&argc, &argv);
///   auto roadmap = rogue::mpi::build_roadmap(MPI_COMM_WORLD, system, validity, controller,
///                                            metric, grid, params);
///   if (roadmap) rogue::save_roadmap(path, *roadmap);  // rank 0
///   MPI_Finalize();

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <mpi.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rogue/roadmap/builder.hpp"
#include "rogue/roadmap/roadmap_io.hpp"
#include "rogue/roadmap/shards.hpp"

namespace rogue::mpi {

/// The calling process's rank and the communicator's size.
inline std::pair<int, int> rank_and_size(MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  return {rank, size};
}

namespace detail {

// MPI counts are ints: a part larger than 2 GiB goes in pieces.
inline constexpr std::size_t kPiece = std::size_t{1} << 30;
inline constexpr int kSizeTag = 71, kBytesTag = 72;

inline void send_bytes(MPI_Comm comm, int to, const std::string& bytes) {
  std::uint64_t size = bytes.size();
  MPI_Send(&size, 1, MPI_UINT64_T, to, kSizeTag, comm);
  for (std::size_t at = 0; at < bytes.size(); at += kPiece)
    MPI_Send(bytes.data() + at, static_cast<int>(std::min(kPiece, bytes.size() - at)), MPI_BYTE, to,
             kBytesTag, comm);
}

inline std::string receive_bytes(MPI_Comm comm, int from) {
  std::uint64_t size = 0;
  MPI_Recv(&size, 1, MPI_UINT64_T, from, kSizeTag, comm, MPI_STATUS_IGNORE);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  for (std::size_t at = 0; at < bytes.size(); at += kPiece)
    MPI_Recv(bytes.data() + at, static_cast<int>(std::min(kPiece, bytes.size() - at)), MPI_BYTE,
             from, kBytesTag, comm, MPI_STATUS_IGNORE);
  return bytes;
}

}  // namespace detail

/// rogue::build_roadmap over `grid` and `extra_milestones`, shared out over the ranks of `comm`
/// (collective: every rank calls it with the same arguments). Rank 0 returns the whole roadmap,
/// the others std::nullopt. Throws what build_roadmap throws, and RoadmapFileError or
/// std::invalid_argument on rank 0 when a part arrives damaged or from another build.
template <class Propagation = state_check, System S, ValidityChecker<StateOf<S>> V, Controller<S> C,
          AxisDecomposableDistance<ConfigOf<S>> Metric>
std::optional<Roadmap<ConfigOf<S>, Metric>> build_roadmap(
    MPI_Comm comm, const S& system, const V& validity, const C& controller, const Metric& metric,
    const MilestoneGrid<ConfigOf<S>>& grid, RoadmapBuildParams params = {},
    const std::vector<ConfigOf<S>>& extra_milestones = {}) {
  const auto [rank, size] = rank_and_size(comm);
  params.shard = {static_cast<std::size_t>(rank), static_cast<std::size_t>(size)};
  auto part = rogue::build_roadmap<Propagation>(system, validity, controller, metric, grid, params,
                                                extra_milestones);
  if (rank != 0) {
    detail::send_bytes(comm, 0, rogue::detail::encode_roadmap(part));
    return std::nullopt;
  }
  std::vector<Roadmap<ConfigOf<S>, Metric>> parts;
  parts.push_back(std::move(part));
  for (int from = 1; from < size; ++from) {
    const std::string image = detail::receive_bytes(comm, from);
    parts.push_back(decode_roadmap<ConfigOf<S>, Metric>(
        image, "the part of rank " + std::to_string(from), parts.front().fingerprint(), metric));
  }
  return merge_roadmap_shards(parts);
}

}  // namespace rogue::mpi
