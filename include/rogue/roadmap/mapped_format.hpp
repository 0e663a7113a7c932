#pragma once
/// \file
/// The mapped roadmap file, format version 5: its layout, its arrays checksum and its writer
/// (what mapped_roadmap.hpp maps and checks).
///
/// File format, version 5 (little-endian, as version 3; roadmap_io.hpp):
///
///     offset  size  field
///     0       8     magic "ROGUERMP"
///     8       4     format version (5)
///     12      4     configuration dimension D
///     16      8     file size in bytes
///     24      8     milestones n (1 <= n < 2^32)
///     32      8     edges m
///     40      8     offset of the milestones: n x D f64
///     48      8     offset of the row starts: (n + 1) x u64, 0 first, m last, non-decreasing
///     56      8     offset of the edge targets: m x u32, milestone v's out-edges at
///                   [row start v, row start v+1), in graph order
///     64      8     offset of the edge durations: m x f64, the same order
///     72      8     arrays checksum: WordHash of every 8-byte word from the milestones' offset to
///                   the header checksum
///     80      8     offset of the in-row starts: (n + 1) x u64, as the row starts, by target
///     88      8     offset of the in-edge sources: m x u32, milestone u's in-edges at
///                   [in-row start u, in-row start u+1), by source then out-edge order (the order
///                   of Boost's bidirectional CSR graph, so a wavefront relaxes them as on a
///                   Roadmap)
///     96      8     offset of the in-edge durations: m x f64, the same order
///     104     8     levels of the nearest-milestone index (FlatKdTree, nn/flat_kd_tree.hpp)
///     112     8     offset of the index's ids: n x u32
///     120     8     offset of the index's points: n x D f64
///     128     8     offset of the index's boxes: (2^(levels + 1) - 1) x 2D f64; it ends where
///                   the header checksum begins
///     136           fingerprint and statistics, as in version 3
///                   zeros up to the milestones' offset (each array starts at a multiple of 64)
///     size-8  8     header checksum: FNV-1a of the bytes before the milestones' offset
///
/// Why the in-edges and the index are stored: the planner reads a roadmap backward (the
/// wavefront relaxes in-edges) and looks milestones up by distance; making either from the rows
/// on load costs what loading a version-3 file cost (a transpose of every edge, a KD-tree over
/// every milestone: benchmarks/bench_roadmap_file.cpp). Stored, both are used where they lie. The
/// price is the file: 24 bytes an edge instead of 12.
///
/// Version 4 (the same without the in-edges and the index, written by development builds for a
/// few hours) is refused by name; rebuild such a file.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "rogue/base/binary_file.hpp"
#include "rogue/nn/flat_kd_tree.hpp"
#include "rogue/roadmap/roadmap_file.hpp"
#include "rogue/roadmap/rows.hpp"

namespace rogue::detail {

/// A 64-bit checksum of 8-byte words in four interleaved lanes (so that it runs at memory speed,
/// not at one multiply's latency a word); each step is a bijection of the lane, so a change to
/// one word always changes the result.
class WordHash {
 public:
  void add(std::uint64_t w) {
    std::uint64_t& h = lanes_[count_++ & 3];
    h = std::rotl(h ^ w, 29) * 0x100000001b3ULL;
  }
  std::uint64_t value() const {
    std::uint64_t h = count_;
    for (const std::uint64_t lane : lanes_) h = std::rotl(h, 17) ^ (lane * 0x9e3779b97f4a7c15ULL);
    return h;
  }

 private:
  std::array<std::uint64_t, 4> lanes_{0xcbf29ce484222325ULL, 1, 2, 3};
  std::uint64_t count_ = 0;
};

/// Where the fields of a version-5 header are (see the file comment).
struct MappedLayout {
  static constexpr std::size_t n_at = 24, m_at = 32, checksum_at = 72, levels_at = 104;
  /// The arrays in file order, by the header field that holds each one's offset.
  enum Array : std::size_t {
    milestones,
    rows,
    targets,
    durations,
    in_rows,
    in_sources,
    in_durations,
    index_ids,
    index_points,
    index_boxes,
    count
  };
  static constexpr std::array<std::size_t, count> offset_at{40, 48, 56,  64,  80,
                                                            88, 96, 112, 120, 128};
  static constexpr std::array<const char*, count> name{
      "milestones",      "row starts",        "edge targets", "edge durations", "in-row starts",
      "in-edge sources", "in-edge durations", "index ids",    "index points",   "index boxes"};
  static constexpr std::size_t fields = 136;  ///< the fixed fields before the fingerprint
  static constexpr std::size_t alignment = 64;
  static std::size_t aligned(std::size_t at) {
    return (at + alignment - 1) / alignment * alignment;
  }
  /// Each array's item count and item size for n milestones, m edges and an index of `levels`.
  static std::array<std::pair<std::uint64_t, std::uint64_t>, count> sizes(int dim, std::uint64_t n,
                                                                          std::uint64_t m,
                                                                          std::uint32_t levels) {
    const auto d = static_cast<std::uint64_t>(dim);
    return {{{n, 8 * d},
             {n + 1, 8},
             {m, 4},
             {m, 8},
             {n + 1, 8},
             {m, 4},
             {m, 8},
             {n, 4},
             {n, 8 * d},
             {flat_kd_nodes(levels), 16 * d}}};
  }
};

/// The version-5 image of anything in rows, its index under `metric` (see the file comment).
template <int Dim, class Rows, class Metric>
std::string encode_mapped_rows(const Rows& rows, const Metric& metric) {
  const std::size_t n = rows.num_milestones(), m = rows.num_edges();
  if (n == 0 || n > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("save_mapped_roadmap: " + std::to_string(n) +
                                " milestones; the file format holds 1 to 2^32 - 1");
  using Config = std::decay_t<decltype(rows.milestone(0))>;
  const FlatKdArrays index = build_flat_kd_tree(
      n, [&](std::size_t v) { return Config(rows.milestone(v)); }, metric);
  ByteWriter w;
  w.header(RoadmapFormat::magic, RoadmapFormat::mapped_version, static_cast<std::uint32_t>(Dim));
  for (std::size_t at = RoadmapFormat::header_size; at < MappedLayout::fields; at += 8) w.u64(0);
  w.fingerprint(rows.fingerprint());
  const RoadmapStats& s = rows.stats();
  for (const std::uint64_t v : {s.milestones, s.rejected_milestones, s.edges, s.rollouts,
                                s.dynamics_steps, s.controller_calls})
    w.u64(v);
  std::string image = w.seal();  // only its first part is kept: the fields and the fingerprint
  image.resize(image.size() - 8);
  std::array<std::size_t, MappedLayout::count> at{};
  std::size_t end = image.size();
  const auto sizes = MappedLayout::sizes(Dim, n, m, index.levels);
  for (std::size_t a = 0; a < MappedLayout::count; ++a) {
    at[a] = MappedLayout::aligned(end);
    end = at[a] + static_cast<std::size_t>(sizes[a].first * sizes[a].second);
  }
  const std::size_t size = end + 8;
  image.resize(size, '\0');
  char* b = image.data();
  store_le<std::uint64_t>(b + 16, size);
  store_le<std::uint64_t>(b + MappedLayout::n_at, n);
  store_le<std::uint64_t>(b + MappedLayout::m_at, m);
  store_le<std::uint64_t>(b + MappedLayout::levels_at, index.levels);
  for (std::size_t a = 0; a < MappedLayout::count; ++a)
    store_le<std::uint64_t>(b + MappedLayout::offset_at[a], at[a]);
  auto f64 = [b](std::size_t where, double v) {
    store_le<std::uint64_t>(b + where, std::bit_cast<std::uint64_t>(v));
  };
  using L = MappedLayout;
  // Out-edges in rows, and the in-degrees on the way.
  std::vector<std::uint64_t> next(n + 1, 0);  // in-row starts, then each row's next free slot
  for (std::size_t v = 0, k = 0; v < n; ++v) {
    for (int a = 0; a < Dim; ++a) f64(at[L::milestones] + 8 * (Dim * v + a), rows.milestone(v)[a]);
    store_le<std::uint64_t>(b + at[L::rows] + 8 * v, k);
    for (std::size_t j = 0, d = rows.out_degree(v); j < d; ++j, ++k) {
      const OutEdge e = rows.out_edge(v, j);
      store_le<std::uint32_t>(b + at[L::targets] + 4 * k, static_cast<std::uint32_t>(e.target));
      f64(at[L::durations] + 8 * k, e.duration);
      ++next[e.target + 1];
    }
  }
  store_le<std::uint64_t>(b + at[L::rows] + 8 * n, m);
  // In-edges: a counting sort of the out-edges by target, stable (by source, then out order).
  for (std::size_t v = 0; v < n; ++v) next[v + 1] += next[v];
  for (std::size_t v = 0; v <= n; ++v) store_le<std::uint64_t>(b + at[L::in_rows] + 8 * v, next[v]);
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t j = 0, d = rows.out_degree(v); j < d; ++j) {
      const OutEdge e = rows.out_edge(v, j);
      const std::uint64_t k = next[e.target]++;
      store_le<std::uint32_t>(b + at[L::in_sources] + 4 * k, static_cast<std::uint32_t>(v));
      f64(at[L::in_durations] + 8 * k, e.duration);
    }
  for (std::size_t k = 0; k < n; ++k)
    store_le<std::uint32_t>(b + at[L::index_ids] + 4 * k, index.ids[k]);
  for (std::size_t k = 0; k < index.points.size(); ++k)
    f64(at[L::index_points] + 8 * k, index.points[k]);
  for (std::size_t k = 0; k < index.boxes.size(); ++k)
    f64(at[L::index_boxes] + 8 * k, index.boxes[k]);
  WordHash arrays;
  for (std::size_t i = at[0]; i < size - 8; i += 8) arrays.add(load_le<std::uint64_t>(b + i));
  store_le<std::uint64_t>(b + L::checksum_at, arrays.value());
  store_le<std::uint64_t>(b + size - 8, checksum_of(std::string_view(image).substr(0, at[0])));
  return image;
}

}  // namespace rogue::detail
