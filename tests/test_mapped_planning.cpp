// Planning on a mapped roadmap (format version 5, used where it lies) against planning on the
// Roadmap it was saved from: the same wavefront on every milestone (and Bellman-Ford's), the same
// nearest milestones, the same query connection and, seeded and capped by iterations, the same
// trees and plans with DIRT (front selection off and on) and RRT on every Narrow query.
#include <doctest/doctest.h>

#include "narrow_fixture.hpp"
#include "temp_dir.hpp"
#include "wavefront_oracle.hpp"

#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "rogue/draw/roadmap.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/roadmap/mapped_roadmap.hpp"
#include "rogue/roadmap/query.hpp"
#include "rogue/roadmap/wavefront.hpp"
#include "rogue/rogue_tree.hpp"

using namespace rogue;
using namespace rogue::test;

namespace {

using Config = Eigen::Vector3d;
using Mapped = MappedRoadmap<Config>;
using P = PlanarProblem<Unicycle>;
using Pose = PoseReaching<Unicycle>;

static_assert(PlanningRoadmap<Roadmap<Config>> && PlanningRoadmap<Mapped>);

/// Narrow's roadmap saved in format 5 and mapped back, once.
const std::shared_ptr<const Mapped>& mapped_narrow() {
  static const TempDir dir("rogue_test_mapped_planning_");
  static const std::shared_ptr<const Mapped> m = [] {
    const auto& r = *fixture::narrow_roadmap();
    save_mapped_roadmap(dir / "narrow.roadmap", r);
    return std::make_shared<const Mapped>(
        map_roadmap<Config>(dir / "narrow.roadmap", r.fingerprint(), r.metric()));
  }();
  return m;
}

void check_same_wavefront(const Wavefront& a, const Wavefront& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t v = 0; v < a.size(); ++v) {
    CHECK(std::bit_cast<std::uint64_t>(a.cost_to_go[v]) ==
          std::bit_cast<std::uint64_t>(b.cost_to_go[v]));
    CHECK(a.successor[v] == b.successor[v]);
  }
  CHECK(a.relaxations == b.relaxations);
  CHECK(a.heap_pushes == b.heap_pushes);
}

}  // namespace

TEST_CASE("A mapped roadmap's wavefront is the loaded one's and Bellman-Ford's, overlay included") {
  const auto& r = *fixture::narrow_roadmap();
  const Mapped& m = *mapped_narrow();
  const auto edges = edges_of(r);
  for (const std::size_t goal : {std::size_t{0}, r.num_milestones() / 2, r.num_milestones() - 1}) {
    CAPTURE(goal);
    const Wavefront a = compute_wavefront(m, goal), b = compute_wavefront(r, goal);
    check_same_wavefront(a, b);
    const auto oracle = bellman_ford(r.num_milestones(), edges, goal);
    for (std::size_t v = 0; v < oracle.size(); ++v) CHECK(a.cost_to_go[v] == oracle[v]);
    check_successors(a, r.num_milestones(), edges);
  }
  // Random roadmaps with ties, zero-cost cycles, parallel edges and unreachable milestones.
  Rng rng(23);
  TempDir dir("rogue_test_mapped_planning_");
  for (int k = 0; k < 6; ++k) {
    // Files hold no self-loops: the random roadmap's are dropped.
    const auto with_loops = random_roadmap(rng, 300, 1500);
    Roadmap<Config> rr(with_loops.metric());
    for (std::size_t v = 0; v < with_loops.num_milestones(); ++v)
      rr.add_milestone(with_loops.milestone(v));
    std::vector<RoadmapEdge> kept;
    for (const EdgeRec& e : edges_of(with_loops))
      if (e.source != e.target) kept.push_back({e.source, e.target, e.duration});
    rr.add_edges(kept);
    save_mapped_roadmap(dir / "random.roadmap", rr);
    const auto mm = map_roadmap<Config>(dir / "random.roadmap", {}, rr.metric());
    const auto goal = static_cast<std::size_t>(rng.uniform_int(0, 200));
    check_same_wavefront(compute_wavefront(mm, goal), compute_wavefront(rr, goal));
  }
  // With an overlay (a query's start and goal), asked lazily in the same order.
  QueryGraph<Config> overlay(r);
  const std::size_t g = overlay.add_milestone(Config(3, 3, 0));
  const std::size_t s = overlay.add_milestone(Config(-3, -3, 1));
  for (std::size_t v = 0; v < r.num_milestones(); v += 97) overlay.add_edge(v, g, 1.0 + v % 3);
  overlay.add_edge(s, 5, 0.5);
  overlay.add_edge(s, 9, 0.5);
  const LazyWavefront<Config> lazy_m(m, overlay, g), lazy_r(r, overlay, g);
  for (const std::size_t v : {s, std::size_t{17}, std::size_t{400}, g})
    CHECK(lazy_m.entry(v).successor == lazy_r.entry(v).successor);
  CHECK(lazy_m.settled_count() == lazy_r.settled_count());
  check_same_wavefront(lazy_m.settle_all(), lazy_r.settle_all());
  // The nearest milestone of roadmap + overlay.
  for (const Config& q : {Config(3, 3, 0.1), Config(0.2, 0.3, 3.0), Config(-3, -3, 1)}) {
    const auto a = nearest_milestone(m, overlay, q), b = nearest_milestone(r, overlay, q);
    REQUIRE(a);
    CHECK(a->id == b->id);
    CHECK(a->distance == b->distance);
  }
}

TEST_CASE("RogueTree plans on a mapped roadmap exactly as on the loaded one") {
  // Seeded and capped by iterations, so that every decision is compared.
  using MappedTree = RogueTree<P, Pose, roadmap_type<Mapped>>;
  static_assert(std::is_same_v<MappedTree::RoadmapType, Mapped>);
  const auto& sc = fixture::narrow();
  std::size_t solved = 0;
  for (std::size_t q = 0; q < sc.queries.size(); ++q)
    for (const double front : {0.0, 0.5}) {
      CAPTURE(q);
      CAPTURE(front);
      const P p = planar_problem(sc, q, fixture::treaded(), {.radius = 0.5});
      RogueTreeParams params;
      params.dirt.front_share = front;
      MappedTree a(p, Pose(fixture::treaded()), mapped_narrow(), params, 4);
      RogueTree<P, Pose> b(p, Pose(fixture::treaded()), fixture::narrow_roadmap(), params, 4);
      CHECK(a.query().start.edges == b.query().start.edges);
      CHECK(a.query().goal.edges == b.query().goal.edges);
      CHECK(a.query().start.dynamics_steps == b.query().start.dynamics_steps);
      CHECK(a.query().start_cost_to_go() == b.query().start_cost_to_go());
      const auto x = a.solve({.iterations = 2000});
      const auto y = b.solve({.iterations = 2000});
      CHECK(x.solved == y.solved);
      solved += x.solved;
      CHECK(x.cost == y.cost);
      CHECK(x.stats.nodes_added == y.stats.nodes_added);
      CHECK(x.stats.dynamics_steps == y.stats.dynamics_steps);
      CHECK(x.stats.controller_calls == y.stats.controller_calls);
      CHECK(a.query().wavefront.settled_count() == b.query().wavefront.settled_count());
      REQUIRE(a.nodes().size() == b.nodes().size());
      for (std::size_t i = 0; i < a.nodes().size(); ++i) {
        CHECK(a.nodes()[i].parent == b.nodes()[i].parent);
        CHECK(a.nodes()[i].state == b.nodes()[i].state);
      }
      REQUIRE(x.plan.size() == y.plan.size());
      for (std::size_t i = 0; i < x.plan.size(); ++i) CHECK(x.plan[i].control == y.plan[i].control);
    }
  CHECK(solved >= sc.queries.size());  // plans to compare, not only trees
  for (const std::size_t q : {std::size_t{0}, std::size_t{5}}) {
    const P p = planar_problem(sc, q, fixture::treaded(), {.radius = 0.5});
    RogueTree<P, Pose, tree<rrt>, roadmap_type<Mapped>> a(p, Pose(fixture::treaded()),
                                                          mapped_narrow(), {}, 2);
    RogueTree<P, Pose, tree<rrt>> b(p, Pose(fixture::treaded()), fixture::narrow_roadmap(), {}, 2);
    const auto x = a.solve({.iterations = 2000});
    const auto y = b.solve({.iterations = 2000});
    CHECK(x.cost == y.cost);
    CHECK(x.stats.dynamics_steps == y.stats.dynamics_steps);
    CHECK(x.stats.nodes_added == y.stats.nodes_added);
  }
  // Stand-in milestones: the nearest-milestone index decides them.
  const P p = planar_problem(sc, 2, fixture::treaded(), {.radius = 0.5});
  RogueTreeParams stand_in{.connect = QueryConnect::stand_in};
  MappedTree a(p, Pose(fixture::treaded()), mapped_narrow(), stand_in, 1);
  RogueTree<P, Pose> b(p, Pose(fixture::treaded()), fixture::narrow_roadmap(), stand_in, 1);
  CHECK(a.query().start.vertex == b.query().start.vertex);
  CHECK(a.query().goal.vertex == b.query().goal.vertex);
  CHECK(a.solve({.iterations = 1000}).cost == b.solve({.iterations = 1000}).cost);
}

TEST_CASE("A mapped roadmap draws as the loaded one") {
  const auto& r = fixture::narrow_roadmap();
  const P p = planar_problem(fixture::narrow(), 1, fixture::treaded(), {.radius = 0.5});
  const auto qa = prepare_query(mapped_narrow(), p.system, p.validity, Pose(fixture::treaded()),
                                p.start, p.goal);
  const auto qb = prepare_query(r, p.system, p.validity, Pose(fixture::treaded()), p.start, p.goal);
  const auto lo = fixture::narrow().world.min(), hi = fixture::narrow().world.max();
  SvgCanvas a(lo[0], lo[1], hi[0], hi[1]), b(lo[0], lo[1], hi[0], hi[1]);
  draw_roadmap(a, *mapped_narrow(), qa.get());
  draw_roadmap(b, *r, qb.get());
  CHECK(a.str() == b.str());
  CHECK(a.str().find("roadmap edge (") != std::string::npos);
}
