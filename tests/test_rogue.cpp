// RoGuE end to end on Narrow: roadmap, query connection, wavefront guide, DIRT and RRT.
#include <doctest/doctest.h>

#include "plan_check.hpp"

#include <string>

#include "planning/roadmap_setup.hpp"
#include "rogue/expansions/controller_expansions.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/planners/rrt.hpp"

using namespace rogue;
using namespace rogue::examples;

namespace {

using P = PlanarProblem<Unicycle>;
using Pose = PoseReaching<Unicycle>;
using Guide = WavefrontGuide<Unicycle, WeightedMetric<3>>;
using Rogue = RogueExpansion<Pose, Guide>;

const Scenario& narrow() {
  static const Scenario sc = load_scenario(std::string(ROGUE_SCENARIO_DIR) + "/narrow.yaml");
  return sc;
}
const Unicycle& treaded() {
  static const Unicycle s(UnicycleParams::treaded());
  return s;
}
const PlanarRoadmap& roadmap() {
  static const PlanarRoadmap r = [] {
    RoadmapOptions o;
    o.progress = false;
    return build_planar_roadmap(narrow(), treaded(), Pose(treaded()), o);
  }();
  return r;
}

}  // namespace

TEST_CASE("the Narrow roadmap connects every query's start to its goal") {
  const RoadmapOptions o;
  CHECK(roadmap().num_milestones() > 1000);
  CHECK(roadmap().num_edges() > 20 * roadmap().num_milestones());
  for (std::size_t q = 0; q < narrow().queries.size(); ++q) {
    const auto problem = make_problem(narrow(), q, treaded(), {.radius = 0.5});
    const auto data = prepare_query(roadmap(), problem, Pose(treaded()), o);
    CAPTURE(q);
    CHECK(data->start.edges > 0);
    CHECK(data->goal.edges > 0);
    const double w = data->wavefront.cost_to_go[data->start.vertex];
    CHECK(std::isfinite(w));
    // The roadmap's cost-to-go can't beat physics: at least the straight-line time.
    CHECK(w >= problem.heuristic(problem.start) - 1e-9);
  }
}

TEST_CASE("DIRT-RoGuE solves every Narrow query for several seeds within an iteration cap") {
  const RoadmapOptions o;
  for (std::size_t q = 0; q < narrow().queries.size(); ++q) {
    const auto problem = make_problem(narrow(), q, treaded(), {.radius = 0.5});
    const auto data = prepare_query(roadmap(), problem, Pose(treaded()), o);
    const Guide guide(treaded(), roadmap(), data->overlay, data->wavefront);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      CAPTURE(q);
      CAPTURE(seed);
      Dirt<P, expansion<Rogue>> planner(problem, {.blossom = 1, .pruning = false},
                                        Rogue(Pose(treaded()), guide), seed);
      const auto s = planner.solve({.iterations = 30000, .stop_at_first_solution = true});
      REQUIRE(s.solved);
      CHECK(s.valid);
      CHECK(s.stats.controller_calls > 0);
      check_plan_independently(problem, s);
      CHECK(planner.expansion_strategy().guided_expansions() > 0);
    }
  }
}

TEST_CASE("RRT-RoGuE solves Narrow queries within an iteration cap") {
  const RoadmapOptions o;
  for (std::size_t q : {0u, 3u, 7u}) {
    const auto problem = make_problem(narrow(), q, treaded(), {.radius = 0.5});
    const auto data = prepare_query(roadmap(), problem, Pose(treaded()), o);
    const Guide guide(treaded(), roadmap(), data->overlay, data->wavefront);
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      CAPTURE(q);
      CAPTURE(seed);
      Rrt<P, expansion<Rogue>> planner(problem, {}, Rogue(Pose(treaded()), guide), seed);
      const auto s = planner.solve({.iterations = 100000, .stop_at_first_solution = true});
      REQUIRE(s.solved);
      CHECK(s.valid);
      check_plan_independently(problem, s);
    }
  }
}

TEST_CASE("guided DIRT needs far fewer iterations than DIRT-Random on the hardest query") {
  // Query 0 crosses all four walls. Same seeds, same cap: RoGuE's first solutions come at least 5x
  // sooner in iterations (a run that fails counts as the whole cap).
  const RoadmapOptions o;
  const auto problem = make_problem(narrow(), 0, treaded(), {.radius = 0.5});
  const auto data = prepare_query(roadmap(), problem, Pose(treaded()), o);
  const Guide guide(treaded(), roadmap(), data->overlay, data->wavefront);
  const std::uint64_t cap = 60000;
  std::uint64_t guided = 0, random = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Dirt<P, expansion<Rogue>> a(problem, {.blossom = 1, .pruning = false},
                                Rogue(Pose(treaded()), guide), seed);
    Dirt<P> b(problem, {}, RandomExpansion{}, seed);
    const auto sa = a.solve({.iterations = cap, .stop_at_first_solution = true});
    const auto sb = b.solve({.iterations = cap, .stop_at_first_solution = true});
    guided += sa.solved ? sa.improvements.front().iterations : cap;
    random += sb.solved ? sb.improvements.front().iterations : cap;
  }
  CHECK(5 * guided < random);
}

TEST_CASE("RLG expansion runs the controller toward random local goals") {
  const auto problem = make_problem(narrow(), 5, treaded(), {.radius = 0.5});
  Dirt<P, expansion<RlgExpansion<Pose>>> planner(problem, {}, RlgExpansion<Pose>(Pose(treaded())),
                                                 2);
  const auto s = planner.solve({.iterations = 40000, .stop_at_first_solution = true});
  REQUIRE(s.solved);
  check_plan_independently(problem, s);
  CHECK(s.stats.controller_calls >= s.stats.nodes_added - 1);
}

TEST_CASE("a controller that leaves the control bounds is reported, not clamped silently") {
  struct Wild {
    Unicycle::Control control(const Unicycle::State&, const Unicycle::Config&) {
      return {5.0, 0.0};
    }
  };
  const auto problem = make_problem(narrow(), 5, treaded(), {.radius = 0.5});
  Dirt<P, expansion<RlgExpansion<Wild>>> planner(problem, {}, RlgExpansion<Wild>(Wild{}), 2);
  CHECK_THROWS_WITH_AS(planner.solve({.iterations = 10}),
                       doctest::Contains("controller returned a control outside the bounds"),
                       std::logic_error);
}
