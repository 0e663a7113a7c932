#pragma once
/// \file
/// The paths FirstOrderPoseReaching (controllers/first_order_pose.hpp) follows toward a pose:
/// at most three pieces of constant speed and turn rate (turn on the spot, drive, turn; or Dubins
/// paths with different left and right turn radii), and the one constant control that reproduces
/// the next period of a path.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "rogue/base/angles.hpp"

namespace rogue {

namespace detail {

/// A constant (speed, heading rate) held for a duration.
struct PathPiece {
  double v = 0.0;
  double omega = 0.0;
  double duration = 0.0;
};

/// At most three pieces and their total duration (infinite when no path was found).
struct PiecewisePath {
  std::array<PathPiece, 3> pieces{};
  int count = 0;
  double duration = std::numeric_limits<double>::infinity();

  void add(double v, double omega, double duration_s) {
    pieces[static_cast<std::size_t>(count++)] = {v, omega, duration_s};
  }
  double total() const {
    double t = 0.0;
    for (int i = 0; i < count; ++i) t += pieces[static_cast<std::size_t>(i)].duration;
    return t;
  }
};

/// An angle in [0, 2 pi), with values within 1e-9 of a full turn taken as 0: the arcs below are
/// differences of headings that should be equal, and rounding must not turn "no turn" into a
/// loop.
inline double ccw_angle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a, two_pi);
  if (a < 0) a += two_pi;
  return a > two_pi - 1e-9 ? 0.0 : a;
}

/// How a vehicle turns and drives, for the path search. Left and right each have a speed and a
/// (positive) heading rate; their ratio is that side's turn radius.
struct TurnModel {
  double left_speed = 0.0, left_rate = 0.0;    ///< arcs to the left (counter-clockwise)
  double right_speed = 0.0, right_rate = 0.0;  ///< arcs to the right (clockwise)
  double straight_speed = 0.0;                 ///< forward speed on straights, > 0
  double reverse_speed = 0.0;                  ///< backward speed (< 0), 0 when none

  double speed(int side) const { return side > 0 ? left_speed : right_speed; }
  double rate(int side) const { return side > 0 ? left_rate : right_rate; }
  double radius(int side) const { return speed(side) / rate(side); }
};

/// Turn on the spot by `delta` (rad, either sign), the quicker way round; appends the piece.
inline void turn_on_spot(PiecewisePath& path, const TurnModel& m, double delta) {
  const double left = ccw_angle(delta), right = ccw_angle(-delta);
  if (left == 0.0 || right == 0.0) return;
  constexpr double never = std::numeric_limits<double>::infinity();
  const double t_left = m.left_rate > 0 ? left / m.left_rate : never;
  const double t_right = m.right_rate > 0 ? right / m.right_rate : never;
  if (t_left <= t_right)
    path.add(0.0, m.left_rate, t_left);
  else
    path.add(0.0, -m.right_rate, t_right);
}

/// Turn, straight, turn (forward, and backward when the model has a reverse speed): the fastest.
inline PiecewisePath turn_drive_turn(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                     const TurnModel& m) {
  PiecewisePath best;
  const double dx = to[0] - from[0], dy = to[1] - from[1];
  const double distance = std::hypot(dx, dy);
  if (distance < 1e-12) {
    PiecewisePath p;
    turn_on_spot(p, m, to[2] - from[2]);
    p.duration = p.total();
    return p;
  }
  const double line = std::atan2(dy, dx);
  for (const double speed : {m.straight_speed, m.reverse_speed}) {
    if (speed == 0.0) continue;
    // Backwards, the vehicle faces away from the goal.
    const double facing = speed > 0 ? line : line + std::numbers::pi;
    PiecewisePath p;
    turn_on_spot(p, m, facing - from[2]);
    p.add(speed, 0.0, distance / std::abs(speed));
    turn_on_spot(p, m, to[2] - facing);
    p.duration = p.total();
    if (p.duration < best.duration) best = p;
  }
  return best;
}

/// Centre of the turning circle of `side` (+1 left, -1 right) of radius r at pose p.
inline Eigen::Vector2d turn_centre(const Eigen::Vector3d& p, int side, double r) {
  return {p[0] - side * r * std::sin(p[2]), p[1] + side * r * std::cos(p[2])};
}

/// Heading psi whose right normal (sin psi, -cos psi) is the unit vector n.
inline double heading_of_normal(const Eigen::Vector2d& n) {
  return std::atan2(n[0], -n[1]);
}

/// The fastest Dubins path (forward only) from `from` to `to`, left and right turns each of the
/// model's radius. A point on a circle of centre c, radius r, turning `side`, moving with heading
/// psi, is c + side r (sin psi, -cos psi); every tangency below follows from that.
inline PiecewisePath dubins(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                            const TurnModel& m) {
  PiecewisePath best;
  auto arc = [&](PiecewisePath& p, int side, double angle) {
    if (angle > 0) p.add(m.speed(side), side * m.rate(side), angle / m.rate(side));
  };
  // Circle, straight, circle.
  for (const int s1 : {1, -1}) {
    for (const int s2 : {1, -1}) {
      const double r1 = m.radius(s1), r2 = m.radius(s2);
      const Eigen::Vector2d c1 = turn_centre(from, s1, r1), c2 = turn_centre(to, s2, r2);
      const Eigen::Vector2d d = c2 - c1;
      const double k = s1 * r1 - s2 * r2;  // d = L h(psi) + k n(psi)
      const double dd = d.squaredNorm() - k * k;
      if (dd < 0) continue;
      const double straight = std::sqrt(dd);
      const double psi = std::atan2(d[1], d[0]) + std::atan2(k, straight);
      PiecewisePath p;
      arc(p, s1, ccw_angle(s1 * (psi - from[2])));
      if (straight > 0) p.add(m.straight_speed, 0.0, straight / m.straight_speed);
      arc(p, s2, ccw_angle(s2 * (to[2] - psi)));
      p.duration = p.total();
      if (p.duration < best.duration) best = p;
    }
  }
  // Circle, circle, circle: outer arcs on one side, the middle on the other.
  for (const int s : {1, -1}) {
    const double r = m.radius(s), rm = m.radius(-s);
    const Eigen::Vector2d c1 = turn_centre(from, s, r), c2 = turn_centre(to, s, r);
    const Eigen::Vector2d d = c2 - c1;
    const double reach = r + rm, half = 0.5 * d.norm();
    if (half > reach || half < 1e-12) continue;
    const Eigen::Vector2d mid = c1 + 0.5 * d, across = Eigen::Vector2d(-d[1], d[0]) / d.norm();
    const double offset = std::sqrt(reach * reach - half * half);
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector2d c3 = mid + sign * offset * across;
      // First tangency: c3 = c1 + (s r + s rm) n(psi1); second: c2 = c3 - (s rm + s r) n(psi2).
      const double psi1 = heading_of_normal((c3 - c1) / (s * reach));
      const double psi2 = heading_of_normal((c2 - c3) / (-s * reach));
      PiecewisePath p;
      arc(p, s, ccw_angle(s * (psi1 - from[2])));
      arc(p, -s, ccw_angle(-s * (psi2 - psi1)));
      arc(p, s, ccw_angle(s * (to[2] - psi2)));
      p.duration = p.total();
      if (p.duration < best.duration) best = p;
    }
  }
  return best;
}

/// The constant (speed, heading rate) that covers the path's distance and heading change over
/// its first `period` seconds (the whole path when shorter): the time-weighted mean of its pieces.
inline PathPiece mean_over(const PiecewisePath& path, double period) {
  const double window = std::min(period, path.total());
  if (!(window > 0)) return {};
  double left = window, distance = 0.0, turn = 0.0;
  for (int i = 0; i < path.count && left > 0; ++i) {
    const PathPiece& piece = path.pieces[static_cast<std::size_t>(i)];
    const double t = std::min(left, piece.duration);
    distance += piece.v * t;
    turn += piece.omega * t;
    left -= t;
  }
  return {distance / window, turn / window, window};
}

}  // namespace detail

}  // namespace rogue
