// The binary file framing (base/binary_file.hpp) shared by roadmap and weights files.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "rogue/base/binary_file.hpp"

using namespace rogue;
using rogue::detail::ByteReader;
using rogue::detail::ByteWriter;

namespace {

/// A fingerprint block of `n` entries, the last key repeating the first when `duplicate`.
std::string fingerprint_block(std::size_t n, bool duplicate) {
  ByteWriter w;
  w.header("ROGUETST", 1, 0);  // 24 bytes; seal() fills in the size there
  w.u64(n);
  for (std::size_t i = 0; i < n; ++i) {
    w.text(duplicate && i + 1 == n ? "k0" : "k" + std::to_string(i));
    w.text("v" + std::to_string(i));
  }
  return w.seal();
}

}  // namespace

TEST_CASE("a fingerprint of 200 000 entries decodes in one pass, a repeated key is corrupt") {
  // Decoding compared each key with every earlier one: 100 k entries (5.9 MB) took 19.9 s of
  // CPU; this size would take minutes. Now a hash of the keys: linear.
  const std::string ok = fingerprint_block(200'000, false);
  ByteReader r(ok, 24);
  const Fingerprint fp = r.fingerprint();
  REQUIRE(fp.size() == 200'000);
  CHECK(fp.entries().front().first == "k0");
  CHECK(*fp.find("k199999") == "v199999");
  const std::string bad = fingerprint_block(200'000, true);
  ByteReader rb(bad, 24);
  CHECK_THROWS_WITH_AS(rb.fingerprint(), "corrupt: fingerprint key k0 twice", std::runtime_error);
  CHECK_THROWS_AS(Fingerprint::from_entries({{"a", "1"}, {"b", "2"}, {"a", "3"}}),
                  std::invalid_argument);
  CHECK(Fingerprint::from_entries({{"b", "2"}, {"a", "1"}}).entries().front().first == "b");
}
