#pragma once
// The fuzzers of our binary files (roadmaps, weights) reseal every input: they write the input's
// size into the header's size field and a correct checksum at its end, so that mutations reach
// the structure behind the checksum instead of being refused by it. (The checksum and size checks
// themselves are a few lines that the unit tests cover.) A version-5 roadmap (mapped) gets its
// two checksums.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "rogue/base/binary_file.hpp"
#include "rogue/roadmap/mapped_format.hpp"  // the version-5 layout

namespace rogue::fuzz {

inline std::string resealed(const std::uint8_t* data, std::size_t size) {
  std::string image(reinterpret_cast<const char*>(data), size);
  if (image.size() < 32) return image;  // too short for header and checksum: refused as it is
  auto put = [&](std::size_t at, std::uint64_t v) {
    for (std::size_t i = 0; i < 8; ++i) image[at + i] = static_cast<char>((v >> (8 * i)) & 0xFF);
  };
  put(16, image.size());
  const auto version = detail::load_le<std::uint32_t>(image.data() + 8);
  using L = detail::MappedLayout;
  const auto header_end =
      image.size() >= L::fields + 8 ? detail::load_le<std::uint64_t>(image.data() + 40) : 0;
  if (image.compare(0, 8, "ROGUERMP") == 0 && version == 5 && header_end >= L::fields &&
      header_end <= image.size() - 8) {
    // The mapped layout (roadmap/mapped_roadmap.hpp): the arrays' word hash, then the header's.
    detail::WordHash arrays;
    for (std::size_t at = header_end; at + 8 <= image.size() - 8; at += 8)
      arrays.add(detail::load_le<std::uint64_t>(image.data() + at));
    put(L::checksum_at, arrays.value());
    put(image.size() - 8, detail::checksum_of(std::string_view(image).substr(0, header_end)));
    return image;
  }
  put(image.size() - 8, detail::checksum_of(std::string_view(image).substr(0, image.size() - 8)));
  return image;
}

}  // namespace rogue::fuzz
