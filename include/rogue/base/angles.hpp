#pragma once
/// \file
/// Angle helpers shared by metrics, systems and controllers.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cmath>
#include <numbers>

namespace rogue {

/// Wraps an angle to [-pi, pi). Forced inline where the compiler allows: every integration step
/// of the planar vehicles calls it, and GCC stops inlining it into the roadmap builder's large
/// worker body otherwise (measured: 5x the instructions in calls, 6-12% slower builds).
#if defined(__GNUC__)
[[gnu::always_inline]]
#endif
inline double
wrap_angle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  if (a >= -std::numbers::pi && a < std::numbers::pi) return a;  // the common case, exact
  // One turn off: the difference of two wrapped angles always is. Avoids fmod on the hot path.
  if (a >= std::numbers::pi && a < 3 * std::numbers::pi) return a - two_pi;
  if (a < -std::numbers::pi && a >= -3 * std::numbers::pi) return a + two_pi;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a < 0) a += two_pi;
  return a - std::numbers::pi;
}

/// Signed shortest difference a - b on the circle, in [-pi, pi).
inline double angle_difference(double a, double b) {
  return wrap_angle(a - b);
}

}  // namespace rogue
