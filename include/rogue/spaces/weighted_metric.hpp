#pragma once
/// \file
/// Weighted Euclidean metrics over fixed-size vectors, with optional wrapped (angular) axes.
///
/// distance(a, b) = sqrt( sum_i w_i^2 * diff_i(a_i, b_i)^2 ), where diff_i is a_i - b_i on a plain
/// axis and the shortest signed angle on a wrapped axis (values in [-pi, pi)). The weights multiply
/// the coordinate differences (w_i, not w_i^2, is "metres per unit"), so a weight of zero removes
/// an axis, e.g. heading from a position-only goal test. Distances are true distances, never
/// squared; the squared form has its own name.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "rogue/base/angles.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/concepts/distance.hpp"

namespace rogue {

template <int N>
class WeightedMetric {
 public:
  static constexpr int dimension = N;
  using Point = Eigen::Matrix<double, N, 1>;

  /// All axes plain with unit weight (the Euclidean metric of R^N).
  WeightedMetric() {
    weights_.fill(1.0);
    wrapped_.fill(false);
  }
  WeightedMetric(const std::array<double, N>& weights, const std::array<bool, N>& wrapped)
      : weights_(weights), wrapped_(wrapped) {
    for (int i = 0; i < N; ++i)
      checked(weights_[i], kNonNegative, "WeightedMetric: weight " + std::to_string(i));
  }

  double axis_difference(int axis, double a, double b) const {
    return wrapped_[axis] ? angle_difference(a, b) : a - b;
  }
  double squared_distance(const Point& a, const Point& b) const {
    double s = 0.0;
    for (int i = 0; i < N; ++i) {
      const double d = weights_[i] * axis_difference(i, a[i], b[i]);
      s += d * d;
    }
    return s;
  }
  double distance(const Point& a, const Point& b) const {
    return std::sqrt(squared_distance(a, b));
  }

  /// Smallest squared weighted difference between v and any value in [lo, hi].
  double squared_axis_gap(int axis, double v, double lo, double hi) const {
    double gap;
    if (v >= lo && v <= hi) {
      gap = 0.0;
    } else if (!wrapped_[axis]) {
      gap = v < lo ? lo - v : v - hi;
    } else {
      // On the circle the interval can be reached from either side.
      const double to_lo = std::abs(angle_difference(v, lo));
      const double to_hi = std::abs(angle_difference(v, hi));
      gap = std::min(to_lo, to_hi);
    }
    const double w = weights_[axis] * gap;
    return w * w;
  }
  double axis_lower(int axis) const {
    return wrapped_[axis] ? -std::numbers::pi : -std::numeric_limits<double>::infinity();
  }
  double axis_upper(int axis) const {
    return wrapped_[axis] ? std::numbers::pi : std::numeric_limits<double>::infinity();
  }

  const std::array<double, N>& weights() const { return weights_; }
  const std::array<bool, N>& wrapped() const { return wrapped_; }

 private:
  std::array<double, N> weights_;
  std::array<bool, N> wrapped_;
};

/// Euclidean R^N.
template <int N>
using EuclideanMetric = WeightedMetric<N>;

/// Weighted SE(2) over (x, y, heading): sqrt(wxy^2 (dx^2 + dy^2) + wtheta^2 dtheta^2), heading
/// wrapped. `se2_metric(1.0, 0.0)` is the position-only goal test.
inline WeightedMetric<3> se2_metric(double position_weight = 1.0, double heading_weight = 1.0) {
  return WeightedMetric<3>({position_weight, position_weight, heading_weight},
                           {false, false, true});
}

static_assert(AxisDecomposableDistance<WeightedMetric<3>, Eigen::Vector3d>);

}  // namespace rogue
