#pragma once
/// \file
/// What every roadmap file format shares (versions 1-3, roadmap_io.hpp; version 5, mapped,
/// mapped_format.hpp and mapped_roadmap.hpp): the error a refused file raises, the format's
/// constants, the atomic write and the fingerprint check.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rogue/base/binary_file.hpp"
#include "rogue/base/fingerprint.hpp"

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
  /// The aligned layout that is used where it lies (roadmap/mapped_format.hpp).
  static constexpr std::uint32_t mapped_version = 5;
  /// The first mapped layout, without in-edges and index: refused, by name.
  static constexpr std::uint32_t retired_mapped_version = 4;
  static constexpr std::size_t header_size = 24;  ///< magic, version, dimension, file size
};

/// The format version of the roadmap file at `path` (its bytes 8-11), or 0 when it cannot be
/// read or does not begin like a roadmap file; the readers then say why.
inline std::uint32_t roadmap_file_version(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[12] = {};
  if (!in || !in.read(head, sizeof head) ||
      std::string_view(head, RoadmapFormat::magic.size()) != RoadmapFormat::magic)
    return 0;
  return detail::load_le<std::uint32_t>(head + 8);
}

namespace detail {

/// Writes a file image atomically; a failure is a RoadmapFileError naming the path.
inline void write_roadmap_image(const std::filesystem::path& path, std::string_view image) {
  try {
    write_file_atomically(path, image);
  } catch (const std::runtime_error& e) {
    throw RoadmapFileError(path, e.what());
  }
}

/// Throws RoadmapFileError with fingerprint_problem's message unless `fp` is what was asked for.
inline void check_roadmap_fingerprint(const Fingerprint& fp, const Fingerprint& expected,
                                      const std::optional<std::string>& metric,
                                      const std::filesystem::path& path) {
  if (std::string p = fingerprint_problem(fp, expected, metric); !p.empty())
    throw RoadmapFileError(path, p);
}

}  // namespace detail

}  // namespace rogue
