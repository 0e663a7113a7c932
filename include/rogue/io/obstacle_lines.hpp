#pragma once
/// \file
/// The scenario reader's fast path for long obstacle lists. yaml-cpp builds a node tree of seven
/// nodes per box and scans every character through its regular expressions: about 0.15 ms and
/// 5 KB per box, so 10^6 boxes took minutes and gigabytes. Obstacle lists in the one-line form
/// that write_scenario writes,
///
/// ```yaml
/// environment:
///   ...
///   obstacles:
///     - {type: box, center: [x, y], size: [w, h]}
/// ```
///
/// are read here with std::from_chars instead, and their lines are blanked before yaml-cpp sees
/// the text (so line numbers in its messages stay right). Anything else — another layout, a
/// comment or a blank line inside the list, a number in a form other than plain decimal, a size
/// that is not positive — leaves the whole text to yaml-cpp, so every error is still reported by
/// the one reader, with its key path.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "rogue/environment/geometry.hpp"

namespace rogue::detail {

struct ObstacleLines {
  std::vector<Box> boxes;
  std::string text;      ///< the input with `obstacles: []` and the obstacle lines blanked
  std::size_t line = 0;  ///< the line of `obstacles:` (0-based, as yaml-cpp's marks count)
};

/// Consumes a plain decimal number -?d+(.d*)?([eE][-+]?d+)? from the front of s; false (s
/// unspecified) when s does not start with one or it is out of the double range.
inline bool take_number(std::string_view& s, double& v) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i > start;
  };
  if (i < s.size() && s[i] == '-') ++i;
  if (!digits()) return false;
  if (i < s.size() && s[i] == '.') {
    ++i;
    digits();
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    if (!digits()) return false;
  }
  const auto r = std::from_chars(s.data(), s.data() + i, v);
  if (r.ec != std::errc{} || r.ptr != s.data() + i) return false;
  s.remove_prefix(i);
  return true;
}

inline bool take_literal(std::string_view& s, std::string_view literal) {
  if (s.substr(0, literal.size()) != literal) return false;
  s.remove_prefix(literal.size());
  return true;
}

/// `    - {type: box, center: [x, y], size: [w, h]}` with positive w and h, exactly.
inline std::optional<Box> box_line(std::string_view s) {
  Box b;
  double v[4];
  if (!take_literal(s, "    - {type: box, center: [") || !take_number(s, v[0]) ||
      !take_literal(s, ", ") || !take_number(s, v[1]) || !take_literal(s, "], size: [") ||
      !take_number(s, v[2]) || !take_literal(s, ", ") || !take_number(s, v[3]) ||
      !take_literal(s, "]}") || !s.empty())
    return std::nullopt;
  if (!(v[2] > 0.0) || !(v[3] > 0.0)) return std::nullopt;
  b.center = {v[0], v[1]};
  b.size = {v[2], v[3]};
  return b;
}

/// The obstacles of `text` when its environment's list is entirely in the one-line form (see the
/// file comment); nullopt otherwise, and then yaml-cpp reads everything.
inline std::optional<ObstacleLines> take_obstacle_lines(const std::string& text) {
  // The block map `environment:` at column 0, then its key `obstacles:` at column 2.
  std::size_t pos = text.rfind("environment:\n", 0) == 0 ? 0 : text.find("\nenvironment:\n");
  if (pos == std::string::npos) return std::nullopt;
  pos = text.find('\n', pos + (text[pos] == '\n' ? 1 : 0)) + 1;
  std::size_t key = std::string::npos;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line(text.data() + pos, end - pos);
    if (!line.empty() && line[0] != ' ') break;  // the next top-level key: environment ends
    if (line == "  obstacles:") {
      key = pos;
      break;
    }
    pos = end + 1;
  }
  if (key == std::string::npos) return std::nullopt;

  ObstacleLines out;
  std::size_t first = key + std::string_view("  obstacles:\n").size(), last = first;
  for (pos = first; pos < text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line(text.data() + pos, end - pos);
    if (!line.empty() && line.substr(0, 3) != "   " && line.substr(0, 4) != "  - ") {
      // The list ends only at the next key (of environment or of the file), not at a comment.
      if (line[0] == ' ' && line.substr(0, 2) != "  ") return std::nullopt;
      const std::string_view rest = line.substr(line[0] == ' ' ? 2 : 0);
      if (rest.empty() || rest[0] == ' ' || rest[0] == '#' || rest[0] == '-' || rest[0] == '\t')
        return std::nullopt;
      break;
    }
    const std::optional<Box> b = box_line(line);
    if (!b) return std::nullopt;  // a line of the list that is not in the one-line form
    out.boxes.push_back(*b);
    pos = end + 1;
    last = std::min(pos, text.size());
  }
  if (out.boxes.empty()) return std::nullopt;
  // Blank the lines (keeping their newlines) so that yaml-cpp's line numbers stay those of the
  // file, and give it an empty list in their place.
  out.line = static_cast<std::size_t>(std::count(text.begin(), text.begin() + key, '\n'));
  out.text.reserve(text.size());
  out.text.append(text, 0, key);
  out.text += "  obstacles: []\n";
  for (std::size_t i = first; i < last; ++i)
    if (text[i] == '\n') out.text += '\n';
  out.text.append(text, last, std::string::npos);
  return out;
}

}  // namespace rogue::detail
