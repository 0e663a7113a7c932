#pragma once
/// \file
/// A collision shape of a Dynobench robot placed in the plane: what the robot's
/// `transformation_collision_geometries` computes for a state in Dynobench
/// (quimortiz/dynobench, src/robot_models_base.cpp and the models' own overrides), as our
/// Footprint at a Pose2. A robot with several bodies (the car with a trailer) returns one per
/// body, in Dynobench's order; a state is collision-free when every one is.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <string_view>

#include "rogue/environment/geometry.hpp"

namespace rogue {

/// One body of a robot: its shape in its own frame, where that frame is, and a name for messages.
struct PlacedShape {
  std::string_view body;  ///< e.g. "car", "trailer" (static strings)
  Footprint footprint;
  Pose2 pose;
};

}  // namespace rogue
