#pragma once
/// \file
/// Wall-clock stopwatch for budgets, the anytime record and the expansions' blossom stop.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <chrono>

namespace rogue::detail {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rogue::detail
