#pragma once
/// \file
/// The Distance role: a true (not squared) distance between two points of one space.
///
/// Refinement: AxisDecomposableDistance adds what a KD-tree needs to prune exactly: the squared
/// distance and, per axis, a lower bound on the squared contribution of any point whose coordinate
/// lies in an interval.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <cstddef>

namespace rogue {

/// `d.distance(a, b)` is a metric: non-negative, symmetric, zero on equal points, triangle
/// inequality. It is never squared.
template <class D, class Point>
concept Distance = std::copy_constructible<D> &&
    requires(const D& d, const Point& a, const Point& b) {
  { d.distance(a, b) } -> std::convertible_to<double>;
};

/// A distance of the form sqrt(sum_i g_i(a_i, b_i)) whose per-axis terms can be bounded over an
/// interval; every weighted Euclidean metric, with or without wrapped (angular) axes, is one.
///
/// - `D::dimension`: number of axes;
/// - `d.squared_distance(a, b)`: distance squared, cheaper where only comparisons are needed;
/// - `d.squared_axis_gap(axis, v, lo, hi)`: the smallest squared per-axis term between the value v
///   and any value in [lo, hi] (for a wrapped axis, the shortest way round the circle);
/// - `d.axis_lower(axis)`, `d.axis_upper(axis)`: the range of the axis (infinite unless wrapped).
template <class D, class Point>
concept AxisDecomposableDistance = Distance<D, Point> &&
    requires(const D& d, const Point& a, const Point& b, int axis, double v, double lo, double hi) {
  { D::dimension } -> std::convertible_to<int>;
  { d.squared_distance(a, b) } -> std::convertible_to<double>;
  { d.squared_axis_gap(axis, v, lo, hi) } -> std::convertible_to<double>;
  { d.axis_lower(axis) } -> std::convertible_to<double>;
  { d.axis_upper(axis) } -> std::convertible_to<double>;
};

}  // namespace rogue
