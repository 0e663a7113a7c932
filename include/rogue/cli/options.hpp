#pragma once
/// \file
/// The program's numeric options go through the library's one number check (rogue::NumberRule in
/// base/finite.hpp), as CLI11 validators: CLI11 puts the flag in front of the message, e.g.
/// "--time: expected a number > 0 or inf, got nan". CLI11's own PositiveNumber lets NaN through,
/// and its unsigned conversion wraps "-1" and saturates 2^64: whole numbers are checked here as
/// text, before any conversion.
#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "rogue/base/finite.hpp"

namespace rogue::cli {

/// A real-valued option admitted by `rule`.
inline CLI::Validator number_option(const NumberRule& rule) {
  return CLI::Validator(
      [rule](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v)) return "expected a number, got '" + text + "'";
        return number_problem(v, rule);
      },
      rule.describe());
}

/// A whole-number option in [lo, hi], digits only (no sign, no exponent, no wrap-around).
inline CLI::Validator whole_option(std::uint64_t lo,
                                   std::uint64_t hi = std::numeric_limits<std::uint64_t>::max()) {
  // The type's own limit is no range a user chose: "a whole number >= 0" reads better in --help
  // than "[0, 18446744073709551615]"; the limit is still named when a value passes it.
  const bool type_limit = hi == std::numeric_limits<std::uint64_t>::max() ||
                          hi == std::numeric_limits<unsigned>::max() ||
                          hi == static_cast<std::uint64_t>(std::numeric_limits<int>::max());
  const std::string range =
      type_limit ? "a whole number >= " + std::to_string(lo)
                 : "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const std::string limit = type_limit ? " (at most " + std::to_string(hi) + ")" : "";
  return CLI::Validator(
      [lo, hi, range, limit](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, v);
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == text.npos;
        if (!digits || r.ec != std::errc{} || r.ptr != end || v < lo || v > hi)
          return "expected " + range + limit + ", got '" + text + "'";
        return "";
      },
      range);
}

/// A file to write whose format the extension chooses: one of `extensions` (".json", ...), and
/// not a directory (refused before any work, not after it when the file is renamed into place).
inline CLI::Validator output_file_option(std::initializer_list<const char*> extensions) {
  std::string names;
  for (const char* e : extensions) names += std::string(names.empty() ? "" : ", ") + e;
  std::vector<std::string> list(extensions.begin(), extensions.end());
  return CLI::Validator(
      [list, names](std::string& text) -> std::string {
        const std::filesystem::path p(text);
        if (std::filesystem::is_directory(p))
          return "expected a file to write, got the directory '" + text + "'";
        if (std::find(list.begin(), list.end(), p.extension().string()) == list.end())
          return "expected a file name ending in " + names + ", got '" + text + "'";
        return "";
      },
      "FILE (" + names + ")");
}

/// A file to write of any name: not a directory.
inline CLI::Validator output_path_option() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (std::filesystem::is_directory(std::filesystem::path(text)))
          return "expected a file to write, got the directory '" + text + "'";
        return "";
      },
      "FILE");
}

/// The ranges of int-typed options.
inline constexpr std::uint64_t kIntMax = std::numeric_limits<int>::max();
inline constexpr std::uint64_t kUnsignedMax = std::numeric_limits<unsigned>::max();

}  // namespace rogue::cli
