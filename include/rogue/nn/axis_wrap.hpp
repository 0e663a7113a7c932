#pragma once
/// \file
/// AxisWrap: the ranges of a metric's wrapped (angular) axes, and the points mapped into them,
/// as the KD-trees store and search them (KdTree, FlatKdTree). One place, so that both compute
/// the same squared distances bit for bit.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "rogue/concepts/distance.hpp"

namespace rogue::detail {

/// Per axis of Metric: its range, whether it wraps, the padding a wrapped gap needs and the
/// squared weight of the axis.
template <class Metric>
struct AxisWrap {
  static constexpr auto D = static_cast<std::size_t>(Metric::dimension);
  std::array<double, D> lower{}, upper{}, pad{}, scale{};
  std::array<bool, D> wrapped{};

  explicit AxisWrap(const Metric& metric) {
    for (std::size_t i = 0; i < D; ++i) {
      const int a = static_cast<int>(i);
      lower[i] = metric.axis_lower(a);
      upper[i] = metric.axis_upper(a);
      wrapped[i] = std::isfinite(lower[i]) && std::isfinite(upper[i]);
      // Wrapped-axis gaps pass through a wrap-around whose rounding (a few ulps of the period) is
      // not monotone; widening the interval by far more than that keeps the bound a lower bound.
      pad[i] = wrapped[i] ? (upper[i] - lower[i]) * 1e-10 : 0.0;
      // Squared weight of the axis, probed through the metric: it ranks axes for splitting
      // (a zero-weight axis is never split on) and affects nothing else.
      scale[i] = metric.squared_axis_gap(a, 0.0, 1.0, 1.0);
    }
  }

  /// p with each wrapped coordinate mapped into [lower, upper] (values inside left bit-exact).
  template <class Point>
  Point normalized(const Point& p) const {
    Point c = p;
    for (std::size_t i = 0; i < D; ++i) {
      if (!wrapped[i]) continue;
      double v = c[static_cast<int>(i)];
      if (v >= lower[i] && v <= upper[i]) continue;  // the common case, left bit-exact
      const double period = upper[i] - lower[i];
      v = std::fmod(v - lower[i], period);
      if (v < 0.0) v += period;
      c[static_cast<int>(i)] = std::min(lower[i] + v, upper[i]);
    }
    return c;
  }
};

}  // namespace rogue::detail
