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
/// the statistics); a loaded roadmap's stats().seconds is 0.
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
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "rogue/io/binary_file.hpp"
#include "rogue/roadmap/roadmap.hpp"

namespace rogue {

/// A roadmap file that cannot be written, or that is refused on loading. what() reads
/// "<path>: <problem>".
class RoadmapFileError : public FileError {
 public:
  using FileError::FileError;
};

/// The roadmap file format's identification and layout constants.
struct RoadmapFormat {
  static constexpr std::string_view magic{"ROGUERMP", 8};
  static constexpr std::uint32_t version = 3;
  static constexpr std::uint32_t oldest_version = 1;  ///< also stored the build time
  static constexpr std::size_t header_size = 24;      ///< magic, version, dimension, file size
};

namespace detail {

/// The file image of a roadmap, checksum included (no validation: save_roadmap validates).
template <class Config, class Metric>
std::string encode_roadmap(const Roadmap<Config, Metric>& roadmap) {
  constexpr int dim = Roadmap<Config, Metric>::dimension;
  ByteWriter w;
  w.header(RoadmapFormat::magic, RoadmapFormat::version, static_cast<std::uint32_t>(dim));
  w.fingerprint(roadmap.fingerprint());
  const RoadmapStats& s = roadmap.stats();
  for (const std::uint64_t v : {s.milestones, s.rejected_milestones, s.edges, s.rollouts,
                                s.dynamics_steps, s.controller_calls})
    w.u64(v);
  const std::size_t n = roadmap.num_milestones();
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("save_roadmap: " + std::to_string(n) +
                                " milestones; the file format holds fewer than 2^32");
  w.reserve(8 * (2 + static_cast<std::size_t>(dim) * n) + 4 * n + 12 * roadmap.num_edges() + 8);
  w.u64(n);
  for (std::size_t v = 0; v < n; ++v)
    for (int a = 0; a < dim; ++a) w.f64(roadmap.milestone(v)[a]);
  w.u64(roadmap.num_edges());
  const auto& g = roadmap.graph();
  for (std::size_t v = 0; v < n; ++v) w.u32(static_cast<std::uint32_t>(boost::out_degree(v, g)));
  for (std::size_t v = 0; v < n; ++v)
    for (auto [e, end] = boost::out_edges(v, g); e != end; ++e)
      w.u32(static_cast<std::uint32_t>(boost::target(*e, g)));
  for (std::size_t v = 0; v < n; ++v)
    for (auto [e, end] = boost::out_edges(v, g); e != end; ++e) w.f64(g[*e].duration);
  return w.seal();
}

}  // namespace detail

/// Writes `roadmap` to `path` atomically (a temporary file beside it, then a rename over it).
/// Throws std::invalid_argument for an empty roadmap (load_roadmap would refuse it) and
/// RoadmapFileError when the file cannot be written; the target is then left as it was.
template <class Config, class Metric>
void save_roadmap(const std::filesystem::path& path, const Roadmap<Config, Metric>& roadmap) {
  if (roadmap.empty())
    throw std::invalid_argument("save_roadmap: refusing to save an empty roadmap to " +
                                path.string());
  const std::string image = detail::encode_roadmap(roadmap);
  try {
    detail::write_file_atomically(path, image);
  } catch (const std::runtime_error& e) {
    throw RoadmapFileError(path, e.what());
  }
}

/// Decodes a file image (what save_roadmap writes) into a roadmap, with every check of
/// load_roadmap; `path` only names the file in messages. For tests and for images kept in memory.
template <class Config, class Metric = WeightedMetric<Config::RowsAtCompileTime>>
Roadmap<Config, Metric> decode_roadmap(std::string_view data, const std::filesystem::path& path,
                                       const Fingerprint& expected, Metric metric = Metric()) {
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
    throw fail("truncated: file ends after " + std::to_string(size) + " bytes, expected at least " +
               std::to_string(RoadmapFormat::header_size) + " (the header)");
  detail::ByteReader header(data, RoadmapFormat::magic.size());
  const std::uint32_t version = header.u32();
  if (version < RoadmapFormat::oldest_version || version > RoadmapFormat::version)
    throw fail("unsupported format version " + std::to_string(version) +
               " (this build reads versions " + std::to_string(RoadmapFormat::oldest_version) +
               " to " + std::to_string(RoadmapFormat::version) + ")");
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

  Roadmap<Config, Metric> roadmap(metric);
  Fingerprint fp;
  try {
    detail::ByteReader r(body, RoadmapFormat::header_size);
    fp = r.fingerprint();
    RoadmapStats& st = roadmap.stats();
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
    for (std::uint64_t v = 0; v < n; ++v) {
      Config q;
      for (int a = 0; a < dim; ++a) q[a] = r.f64();
      if (!all_finite(q))
        throw std::runtime_error("milestone " + std::to_string(v) +
                                 " is not finite: " + detail::format_values(q));
      if (!(q.cwiseAbs().maxCoeff() <= kCoordinateLimit))
        throw std::runtime_error("milestone " + std::to_string(v) + " " + detail::format_values(q) +
                                 " lies beyond +-1e6, expected coordinates within it");
      roadmap.add_milestone(q);
    }
    const std::uint64_t m = r.u64();
    r.need_items(m, version >= 3 ? 12 : 24, "edge");
    auto check_edge = [&](std::uint64_t k, std::uint64_t s, std::uint64_t t, double d) {
      if (s >= n || t >= n)
        throw std::runtime_error("edge " + std::to_string(k) + " (" + std::to_string(s) + " -> " +
                                 std::to_string(t) + ") refers to a missing milestone: " +
                                 "the file has " + std::to_string(n) + " milestones");
      if (s == t)
        throw std::runtime_error("edge " + std::to_string(k) + " (" + std::to_string(s) + " -> " +
                                 std::to_string(t) + ") is a self-loop: expected two milestones");
      if (!(d >= 0.0) || !std::isfinite(d))
        throw std::runtime_error("edge " + std::to_string(k) + " (" + std::to_string(s) + " -> " +
                                 std::to_string(t) + ") has duration " + detail::format_double(d) +
                                 ", expected finite and >= 0");
    };
    if (version >= 3) {
      // Rows: out-degrees, then targets, then durations, read in place from the image and given
      // to the graph as they are (Roadmap::assign_edges): no edge list in between.
      const char* degrees = body.data() + r.skip_items(n, 4, "out-degree");
      std::vector<std::uint32_t> source(static_cast<std::size_t>(m));
      std::uint64_t k = 0;
      for (std::uint64_t v = 0; v < n; ++v) {
        const auto degree = detail::load_le<std::uint32_t>(degrees + 4 * v);
        if (degree > m - k)
          throw std::runtime_error("corrupt: the out-degrees add up to more than the " +
                                   std::to_string(m) + " edges");
        std::fill_n(source.begin() + static_cast<std::ptrdiff_t>(k), degree,
                    static_cast<std::uint32_t>(v));
        k += degree;
      }
      if (k != m)
        throw std::runtime_error("corrupt: the out-degrees add up to " + std::to_string(k) +
                                 ", expected " + std::to_string(m) + " edges");
      const char* targets = body.data() + r.skip_items(m, 4, "edge target");
      const char* durations = body.data() + r.skip_items(m, 8, "edge duration");
      auto source_of = [&source](std::size_t e) -> std::size_t { return source[e]; };
      auto target_of = [targets](std::size_t e) -> std::size_t {
        return detail::load_le<std::uint32_t>(targets + 4 * e);
      };
      auto duration_of = [durations](std::size_t e) {
        return std::bit_cast<double>(detail::load_le<std::uint64_t>(durations + 8 * e));
      };
      for (std::uint64_t e = 0; e < m; ++e) check_edge(e, source[e], target_of(e), duration_of(e));
      roadmap.assign_edges(static_cast<std::size_t>(m), source_of, target_of, duration_of);
    } else {  // triples
      std::vector<RoadmapEdge> edges(static_cast<std::size_t>(m));
      for (RoadmapEdge& e : edges) {
        e.source = r.u64();
        e.target = r.u64();
        e.duration = r.f64();
      }
      for (std::uint64_t e = 0; e < m; ++e)
        check_edge(e, edges[e].source, edges[e].target, edges[e].duration);
      roadmap.add_edges(edges);
    }
    if (r.position() != body.size())
      throw std::runtime_error("corrupt: " + std::to_string(body.size() - r.position()) +
                               " unread bytes before the checksum");
  } catch (const std::runtime_error& e) {
    checksum_verdict();  // a damaged file is reported as damaged, not by its first symptom
    throw fail(e.what());
  }
  checksum_verdict();

  // The caller's metric must be the one the roadmap was built with, or nearest-milestone lookups
  // would quietly differ: check it even when `expected` does not name it.
  Fingerprint asked = expected;
  if (!expected.find("metric") && fp.find("metric"))
    if (const auto m = detail::describe_metric(metric)) asked.set("metric", *m);
  const std::vector<std::string> diff = fingerprint_mismatches(fp, asked);
  if (!diff.empty()) {
    std::string s = "fingerprint mismatch: ";
    for (std::size_t i = 0; i < diff.size(); ++i) s += (i ? "; " : "") + diff[i];
    throw fail(s);
  }
  roadmap.fingerprint() = std::move(fp);
  return roadmap;
}

/// Loads the roadmap at `path`, built for `expected` (every key of expected must be in the file
/// with the same value; see fingerprint_mismatches) and looked up with `metric`, which must be the
/// metric the roadmap was built with when the file records one (the check is automatic). Throws
/// RoadmapFileError naming the file and what is wrong; see the file comment for the checks.
template <class Config, class Metric = WeightedMetric<Config::RowsAtCompileTime>>
Roadmap<Config, Metric> load_roadmap(const std::filesystem::path& path, const Fingerprint& expected,
                                     Metric metric = Metric()) {
  detail::FileBytes data;
  try {
    data = detail::read_file_bytes(path, "roadmap");
  } catch (const std::runtime_error& e) {
    throw RoadmapFileError(path, e.what());
  }
  return decode_roadmap<Config, Metric>(data.view(), path, expected, std::move(metric));
}

}  // namespace rogue
