#pragma once
/// \file
/// The top view of a reference vehicle: a rectangle of its parameters' body_length (along the
/// heading) and body_width, centred on its pose. Found by argument-dependent lookup as
/// footprint_of(system), which PlanarValidity users and the drawing code call.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>

#include "rogue/environment/geometry.hpp"

namespace rogue {

template <class S>
requires requires(const S& s) {
  { s.params().body_length } -> std::convertible_to<double>;
  { s.params().body_width } -> std::convertible_to<double>;
}
Footprint footprint_of(const S& s) {
  return Footprint::rectangle(s.params().body_length, s.params().body_width);
}

}  // namespace rogue
