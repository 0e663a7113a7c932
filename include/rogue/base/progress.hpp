#pragma once
/// \file
/// The one way long work (roadmap builds, training, benchmark suites, the demo) reports progress:
/// done/total, rate and ETA, with durations rounded to what they mean ("3 min 05 s", not
/// "185.0234 s").

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace rogue {

/// A duration for people: "0.35 s", "4.2 s", "42 s", "3 min 05 s", "2 h 07 min"; "?" when not
/// finite or negative.
inline std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  char buf[48];
  if (seconds < 1)
    std::snprintf(buf, sizeof buf, "%.2f s", seconds);
  else if (seconds < 10)
    std::snprintf(buf, sizeof buf, "%.1f s", seconds);
  else if (seconds < 59.5)
    std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  else if (const long s = std::lround(seconds); s < 3600)
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  else if (const long m = std::lround(seconds / 60); m < 100'000'000)
    std::snprintf(buf, sizeof buf, "%ld h %02ld min", m / 60, m % 60);
  else
    return "years";
  return buf;
}

/// A rate for people, to three significant digits ("1240 steps/s", "3.57 runs/s"); work slower
/// than one unit a second reads better per unit ("12 s/run").
inline std::string format_rate(double per_second, std::string_view unit) {
  if (!std::isfinite(per_second) || per_second <= 0) return "? " + std::string(unit) + "/s";
  if (per_second < 1) return format_duration(1 / per_second) + "/" + std::string(unit);
  char buf[48];
  if (per_second < 100) {
    std::snprintf(buf, sizeof buf, "%.3g", per_second);
  } else {
    const double step = std::pow(10.0, std::floor(std::log10(per_second)) - 2);
    std::snprintf(buf, sizeof buf, "%.0f", std::round(per_second / step) * step);
  }
  return std::string(buf) + " " + std::string(unit) + "/s";
}

/// "12/40 runs, 8.1 s/run, 1 min 37 s elapsed, ETA 3 min 47 s": `done` of `total` units after
/// `elapsed` seconds of this process's work, with the ETA at the rate so far. `done_before`
/// units were done before this process started (a resumed run): they count towards done/total
/// but not towards the rate.
inline std::string progress_text(std::size_t done, std::size_t total, double elapsed,
                                 std::string_view unit, std::size_t done_before = 0) {
  std::string s = std::to_string(done) + "/" + std::to_string(total) + " " + std::string(unit);
  const std::size_t here = done >= done_before ? done - done_before : 0;
  const double rate = elapsed > 0 && here > 0 ? static_cast<double>(here) / elapsed : NAN;
  std::string single(unit);
  if (single.size() > 1 && single.back() == 's') single.pop_back();
  if (here > 0) s += ", " + format_rate(rate, single);
  s += ", " + format_duration(elapsed) + " elapsed";
  if (done >= total) return s + ", done";
  return s + ", ETA " + format_duration(static_cast<double>(total - done) / rate);
}

}  // namespace rogue
