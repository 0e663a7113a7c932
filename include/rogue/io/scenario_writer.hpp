#pragma once
/// \file
/// Writing scenario files (the layout is described in scenario.hpp), the inverse of
/// load_scenario: what write_scenario writes loads back as an equal Scenario (every number in its
/// shortest exact form, so doubles round-trip bit for bit).
///
/// The text is put together here, line by line, rather than by yaml-cpp's emitter, which takes
/// ~75 us per obstacle (over a minute for 10^6 boxes); the emitter only quotes strings. Numbers
/// are detail::format_double's shortest exact text.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <utility>

#include "rogue/base/binary_file.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/environment/site_generator.hpp"
#include "rogue/io/scenario_types.hpp"

namespace rogue {

namespace detail {

/// A string as one YAML scalar, quoted by yaml-cpp's emitter when it needs to be.
inline std::string yaml_scalar(const std::string& text) {
  YAML::Emitter out;
  out << text;
  return out.c_str();
}

template <class V>
void append_numbers(std::string& out, const V& v) {
  out += '[';
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    out += format_double(static_cast<double>(v[i]));
  }
  out += ']';
}

inline void append_query(std::string& out, const Query& q) {
  out += "start: ";
  append_numbers(out, q.start);
  out += ", goal: ";
  append_numbers(out, q.goal);
}

/// One obstacle line, `    - {type: box, center: [x, y], size: [w, h]}`: the form the reader's
/// fast path for long obstacle lists recognises (scenario_reader.hpp).
inline void append_box_line(std::string& out, const Box& b) {
  out += "    - {type: box, center: ";
  append_numbers(out, b.center);
  out += ", size: ";
  append_numbers(out, b.size);
  out += "}\n";
}

}  // namespace detail

/// The scenario as YAML text, one obstacle and one query per line. The robot's own start and goal
/// are written only when the queries came from them (queries_from_robot); otherwise the file has
/// a `queries` list. `file` is not written (it is where a scenario was read from); a MuJoCo model
/// is written as an absolute path.
inline std::string scenario_yaml(const Scenario& sc) {
  std::string out;
  out.reserve(256 + 64 * sc.world.boxes().size() + 96 * sc.queries.size());
  out += "name: " + detail::yaml_scalar(sc.name) + "\n";
  out += "environment:\n  min: ";
  detail::append_numbers(out, sc.world.min());
  out += "\n  max: ";
  detail::append_numbers(out, sc.world.max());
  out += "\n";
  if (!sc.world.boxes().empty()) {
    out += "  obstacles:\n";
    for (const Box& b : sc.world.boxes()) detail::append_box_line(out, b);
  }
  out += "robots:\n  - type: " + detail::yaml_scalar(sc.robot_type) + "\n";
  if (sc.queries_from_robot && !sc.queries.empty()) {
    out += "    start: ";
    detail::append_numbers(out, sc.queries.front().start);
    out += "\n    goal: ";
    detail::append_numbers(out, sc.queries.front().goal);
    out += "\n";
  }
  out += "eps: " + detail::format_double(sc.eps) + "\n";
  if (!sc.queries_from_robot) {
    out += "queries:\n";
    for (const Query& q : sc.queries) {
      out += "  - {";
      detail::append_query(out, q);
      out += "}\n";
    }
  }
  if (!sc.mujoco_model.empty())
    out += "mujoco_model: " +
           detail::yaml_scalar(
               std::filesystem::absolute(sc.mujoco_model).lexically_normal().string()) +
           "\n";
  if (sc.z_range) {
    out += "z_range: ";
    detail::append_numbers(out, Eigen::Vector2d((*sc.z_range)[0], (*sc.z_range)[1]));
    out += "\n";
  }
  return out;
}

/// Writes scenario_yaml(sc) to `path` atomically. Throws std::runtime_error naming the path when
/// it cannot be written.
inline void write_scenario(const std::filesystem::path& path, const Scenario& sc) {
  try {
    detail::write_file_atomically(path, scenario_yaml(sc));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

/// A generated site as a scenario for `robot_type` (the file's robots[0].type), goal radius eps.
inline Scenario site_scenario(const Site& site, std::string robot_type = "treaded",
                              double eps = 0.5) {
  Scenario sc;
  sc.name = site.name;
  sc.file = site.name;
  sc.robot_type = std::move(robot_type);
  sc.world = site.world;
  sc.eps = eps;
  for (const SiteQuery& q : site.queries) sc.queries.push_back({q.start, q.goal});
  return sc;
}

}  // namespace rogue
