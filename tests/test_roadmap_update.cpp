// update_roadmap against its oracle, a fresh build in the changed world: boxes added, removed and
// moved, in a world larger than one rollout's reach so that most sources keep their edges.
#include <doctest/doctest.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/environment/planar_world.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/roadmap/roadmap_io.hpp"
#include "rogue/roadmap/sparse.hpp"
#include "rogue/roadmap/update.hpp"
#include "rogue/systems/unicycle.hpp"

using namespace rogue;

namespace {

const Unicycle& vehicle() {
  static const Unicycle s(UnicycleParams::treaded());
  return s;
}
const Footprint& footprint() {
  static const Footprint f = Footprint::rectangle(0.6, 0.4);
  return f;
}
PlanarValidity<Unicycle> validity(const std::vector<Box>& boxes) {
  return PlanarValidity<Unicycle>(PlanarWorld({0, 0}, {18, 18}, boxes), footprint(), vehicle());
}
Box box(double x, double y, double w, double h) {
  return Box{{x, y}, {w, h}};
}

const MilestoneGrid<Eigen::Vector3d>& grid() {
  static const auto g = se2_grid({0, 0}, {18, 18}, 1.5, 2);
  return g;
}
RoadmapBuildParams params(double eps = 0.5) {
  RoadmapBuildParams p;
  p.rollout = {.control_period = 1.0, .max_duration = 4.0, .goal_radius = eps};
  p.threads = 2;
  return p;
}
const std::vector<Eigen::Vector3d> extras{{9.2, 9.1, 0.3}};

Roadmap<Eigen::Vector3d> build(const std::vector<Box>& boxes, double eps = 0.5) {
  return build_roadmap(vehicle(), validity(boxes), PoseReaching<Unicycle>(vehicle()),
                       se2_metric(1.0, 0.5), grid(), params(eps), extras);
}

/// The oracle: same milestones, same edges in the same order (same_graph), same fingerprint.
void check_same(const Roadmap<Eigen::Vector3d>& got, const Roadmap<Eigen::Vector3d>& want) {
  REQUIRE(same_graph(got, want));
  CHECK(got.fingerprint() == want.fingerprint());
  CHECK(got.stats().milestones == want.stats().milestones);
  CHECK(got.stats().rejected_milestones == want.stats().rejected_milestones);
  CHECK(got.stats().edges == want.stats().edges);
}

}  // namespace

TEST_CASE("changed_boxes: the boxes in one list and not the other, a moved box twice") {
  const std::vector<Box> before{box(1, 1, 1, 1), box(5, 5, 2, 1), box(8, 2, 1, 1)};
  const std::vector<Box> after{box(8, 2, 1, 1), box(1, 1, 1, 1), box(5, 6, 2, 1), box(3, 3, 1, 1)};
  const auto changed = changed_boxes(before, after);
  REQUIRE(changed.size() == 3);  // (5, 5) moved to (5, 6), (3, 3) added
  auto has = [&](const Box& b) {
    return std::any_of(changed.begin(), changed.end(),
                       [&](const Box& c) { return c.center == b.center && c.size == b.size; });
  };
  CHECK(has(box(5, 5, 2, 1)));
  CHECK(has(box(5, 6, 2, 1)));
  CHECK(has(box(3, 3, 1, 1)));
  CHECK(changed_boxes(before, before).empty());
}

TEST_CASE("update_roadmap equals a fresh build after boxes are added, removed and moved") {
  const std::vector<Box> before{box(4, 4, 1.5, 3), box(13, 6, 3, 1), box(9, 14, 1, 1)};
  const auto old = build(before);
  REQUIRE(old.num_edges() > 500);
  struct Case {
    const char* what;
    std::vector<Box> after;
  };
  const std::vector<Case> cases{
      {"a rack added", {box(4, 4, 1.5, 3), box(13, 6, 3, 1), box(9, 14, 1, 1), box(15, 15, 2, 1)}},
      {"a box removed", {box(4, 4, 1.5, 3), box(9, 14, 1, 1)}},
      {"a box moved", {box(4, 4, 1.5, 3), box(13, 6, 3, 1), box(9.5, 14.5, 1, 1)}},
      {"a box over the extra milestone's neighbours",
       {box(4, 4, 1.5, 3), box(13, 6, 3, 1), box(9, 14, 1, 1), box(10.5, 9, 0.5, 0.5)}},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    const auto fresh = build(c.after);
    const auto upd = update_roadmap(
        old, vehicle(), validity(c.after), PoseReaching<Unicycle>(vehicle()), grid(),
        changed_boxes(before, c.after), footprint().bounding_radius(), params(), extras);
    check_same(upd.roadmap, fresh);
    // The point of it: most sources keep their edges, and far fewer rollouts run.
    CHECK(upd.sources_kept > upd.sources_redone);
    CHECK(upd.sources_kept + upd.sources_redone == fresh.num_milestones());
    CHECK(upd.roadmap.stats().rollouts < fresh.stats().rollouts / 2);
  }
  // No change: nothing is redone, and the roadmap is the old one.
  const auto same =
      update_roadmap(old, vehicle(), validity(before), PoseReaching<Unicycle>(vehicle()), grid(),
                     {}, footprint().bounding_radius(), params(), extras);
  CHECK(same.sources_redone == 0);
  CHECK(same.roadmap.stats().rollouts == 0);
  check_same(same.roadmap, old);
}

TEST_CASE("update_roadmap_rows: from a file's rows to a file, no graph, the fresh build's bytes") {
  // The program's path: the old file read as rows (load_roadmap_rows), the update written
  // straight from rows. Its file must be the fresh build's file except the three counters of
  // the update's own work, and load into the graph update_roadmap gives.
  const std::vector<Box> before{box(4, 4, 1.5, 3), box(13, 6, 3, 1), box(9, 14, 1, 1)};
  const std::vector<Box> after{box(4, 4, 1.5, 3), box(9, 14, 1, 1), box(15, 15, 2, 1)};
  const auto old = build(before);
  const std::string image = detail::encode_roadmap(old);
  const auto rows =
      decode_roadmap_rows<Eigen::Vector3d>(image, "old.roadmap", old.fingerprint(), std::nullopt);
  REQUIRE(rows.num_edges() == old.num_edges());
  const auto upd = update_roadmap_rows(
      rows, vehicle(), validity(after), PoseReaching<Unicycle>(vehicle()), se2_metric(1.0, 0.5),
      grid(), changed_boxes(before, after), footprint().bounding_radius(), params(), extras);
  CHECK(upd.sources_redone() > 0);
  CHECK(upd.sources_kept() > upd.sources_redone());
  auto fresh = build(after);
  check_same(upd.to_roadmap(), fresh);
  const auto graph_update =
      update_roadmap(old, vehicle(), validity(after), PoseReaching<Unicycle>(vehicle()), grid(),
                     changed_boxes(before, after), footprint().bounding_radius(), params(), extras);
  CHECK(upd.stats().rollouts == graph_update.roadmap.stats().rollouts);
  CHECK(upd.stats().rollouts < fresh.stats().rollouts / 2);
  // The same bytes as the fresh build once the update's own counters are the build's.
  fresh.stats().rollouts = upd.stats().rollouts;
  fresh.stats().dynamics_steps = upd.stats().dynamics_steps;
  fresh.stats().controller_calls = upd.stats().controller_calls;
  CHECK(detail::encode_rows<3>(upd) == detail::encode_roadmap(fresh));
  CHECK(detail::encode_rows<3>(upd) == detail::encode_roadmap(graph_update.roadmap));
  // The rows carry no metric: the caller's must be the one the old roadmap was built with.
  CHECK_THROWS_WITH_AS(
      update_roadmap_rows(rows, vehicle(), validity(after), PoseReaching<Unicycle>(vehicle()),
                          se2_metric(1.0, 0.25), grid(), changed_boxes(before, after),
                          footprint().bounding_radius(), params(), extras),
      doctest::Contains("the roadmap was not built with these settings: metric is"),
      std::invalid_argument);
}

TEST_CASE("update_roadmap with a goal ball wider than the motion: reach, not motion, decides") {
  // eps 1.5: the builder tries targets 0.7 m/s x 4 s + 1.5 = 4.3 m away, farther than a rollout
  // moves (2.8 m), so a source may gain an edge to a freed milestone without its rollouts
  // touching the removed box: such sources must be redone as well.
  const std::vector<Box> before{box(13, 9, 2, 2), box(4, 14, 1, 1)};
  const std::vector<Box> after{box(4, 14, 1, 1)};
  const auto old = build(before, 1.5);
  const auto without = build(after, 1.5);
  auto update = [&](const Roadmap<Eigen::Vector3d>& from, const std::vector<Box>& was,
                    const std::vector<Box>& now) {
    return update_roadmap(from, vehicle(), validity(now), PoseReaching<Unicycle>(vehicle()), grid(),
                          changed_boxes(was, now), footprint().bounding_radius(), params(1.5),
                          extras);
  };
  const auto removed = update(old, before, after);  // milestones freed
  check_same(removed.roadmap, without);
  CHECK(removed.sources_kept > 0);
  const auto added = update(without, after, before);  // milestones blocked
  check_same(added.roadmap, old);
  CHECK(added.sources_kept > 0);
}

TEST_CASE("update_roadmap refuses a roadmap of other settings, and says which") {
  const std::vector<Box> boxes{box(4, 4, 1.5, 3)};
  const auto old = build(boxes);
  auto other = params();
  other.rollout.max_duration = 5.0;
  CHECK_THROWS_WITH_AS(
      update_roadmap(old, vehicle(), validity(boxes), PoseReaching<Unicycle>(vehicle()), grid(), {},
                     0.4, other, extras),
      "update_roadmap: the roadmap was not built with these settings: T_max is 4, expected 5",
      std::invalid_argument);
  CHECK_THROWS_AS(update_roadmap(old, vehicle(), validity(boxes), PoseReaching<Unicycle>(vehicle()),
                                 se2_grid({0, 0}, {18, 18}, 1.0, 2), {}, 0.4, params(), extras),
                  std::invalid_argument);
  CHECK_THROWS_WITH_AS(
      update_roadmap(old, vehicle(), validity(boxes), PoseReaching<Unicycle>(vehicle()), grid(), {},
                     -1.0, params(), extras),
      "update_roadmap: margin: expected a number >= 0, got -1", std::invalid_argument);
  CHECK_THROWS_WITH_AS(
      update_roadmap(sparsify_roadmap(old, 1.5), vehicle(), validity(boxes),
                     PoseReaching<Unicycle>(vehicle()), grid(), {}, 0.4, params(), extras),
      "update_roadmap: the roadmap was thinned (sparsify_roadmap): update the dense roadmap, "
      "then thin the result",
      std::invalid_argument);
}
