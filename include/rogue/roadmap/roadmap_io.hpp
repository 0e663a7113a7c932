#pragma once
/// \file
/// Saving a roadmap once and loading it in many planning runs, refusing any file that is not
/// exactly what the run asks for.
///
/// File format, version 3. All integers are unsigned little-endian, all reals IEEE-754 binary64
/// stored as the little-endian bytes of their bit pattern, so files are byte-identical across
/// machines and values round-trip exactly.
///
///     offset  size  field
///     0       8     magic "ROGUERMP"
///     8       4     format version (3)
///     12      4     configuration dimension D
///     16      8     file size in bytes, checksum included
///     24            fingerprint: u64 entry count, then per entry u64 key length, key bytes,
///                   u64 value length, value bytes
///                   statistics: u64 milestones, rejected_milestones, edges, rollouts,
///                   dynamics_steps, controller_calls
///                   milestones: u64 count n (< 2^32), then n x D f64
///                   edges, as compressed sparse rows: u64 count m, then n x u32 out-degree
///                   (summing to m), then m x u32 target, then m x f64 duration; sources in
///                   increasing order, each source's out-edges in graph order
///     size-8  8     checksum: 64-bit FNV-1a of every byte before it
///
/// Why rows: the edges are stored as the graph holds them, 12 bytes an edge (versions 1 and 2
/// spent 24 on (u64 source, u64 target, f64 duration) triples), and loading is one pass over
/// each array.
///
/// Two builds of the same roadmap give the same bytes, so files can be compared and cached by
/// them: nothing that depends on the run (the build's wall-clock time) is stored. Older files
/// still load: version 2 (edges as triples) and version 1 (also the build time, f64 seconds after
/// the statistics); a loaded roadmap's stats().seconds is 0. load_roadmap and decode_roadmap also
/// read version 5, the mapped layout of mapped_format.hpp (save_mapped_roadmap), with its checks,
/// and so do the rows readers (load_roadmap_rows); the first mapped layout, version 4, is refused
/// by name.
///
/// save_roadmap writes to a temporary file beside the target and renames it over the target, so a
/// reader sees the old file or the new one, never half of one (rename is atomic on POSIX within a
/// file system; the data is not fsync'ed, so a power cut may still lose the new file).
///
/// load_roadmap checks, in this order, and throws RoadmapFileError naming the file and the first
/// problem: the file can be read; the magic ("not a rogue roadmap file"); the version; the
/// dimension; the size against the header ("truncated: file ends after N bytes, expected M"); the
/// checksum ("corrupt: ..."); the structure; at least one milestone; milestones finite and within
/// +-kCoordinateLimit; edges that name two different existing milestones and have finite durations
/// >= 0; and last the fingerprint (every key
/// that differs: "built for eps=0.5, asked for eps=0.3").

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "rogue/base/binary_file.hpp"
#include "rogue/roadmap/mapped_roadmap.hpp"
#include "rogue/roadmap/roadmap.hpp"
#include "rogue/roadmap/roadmap_file.hpp"

namespace rogue {

namespace detail {

/// The file image of anything that reads like a roadmap in rows (Roadmap, RoadmapRows, an
/// update's result): num_milestones(), milestone(v), num_edges(), out_degree(v), out_edge(v, j),
/// stats(), fingerprint(). Checksum included; no validation (save_roadmap validates).
template <int Dim, class Rows>
std::string encode_rows(const Rows& rows) {
  ByteWriter w;
  w.header(RoadmapFormat::magic, RoadmapFormat::version, static_cast<std::uint32_t>(Dim));
  w.fingerprint(rows.fingerprint());
  const RoadmapStats& s = rows.stats();
  for (const std::uint64_t v : {s.milestones, s.rejected_milestones, s.edges, s.rollouts,
                                s.dynamics_steps, s.controller_calls})
    w.u64(v);
  const std::size_t n = rows.num_milestones();
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("save_roadmap: " + std::to_string(n) +
                                " milestones; the file format holds fewer than 2^32");
  w.reserve(8 * (2 + static_cast<std::size_t>(Dim) * n) + 4 * n + 12 * rows.num_edges() + 8);
  w.u64(n);
  for (std::size_t v = 0; v < n; ++v)
    for (int a = 0; a < Dim; ++a) w.f64(rows.milestone(v)[a]);
  w.u64(rows.num_edges());
  for (std::size_t v = 0; v < n; ++v) w.u32(static_cast<std::uint32_t>(rows.out_degree(v)));
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t j = 0, d = rows.out_degree(v); j < d; ++j)
      w.u32(static_cast<std::uint32_t>(rows.out_edge(v, j).target));
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t j = 0, d = rows.out_degree(v); j < d; ++j) w.f64(rows.out_edge(v, j).duration);
  return w.seal();
}

/// The file image of a roadmap, checksum included (no validation: save_roadmap validates).
template <class Config, class Metric>
std::string encode_roadmap(const Roadmap<Config, Metric>& roadmap) {
  return encode_rows<Roadmap<Config, Metric>::dimension>(roadmap);
}

}  // namespace detail

/// Writes `roadmap` (a Roadmap, or any RoadmapInRows such as an update's result) to `path`
/// atomically (a temporary file beside it, then a rename over it). Throws std::invalid_argument
/// for an empty roadmap (load_roadmap would refuse it) and RoadmapFileError when the file cannot
/// be written; the target is then left as it was.
template <RoadmapInRows R>
void save_roadmap(const std::filesystem::path& path, const R& roadmap) {
  if (roadmap.num_milestones() == 0)
    throw std::invalid_argument("save_roadmap: refusing to save an empty roadmap to " +
                                path.string());
  detail::write_roadmap_image(path, detail::encode_rows<R::dimension>(roadmap));
}

template <class Config>
class RoadmapRows;

namespace detail {
template <class Config>
struct RowsDecoder;
}  // namespace detail

/// A roadmap file's contents, checked and decoded except for the graph: the milestones, the
/// statistics, the fingerprint, and the out-edges in rows read in place from the file's bytes
/// (12 bytes an edge, against the graph's 32 with its in-edges). load_roadmap builds the graph
/// from it; update_roadmap_rows (roadmap/update.hpp) reads the old edges from it, and save_roadmap
/// writes the update's result, without building a graph at all. Made by load_roadmap_rows (it then
/// holds the bytes) or decode_roadmap_rows (the caller's bytes, which must outlive it).
template <class Config>
class RoadmapRows {
 public:
  static constexpr int dimension = Config::RowsAtCompileTime;
  std::size_t num_milestones() const { return milestones_.size(); }
  std::size_t num_edges() const { return static_cast<std::size_t>(row_start_.back()); }
  const Config& milestone(std::size_t v) const { return milestones_[v]; }
  std::size_t out_degree(std::size_t v) const {
    return static_cast<std::size_t>(row_start_[v + 1] - row_start_[v]);
  }
  /// Out-edge j < out_degree(v) of milestone v, in the order the graph holds them.
  OutEdge out_edge(std::size_t v, std::size_t j) const {
    const std::size_t k = static_cast<std::size_t>(row_start_[v]) + j;
    return {detail::load_le<std::uint32_t>(targets_ + 4 * k),
            std::bit_cast<double>(detail::load_le<std::uint64_t>(durations_ + 8 * k))};
  }
  const RoadmapStats& stats() const { return stats_; }
  const Fingerprint& fingerprint() const { return fingerprint_; }

 private:
  friend struct detail::RowsDecoder<Config>;

  detail::FileBytes file_;    // the bytes the rows point into, when it holds them
  detail::FileBytes legacy_;  // versions 1 and 2: their edge triples as rows
  std::vector<Config> milestones_;
  std::vector<std::uint64_t> row_start_{0};
  const char* targets_ = nullptr;    // u32 little-endian, one an edge
  const char* durations_ = nullptr;  // f64 little-endian, one an edge
  RoadmapStats stats_;
  Fingerprint fingerprint_;
};

namespace detail {

/// decode_roadmap_rows, and what load_roadmap does while a large image's checksum is verified
/// on the other thread: `meanwhile(rows)` runs once the structure is checked, before the
/// checksum's verdict and the fingerprint's (so a roadmap is built from any image that decodes,
/// then discarded if the image is refused).
template <class Config>
struct RowsDecoder {
  template <class Meanwhile>
  static RoadmapRows<Config> decode(std::string_view data, const std::filesystem::path& path,
                                    const Fingerprint& expected,
                                    const std::optional<std::string>& metric,
                                    Meanwhile&& meanwhile) {
    constexpr int dim = Config::RowsAtCompileTime;
    auto fail = [&](const std::string& problem) -> RoadmapFileError {
      return RoadmapFileError(path, problem);
    };
    const std::size_t size = data.size();
    if (size == 0) throw fail("empty file (0 bytes): not a rogue roadmap file");
    if (size < RoadmapFormat::magic.size() ||
        data.substr(0, RoadmapFormat::magic.size()) != RoadmapFormat::magic)
      throw fail("not a rogue roadmap file (no \"ROGUERMP\" magic at the start)");
    if (size < RoadmapFormat::header_size)
      throw fail("truncated: file ends after " + std::to_string(size) +
                 " bytes, expected at least " + std::to_string(RoadmapFormat::header_size) +
                 " (the header)");
    detail::ByteReader header(data, RoadmapFormat::magic.size());
    const std::uint32_t version = header.u32();
    if (version == RoadmapFormat::mapped_version ||
        version == RoadmapFormat::retired_mapped_version) {  // refused there, by name
      RoadmapRows<Config> rows = from_mapped(data, path, expected, metric);
      meanwhile(static_cast<const RoadmapRows<Config>&>(rows));
      return rows;
    }
    if (version < RoadmapFormat::oldest_version || version > RoadmapFormat::version)
      throw fail("unsupported format version " + std::to_string(version) +
                 " (this build reads versions " + std::to_string(RoadmapFormat::oldest_version) +
                 " to " + std::to_string(RoadmapFormat::version) + " and " +
                 std::to_string(RoadmapFormat::mapped_version) + ")");
    const std::uint32_t file_dim = header.u32();
    if (file_dim != static_cast<std::uint32_t>(dim))
      throw fail("configuration dimension mismatch: the file has " + std::to_string(file_dim) +
                 "-D milestones, asked for " + std::to_string(dim) + "-D");
    std::string_view body;
    try {
      body = detail::sized_body(data, RoadmapFormat::header_size);
    } catch (const std::runtime_error& e) {
      throw fail(e.what());
    }
    // The checksum, a byte-serial FNV-1a, was a fifth of a large roadmap's load: a large image is
    // checked on a second thread while it is decoded (decoding is safe on any bytes: it only
    // trusts what it has checked), and its verdict comes first, as if checked before.
    auto checksum_error = [data]() -> std::string {
      try {
        detail::verify_checksum(data);
        return {};
      } catch (const std::runtime_error& e) {
        return e.what();
      }
    };
    std::future<std::string> concurrent_check;
    if (data.size() >= (std::size_t{8} << 20))
      concurrent_check = std::async(std::launch::async, checksum_error);
    else if (std::string problem = checksum_error(); !problem.empty())
      throw fail(problem);
    auto checksum_verdict = [&] {
      if (!concurrent_check.valid()) return;
      if (std::string problem = concurrent_check.get(); !problem.empty()) throw fail(problem);
    };

    RoadmapRows<Config> rows;
    Fingerprint fp;
    try {
      detail::ByteReader r(body, RoadmapFormat::header_size);
      fp = r.fingerprint();
      RoadmapStats& st = rows.stats_;
      st.milestones = r.u64();
      st.rejected_milestones = r.u64();
      st.edges = r.u64();
      st.rollouts = r.u64();
      st.dynamics_steps = r.u64();
      st.controller_calls = r.u64();
      if (version == 1) (void)r.f64();  // the build time, no longer kept
      const std::uint64_t n = r.u64();
      r.need_items(n, 8 * static_cast<std::size_t>(dim), "milestone");
      if (n == 0) throw std::runtime_error("empty roadmap (0 milestones)");
      rows.milestones_.reserve(static_cast<std::size_t>(n));
      for (std::uint64_t v = 0; v < n; ++v) {
        Config q;
        for (int a = 0; a < dim; ++a) q[a] = r.f64();
        if (!all_finite(q))
          throw std::runtime_error("milestone " + std::to_string(v) +
                                   " is not finite: " + detail::format_values(q));
        if (!(q.cwiseAbs().maxCoeff() <= kCoordinateLimit))
          throw std::runtime_error("milestone " + std::to_string(v) + " " +
                                   detail::format_values(q) +
                                   " lies beyond +-1e6, expected coordinates within it");
        rows.milestones_.push_back(q);
      }
      const std::uint64_t m = r.u64();
      r.need_items(m, version >= 3 ? 12 : 24, "edge");
      std::vector<std::uint64_t>& start = rows.row_start_;
      start.assign(static_cast<std::size_t>(n) + 1, 0);
      if (version >= 3) {  // rows: out-degrees, then targets, then durations, read in place
        const char* degrees = body.data() + r.skip_items(n, 4, "out-degree");
        for (std::uint64_t v = 0; v < n; ++v) {
          const auto degree = detail::load_le<std::uint32_t>(degrees + 4 * v);
          if (degree > m - start[v])
            throw std::runtime_error("corrupt: the out-degrees add up to more than the " +
                                     std::to_string(m) + " edges");
          start[v + 1] = start[v] + degree;
        }
        if (start[n] != m)
          throw std::runtime_error("corrupt: the out-degrees add up to " +
                                   std::to_string(start[n]) + ", expected " + std::to_string(m) +
                                   " edges");
        rows.targets_ = body.data() + r.skip_items(m, 4, "edge target");
        rows.durations_ = body.data() + r.skip_items(m, 8, "edge duration");
      } else {  // triples (source, target, duration), u64 u64 f64: laid out as rows, stably by
                // source
        const std::size_t first = r.skip_items(m, 24, "edge");
        auto field = [&](std::uint64_t k, int f) {
          return detail::load_le<std::uint64_t>(body.data() + first + 24 * k + 8 * f);
        };
        for (std::uint64_t k = 0; k < m; ++k)
          if (const std::uint64_t s = field(k, 0); s < n) ++start[s + 1];
        for (std::uint64_t v = 0; v < n; ++v) start[v + 1] += start[v];
        rows.legacy_ = detail::FileBytes{std::make_unique<char[]>(12 * m + 1), 12 * m};
        char* targets = rows.legacy_.bytes.get();
        char* durations = targets + 4 * m;
        std::vector<std::uint64_t> next(start.begin(), start.end() - 1);
        for (std::uint64_t k = 0; k < m; ++k) {
          const std::uint64_t s = field(k, 0), t = field(k, 1);
          if (s >= n || t >= n)  // the same message as a row's below
            throw std::runtime_error("edge " + std::to_string(k) + " (" + std::to_string(s) +
                                     " -> " + std::to_string(t) + ") refers to a missing " +
                                     "milestone: the file has " + std::to_string(n) +
                                     " milestones");
          const std::uint64_t at = next[s]++;
          detail::store_le<std::uint32_t>(targets + 4 * at, static_cast<std::uint32_t>(t));
          detail::store_le<std::uint64_t>(durations + 8 * at, field(k, 2));
        }
        rows.targets_ = targets;
        rows.durations_ = durations;
      }
      for (std::uint64_t v = 0, k = 0; v < n; ++v)
        for (std::size_t j = 0, d = rows.out_degree(v); j < d; ++j, ++k) {
          const auto [t, duration] = rows.out_edge(v, j);
          if (t < n && t != v && duration >= 0.0 && std::isfinite(duration)) continue;
          const std::string which = "edge " + std::to_string(k) + " (" + std::to_string(v) +
                                    " -> " + std::to_string(t) + ")";
          if (t >= n)
            throw std::runtime_error(which + " refers to a missing milestone: the file has " +
                                     std::to_string(n) + " milestones");
          if (t == v) throw std::runtime_error(which + " is a self-loop: expected two milestones");
          throw std::runtime_error(which + " has duration " + detail::format_double(duration) +
                                   ", expected finite and >= 0");
        }
      if (r.position() != body.size())
        throw std::runtime_error("corrupt: " + std::to_string(body.size() - r.position()) +
                                 " unread bytes before the checksum");
    } catch (const std::runtime_error& e) {
      checksum_verdict();  // a damaged file is reported as damaged, not by its first symptom
      throw fail(e.what());
    }
    rows.fingerprint_ = fp;
    try {
      meanwhile(static_cast<const RoadmapRows<Config>&>(rows));
    } catch (...) {
      checksum_verdict();  // a damaged file is reported as damaged first here too
      throw;
    }
    checksum_verdict();

    check_roadmap_fingerprint(fp, expected, metric, path);
    return rows;
  }
  static void hold(RoadmapRows<Config>& rows, FileBytes bytes) { rows.file_ = std::move(bytes); }
  /// A version-5 image, checked as map_roadmap checks it (but for the nearest-milestone index,
  /// which rows never use: its bytes are checksummed), as rows over its arrays (the milestones
  /// and row starts copied, the edges read in place).
  static RoadmapRows<Config> from_mapped(std::string_view data, const std::filesystem::path& path,
                                         const Fingerprint& expected,
                                         const std::optional<std::string>& metric) {
    constexpr int dim = Config::RowsAtCompileTime;
    const MappedArrays m =
        check_mapped_image<dim, WeightedMetric<dim>>(data, path, expected, metric, nullptr);
    RoadmapRows<Config> rows;
    rows.milestones_.reserve(m.n);
    for (std::size_t v = 0; v < m.n; ++v)
      rows.milestones_.push_back(Eigen::Map<const Config>(m.milestones + dim * v));
    rows.row_start_.assign(m.rows, m.rows + m.n + 1);
    rows.targets_ = reinterpret_cast<const char*>(m.targets);
    rows.durations_ = reinterpret_cast<const char*>(m.durations);
    rows.stats_ = m.stats;
    rows.fingerprint_ = m.fingerprint;
    return rows;
  }
};

}  // namespace detail

/// Decodes a file image (what save_roadmap writes) into rows that point into `data`, with every
/// check of load_roadmap; `path` only names the file in messages, and `metric` (the description
/// of the metric the caller will look milestones up with, or nullopt) is checked against the
/// file's when `expected` does not name one.
template <class Config>
RoadmapRows<Config> decode_roadmap_rows(std::string_view data, const std::filesystem::path& path,
                                        const Fingerprint& expected,
                                        const std::optional<std::string>& metric) {
  return detail::RowsDecoder<Config>::decode(data, path, expected, metric,
                                             [](const RoadmapRows<Config>&) {});
}
/// The rows would point into a temporary that dies with the call.
template <class Config>
RoadmapRows<Config> decode_roadmap_rows(std::string&& data, const std::filesystem::path& path,
                                        const Fingerprint& expected,
                                        const std::optional<std::string>& metric) = delete;

/// Reads and decodes the roadmap file at `path` into rows (load_roadmap without the graph), with
/// all of its checks; `metric` is only described, for the check against the file's.
template <class Config, class Metric = WeightedMetric<Config::RowsAtCompileTime>>
RoadmapRows<Config> load_roadmap_rows(const std::filesystem::path& path,
                                      const Fingerprint& expected, Metric metric = Metric()) {
  detail::FileBytes data;
  try {
    data = detail::read_file_bytes(path, "roadmap");
  } catch (const std::runtime_error& e) {
    throw RoadmapFileError(path, e.what());
  }
  RoadmapRows<Config> rows =
      decode_roadmap_rows<Config>(data.view(), path, expected, detail::describe_metric(metric));
  detail::RowsDecoder<Config>::hold(rows, std::move(data));  // the buffer itself does not move
  return rows;
}

/// Decodes a file image (what save_roadmap writes) into a roadmap, with every check of
/// load_roadmap; `path` only names the file in messages. For tests and for images kept in memory.
template <class Config, class Metric = WeightedMetric<Config::RowsAtCompileTime>>
Roadmap<Config, Metric> decode_roadmap(std::string_view data, const std::filesystem::path& path,
                                       const Fingerprint& expected, Metric metric = Metric()) {
  const std::optional<std::string> described = detail::describe_metric(metric);
  // The graph is built while a large image's checksum is verified (RowsDecoder).
  std::optional<Roadmap<Config, Metric>> roadmap;
  detail::RowsDecoder<Config>::decode(
      data, path, expected, described, [&](const RoadmapRows<Config>& rows) {
        roadmap.emplace(roadmap_from_rows<Metric>(rows, std::move(metric)));
      });
  return std::move(*roadmap);
}

/// Loads the roadmap at `path`, built for `expected` (every key of expected must be in the file
/// with the same value; see fingerprint_mismatches) and looked up with `metric`, which must be the
/// metric the roadmap was built with when the file records one (the check is automatic). Throws
/// RoadmapFileError naming the file and what is wrong; see the file comment for the checks.
template <class Config, class Metric = WeightedMetric<Config::RowsAtCompileTime>>
Roadmap<Config, Metric> load_roadmap(const std::filesystem::path& path, const Fingerprint& expected,
                                     Metric metric = Metric()) {
  if (roadmap_file_version(path) == RoadmapFormat::mapped_version)  // mapped, not read
    return roadmap_from_rows(map_roadmap<Config>(path, expected, metric), metric);
  detail::FileBytes data;
  try {
    data = detail::read_file_bytes(path, "roadmap");
  } catch (const std::runtime_error& e) {
    throw RoadmapFileError(path, e.what());
  }
  return decode_roadmap<Config, Metric>(data.view(), path, expected, std::move(metric));
}

}  // namespace rogue
