#pragma once
/// \file
/// MappedRoadmap: a roadmap file of format version 5 (mapped_format.hpp) used where it lies: its
/// arrays read through a read-only memory map, checked once without copying, and planned on as
/// they are (a PlanningRoadmap, like Roadmap: the wavefront reads its stored in-edges, the
/// nearest-milestone lookup its stored FlatKdTree).
///
/// Why: loading a version-3 file reads every byte into memory and then builds the graph, its
/// in-edges and a KD-tree from it. A mapped file costs what checking it costs: map_roadmap maps
/// it, checks the header (magic, version, dimension, size, the header checksum, the offsets
/// against the sizes, the fingerprint), then streams once over the arrays, verifying the arrays
/// checksum and every index and value on the way (finite milestones within +-kCoordinateLimit,
/// row starts, targets and sources that name another milestone, finite durations >= 0, in-edges
/// that carry the out-edges' sources, targets and durations (their sums compared), and the index
/// against the milestones (FlatKdTree::problem)), as load_roadmap does. A damaged array is
/// reported as damaged (the checksum's verdict comes first, as in version 3).
///
/// save_mapped_roadmap writes it; load_roadmap builds a Roadmap from it (roadmap_from_rows), and
/// load_roadmap_rows reads it as rows. A MappedRoadmap may also hold an image in memory
/// (from_image: what the program plans on after building a roadmap, or after reading a
/// version-3 file).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "rogue/base/binary_file.hpp"
#include "rogue/base/mapped_file.hpp"
#include "rogue/concepts/planning_roadmap.hpp"
#include "rogue/nn/flat_kd_tree.hpp"
#include "rogue/roadmap/mapped_check.hpp"
#include "rogue/roadmap/mapped_format.hpp"
#include "rogue/roadmap/roadmap.hpp"
#include "rogue/roadmap/roadmap_file.hpp"

namespace rogue {

/// Writes `rows` (a Roadmap, RoadmapRows, MappedRoadmap, ...) to `path` in format version 5, its
/// nearest-milestone index under `metric` (the one the roadmap is looked up with), atomically as
/// save_roadmap. Throws std::invalid_argument for an empty roadmap.
template <RoadmapInRows R, class Metric>
void save_mapped_roadmap(const std::filesystem::path& path, const R& rows, const Metric& metric) {
  detail::write_roadmap_image(path, detail::encode_mapped_rows<R::dimension>(rows, metric));
}
/// The same for a roadmap that knows its metric (Roadmap, MappedRoadmap).
template <RoadmapInRows R>
requires requires(const R& r) {
  r.metric();
}
void save_mapped_roadmap(const std::filesystem::path& path, const R& roadmap) {
  save_mapped_roadmap(path, roadmap, roadmap.metric());
}

/// A version-5 roadmap, mapped read-only from its file (map) or held in memory (from_image),
/// checked; its arrays are read where they lie. A PlanningRoadmap. Move-only.
template <class Config, class Metric = WeightedMetric<Config::RowsAtCompileTime>>
class MappedRoadmap {
  // Milestones are read through Config pointers into the file: no padding, and every milestone's
  // offset from a 64-byte aligned array is a multiple of the type's alignment.
  static_assert(sizeof(Config) == 8 * Config::RowsAtCompileTime &&
                    (8 * Config::RowsAtCompileTime) % alignof(Config) == 0 &&
                    alignof(Config) <= detail::MappedLayout::alignment,
                "rogue: a mapped roadmap's configurations are packed doubles");

 public:
  using ConfigType = Config;
  using MetricType = Metric;
  static constexpr int dimension = Config::RowsAtCompileTime;

  std::size_t num_milestones() const { return a_.n; }
  std::size_t num_edges() const { return a_.m; }
  bool empty() const { return a_.n == 0; }
  /// Milestone v, where it lies in the file.
  const Config& milestone(std::size_t v) const {
    return reinterpret_cast<const Config*>(a_.milestones)[v];
  }
  /// The milestones themselves: n x D values.
  const double* milestone_values() const { return a_.milestones; }
  std::size_t out_degree(std::size_t v) const {
    return static_cast<std::size_t>(a_.rows[v + 1] - a_.rows[v]);
  }
  OutEdge out_edge(std::size_t v, std::size_t j) const {
    const std::size_t k = static_cast<std::size_t>(a_.rows[v]) + j;
    return {a_.targets[k], a_.durations[k]};
  }
  std::size_t in_degree(std::size_t v) const {
    return static_cast<std::size_t>(a_.in_rows[v + 1] - a_.in_rows[v]);
  }
  InEdge in_edge(std::size_t v, std::size_t j) const {
    const std::size_t k = static_cast<std::size_t>(a_.in_rows[v]) + j;
    return {a_.in_sources[k], a_.in_durations[k]};
  }
  /// The compressed sparse rows themselves, out-edges (n + 1 row starts, m targets, m durations)
  /// and in-edges (n + 1 row starts, m sources, m durations).
  const std::uint64_t* row_starts() const { return a_.rows; }
  const std::uint32_t* targets() const { return a_.targets; }
  const double* durations() const { return a_.durations; }
  const std::uint64_t* in_row_starts() const { return a_.in_rows; }
  const std::uint32_t* in_sources() const { return a_.in_sources; }
  const double* in_durations() const { return a_.in_durations; }

  const Metric& metric() const { return index_.metric(); }
  /// The milestone closest to q under the metric (ties: smallest vertex) with its distance, as
  /// Roadmap::nearest_milestone answers it; nullopt when empty. O(log n) expected.
  std::optional<Neighbor> nearest_milestone(const Config& q) const { return index_.nearest(q); }
  /// Statistics of the build (as stored; yours to update, e.g. the build time, not stored).
  RoadmapStats& stats() { return a_.stats; }
  const RoadmapStats& stats() const { return a_.stats; }
  const Fingerprint& fingerprint() const { return a_.fingerprint; }
  /// The image's size in bytes (the file's).
  std::size_t file_size() const { return a_.size; }

  /// Checks an image (mapped or not: `data` must outlive the result's use of it, and start at an
  /// 8-byte aligned address, or std::invalid_argument) and returns the roadmap over it, looked
  /// up with `metric` (checked against the file's, as load_roadmap checks it).
  static MappedRoadmap over(std::string_view data, const std::filesystem::path& path,
                            const Fingerprint& expected, Metric metric = Metric()) {
    MappedRoadmap r;
    r.a_ = detail::check_mapped_image<dimension>(data, path, expected,
                                                 detail::describe_metric(metric), &metric);
    r.index_ = FlatKdTree<Config, Metric>(std::move(metric), r.a_.n, r.a_.index_levels,
                                          r.a_.index_ids, r.a_.index_points, r.a_.index_boxes);
    return r;
  }
  /// Maps the file at `path` and checks it (map_roadmap).
  static MappedRoadmap map(const std::filesystem::path& path, const Fingerprint& expected,
                           Metric metric = Metric()) {
    detail::MappedFile file;
    try {
      file = detail::MappedFile(path, "roadmap");
    } catch (const std::runtime_error& e) {
      throw RoadmapFileError(path, e.what());
    }
    MappedRoadmap r = over(file.view(), path, expected, std::move(metric));
    r.file_ = std::move(file);  // the mapping itself does not move
    return r;
  }
  /// Checks an image held in memory (encode_mapped_rows's, say) and keeps it; `path` names it in
  /// messages.
  static MappedRoadmap from_image(std::string image, const std::filesystem::path& path,
                                  const Fingerprint& expected, Metric metric = Metric()) {
    // The string stays where it is on the heap (its buffer, from operator new, is aligned for
    // any fundamental type, as the arrays need).
    auto held = std::make_unique<const std::string>(std::move(image));
    MappedRoadmap r = over(*held, path, expected, std::move(metric));
    r.image_ = std::move(held);
    return r;
  }

 private:
  detail::MappedFile file_;
  std::unique_ptr<const std::string> image_;
  detail::MappedArrays a_;
  FlatKdTree<Config, Metric> index_;
};

/// Maps the version-5 roadmap file at `path` read-only and checks it (see the file comment),
/// built for `expected` and looked up with `metric` (checked as load_roadmap checks them). Throws
/// RoadmapFileError naming the file and the first problem.
template <class Config, class Metric = WeightedMetric<Config::RowsAtCompileTime>>
MappedRoadmap<Config, Metric> map_roadmap(const std::filesystem::path& path,
                                          const Fingerprint& expected, Metric metric = Metric()) {
  return MappedRoadmap<Config, Metric>::map(path, expected, std::move(metric));
}

/// A PlanningRoadmap over anything in rows (a Roadmap, a file's RoadmapRows, an update's result),
/// its version-5 image held in memory and looked up with `metric`: what the program plans on
/// when it did not map a file.
template <class Metric, RoadmapInRows R>
auto mapped_from_rows(const R& rows, Metric metric) {
  using Config = std::decay_t<decltype(rows.milestone(0))>;
  return MappedRoadmap<Config, Metric>::from_image(
      detail::encode_mapped_rows<R::dimension>(rows, metric), "(in memory)", rows.fingerprint(),
      std::move(metric));
}

}  // namespace rogue
