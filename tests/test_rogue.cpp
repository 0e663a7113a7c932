// RoGuE end to end on Narrow with the library alone: roadmap from the milestone grid, RogueTree
// (query connection, wavefront guide, DIRT and RRT), many queries on one shared roadmap.
#include <doctest/doctest.h>

#include "narrow_fixture.hpp"
#include "plan_check.hpp"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "rogue/base/parallel_for.hpp"
#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/rogue_tree.hpp"
#include "rogue/systems/unicycle.hpp"

using namespace rogue;

namespace {

using P = PlanarProblem<Unicycle>;
using Pose = PoseReaching<Unicycle>;
using NarrowRoadmap = Roadmap<Eigen::Vector3d>;

using fixture::narrow;
using fixture::treaded;
const std::shared_ptr<const NarrowRoadmap>& roadmap() {
  return fixture::narrow_roadmap();
}
P problem(std::size_t q) {
  return planar_problem(narrow(), q, treaded(), {.radius = 0.5});
}

}  // namespace

TEST_CASE("RogueTree connects every Narrow query's start to its goal through the roadmap") {
  CHECK(roadmap()->num_milestones() > 1000);
  CHECK(roadmap()->num_edges() > 20 * roadmap()->num_milestones());
  for (std::size_t q = 0; q < narrow().queries.size(); ++q) {
    CAPTURE(q);
    const RogueTree<P, Pose> planner(problem(q), Pose(treaded()), roadmap());
    const auto& query = planner.query();
    CHECK(query.start.edges > 0);
    CHECK(query.goal.edges > 0);
    CHECK(query.seconds > 0);
    const double w = query.start_cost_to_go();
    CHECK(std::isfinite(w));
    // The roadmap's cost-to-go can't beat physics: at least the straight-line time.
    CHECK(w >= problem(q).heuristic(problem(q).start) - 1e-9);
  }
}

TEST_CASE("DIRT-RoGuE (RogueTree) solves every Narrow query for several seeds within a cap") {
  for (std::size_t q = 0; q < narrow().queries.size(); ++q)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      CAPTURE(q);
      CAPTURE(seed);
      RogueTree<P, Pose> planner(problem(q), Pose(treaded()), roadmap(), {}, seed);
      const auto s = planner.solve({.iterations = 30000, .stop_at_first_solution = true});
      REQUIRE(s.solved);
      CHECK(s.valid);
      CHECK(s.stats.controller_calls > 0);
      // The query's connection and wavefront are online time, in the record and the first time.
      CHECK(s.stats.preparation_seconds == planner.query().seconds);
      CHECK(s.time_to_first_solution() >= planner.query().seconds);
      check_plan_independently(problem(q), s);
      CHECK(planner.expansion_strategy().guided_expansions() > 0);
    }
}

TEST_CASE("RRT-RoGuE (RogueTree with tree<rrt>) solves Narrow queries within a cap") {
  for (std::size_t q : {0u, 3u, 7u})
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      CAPTURE(q);
      CAPTURE(seed);
      RogueTree<P, Pose, tree<rrt>> planner(problem(q), Pose(treaded()), roadmap(), {}, seed);
      const auto s = planner.solve({.iterations = 100000, .stop_at_first_solution = true});
      REQUIRE(s.solved);
      CHECK(s.valid);
      check_plan_independently(problem(q), s);
    }
}

TEST_CASE("RogueTree is the paper's pipeline: the same tree as DIRT with RoGuE assembled by hand") {
  // The oracle: connect goal, then start, wavefront, guide, DIRT with blossom 1 and no pruning.
  const auto p = problem(2);
  const auto query =
      prepare_query(roadmap(), p.system, p.validity, Pose(treaded()), p.start, p.goal);
  using Guide = WavefrontGuide<Unicycle, WeightedMetric<3>>;
  using Rogue = RogueExpansion<Pose, Guide>;
  Dirt<P, expansion<Rogue>> by_hand(p, {.blossom = 1, .pruning = false},
                                    Rogue(Pose(treaded()), Guide(treaded(), query)), 5);
  RogueTree<P, Pose> tree(p, Pose(treaded()), roadmap(), {}, 5);
  const auto a = by_hand.solve({.iterations = 5000});
  const auto b = tree.solve({.iterations = 5000});
  CHECK(a.solved == b.solved);
  CHECK(a.cost == b.cost);
  CHECK(a.stats.dynamics_steps == b.stats.dynamics_steps);
  CHECK(a.stats.nodes_added == b.stats.nodes_added);
  REQUIRE(a.plan.size() == b.plan.size());
  for (std::size_t i = 0; i < a.plan.size(); ++i) CHECK(a.plan[i].control == b.plan[i].control);
  CHECK(tree.query().start_cost_to_go() == query->start_cost_to_go());
}

TEST_CASE("RogueTree owns its query and shares the roadmap: it outlives every caller handle") {
  auto mine = std::make_shared<const NarrowRoadmap>(*roadmap());
  RogueTree<P, Pose> planner(problem(1), Pose(treaded()), mine);
  const std::weak_ptr<const NarrowRoadmap> watch = mine;
  mine.reset();  // the caller lets go; the planner's query keeps the roadmap alive
  CHECK_FALSE(watch.expired());
  const auto s = planner.solve({.iterations = 30000, .stop_at_first_solution = true});
  CHECK(s.solved);
  CHECK(s.valid);
}

TEST_CASE("many queries on one roadmap from several threads give the sequential results") {
  const std::size_t n = narrow().queries.size();
  auto run = [&](std::size_t q) {
    RogueTree<P, Pose> planner(problem(q), Pose(treaded()), roadmap(), {}, 7);
    return planner.solve({.iterations = 4000});
  };
  std::vector<double> sequential(n), parallel(n);
  std::vector<std::uint64_t> steps_sequential(n), steps_parallel(n);
  for (std::size_t q = 0; q < n; ++q) {
    const auto s = run(q);
    sequential[q] = s.cost;
    steps_sequential[q] = s.stats.dynamics_steps;
  }
  parallel_for(n, {.threads = 2}, [&](std::size_t q) {
    const auto s = run(q);
    parallel[q] = s.cost;
    steps_parallel[q] = s.stats.dynamics_steps;
  });
  CHECK(parallel == sequential);
  CHECK(steps_parallel == steps_sequential);
}

TEST_CASE("RogueTree with stand-in milestones: no connection rollouts, still guided to the goal") {
  RogueTreeParams params;
  params.connect = QueryConnect::stand_in;
  RogueTree<P, Pose> planner(problem(4), Pose(treaded()), roadmap(), params, 3);
  CHECK(planner.query().overlay.num_extra() == 0);
  CHECK(planner.query().start.rollouts == 0);
  const auto s = planner.solve({.iterations = 30000, .stop_at_first_solution = true});
  REQUIRE(s.solved);
  check_plan_independently(problem(4), s);
}

TEST_CASE(
    "DIRT's front selection: valid plans, first plans in fewer iterations, bad shares refused") {
  // Every Narrow query, three seeds, capped by iterations: with half the selections taking the
  // node nearest the goal along the roadmap, every plan re-propagates valid into the goal and the
  // first plans come in fewer iterations in total than with DIRT's sampling alone (measured: about
  // half as many).
  std::uint64_t plain = 0, front = 0;
  const std::uint64_t cap = 30000;
  for (std::size_t q = 0; q < narrow().queries.size(); ++q)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      CAPTURE(q);
      CAPTURE(seed);
      RogueTreeParams with_front;
      with_front.dirt.front_share = 0.5;
      RogueTree<P, Pose> a(problem(q), Pose(treaded()), roadmap(), with_front, seed);
      RogueTree<P, Pose> b(problem(q), Pose(treaded()), roadmap(), {}, seed);
      const auto sa = a.solve({.iterations = cap, .stop_at_first_solution = true});
      const auto sb = b.solve({.iterations = cap, .stop_at_first_solution = true});
      REQUIRE(sa.solved);
      check_plan_independently(problem(q), sa);
      front += sa.improvements.front().iterations;
      plain += sb.solved ? sb.improvements.front().iterations : cap;
    }
  MESSAGE("iterations to the first plans: ", front, " with front selection, ", plain, " without");
  CHECK(front < plain);
  for (const double bad : {-0.1, 1.5, std::nan("")}) {
    RogueTreeParams p;
    p.dirt.front_share = bad;
    CHECK_THROWS_WITH_AS((RogueTree<P, Pose>(problem(0), Pose(treaded()), roadmap(), p)),
                         doctest::Contains("DirtParams.front_share"), std::invalid_argument);
  }
  RogueTreeParams negative;
  negative.dirt.front_penalty = -1.0;
  CHECK_THROWS_WITH_AS((RogueTree<P, Pose>(problem(0), Pose(treaded()), roadmap(), negative)),
                       doctest::Contains("DirtParams.front_penalty"), std::invalid_argument);
}

TEST_CASE("RogueTree refuses what cannot work, and says what") {
  CHECK_THROWS_WITH_AS((RogueTree<P, Pose>(problem(0), Pose(treaded()), nullptr)),
                       doctest::Contains("no milestones"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(
      (RogueTree<P, Pose>(problem(0), Pose(treaded()), std::make_shared<const NarrowRoadmap>())),
      doctest::Contains("no milestones"), std::invalid_argument);
  RogueTreeParams other_eps;
  other_eps.connection.rollout.goal_radius = 0.3;
  CHECK_THROWS_WITH_AS((RogueTree<P, Pose>(problem(0), Pose(treaded()), roadmap(), other_eps)),
                       doctest::Contains("eps is 0.3 but the roadmap was built with 0.5"),
                       std::invalid_argument);
  auto in_wall = problem(0);
  in_wall.start[0] = narrow().world.boxes().front().center.x();
  in_wall.start[1] = narrow().world.boxes().front().center.y();
  CHECK_THROWS_WITH_AS((RogueTree<P, Pose>(in_wall, Pose(treaded()), roadmap())),
                       doctest::Contains("Problem.start is in collision"), std::invalid_argument);
}

TEST_CASE("guided DIRT needs far fewer iterations than DIRT-Random on the hardest query") {
  // Query 0 crosses all four walls. Same seeds, same cap: RoGuE's first solutions come at least 5x
  // sooner in iterations (a run that fails counts as the whole cap).
  const std::uint64_t cap = 60000;
  std::uint64_t guided = 0, random = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    RogueTree<P, Pose> a(problem(0), Pose(treaded()), roadmap(), {}, seed);
    Dirt<P> b(problem(0), {}, RandomExpansion{}, seed);
    const auto sa = a.solve({.iterations = cap, .stop_at_first_solution = true});
    const auto sb = b.solve({.iterations = cap, .stop_at_first_solution = true});
    guided += sa.solved ? sa.improvements.front().iterations : cap;
    random += sb.solved ? sb.improvements.front().iterations : cap;
  }
  CHECK(5 * guided < random);
}

TEST_CASE("RLG expansion runs the controller toward random local goals") {
  const auto p = problem(5);
  Dirt<P, expansion<RlgExpansion<Pose>>> planner(p, {}, RlgExpansion<Pose>(Pose(treaded())), 2);
  const auto s = planner.solve({.iterations = 40000, .stop_at_first_solution = true});
  REQUIRE(s.solved);
  check_plan_independently(p, s);
  CHECK(s.stats.controller_calls >= s.stats.nodes_added - 1);
}

TEST_CASE("a controller that leaves the control bounds is reported, not clamped silently") {
  struct Wild {
    Unicycle::Control control(const Unicycle::State&, const Unicycle::Config&) {
      return {5.0, 0.0};
    }
  };
  Dirt<P, expansion<RlgExpansion<Wild>>> planner(problem(5), {}, RlgExpansion<Wild>(Wild{}), 2);
  CHECK_THROWS_WITH_AS(planner.solve({.iterations = 10}),
                       doctest::Contains("controller returned a control outside the bounds"),
                       std::logic_error);
}
