#pragma once
/// \file
/// What a roadmap file says of itself, read without knowing its robot: its format version,
/// dimension, size, counts, statistics and fingerprint (`rogue roadmap info`).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rogue/base/binary_file.hpp"
#include "rogue/base/fingerprint.hpp"
#include "rogue/concepts/roadmap_in_rows.hpp"
#include "rogue/roadmap/mapped_format.hpp"
#include "rogue/roadmap/roadmap_file.hpp"

namespace rogue {

/// What a roadmap file says of itself, read without knowing its robot (`rogue roadmap info`).
struct RoadmapFileInfo {
  std::uint32_t version = 0;
  std::uint32_t dimension = 0;
  std::uint64_t size = 0;  ///< bytes
  std::uint64_t milestones = 0, edges = 0;
  RoadmapStats stats;
  Fingerprint fingerprint;
  /// "3 (read and converted)", "5 (mapped: used where it lies)"
  std::string version_description() const {
    return std::to_string(version) + (version == RoadmapFormat::mapped_version
                                          ? " (mapped: used where it lies)"
                                          : " (read, then made mappable in memory)");
  }
};

/// Reads the header, fingerprint and statistics of the roadmap file at `path`, verifying its
/// framing and checksums (versions 1 to 3: the whole file's; version 5: the header's and the
/// arrays'), not the values a reader for its robot checks. Throws RoadmapFileError.
inline RoadmapFileInfo read_roadmap_info(const std::filesystem::path& path) {
  detail::FileBytes bytes;
  try {
    bytes = detail::read_file_bytes(path, "roadmap");
  } catch (const std::runtime_error& e) {
    throw RoadmapFileError(path, e.what());
  }
  const std::string_view data = bytes.view();
  RoadmapFileInfo info;
  try {
    if (data.size() < RoadmapFormat::header_size ||
        data.substr(0, RoadmapFormat::magic.size()) != RoadmapFormat::magic)
      throw std::runtime_error("not a rogue roadmap file (no \"ROGUERMP\" magic at the start)");
    info.version = detail::load_le<std::uint32_t>(data.data() + 8);
    info.dimension = detail::load_le<std::uint32_t>(data.data() + 12);
    info.size = data.size();
    std::size_t pos = RoadmapFormat::header_size;
    if (info.version == RoadmapFormat::mapped_version) {
      using L = detail::MappedLayout;
      (void)detail::sized_body(data, L::fields);
      const std::uint64_t at = detail::load_le<std::uint64_t>(data.data() + L::offset_at[0]);
      if (at < L::fields || at > data.size() - 8)
        throw std::runtime_error("corrupt: the milestones' offset lies outside the file");
      if (detail::load_le<std::uint64_t>(data.data() + data.size() - 8) !=
          detail::checksum_of(data.substr(0, static_cast<std::size_t>(at))))
        throw std::runtime_error("corrupt: header checksum mismatch");
      detail::WordHash arrays;
      for (std::size_t w = static_cast<std::size_t>(at); w + 8 < data.size(); w += 8)
        arrays.add(detail::load_le<std::uint64_t>(data.data() + w));
      if (arrays.value() != detail::load_le<std::uint64_t>(data.data() + L::checksum_at))
        throw std::runtime_error("corrupt: arrays checksum mismatch");
      info.milestones = detail::load_le<std::uint64_t>(data.data() + L::n_at);
      info.edges = detail::load_le<std::uint64_t>(data.data() + L::m_at);
      pos = L::fields;
    } else if (info.version >= RoadmapFormat::oldest_version &&
               info.version <= RoadmapFormat::version) {
      (void)detail::verified_body(data, RoadmapFormat::header_size);
    } else {
      throw std::runtime_error("unsupported format version " + std::to_string(info.version));
    }
    detail::ByteReader r(data.substr(0, data.size() - 8), pos);
    info.fingerprint = r.fingerprint();
    for (std::uint64_t* v :
         {&info.stats.milestones, &info.stats.rejected_milestones, &info.stats.edges,
          &info.stats.rollouts, &info.stats.dynamics_steps, &info.stats.controller_calls})
      *v = r.u64();
    if (info.version != RoadmapFormat::mapped_version) {
      if (info.version == 1) (void)r.f64();
      info.milestones = r.u64();
      (void)r.skip_items(info.milestones, 8 * std::size_t{info.dimension}, "milestone");
      info.edges = r.u64();
    }
  } catch (const std::runtime_error& e) {
    throw RoadmapFileError(path, e.what());
  }
  return info;
}

}  // namespace rogue
