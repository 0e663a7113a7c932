// libFuzzer harness: the weights loader (decode_policy) on arbitrary, resealed bytes (see
// reseal.hpp). Any input must load or be refused with PolicyFileError; anything else (an
// allocation the file's size cannot justify included: run_fuzz.sh caps memory) is a bug.
#include <cstddef>
#include <cstdint>

#include "reseal.hpp"
#include "rogue/controllers/policy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string image = rogue::fuzz::resealed(data, size);
  try {
    (void)rogue::decode_policy(image, "fuzz.weights", {});
  } catch (const rogue::PolicyFileError&) {
  }
  return 0;
}
