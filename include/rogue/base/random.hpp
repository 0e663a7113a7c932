#pragma once
/// \file
/// The one random number generator every rogue component draws from.
///
/// Why our own: std::uniform_real_distribution and friends are implementation-defined, so the same
/// seed would give different plans with different standard libraries. These helpers are fully
/// specified, so a seed names a result.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rogue {

/// 64-bit Mersenne twister with fully specified derived distributions.
class Rng {
 public:
  using result_type = std::uint64_t;
  explicit Rng(std::uint64_t seed = 1) : engine_(seed) {}

  static constexpr result_type min() { return std::mt19937_64::min(); }
  static constexpr result_type max() { return std::mt19937_64::max(); }
  result_type operator()() { return engine_(); }

  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Uniform integer in [lo, hi] (inclusive). Requires lo <= hi.
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi) {
    const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
    if (span == 0) return static_cast<std::int64_t>(engine_());  // full 64-bit range
    // Rejection keeps the draw unbiased.
    const std::uint64_t limit = max() - max() % span;
    std::uint64_t r;
    do r = engine_();
    while (r >= limit);
    return lo + static_cast<std::int64_t>(r % span);
  }
  /// Uniform angle in [-pi, pi).
  double angle() { return uniform(-std::numbers::pi, std::numbers::pi); }
  /// A new generator whose stream is independent of this one (for a worker or a sub-task).
  Rng split() { return Rng(engine_() ^ 0x9E3779B97F4A7C15ull); }

  /// The generator's full state as text (the standard's textual form), for checkpoints.
  std::string save_state() const {
    std::ostringstream out;
    out << engine_;
    return out.str();
  }
  /// Restores a state from save_state(); throws std::invalid_argument when it does not parse.
  void restore_state(const std::string& state) {
    std::istringstream in(state);
    std::mt19937_64 e;
    in >> e;
    if (!in) throw std::invalid_argument("Rng: not a saved generator state");
    engine_ = e;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace rogue
