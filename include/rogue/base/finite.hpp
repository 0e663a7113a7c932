#pragma once
/// \file
/// The one numeric validation every input goes through (library parameters, file fields,
/// command-line options):
/// - all_finite(v): no NaN and no infinity in a vector (an Eigen vector or any range of numbers);
/// - NumberRule: what a number may be (a range, whether infinity means "no limit"); NaN is never
///   admitted, so NaN can never mean "unlimited";
/// - checked_finite(v, name): v when every element is finite, else std::invalid_argument
///   "<name>: expected finite numbers, got (1, nan)";
/// - number_problem(v, rule): "" or "expected a number > 0, got nan";
/// - checked(v, rule, name): v, or std::invalid_argument "<name>: expected ..., got ...", where
///   name is what the user wrote (a flag, a file key) or the library field;
/// - detail::format_double: the shortest text that reads back as v, which every message prints
///   numbers with (std::to_string writes DBL_MAX with 310 digits and 1e-9 as 0.000000).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <charconv>
#include <cmath>
#include <concepts>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rogue {

namespace detail {
/// Shortest exact text of v ("0.1", "1e+300", "nan", "inf").
inline std::string format_double(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// "(a, b, c)" with format_double.
template <class V>
std::string format_values(const V& v) {
  std::string s = "(";
  for (decltype(v.size()) i = 0; i < v.size(); ++i)
    s += (i ? ", " : "") + format_double(static_cast<double>(v[i]));
  return s + ")";
}
}  // namespace detail

template <class V>
bool all_finite(const V& v) {
  if constexpr (requires {
                  { v.allFinite() } -> std::convertible_to<bool>;
                }) {
    return v.allFinite();
  } else {
    for (const auto& e : v)
      if (!std::isfinite(static_cast<double>(e))) return false;
    return true;
  }
}

/// The numbers an option or field admits: min <= v <= max (min < v with min_exclusive, v < max
/// with max_exclusive), finite unless allow_infinity (then +inf passes when max is +inf: "no
/// limit"). NaN never passes.
struct NumberRule {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool allow_infinity = false;
  bool max_exclusive = false;

  bool admits(double v) const {
    if (std::isnan(v)) return false;
    if (std::isinf(v)) return allow_infinity && v > 0 && std::isinf(max);
    return (min_exclusive ? v > min : v >= min) && (max_exclusive ? v < max : v <= max);
  }
  /// "a number > 0", "a number in [0, 1]", "a number in [0, 1.5)", "a number >= 0 or inf".
  std::string describe() const {
    const bool low = std::isfinite(min), high = std::isfinite(max);
    std::string s = "a number";
    if (low && high)
      s += std::string(" in ") + (min_exclusive ? "(" : "[") + detail::format_double(min) + ", " +
           detail::format_double(max) + (max_exclusive ? ")" : "]");
    else if (low)
      s += (min_exclusive ? " > " : " >= ") + detail::format_double(min);
    else if (high)
      s += (max_exclusive ? " < " : " <= ") + detail::format_double(max);
    if (allow_infinity && !high) s += " or inf";
    return s;
  }
};

/// The largest magnitude of a coordinate in a world, a milestone or a state our files hold (m,
/// rad): past it a grid's cell count overflows and a 1 m footprint is below the numbers'
/// resolution.
inline constexpr double kCoordinateLimit = 1e6;

/// The common rules.
inline constexpr NumberRule kFinite{};
inline constexpr NumberRule kPositive{.min = 0, .min_exclusive = true};
inline constexpr NumberRule kNonNegative{.min = 0};
/// A limit: > 0, or inf for none.
inline constexpr NumberRule kPositiveOrUnlimited{
    .min = 0, .min_exclusive = true, .allow_infinity = true};
inline constexpr NumberRule kNonNegativeOrUnlimited{.min = 0, .allow_infinity = true};

/// "" when `rule` admits v, else "expected <rule>, got <v>".
inline std::string number_problem(double v, const NumberRule& rule) {
  if (rule.admits(v)) return "";
  return "expected " + rule.describe() + ", got " + detail::format_double(v);
}

/// v when `rule` admits it; else throws std::invalid_argument("<name>: expected ..., got ...").
inline double checked(double v, const NumberRule& rule, std::string_view name) {
  if (const std::string p = number_problem(v, rule); !p.empty())
    throw std::invalid_argument(std::string(name) + ": " + p);
  return v;
}

/// v when every element of it is finite; else throws
/// std::invalid_argument("<name>: expected finite numbers, got (1, nan)").
template <class V>
const V& checked_finite(const V& v, std::string_view name) {
  if (!all_finite(v))
    throw std::invalid_argument(std::string(name) + ": expected finite numbers, got " +
                                detail::format_values(v));
  return v;
}

}  // namespace rogue
