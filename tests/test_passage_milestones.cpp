// Passage milestones (roadmap/passage_milestones.hpp): the bridge test finds a passage the grid
// misses, and the roadmap with them connects the two sides of a wall that the grid's alone does
// not.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/environment/planar_world.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/roadmap/passage_milestones.hpp"
#include "rogue/roadmap/wavefront.hpp"
#include "rogue/systems/unicycle.hpp"

using namespace rogue;

namespace {

using Config = Eigen::Vector3d;

/// A 10 x 10 m world cut by a 2 m thick wall at x in [4, 6] with one 0.6 m gap, y in [4.7, 5.3]:
/// on the 1 m grid (x, y in 0.5, 1.5, ..., 9.5) every point in the wall's columns is in
/// collision, so the grid has no milestone in the gap.
PlanarWorld wall_with_gap() {
  return PlanarWorld({0, 0}, {10, 10}, {Box{{5, 2.35}, {2, 4.7}}, Box{{5, 7.65}, {2, 4.7}}});
}

struct Setup {
  Unicycle system{UnicycleParams::unicycle2()};  // Dynobench's 0.5 x 0.25 m box fits the gap
  PlanarValidity<Unicycle> validity;
  MilestoneGrid<Config> grid = se2_grid({0, 0}, {10, 10}, 1.0, 4);
  explicit Setup(PlanarWorld world)
      : validity(std::make_shared<const PlanarWorld>(std::move(world)), footprint_of(system),
                 system) {}
};

bool in_gap(const Config& q) {
  return q[0] > 4 && q[0] < 6 && q[1] > 4.7 && q[1] < 5.3;
}

}  // namespace

TEST_CASE("Passage milestones: the bridge test finds the gap the grid misses, turned along it") {
  const Setup s(wall_with_gap());
  for (const Config& q : grid_configurations(s.grid))
    if (q[0] > 4 && q[0] < 6) REQUIRE_FALSE(s.validity.is_valid(s.system.from_config(q)));

  const std::vector<Config> found = passage_milestones(s.system, s.validity, s.grid);
  int gap = 0;
  for (const Config& q : found) {
    CAPTURE(q.transpose());
    CHECK(s.validity.is_valid(s.system.from_config(q)));
    CHECK(q[2] >= -std::numbers::pi);
    CHECK(q[2] < std::numbers::pi);
    if (in_gap(q)) ++gap;
    // Along the gap, not across it (the 0.56 m diagonal of the box fits the 0.6 m gap at any
    // heading: the direction comes from the bridges, not from the fit). Away from the gap's
    // mouths, where the walls on both sides are straight.
    if (in_gap(q) && q[0] > 4.5 && q[0] < 5.5) CHECK(std::abs(std::sin(q[2])) < 0.2);
  }
  // The gap is 2 m long and points closer than 0.5 m are merged: at least two places, each
  // with both headings.
  CHECK(gap >= 4);
  // Same seed, same milestones; another seed samples other bridges.
  CHECK(passage_milestones(s.system, s.validity, s.grid) == found);
  PassageParams other;
  other.seed = 2;
  CHECK(passage_milestones(s.system, s.validity, s.grid, other) != found);
}

TEST_CASE("Passage milestones: none in a world without obstacles") {
  const Setup s(PlanarWorld({0, 0}, {10, 10}, {}));
  // Every bridge has a free end, except across a corner of the world, where the corner's grid
  // milestone is nearer than the separation.
  CHECK(passage_milestones(s.system, s.validity, s.grid).empty());
}

TEST_CASE("Passage milestones: with them the roadmap crosses the wall, without them it does not") {
  const Setup s(wall_with_gap());
  const PoseReaching<Unicycle> controller(s.system);
  RoadmapBuildParams params;
  params.threads = 1;
  params.rollout = {.control_period = 1.0, .max_duration = 10.0, .goal_radius = 0.5};
  // Grid points on either side of the wall are 3 m apart or more: with pairs tried within 2 m
  // only, no grid edge can cross the wall, whatever path the controller takes (without the
  // limit some rollouts between the columns at x = 3.5 and 6.5 slip through the gap).
  params.reach_radius = 2.0;
  const std::vector<Config> passages = passage_milestones(s.system, s.validity, s.grid);
  REQUIRE_FALSE(passages.empty());

  // The milestones from (1.5, 5.5, 0) on the left to (8.5, 5.5, 0) on the right along the
  // wavefront (empty when the right one cannot be reached).
  auto path_across = [&](const std::vector<Config>& extras) {
    const auto roadmap = build_roadmap(s.system, s.validity, controller, s.system.config_metric(),
                                       s.grid, params, extras);
    std::size_t left = roadmap.num_milestones(), right = roadmap.num_milestones();
    for (std::size_t v = 0; v < roadmap.num_milestones(); ++v) {
      const Config& q = roadmap.milestone(v);
      if ((q - Config(1.5, 5.5, 0)).norm() < 1e-9) left = v;
      if ((q - Config(8.5, 5.5, 0)).norm() < 1e-9) right = v;
    }
    std::vector<Config> path;
    if (left == roadmap.num_milestones() || right == roadmap.num_milestones()) return path;
    const Wavefront w = compute_wavefront(roadmap, right);
    if (!w.reachable(left)) return path;
    for (std::optional<std::size_t> v = left; v; v = w.successor_of(*v))
      path.push_back(roadmap.milestone(*v));
    return path;
  };
  CHECK(path_across({}).empty());
  const std::vector<Config> through = path_across(passages);
  REQUIRE(through.size() >= 2);
  CHECK(through.front() == Config(1.5, 5.5, 0));
  CHECK(through.back() == Config(8.5, 5.5, 0));
  // The route crosses by passage milestones (in the gap or at its mouths).
  int by_passages = 0;
  for (const Config& q : through)
    by_passages += std::find(passages.begin(), passages.end(), q) != passages.end();
  CHECK(by_passages >= 1);
}

TEST_CASE("Passage milestones: bad parameters and grids are refused by name") {
  const Setup s(wall_with_gap());
  auto refused = [&](PassageParams p, const MilestoneGrid<Config>& g, const std::string& field) {
    try {
      (void)passage_milestones(s.system, s.validity, g, p);
    } catch (const std::invalid_argument& e) {
      CHECK_MESSAGE(std::string(e.what()).find(field) != std::string::npos, e.what());
      return;
    }
    FAIL("accepted, expected an error naming " << field);
  };
  PassageParams p;
  p.bridge_length = 0;
  refused(p, s.grid, "bridge_length");
  p = {};
  p.bridges_per_square_metre = std::nan("");
  refused(p, s.grid, "bridges_per_square_metre");
  p = {};
  p.separation = -1;
  refused(p, s.grid, "separation");
  MilestoneGrid<Config> flat = s.grid;
  flat.axes[2] = GridAxis::fixed(0.0);
  refused({}, flat, "wrapped heading");
}
