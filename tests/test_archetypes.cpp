// The planners on the archetypes alone (rogue/concepts/archetypes.hpp): system, validity,
// controller, metrics, nearest-neighbour structure, propagator and expansion are each the
// minimal model of their concept, so this file compiles only while Dirt, Rrt and RogueTree ask
// for no more than their concepts document. Seeded and capped by iterations.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "rogue/concepts/archetypes.hpp"
#include "rogue/expansions/controller_expansions.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/planners/rrt.hpp"
#include "rogue/problem/problem.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/roadmap/roadmap_io.hpp"
#include "rogue/rogue_tree.hpp"

namespace {

namespace archetype = rogue::archetype;
using archetype::Config;
using archetype::State;
using ConfigMetric = archetype::Distance<Config>;
using RoadmapMetric = archetype::AxisDistance<Config, 2>;
using P = rogue::Problem<archetype::System, archetype::Validity, ConfigMetric>;

/// From (-5, 0) at rest to within 0.5 of (5, 0), past the obstacle |x|, |y| <= 1.
template <class Problem = P>
Problem problem() {
  return Problem{.system = {},
                 .validity = {},
                 .goal_metric = {},
                 .start = State(-5, 0, 0, 0),
                 .goal = Config(5, 0),
                 .goal_radius = 0.5,
                 .sample_lower = Config(-10, -10),
                 .sample_upper = Config(10, 10),
                 .heuristic_speed = std::sqrt(2.0)};
}

/// Re-propagates the plan with the archetype propagator (not the planner's): every segment
/// valid and whole, the end equal to the reported trajectory's and in the goal region.
template <class Problem, class Solution>
void check_plan(const Problem& p, const Solution& s) {
  REQUIRE(s.solved);
  CHECK(s.valid);
  REQUIRE_FALSE(s.plan.empty());
  archetype::Propagator<archetype::System, typename Problem::ValidityType> prop(p.system,
                                                                                p.validity);
  State x = p.start;
  int steps = 0;
  for (const auto& seg : s.plan) {
    const auto r = prop.apply(x, seg.control, seg.steps);
    REQUIRE(r.valid);
    REQUIRE(r.steps == seg.steps);
    x = r.end;
    steps += seg.steps;
  }
  CHECK(p.in_goal(x));
  CHECK((x - s.trajectory.back()).norm() < 1e-9);
  CHECK(static_cast<int>(s.trajectory.size()) == steps + 1);
  CHECK(s.cost == doctest::Approx(steps * p.system.time_step()));
}

}  // namespace

TEST_CASE("Dirt and Rrt run on the archetypes alone") {
  const P p = problem();
  using namespace rogue;
  Dirt<P, expansion<archetype::Expansion>, nearest<archetype::region_nearest_neighbors>,
       propagator<archetype::propagation>>
      dirt(p, {}, {}, 3);
  Rrt<P, expansion<archetype::Expansion>, nearest<archetype::nearest_neighbors>,
      propagator<archetype::propagation>>
      rrt(p, {}, {}, 3);
  const auto a = dirt.solve({.iterations = 800});
  const auto b = rrt.solve({.iterations = 3000});
  CHECK(a.stats.iterations == 800);
  CHECK(b.stats.iterations == 3000);
  check_plan(p, a);
  check_plan(p, b);
  CHECK(p.describe_goal() == "d(M(x), (5, 0)) < 0.5");
}

TEST_CASE("the planners run with the goal-region and swept-validity archetypes") {
  using R = rogue::Problem<archetype::System, archetype::MotionValidity, ConfigMetric,
                           archetype::GoalRegion>;
  const R p{.system = {},
            .validity = {},
            .goal_metric = {},
            .start = State(-5, 0, 0, 0),
            .goal = Config(5, 0),
            .sample_lower = Config(-10, -10),
            .sample_upper = Config(10, 10),
            .goal_region = {}};
  using namespace rogue;
  Dirt<R, expansion<archetype::Expansion>, nearest<archetype::region_nearest_neighbors>,
       propagator<swept_check>>
      dirt(p, {}, {}, 5);
  const auto s = dirt.solve({.iterations = 3000});
  check_plan(p, s);
  CHECK(p.goal_region.contains(s.trajectory.back()));  // at rest near (5, 0), not just near it
  CHECK(p.describe_goal() == "within 0.5 of (5, 0, 0, 0)");
}

TEST_CASE("RoGuE's expansion runs on the controller and roadmap-guide archetypes") {
  using Guide = archetype::RoadmapGuide<State, Config>;
  using E = rogue::RogueExpansion<archetype::Controller, Guide>;
  const P p = problem();
  using namespace rogue;
  Dirt<P, expansion<E>, nearest<archetype::region_nearest_neighbors>,
       propagator<archetype::propagation>>
      dirt(p, {}, E(archetype::Controller{}, Guide{}), 7);
  const auto s = dirt.solve({.iterations = 800});
  check_plan(p, s);
  // The guide knows no successor: every first expansion asked the controller toward a random
  // local goal, and none was guided.
  CHECK(dirt.expansion_strategy().controller_calls() > 0);
  CHECK(dirt.expansion_strategy().guided_expansions() == 0);
}

TEST_CASE("RogueTree runs on the archetypes alone, its roadmap built with them") {
  const P p = problem();
  rogue::MilestoneGrid<Config> grid;
  grid.axes = {rogue::GridAxis::open(-8, 8, 2), rogue::GridAxis::open(-8, 8, 2)};
  rogue::RoadmapBuildParams build{.reach_radius = 4.5, .threads = 1};
  auto roadmap = std::make_shared<const rogue::Roadmap<Config, RoadmapMetric>>(
      rogue::build_roadmap<rogue::archetype::propagation>(
          p.system, p.validity, archetype::Controller{}, RoadmapMetric{}, grid, build));
  // Cell centres -7, -5, ..., 7 on both axes, less the 4 of them inside the obstacle.
  CHECK(roadmap->num_milestones() == 60);
  CHECK(roadmap->stats().rejected_milestones == 4);
  REQUIRE(roadmap->num_edges() > 0);

  using namespace rogue;
  using Planner = RogueTree<P, archetype::Controller, nearest<archetype::region_nearest_neighbors>,
                            propagator<archetype::propagation>, roadmap_metric<RoadmapMetric>>;
  Planner dirt(p, archetype::Controller{}, roadmap, {}, 11);
  const auto a = dirt.solve({.iterations = 300});
  CHECK(a.stats.iterations == 300);
  check_plan(p, a);
  CHECK(dirt.expansion_strategy().guided_expansions() > 0);  // the roadmap led the way

  using RrtPlanner =
      RogueTree<P, archetype::Controller, tree<rrt>, nearest<archetype::nearest_neighbors>,
                propagator<archetype::propagation>, roadmap_metric<RoadmapMetric>>;
  RrtPlanner rrt_tree(p, archetype::Controller{}, roadmap, {}, 11);
  const auto b = rrt_tree.solve({.iterations = 300});
  CHECK(b.stats.iterations == 300);
  check_plan(p, b);
}

TEST_CASE("save_roadmap writes the RoadmapInRows archetype") {
  const auto path = std::filesystem::temp_directory_path() / "rogue_test_archetype_rows.rmap";
  rogue::save_roadmap(path, archetype::RoadmapInRows{});
  const auto loaded = rogue::load_roadmap<Config, RoadmapMetric>(path, {}, RoadmapMetric{});
  std::filesystem::remove(path);
  REQUIRE(loaded.num_milestones() == 2);
  CHECK(loaded.milestone(1) == Config(5, 0));
  REQUIRE(loaded.num_edges() == 1);
  CHECK(loaded.out_edge(0, 0).target == 1);
  CHECK(loaded.out_edge(0, 0).duration == 12.0);
  CHECK(loaded.stats().edges == 1);
}

TEST_CASE("ConfigBall is every problem's default goal region, made from its fields") {
  P p = problem();
  using Ball = rogue::ConfigBall<archetype::System, ConfigMetric>;
  static_assert(std::same_as<P::RegionType, Ball>);
  CHECK(p.goal_region.goal() == Config(5, 0));
  CHECK(p.goal_region.radius() == 0.5);
  CHECK(p.in_goal(State(5.4, 0, 1, 1)));  // a configuration ball: the velocity does not count
  CHECK_FALSE(p.in_goal(State(5.5, 0, 0, 0)));
  CHECK(p.goal_distance(State(-5, 0, 0, 0)) == 10.0);
  CHECK(p.heuristic(State(-5, 0, 0, 0)) == doctest::Approx(9.5 / std::sqrt(2.0)));
  CHECK(p.heuristic(State(5.2, 0, 0, 0)) == 0.0);
  // A field assigned after the problem was made would not be the goal test: refused.
  p.goal = Config(4, 0);
  CHECK_THROWS_WITH_AS(p.check(), doctest::Contains("Problem.goal_region: the goal ball differs"),
                       std::invalid_argument);
  p.goal_region = Ball(p.system, p.goal_metric, p.goal, p.goal_radius, p.heuristic_speed);
  CHECK_NOTHROW(p.check());
  CHECK(p.in_goal(State(4.2, 0, 0, 0)));
}
