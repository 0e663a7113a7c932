#pragma once
/// \file
/// Site-sized worlds: a warehouse or a campus of 20 x 20 m up to 500 x 500 m, made from a seed,
/// with queries whose start and goal are far apart. The same SiteSpec always gives the same Site
/// (our own Rng, no platform-dependent distributions).
///
/// The world is [0, width] x [0, height]; its bounds are the outer walls. Box corners and query
/// positions are whole millimetres. Dimensions follow common practice for indoor vehicles and
/// small campuses:
///
/// Warehouse (racks in rows along y, docks along the south wall y = 0):
/// - racks: back-to-back pairs, each rack 1.0-1.2 m deep, so a pair is one box 2.0-2.4 m deep;
/// - aisles between rack pairs 2.6-3.4 m wide (reach trucks need 2.7-3 m, mobile robots >= 2 m);
/// - cross-aisles 3-4 m wide, cutting the rows every 20-30 m of rack;
/// - a 3 m perimeter aisle on the east, west and north walls;
/// - a dock and staging area along the south wall, 20% of the depth (at most 14 m): doors every
///   4 m, a 0.4 x 0.4 m wall column between doors, and at some doors a lane of staged pallets
///   (1.2 m wide, 2 m off the wall, ending 2.5 m before the racks) when the area is >= 8 m deep;
/// - clutter: in some aisle sections a pallet (1.2 x 0.8 m) against one rack face, leaving at
///   least 1.8 m of the aisle free.
///
/// Campus (blocks of buildings on a street grid):
/// - streets 2.5-8 m wide (a twelfth of the site's short side, so 8 m from 96 m up), one along
///   every wall and one between neighbouring blocks; blocks of a size drawn per site in 30-60 m,
///   each street between them moved by up to a fifth of a block (at least two blocks a side, so
///   small sites have small blocks);
/// - each block is cut into buildings by corridors 3-5 m wide that run right through it (so every
///   corridor ends in a street); buildings are at least 5 m on a side, set back 0-1.5 m from the
///   block edge, and some are L-shaped (a notch of at least 3 x 3 m open to the outside);
/// - clutter: trees (0.8 x 0.8 m), 2 m into streets at least 6 m wide, every 10 m in front of
///   blocks (not in crossings), 60% of the places.
///
/// Every gap between obstacles (and between an obstacle and a wall) is either 0 or at least 1.8 m,
/// and every aisle, corridor and street ends in another one, so the free space is one connected
/// region for a disc of radius 0.6 (tests/test_site_generator.cpp checks this with a grid flood
/// fill).
///
/// Queries: start and goal are [x, y, heading] with the reference point at least 1 m from every
/// obstacle and wall (so the treaded 0.9 x 0.6 m and car 0.9 x 0.5 m bodies are free at any
/// heading), headings along the axes, and start and goal at least half the world's diagonal apart.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rogue/base/finite.hpp"
#include "rogue/base/random.hpp"
#include "rogue/environment/geometry.hpp"
#include "rogue/environment/planar_world.hpp"

namespace rogue {

enum class SiteKind { warehouse, campus };

/// What to generate. width and height in [20, 500] m, queries in [1, 10000].
struct SiteSpec {
  SiteKind kind = SiteKind::warehouse;
  double width = 100.0;
  double height = 100.0;
  std::uint64_t seed = 1;
  int queries = 4;
};

/// One query: configurations [x, y, heading] at rest.
struct SiteQuery {
  Eigen::Vector3d start;
  Eigen::Vector3d goal;
};

struct Site {
  std::string name;  ///< e.g. "warehouse-200x200-seed1"
  PlanarWorld world;
  std::vector<SiteQuery> queries;
};

inline const char* site_kind_name(SiteKind k) {
  return k == SiteKind::warehouse ? "warehouse" : "campus";
}

namespace detail {

// Layouts are in whole millimetres: corners are rounded to 1 mm, so a size is a whole number of
// mm and a centre a multiple of 0.5 mm, and the files read "12.35" rather than "12.349999999".
inline double to_mm(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

inline Box box_from_corners(double lx, double ly, double hx, double hy) {
  lx = to_mm(lx), ly = to_mm(ly), hx = to_mm(hx), hy = to_mm(hy);
  auto half_mm = [](double v) { return std::round(v * 2000.0) / 2000.0; };
  return Box{{half_mm(0.5 * (lx + hx)), half_mm(0.5 * (ly + hy))},
             {to_mm(hx - lx), to_mm(hy - ly)}};
}

inline void warehouse_boxes(double W, double H, Rng& rng, std::vector<Box>& out) {
  const double perimeter = 3.0, door_pitch = 4.0;
  const double staging = std::min(14.0, 0.2 * H);
  // Docks: a column between neighbouring doors against the south wall, staged pallets at some.
  const int doors = static_cast<int>(std::floor((W - 2.0 * perimeter) / door_pitch));
  const double door0 = 0.5 * (W - doors * door_pitch);
  for (int k = 0; k <= doors; ++k) {
    const double x = door0 + k * door_pitch;
    out.push_back(box_from_corners(x - 0.2, 0.0, x + 0.2, 0.4));
  }
  if (staging >= 8.0) {
    for (int k = 0; k < doors; ++k) {
      if (rng.uniform01() < 0.5) continue;
      const double x = door0 + (k + 0.5) * door_pitch;
      // 2 m off the wall, 1 m to (staging - 4.5) m long: it ends at least 2.5 m before the racks.
      const double length = rng.uniform(1.0, staging - 4.5);
      out.push_back(box_from_corners(x - 0.6, 2.0, x + 0.6, 2.0 + length));
    }
  }
  // Racks: rows of back-to-back pairs along y in x in [perimeter, W - perimeter], y in
  // [staging, H - perimeter], cut by cross-aisles.
  const double depth = 2.0 * rng.uniform(1.0, 1.2);
  const double aisle = rng.uniform(2.6, 3.4);
  const double x_room = W - 2.0 * perimeter, y0 = staging, y1 = H - perimeter;
  const int rows = std::max(1, static_cast<int>(std::floor((x_room + aisle) / (depth + aisle))));
  const double x0 = perimeter + 0.5 * (x_room - (rows * depth + (rows - 1) * aisle));
  const double cross = rng.uniform(3.0, 4.0);
  const double section_target = rng.uniform(20.0, 30.0);
  const int sections =
      std::max(1, static_cast<int>(std::lround((y1 - y0 + cross) / (section_target + cross))));
  const double section = (y1 - y0 - (sections - 1) * cross) / sections;
  for (int r = 0; r < rows; ++r) {
    const double lx = x0 + r * (depth + aisle), hx = lx + depth;
    for (int s = 0; s < sections; ++s) {
      const double ly = y0 + s * (section + cross), hy = ly + section;
      out.push_back(box_from_corners(lx, ly, hx, hy));
      // A pallet against this rack's east face, in the aisle beside it (not past the last row).
      if (r + 1 < rows && section > 4.0 && rng.uniform01() < 0.3) {
        const double py = rng.uniform(ly + 0.5, hy - 1.7);
        out.push_back(box_from_corners(hx, py, hx + 0.8, py + 1.2));
      }
    }
  }
}

// A building filling `lo`..`hi` minus a setback, L-shaped sometimes.
inline void campus_building(Eigen::Vector2d lo, Eigen::Vector2d hi, Rng& rng,
                            std::vector<Box>& out) {
  // Set back so that the building keeps at least 5 m on a side (blocks of small sites have none).
  const double setback = rng.uniform(0.0, std::clamp(0.5 * ((hi - lo).minCoeff() - 5.0), 0.0, 1.5));
  lo.array() += setback;
  hi.array() -= setback;
  const Eigen::Vector2d size = hi - lo;
  const double nw = rng.uniform(0.3, 0.5) * size.x(), nh = rng.uniform(0.3, 0.5) * size.y();
  if (rng.uniform01() < 0.3 && nw >= 3.0 && nh >= 3.0 &&
      size.minCoeff() - std::max(nw, nh) >= 5.0) {
    // An L: the notch at the north-east corner is left free.
    out.push_back(box_from_corners(lo.x(), lo.y(), hi.x(), hi.y() - nh));
    out.push_back(box_from_corners(lo.x(), hi.y() - nh, hi.x() - nw, hi.y()));
  } else {
    out.push_back(box_from_corners(lo.x(), lo.y(), hi.x(), hi.y()));
  }
}

// Cuts a block into buildings with corridors running right through it, along its longer side.
inline void campus_block(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Rng& rng,
                         std::vector<Box>& out, int depth = 0) {
  const double min_building = 5.0;
  const Eigen::Vector2d size = hi - lo;
  const int axis = size.x() >= size.y() ? 0 : 1;
  const double corridor = rng.uniform(3.0, 5.0);
  const double room = size[axis] - corridor - 2.0 * min_building;
  if (room > 0.0 && depth < 4 && rng.uniform01() < (depth == 0 ? 0.9 : 0.6)) {
    const double cut = lo[axis] + min_building + rng.uniform(0.0, room);
    Eigen::Vector2d a_hi = hi, b_lo = lo;
    a_hi[axis] = cut;
    b_lo[axis] = cut + corridor;
    campus_block(lo, a_hi, rng, out, depth + 1);
    campus_block(b_lo, hi, rng, out, depth + 1);
    return;
  }
  campus_building(lo, hi, rng, out);
}

// Street edges along one axis: `n` blocks between streets of width s on [0, L], each block's
// [lo, hi], with the interior streets moved by up to a fifth of a block.
inline std::vector<std::pair<double, double>> campus_blocks_along(double L, double s, Rng& rng) {
  const double target = rng.uniform(30.0, 60.0);
  const int n = std::max(2, static_cast<int>(std::lround((L - s) / (target + s))));
  const double block = (L - (n + 1) * s) / n;
  std::vector<double> street{0.0};  // west edge of each street
  for (int k = 1; k < n; ++k) street.push_back(k * (block + s) + rng.uniform(-0.2, 0.2) * block);
  street.push_back(L - s);
  std::vector<std::pair<double, double>> blocks;
  for (int k = 0; k < n; ++k) blocks.emplace_back(street[k] + s, street[k + 1]);
  return blocks;
}

inline void campus_boxes(double W, double H, Rng& rng, std::vector<Box>& out) {
  const double s = std::clamp(std::min(W, H) / 12.0, 2.5, 8.0);
  const auto xs = campus_blocks_along(W, s, rng), ys = campus_blocks_along(H, s, rng);
  for (const auto& [lx, hx] : xs)
    for (const auto& [ly, hy] : ys) campus_block({lx, ly}, {hx, hy}, rng, out);
  if (s < 6.0) return;
  // Trees 2 m into the streets, in front of blocks only (never in a crossing): along the street
  // north of each block row and the street east of each block column.
  const double tree = 0.8, pitch = 10.0, off = 2.0;
  for (const auto& [ly, hy] : ys)
    for (const auto& [lx, hx] : xs)
      for (double x = lx + 1.0; x + tree <= hx; x += pitch)
        if (rng.uniform01() < 0.6)
          out.push_back(box_from_corners(x, hy + off, x + tree, hy + off + tree));
  for (const auto& [lx, hx] : xs)
    for (const auto& [ly, hy] : ys)
      for (double y = ly + 1.0; y + tree <= hy; y += pitch)
        if (rng.uniform01() < 0.6)
          out.push_back(box_from_corners(hx + off, y, hx + off + tree, y + tree));
}

// A random position whose 1 m disc is free, and a heading along an axis.
inline Eigen::Vector3d site_pose(const PlanarWorld& world, Rng& rng) {
  const Footprint clearance = Footprint::disc(1.0);
  for (int attempt = 0; attempt < 100000; ++attempt) {
    const double x = to_mm(rng.uniform(world.min().x(), world.max().x()));
    const double y = to_mm(rng.uniform(world.min().y(), world.max().y()));
    const double heading = 0.5 * std::numbers::pi * static_cast<double>(rng.uniform_int(-1, 2));
    if (world.is_free(clearance, {x, y, 0.0})) return {x, y, heading};
  }
  throw std::runtime_error("generate_site: no free pose with 1 m clearance found");
}

}  // namespace detail

/// Generates the site. Throws std::invalid_argument for sizes outside [20, 500] m or a query
/// count outside [1, 10000].
inline Site generate_site(const SiteSpec& spec) {
  for (const double v : {spec.width, spec.height})
    if (!(v >= 20.0 && v <= 500.0))
      throw std::invalid_argument("generate_site: width and height must be in [20, 500] m, got " +
                                  detail::format_double(v));
  if (spec.queries < 1 || spec.queries > 10000)
    throw std::invalid_argument("generate_site: queries must be in [1, 10000], got " +
                                std::to_string(spec.queries));
  Rng rng(spec.seed);
  std::vector<Box> boxes;
  if (spec.kind == SiteKind::warehouse)
    detail::warehouse_boxes(spec.width, spec.height, rng, boxes);
  else
    detail::campus_boxes(spec.width, spec.height, rng, boxes);

  Site site;
  site.name = std::string(site_kind_name(spec.kind)) + "-" + detail::format_double(spec.width) +
              "x" + detail::format_double(spec.height) + "-seed" + std::to_string(spec.seed);
  site.world = PlanarWorld({0.0, 0.0}, {spec.width, spec.height}, std::move(boxes));
  const double far = 0.5 * std::hypot(spec.width, spec.height);
  for (int starts = 0; static_cast<int>(site.queries.size()) < spec.queries; ++starts) {
    if (starts > 100 * spec.queries)
      throw std::runtime_error("generate_site: no start and goal half the diagonal apart found");
    const Eigen::Vector3d start = detail::site_pose(site.world, rng);
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const Eigen::Vector3d goal = detail::site_pose(site.world, rng);
      if ((goal.head<2>() - start.head<2>()).norm() >= far) {
        site.queries.push_back({start, goal});
        break;
      }
    }
  }
  return site;
}

}  // namespace rogue
