// libFuzzer harness: the scenario reader (YAML text -> Scenario) on arbitrary bytes. Any input
// must end in a Scenario or a refusal (an exception); a crash, a sanitizer report, a leak or a
// hang is a bug. Built and run by tests/fuzz/run_fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "rogue/io/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)rogue::parse_scenario(std::string(reinterpret_cast<const char*>(data), size),
                                "fuzz.yaml");
  } catch (const std::exception&) {
  }
  return 0;
}
