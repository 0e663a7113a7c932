#pragma once
/// \file
/// A lower bound on the duration of any plan between two positions of a planar world, to say how
/// far a planner's costs are from the optimum (docs/plan_quality.md).
///
/// Two relaxations, each of which can only shorten the answer:
/// - geometry: the robot is replaced by the largest disc inside its footprint (radius r), whose
///   centre must stay at least r from every box and from the world's walls. The free space of
///   that centre contains the free space of the box grown by r / sqrt(2) on each side (the grown
///   box lies inside the box's r-neighbourhood), so the shortest path around the grown boxes, a
///   visibility graph over their corners, is at most the disc's shortest path, which is at most
///   the robot's;
/// - dynamics: the path is driven from rest by the system's hard motion bound,
///   max_travel_from_rest(t) (max_speed() x t for systems without one), ignoring turning, heading
///   and any speed at the goal; a goal region of radius eps around the goal position removes eps
///   from the path.
/// So no valid plan is shorter than plan_duration_lower_bound(), and for a point robot in open
/// space with a bounded speed it is the straight line at that speed.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rogue/base/finite.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/environment/geometry.hpp"
#include "rogue/environment/planar_world.hpp"

namespace rogue {

/// The radius of the largest disc about the robot's reference point inside its footprint.
inline double inscribed_radius(const Footprint& f) {
  return f.is_disc() ? f.radius() : std::min(f.half_length(), f.half_width());
}

namespace detail {

/// Whether the segment a-b passes through the open interior of the box [lo, hi] (touching its
/// boundary does not count): Liang-Barsky clipping against the box.
inline bool crosses_interior(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                             const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (!(a[k] > lo[k] && a[k] < hi[k])) return false;  // on or outside a side's line
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (!(t0 < t1)) return false;
  }
  // Inside on an interval of positive length: a segment along a side has t0 == t1 on one axis.
  return t1 - t0 > 1e-12;
}

}  // namespace detail

/// The length of the shortest path from a to b for the centre of a disc of radius `clearance`,
/// relaxed as the file comment says (never longer than the true one); infinity when the relaxed
/// free space does not connect them. Throws std::invalid_argument for a clearance that is not
/// finite and >= 0 or a non-finite position.
inline double shortest_path_lower_bound(const PlanarWorld& world, double clearance,
                                        const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  checked(clearance, kNonNegative, "shortest_path_lower_bound: clearance");
  checked_finite(a, "shortest_path_lower_bound: start");
  checked_finite(b, "shortest_path_lower_bound: goal");
  const double grow = clearance / std::sqrt(2.0);
  // Shrunk a hair so that a path along a grown box's side is not taken for a crossing.
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> boxes;
  boxes.reserve(world.boxes().size());
  const Eigen::Vector2d hair = Eigen::Vector2d::Constant(1e-9);
  for (const Box& box : world.boxes())
    boxes.emplace_back(box.lo() - Eigen::Vector2d::Constant(grow) + hair,
                       box.hi() + Eigen::Vector2d::Constant(grow) - hair);
  const Eigen::Vector2d wlo = world.min() + Eigen::Vector2d::Constant(clearance),
                        whi = world.max() - Eigen::Vector2d::Constant(clearance);
  auto usable = [&](const Eigen::Vector2d& p) {
    if ((p.array() < wlo.array() - 1e-9).any() || (p.array() > whi.array() + 1e-9).any())
      return false;
    return std::none_of(boxes.begin(), boxes.end(), [&](const auto& bx) {
      return (p.array() > bx.first.array()).all() && (p.array() < bx.second.array()).all();
    });
  };
  std::vector<Eigen::Vector2d> nodes{a, b};
  for (const auto& [lo, hi] : boxes)
    for (const Eigen::Vector2d& c :
         {lo, hi, Eigen::Vector2d(lo.x(), hi.y()), Eigen::Vector2d(hi.x(), lo.y())})
      if (usable(c)) nodes.push_back(c);
  auto visible = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return std::none_of(boxes.begin(), boxes.end(), [&](const auto& bx) {
      return detail::crosses_interior(p, q, bx.first, bx.second);
    });
  };
  // Dijkstra over the visibility graph, edges tested as they are relaxed.
  const std::size_t n = nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<bool> done(n, false);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  dist[0] = 0.0;
  heap.push({0.0, 0});
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (done[u]) continue;
    done[u] = true;
    if (u == 1) return d;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double nd = d + (nodes[v] - nodes[u]).norm();
      if (nd < dist[v] && visible(nodes[u], nodes[v])) {
        dist[v] = nd;
        heap.push({nd, v});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

/// The least t with max_travel_from_rest(s, t) >= distance (bisection to 1e-9 s; the bound is
/// non-decreasing in t): the shortest time in which s can cover `distance` from rest.
template <class S>
double min_time_to_travel(const S& s, double distance) {
  checked(distance, kNonNegativeOrUnlimited, "min_time_to_travel: distance");
  if (distance == 0.0) return 0.0;
  if (std::isinf(distance)) return distance;
  double hi = 1.0;
  while (max_travel_from_rest(s, hi) < distance) {
    hi *= 2.0;
    if (hi > 1e12)
      throw std::invalid_argument("min_time_to_travel: " + std::string(std::string_view(s.name())) +
                                  " never covers " + detail::format_double(distance) + " m");
  }
  double lo = 0.0;
  while (hi - lo > 1e-9) {
    const double mid = 0.5 * (lo + hi);
    (max_travel_from_rest(s, mid) >= distance ? hi : lo) = mid;
  }
  return hi;
}

/// No plan of system s (footprint `footprint`) from position a at rest into the goal region of
/// radius `goal_radius` about position b is shorter than this, s; infinity when the relaxed free
/// space does not connect them.
template <class S>
double plan_duration_lower_bound(const S& s, const PlanarWorld& world, const Footprint& footprint,
                                 const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                 double goal_radius) {
  checked(goal_radius, kNonNegative, "plan_duration_lower_bound: goal_radius");
  const double length = shortest_path_lower_bound(world, inscribed_radius(footprint), a, b);
  return min_time_to_travel(s, std::max(0.0, length - goal_radius));
}

}  // namespace rogue
