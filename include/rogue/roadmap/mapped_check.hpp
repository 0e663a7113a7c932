#pragma once
/// \file
/// The checks of a version-5 roadmap image (mapped_format.hpp), in the order their verdicts are
/// given: the header (magic, version, dimension, size, the header checksum, every array's offset
/// against the sizes), the fingerprint, then one streaming pass over the arrays that verifies the
/// arrays checksum and notes the first value out of bounds, whose verdict comes after the
/// checksum's. What MappedRoadmap (mapped_roadmap.hpp) and the rows readers (roadmap_io.hpp)
/// share.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rogue/base/binary_file.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/nn/flat_kd_tree.hpp"
#include "rogue/roadmap/mapped_format.hpp"
#include "rogue/roadmap/roadmap_file.hpp"

namespace rogue::detail {

/// Where a checked version-5 image's arrays lie, and what its header says.
struct MappedArrays {
  std::size_t size = 0, n = 0, m = 0;
  const double* milestones = nullptr;
  const std::uint64_t* rows = nullptr;
  const std::uint32_t* targets = nullptr;
  const double* durations = nullptr;
  const std::uint64_t* in_rows = nullptr;
  const std::uint32_t* in_sources = nullptr;
  const double* in_durations = nullptr;
  std::uint32_t index_levels = 0;
  const std::uint32_t* index_ids = nullptr;
  const double* index_points = nullptr;
  const double* index_boxes = nullptr;
  RoadmapStats stats;
  Fingerprint fingerprint;
};

/// Checks a version-5 image of Dim-D milestones (see the file comment); throws RoadmapFileError
/// naming `path` and the first problem. `metric` (nullable) is the metric the index is checked
/// under; without one (a reader of rows, which never looks milestones up) the index's bytes are
/// only checksummed. `data` must start at an 8-byte aligned address (std::invalid_argument).
template <int Dim, class Metric>
MappedArrays check_mapped_image(std::string_view data, const std::filesystem::path& path,
                                const Fingerprint& expected,
                                const std::optional<std::string>& described, const Metric* metric) {
  static_assert(std::endian::native == std::endian::little,
                "rogue: mapped roadmaps are read in place, which needs a little-endian machine");
  using L = MappedLayout;
  // The arrays are read through typed pointers: at 64-byte offsets from an 8-aligned start (a
  // mapping, or any heap buffer), every one is aligned.
  if (reinterpret_cast<std::uintptr_t>(data.data()) % alignof(std::uint64_t) != 0)
    throw std::invalid_argument("MappedRoadmap::over: the image of " + path.string() +
                                " must start at an 8-byte aligned address");
  auto fail = [&](const std::string& problem) { return RoadmapFileError(path, problem); };
  const std::size_t size = data.size();
  if (size == 0) throw fail("empty file (0 bytes): not a rogue roadmap file");
  if (size < RoadmapFormat::magic.size() ||
      data.substr(0, RoadmapFormat::magic.size()) != RoadmapFormat::magic)
    throw fail("not a rogue roadmap file (no \"ROGUERMP\" magic at the start)");
  if (size < 12) throw fail("truncated: file ends after " + std::to_string(size) + " bytes");
  const char* b = data.data();
  auto u64 = [b](std::size_t at) { return load_le<std::uint64_t>(b + at); };
  const auto version = load_le<std::uint32_t>(b + 8);
  if (version == RoadmapFormat::retired_mapped_version)
    throw fail(
        "format version 4: the first mapped layout (without in-edges and index, written "
        "only by development builds); rebuild the roadmap");
  if (version != RoadmapFormat::mapped_version)
    throw fail("format version " + std::to_string(version) + ", expected " +
               std::to_string(RoadmapFormat::mapped_version) +
               " (a mapped roadmap; load_roadmap reads versions 1 to 3 too)");
  if (size < L::fields + 8)
    throw fail("truncated: file ends after " + std::to_string(size) + " bytes, expected at least " +
               std::to_string(L::fields + 8) + " (the header)");
  if (const auto d = load_le<std::uint32_t>(b + 12); d != static_cast<std::uint32_t>(Dim))
    throw fail("configuration dimension mismatch: the file has " + std::to_string(d) +
               "-D milestones, asked for " + std::to_string(Dim) + "-D");
  try {
    (void)sized_body(data, L::fields);
  } catch (const std::runtime_error& e) {
    throw fail(e.what());
  }
  std::array<std::uint64_t, L::count> at{};
  for (std::size_t a = 0; a < L::count; ++a) at[a] = u64(L::offset_at[a]);
  const std::uint64_t n = u64(L::n_at), m = u64(L::m_at), levels = u64(L::levels_at);
  // The header's checksum first, over the bytes it claims: a damaged offset is reported so.
  if (at[0] < L::fields || at[0] > size - 8)
    throw fail("corrupt: the milestones' offset " + std::to_string(at[0]) +
               " lies outside the file's " + std::to_string(size) + " bytes");
  if (const std::uint64_t stored = u64(size - 8),
      computed = checksum_of(data.substr(0, static_cast<std::size_t>(at[0])));
      stored != computed)
    throw fail("corrupt: header checksum mismatch (stored " + format_hex(stored) + ", computed " +
               format_hex(computed) + ")");
  if (n == 0) throw fail("empty roadmap (0 milestones)");
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw fail("corrupt: " + std::to_string(n) + " milestones, the format holds fewer than 2^32");
  if (levels != flat_kd_levels(static_cast<std::size_t>(n)))
    throw fail("corrupt: the nearest-milestone index has " + std::to_string(levels) +
               " levels, expected " + std::to_string(flat_kd_levels(static_cast<std::size_t>(n))) +
               " for " + std::to_string(n) + " milestones");
  // Each array where the header says, aligned, in order, within the file, the last one ending
  // at the header checksum.
  const std::uint64_t limit = size - 8;
  const auto sizes = L::sizes(Dim, n, m, static_cast<std::uint32_t>(levels));
  for (std::size_t a = 0; a < L::count; ++a) {
    const std::uint64_t next = a + 1 < L::count ? at[a + 1] : limit;
    const auto [count, item] = sizes[a];
    if (at[a] % L::alignment != 0 || count > (limit - std::min(at[a], limit)) / item ||
        at[a] + count * item > next)
      throw fail("corrupt: the " + std::string(L::name[a]) + " (" + std::to_string(count) +
                 " at offset " + std::to_string(at[a]) + ") do not fit before offset " +
                 std::to_string(next));
  }
  if (const std::uint64_t end =
          at[L::count - 1] + sizes[L::count - 1].first * sizes[L::count - 1].second;
      end != limit)
    throw fail("corrupt: " + std::to_string(limit - end) + " bytes after the " +
               std::string(L::name[L::count - 1]) + ", expected none");

  MappedArrays r;
  r.size = size;
  r.n = static_cast<std::size_t>(n);
  r.m = static_cast<std::size_t>(m);
  const auto* const base = reinterpret_cast<const unsigned char*>(b);
  auto f64s = [&](std::size_t a) { return reinterpret_cast<const double*>(base + at[a]); };
  auto u64s = [&](std::size_t a) { return reinterpret_cast<const std::uint64_t*>(base + at[a]); };
  auto u32s = [&](std::size_t a) { return reinterpret_cast<const std::uint32_t*>(base + at[a]); };
  r.milestones = f64s(L::milestones);
  r.rows = u64s(L::rows);
  r.targets = u32s(L::targets);
  r.durations = f64s(L::durations);
  r.in_rows = u64s(L::in_rows);
  r.in_sources = u32s(L::in_sources);
  r.in_durations = f64s(L::in_durations);
  r.index_levels = static_cast<std::uint32_t>(levels);
  r.index_ids = u32s(L::index_ids);
  r.index_points = f64s(L::index_points);
  r.index_boxes = f64s(L::index_boxes);
  try {
    ByteReader fields(data.substr(0, static_cast<std::size_t>(at[0])), L::fields);
    r.fingerprint = fields.fingerprint();
    for (std::uint64_t* s : {&r.stats.milestones, &r.stats.rejected_milestones, &r.stats.edges,
                             &r.stats.rollouts, &r.stats.dynamics_steps, &r.stats.controller_calls})
      *s = fields.u64();
  } catch (const std::runtime_error& e) {
    throw fail(e.what());
  }
  check_roadmap_fingerprint(r.fingerprint, expected, described, path);

  // One pass over the arrays: the checksum of every word, and on the way the first value that
  // is out of bounds; the checksum's verdict is given first.
  WordHash hash;
  std::string problem;
  auto note = [&problem](auto&& make) {
    if (problem.empty()) problem = make();
  };
  auto words = [&](std::uint64_t from, std::uint64_t to) {
    for (std::uint64_t w = from; w < to; w += 8) hash.add(u64(w));
  };
  auto end_of = [&](std::size_t a) { return at[a] + sizes[a].first * sizes[a].second; };
  auto until_next = [&](std::size_t a) { words(end_of(a), a + 1 < L::count ? at[a + 1] : limit); };
  for (std::size_t v = 0; v < r.n; ++v) {
    Eigen::Matrix<double, Dim, 1> q;
    for (int a = 0; a < Dim; ++a) {
      q[a] = r.milestones[Dim * v + a];
      hash.add(std::bit_cast<std::uint64_t>(q[a]));
    }
    if (!all_finite(q) || !(q.cwiseAbs().maxCoeff() <= kCoordinateLimit))
      note([&] {
        return "milestone " + std::to_string(v) + " " + format_values(q) +
               (all_finite(q) ? " lies beyond +-1e6, expected coordinates within it"
                              : " is not finite");
      });
  }
  until_next(L::milestones);
  // Row starts (out or in): 0 first, non-decreasing, m last.
  auto row_starts = [&](const std::uint64_t* s, const char* which) {
    for (std::size_t v = 0; v <= r.n; ++v) {
      hash.add(s[v]);
      if ((v == 0 && s[v] != 0) || (v > 0 && s[v] < s[v - 1]) || s[v] > m ||
          (v == r.n && s[v] != m))
        note([&] {
          return "corrupt: " + std::string(which) + " " + std::to_string(v) + " is " +
                 std::to_string(s[v]) + ", expected from " + std::to_string(v == 0 ? 0 : s[v - 1]) +
                 " to " + std::to_string(m) + (v == r.n ? " and exactly the edge count" : "");
        });
    }
  };
  // Edge ends (targets by source, or sources by target): another existing milestone, by rows
  // (only once the row starts are sound); their sum, to compare the two directions.
  auto ends = [&](std::size_t array, const std::uint64_t* s, bool in, std::uint64_t& sum) {
    const bool rows_sound = problem.empty();
    for (std::uint64_t w = at[array], k = 0, v = 0; w < at[array + 1]; w += 8) {
      const std::uint64_t word = u64(w);
      hash.add(word);
      for (int half = 0; half < 2 && k < m; ++half, ++k) {
        const auto t = static_cast<std::uint32_t>(word >> (32 * half));
        sum += t;
        if (!rows_sound) continue;
        while (s[v + 1] <= k) ++v;
        if (t >= n || t == v)
          note([&] {
            const std::string which = "edge " + std::to_string(k) + " (" +
                                      std::to_string(in ? t : v) + " -> " +
                                      std::to_string(in ? v : t) + ")" + (in ? " in-edge" : "");
            return t >= n ? which + " refers to a missing milestone: the file has " +
                                std::to_string(n) + " milestones"
                          : which + " is a self-loop: expected two milestones";
          });
      }
    }
  };
  auto durations = [&](const double* d, std::uint64_t& sum) {
    for (std::size_t k = 0; k < r.m; ++k) {
      const auto bits = std::bit_cast<std::uint64_t>(d[k]);
      hash.add(bits);
      sum += bits;
      if (!(d[k] >= 0.0) || !std::isfinite(d[k]))
        note([&] {
          return "edge " + std::to_string(k) + " has duration " + format_double(d[k]) +
                 ", expected finite and >= 0";
        });
    }
  };
  // Each direction's sum of sources, targets and duration bits: the in-edges must be the
  // out-edges' (Sum over v of v times its degree gives the other end's sum from the rows.)
  std::uint64_t out_targets = 0, out_bits = 0, in_sources = 0, in_bits = 0;
  row_starts(r.rows, "row start");
  until_next(L::rows);
  ends(L::targets, r.rows, false, out_targets);
  durations(r.durations, out_bits);
  until_next(L::durations);
  row_starts(r.in_rows, "in-row start");
  until_next(L::in_rows);
  ends(L::in_sources, r.in_rows, true, in_sources);
  durations(r.in_durations, in_bits);
  until_next(L::in_durations);
  words(at[L::index_ids], limit);
  if (problem.empty()) {
    std::uint64_t out_sources = 0, in_targets = 0;
    for (std::size_t v = 0; v < r.n; ++v) {
      out_sources += v * (r.rows[v + 1] - r.rows[v]);
      in_targets += v * (r.in_rows[v + 1] - r.in_rows[v]);
    }
    if (out_sources != in_sources || out_targets != in_targets || out_bits != in_bits)
      problem =
          "corrupt: the in-edges are not the out-edges reversed (their sources, targets or "
          "durations differ)";
  }
  if (const std::uint64_t stored = u64(L::checksum_at), computed = hash.value(); stored != computed)
    throw fail("corrupt: arrays checksum mismatch (stored " + format_hex(stored) + ", computed " +
               format_hex(computed) + ")");
  if (!problem.empty()) throw fail(problem);
  if (metric) {
    using Config = Eigen::Matrix<double, Dim, 1>;
    const FlatKdTree<Config, Metric> index(*metric, r.n, r.index_levels, r.index_ids,
                                           r.index_points, r.index_boxes);
    if (std::string p = index.problem([&](std::size_t v) {
          return Config(Eigen::Map<const Config>(r.milestones + Dim * v));
        });
        !p.empty())
      throw fail("corrupt: " + p);
  }
  return r;
}

}  // namespace rogue::detail
