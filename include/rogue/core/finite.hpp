#pragma once
/// \file
/// all_finite(v): no NaN and no infinity in a vector (an Eigen vector or any range of numbers).
/// The one check every input validation uses.

#include <cmath>
#include <concepts>

namespace rogue {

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

}  // namespace rogue
