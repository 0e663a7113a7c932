#pragma once
#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

/// \file
/// The validity check of an empty, unbounded world: every state is valid. Where controllers are
/// trained and evaluated.

namespace rogue {

struct EmptyWorld {
  template <class State>
  bool is_valid(const State&) const {
    return true;
  }
  template <class State>
  bool is_valid_motion(const State&, const State&) const {
    return true;
  }
};

}  // namespace rogue
