#pragma once
/// \file
/// Durations in seconds as whole integration steps, checked: the one conversion every rollout,
/// expansion and roadmap build uses, so that no duration is silently cast (a T_max of 1e300 s was
/// `static_cast<int>(lround(1e300 / dt))`, undefined, and gave 0 edges; 0.001 s, under one step,
/// gave 0 edges too).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rogue/base/finite.hpp"

namespace rogue {

/// The most integration steps one duration may span: 10^8 (10^7 s at 0.1 s, 11.6 days at 0.01 s),
/// far below where an int overflows and above any rollout or plan segment a planner runs.
inline constexpr double kMaxDurationSteps = 1e8;

/// `seconds` as the nearest whole number of steps of `dt`. Throws std::invalid_argument naming
/// `what` when seconds or dt is not a finite number > 0, when the duration rounds to no step
/// (under half of dt), or when it spans more than kMaxDurationSteps steps.
inline int duration_steps(double seconds, double dt, std::string_view what) {
  const std::string name(what);
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument(name + ": the time step must be a number > 0, got " +
                                detail::format_double(dt));
  if (!(seconds > 0) || !std::isfinite(seconds))
    throw std::invalid_argument(name + ": expected a number of seconds > 0, got " +
                                detail::format_double(seconds));
  const double steps = std::round(seconds / dt);
  if (steps < 1)
    throw std::invalid_argument(name + ": " + detail::format_double(seconds) +
                                " s is under one integration step (" + detail::format_double(dt) +
                                " s)");
  if (steps > kMaxDurationSteps)
    throw std::invalid_argument(name + ": " + detail::format_double(seconds) + " s is " +
                                detail::format_double(steps) + " integration steps of " +
                                detail::format_double(dt) + " s, more than the limit of 1e8");
  return static_cast<int>(steps);
}

/// As duration_steps, but a duration under one step counts as one (a control period shorter than
/// the integration step holds each control for one step).
inline int at_least_one_step(double seconds, double dt, std::string_view what) {
  if (seconds > 0 && std::isfinite(seconds) && dt > 0 && std::round(seconds / dt) < 1) return 1;
  return duration_steps(seconds, dt, what);
}

}  // namespace rogue
