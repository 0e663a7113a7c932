// libFuzzer harness: the roadmap loader (decode_roadmap) on arbitrary, resealed bytes (see
// reseal.hpp). Any input must load or be refused with RoadmapFileError; anything else is a bug.
#include <cstddef>
#include <cstdint>

#include "reseal.hpp"
#include "rogue/roadmap/roadmap_io.hpp"
#include "rogue/spaces/weighted_metric.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string image = rogue::fuzz::resealed(data, size);
  try {
    (void)rogue::decode_roadmap<Eigen::Vector3d>(image, "fuzz.roadmap", {},
                                                 rogue::se2_metric(1.0, 0.5));
  } catch (const rogue::RoadmapFileError&) {
  }
  return 0;
}
