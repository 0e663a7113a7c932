#pragma once
// The fuzzers of our binary files (roadmaps, weights) reseal every input: they write the input's
// size into the header's size field and a correct checksum at its end, so that mutations reach
// the structure behind the checksum instead of being refused by it. (The checksum and size checks
// themselves are a few lines that the unit tests cover.)
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "rogue/base/binary_file.hpp"

namespace rogue::fuzz {

inline std::string resealed(const std::uint8_t* data, std::size_t size) {
  std::string image(reinterpret_cast<const char*>(data), size);
  if (image.size() < 32) return image;  // too short for header and checksum: refused as it is
  auto put = [&](std::size_t at, std::uint64_t v) {
    for (std::size_t i = 0; i < 8; ++i) image[at + i] = static_cast<char>((v >> (8 * i)) & 0xFF);
  };
  put(16, image.size());
  put(image.size() - 8, detail::checksum_of(std::string_view(image).substr(0, image.size() - 8)));
  return image;
}

}  // namespace rogue::fuzz
