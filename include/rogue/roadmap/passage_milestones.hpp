#pragma once
/// \file
/// Milestones in passages narrower than the milestone grid, found by the bridge test (Hsu, Jiang,
/// Reif and Sun, "The bridge test for sampling narrow passages with probabilistic roadmap
/// planners", ICRA 2003).
///
/// Why: a grid of spacing s can miss a passage narrower than s entirely. Every grid point in it
/// lies in a wall, the roadmap has no path through it, and the wavefront routes the tree the long
/// way round. A bridge is a short segment whose two ends are in collision and whose middle is
/// free: its middle lies in a passage. The robot there, turned along the passage either way, is a
/// milestone the builder can connect. The passage's direction is found at the middle: the
/// bridges through it whose ends are both in collision span an arc of directions around the
/// passage's normal, and their axial mean is the normal. passage_milestones returns such
/// milestones, thinned, for build_roadmap's `extra_milestones`.
///
/// The test runs on configurations, through `system.from_config` and the validity checker, so the
/// robot's footprint and heading count; it needs (x, y, heading) configurations, the grid's axis 2
/// wrapped (se2_grid). It is seeded: the same grid, world and parameters give the same milestones.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "rogue/base/fingerprint.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/concepts/validity.hpp"
#include "rogue/nn/kd_tree.hpp"
#include "rogue/roadmap/milestone_grid.hpp"
#include "rogue/spaces/weighted_metric.hpp"

namespace rogue {

/// How passage_milestones looks for passages.
struct PassageParams {
  /// Longest bridge tried, m: a passage at least as wide as the grid spacing holds grid points
  /// already, so the spacing is the natural value.
  double bridge_length = 1.0;
  /// Bridges tried per square metre of the grid's (x, y) box.
  double bridges_per_square_metre = 200.0;
  /// A passage point this close (in position, m) to a valid grid milestone or to a kept passage
  /// point is dropped: the passage has a milestone there already.
  double separation = 0.5;
  /// At most this many bridges in all, whatever the world's size.
  std::uint64_t max_bridges = 20'000'000;
  std::uint64_t seed = 1;

  /// Throws std::invalid_argument naming the field that is out of range.
  void check() const {
    auto positive = [](double v, const char* name) {
      if (!(v > 0) || !std::isfinite(v))
        throw std::invalid_argument(std::string("PassageParams: ") + name +
                                    " must be finite and > 0, got " + detail::format_double(v));
    };
    positive(bridge_length, "bridge_length");
    positive(bridges_per_square_metre, "bridges_per_square_metre");
    if (!(separation >= 0) || !std::isfinite(separation))
      throw std::invalid_argument("PassageParams: separation must be finite and >= 0, got " +
                                  detail::format_double(separation));
  }
  /// Every parameter, for fingerprints.
  std::string describe() const {
    return "bridges up to " + detail::format_double(bridge_length) + " m, " +
           detail::format_double(bridges_per_square_metre) + " per m2 (at most " +
           std::to_string(max_bridges) + "), separation " + detail::format_double(separation) +
           " m, seed " + std::to_string(seed);
  }
};

namespace detail {

/// `angle` moved into the wrapped axis's [lower, upper).
inline double wrap_into(double angle, const GridAxis& axis) {
  const double span = axis.upper - axis.lower;
  double a = std::fmod(angle - axis.lower, span);
  if (a < 0) a += span;
  if (a >= span) a = 0;  // -1e-17 + span rounds to span
  return axis.lower + a;
}

}  // namespace detail

/// Milestones in the passages of the world that `validity` describes, inside the (x, y) box of
/// `grid` (see the file comment): for each kept bridge middle, the robot turned along the passage
/// each way that is valid. Points near a valid grid milestone are left out (the grid covers them).
/// Throws std::invalid_argument for bad parameters or a grid that is not (x, y, wrapped heading).
template <System S, ValidityChecker<StateOf<S>> V>
std::vector<ConfigOf<S>> passage_milestones(const S& system, const V& validity,
                                            const MilestoneGrid<ConfigOf<S>>& grid,
                                            const PassageParams& params = {}) {
  using Config = ConfigOf<S>;
  static_assert(Config::RowsAtCompileTime == 3,
                "rogue: passage_milestones is for (x, y, heading) configurations");
  params.check();
  grid.check();
  const GridAxis &ax = grid.axes[0], &ay = grid.axes[1], &heading = grid.axes[2];
  if (ax.wrapped || ay.wrapped || !heading.wrapped)
    throw std::invalid_argument(
        "passage_milestones: the grid must be (open x, open y, wrapped heading), got " +
        grid.describe());
  auto valid = [&](double x, double y, double theta) {
    Config q;
    q << x, y, detail::wrap_into(theta, heading);
    return validity.is_valid(system.from_config(q));
  };

  // The positions of the valid grid milestones and of the kept passage points.
  KdTree<Eigen::Vector2d, EuclideanMetric<2>> covered;
  for (const Config& q : grid_configurations(grid))
    if (validity.is_valid(system.from_config(q))) covered.insert(Eigen::Vector2d(q[0], q[1]));
  auto near_covered = [&](double x, double y) {
    const auto n = covered.nearest(Eigen::Vector2d(x, y));
    return n && n->distance < params.separation;
  };

  const double area = (ax.upper - ax.lower) * (ay.upper - ay.lower);
  const double wanted = std::ceil(area * params.bridges_per_square_metre);
  const auto bridges =
      static_cast<std::uint64_t>(std::min(static_cast<double>(params.max_bridges), wanted));
  // Both ends of the bridge across direction `across`, half-length `half`, through (x, y) in
  // collision (the robot turned along the passage there too).
  auto spans = [&](double x, double y, double across, double half) {
    const double dx = half * std::cos(across), dy = half * std::sin(across);
    const double along = across + 0.5 * std::numbers::pi;
    // Cheapest refusal first: in open space the first end is free.
    return !valid(x - dx, y - dy, along) && !valid(x + dx, y + dy, along);
  };
  Rng rng(params.seed);
  std::vector<Config> out;
  for (std::uint64_t k = 0; k < bridges; ++k) {
    const double x = rng.uniform(ax.lower, ax.upper), y = rng.uniform(ay.lower, ay.upper);
    const double across = rng.angle();
    // The bridge's length is uniform in (0, bridge_length]; `half` on either side of (x, y).
    const double half = 0.5 * params.bridge_length * (1.0 - rng.uniform01());
    // The bridge test: both ends in collision, the middle free.
    if (!spans(x, y, across, half) || !valid(x, y, across + 0.5 * std::numbers::pi)) continue;
    if (near_covered(x, y)) continue;
    // The passage's normal: the axial mean (doubled angles: a bridge has no direction) of the
    // directions, over a half circle, whose bridges of this length span it.
    double c = 0, s = 0;
    constexpr int kDirections = 32;
    for (int d = 0; d < kDirections; ++d) {
      const double phi = std::numbers::pi * d / kDirections;
      if (spans(x, y, phi, half)) c += std::cos(2 * phi), s += std::sin(2 * phi);
    }
    const double normal = c * c + s * s > 1e-12 ? 0.5 * std::atan2(s, c) : across;
    const double along = normal + 0.5 * std::numbers::pi;
    bool kept = false;
    for (const double theta : {along, along + std::numbers::pi})
      if (valid(x, y, theta)) {
        Config q;
        q << x, y, detail::wrap_into(theta, heading);
        out.push_back(q);
        kept = true;
      }
    if (kept) covered.insert(Eigen::Vector2d(x, y));
  }
  return out;
}

}  // namespace rogue
