#pragma once
/// \file
/// The collision shapes of a Dynobench planar robot at one state: a few rectangles, each placed at
/// its own pose, as Dynobench's Model_robot::transformation_collision_geometries places its FCL
/// boxes (quimortiz/dynobench, src/robot_models_base.cpp, src/planar_rotor_pole.cpp,
/// src/acrobot.cpp). Dynobench's boxes are 3-D with a unit depth along z; the planar problems put
/// every obstacle at z = 0 too, so the 2-D rectangles decide the same overlaps.
///
/// The contact rule is geometry.hpp's: shapes are closed sets, touching is overlapping. Dynobench
/// (its checker, through FCL's signed distance) tolerates a penetration below 0.01 m; these tests
/// tolerate none.
///
/// Also here, because the three planar models share it: detail::largest_excess, their
/// state-bound violation.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "rogue/environment/geometry.hpp"

namespace rogue {

/// One rigid shape of a robot, placed in the world: its footprint (a rectangle, length along
/// `pose.theta`) centred at (pose.x, pose.y).
struct PlacedShape {
  Footprint footprint;
  Pose2 pose;
  std::string_view body = "";  ///< which body, for messages: "car", "trailer" (static strings)
};

/// Whether one shape overlaps one obstacle box (touching counts).
inline bool overlaps(const PlacedShape& shape, const Box& box) {
  return overlaps(shape.footprint, shape.pose, box);
}

/// The first (shape index, box index) pair that overlaps, shapes in order, then boxes in order;
/// nothing when the shapes are free of every box. `Shapes` is any range of PlacedShape (the
/// systems return a std::array).
template <class Shapes>
std::optional<std::pair<std::size_t, std::size_t>> first_overlap(const Shapes& shapes,
                                                                 const std::vector<Box>& boxes) {
  std::size_t i = 0;
  for (const PlacedShape& s : shapes) {
    for (std::size_t k = 0; k < boxes.size(); ++k)
      if (overlaps(s, boxes[k])) return std::pair{i, k};
    ++i;
  }
  return std::nullopt;
}

/// Whether any of the shapes overlaps any of the boxes.
template <class Shapes>
bool overlaps_any(const Shapes& shapes, const std::vector<Box>& boxes) {
  return first_overlap(shapes, boxes).has_value();
}

namespace detail {

/// The largest of the excesses and 0, NaN when any is NaN: the state-bound violation of the
/// planar models, for which a NaN entry must never read as "in bounds".
inline double largest_excess(std::initializer_list<double> excesses) {
  double largest = 0.0;
  for (double e : excesses) {
    if (std::isnan(e)) return e;
    largest = std::max(largest, e);
  }
  return largest;
}

}  // namespace detail

}  // namespace rogue
