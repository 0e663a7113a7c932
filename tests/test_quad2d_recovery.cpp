// Quad2dReaching's recovery (controllers/quad2d_reaching.hpp, Quad2dRecoveryParams): reach rates
// from any attitude, spinning and falling, against the law before it (Quad2dRecoveryParams::off),
// every control and state within the bounds; Dynobench's upside-down starts flown in their own
// worlds; and seeded, iteration-capped RoGuE plans on the recovery problems and fall_through that
// Dynobench's checker accepts. Run with -s to print the measured rates (the file comment's
// table).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "dynobench_plan_check.hpp"
#include "rogue/cli/dynobench_robots.hpp"
#include "rogue/controllers/quad2d_reaching.hpp"
#include "rollout_rates.hpp"

using namespace rogue;
using namespace rogue::test;

namespace {

/// How the starts of a rate test are drawn: at rest level or at any tilt, or moving.
struct StartSet {
  const char* what;
  bool any_tilt;
  double speed;  ///< |vx|, |vz| uniform up to this, m/s
  double rate;   ///< |w| uniform up to this, rad/s
};

/// 200 seeded starts and goals uniform in [0, 5]^2 m (an empty world), 10 s each.
Rates rates(const Quad2d& s, const Quad2dReaching& c, const StartSet& set) {
  Rng rng(1);
  Rates r;
  for (int i = 0; i < 200; ++i) {
    Quad2d::State x =
        s.from_config({rng.uniform(0, 5), rng.uniform(0, 5), set.any_tilt ? rng.angle() : 0.0});
    x[3] = rng.uniform(-set.speed, set.speed);
    x[4] = rng.uniform(-set.speed, set.speed);
    x[5] = rng.uniform(-set.rate, set.rate);
    // z drawn first, as g++ evaluates the constructor's arguments (the order is unspecified):
    // the same goals, and rates, under every compiler.
    const double goal_z = rng.uniform(0, 5);
    const Quad2d::Config goal(rng.uniform(0, 5), goal_z, 0);
    r.add(roll(s, c, x, goal, c.target(goal), 10.0));
  }
  return r;
}

/// The lowest height of a rollout of c from x toward q (at most 10 s, stopping in the goal), and
/// whether every state was valid in `validity`.
template <class V>
std::pair<double, bool> lowest_height(const Quad2d& s, const Quad2dReaching& c, Quad2d::State x,
                                      const Quad2d::Config& q, const V& validity) {
  const auto d = s.dynobench_distance();
  double lowest = x[1];
  for (int k = 0; k < 1000 && d.distance(x, c.target(q)) >= kGoal; ++k) {
    x = s.step(x, c.control(x, q), s.time_step());
    lowest = std::min(lowest, x[1]);
    if (!validity.is_valid(x)) return {lowest, false};
  }
  return {lowest, d.distance(x, c.target(q)) < kGoal};
}

}  // namespace

TEST_CASE("quad2d recovery: reach rates from any attitude, spinning and falling") {
  // Measured (seed 1), with the recovery / without it: level at rest 200 / 200 (mean 2.4 / 2.7
  // s); any tilt at rest 200 / 200 (3.1 / 3.5 s); |v| <= 1, |w| <= 4: 200 / 198 (3.2 / 3.7 s);
  // |v| <= 2, |w| <= 8: 192 / 186 (3.3 / 3.8 s), every miss upside down and already falling at
  // over 1 m/s (the flip's free fall alone reaches the 4 m/s bound).
  const Quad2d s;
  const Quad2dReaching with(s), without(s, {}, Quad2dRecoveryParams::off());
  for (const StartSet& set :
       {StartSet{"at rest, level", false, 0, 0}, StartSet{"at rest, any tilt", true, 0, 0},
        StartSet{"any tilt, |v| <= 1, |w| <= 4", true, 1, 4},
        StartSet{"any tilt, |v| <= 2, |w| <= 8", true, 2, 8}}) {
    CAPTURE(set.what);
    const Rates a = rates(s, with, set), b = rates(s, without, set);
    MESSAGE(a.line((std::string("recovery, ") + set.what).c_str()));
    MESSAGE(b.line((std::string("without, ") + set.what).c_str()));
    CHECK(a.control_violations == 0);
    CHECK(a.goal >= b.goal);
    if (set.speed <= 1) {  // recoverable within the bounds: every one reached, none left them
      CHECK(a.goal == a.runs);
      CHECK(a.state_violations == 0);
    } else {
      CHECK(a.goal_rate() >= 0.94);
    }
    // Sooner on average where the recovery acts (tilted starts), not slower when level.
    CHECK(a.total_goal_time / a.goal <= b.total_goal_time / b.goal + 1e-9);
  }
}

TEST_CASE("quad2d recovery: the flip turns the way that levels sooner, ties toward the goal") {
  const Quad2d s;
  const Quad2dReaching c(s);
  // The rate after one step of the controller's control from x toward q.
  auto next_rate = [&](const Quad2d::State& x, const Quad2d::Config& q) {
    return s.step(x, c.control(x, q), s.time_step())[5];
  };
  Quad2d::State upside_down = Quad2d::State::Zero();
  upside_down.head<3>() << 2.0, 2.0, 3.14;
  // At rest both ways take as long: the one whose thrust will push toward the goal (w > 0 points
  // the body axis at +x on the way to level).
  CHECK(next_rate(upside_down, {3, 2, 0}) > 0);
  CHECK(next_rate(upside_down, {1, 2, 0}) < 0);
  upside_down[2] = -3.14;
  CHECK(next_rate(upside_down, {3, 2, 0}) > 0);
  CHECK(next_rate(upside_down, {1, 2, 0}) < 0);
  // Already turning at 7 rad/s past upside down: on the same way (0.42 s to level) rather than
  // braking and turning back (0.45 s), whichever side the goal is.
  Quad2d::State spinning = upside_down;
  spinning[2] = 3.0;
  spinning[5] = 7.0;
  CHECK(next_rate(spinning, {1, 2, 0}) > 6.0);
  spinning[2] = -3.0;
  spinning[5] = -7.0;
  CHECK(next_rate(spinning, {3, 2, 0}) < -6.0);
  // Without the recovery, the shorter angle alone decides: 3.14 turns down whatever the goal.
  const Quad2dReaching before(s, {}, Quad2dRecoveryParams::off());
  upside_down[2] = 3.14;
  CHECK(s.step(upside_down, before.control(upside_down, {3, 2, 0}), s.time_step())[5] < 0);
}

TEST_CASE("quad2d recovery: Dynobench's upside-down starts, in their own worlds") {
  // quad2d_recovery_wo_obs: from (0, 1) upside down to hover at (1, 1), the floor at z = -2.
  // Measured: the recovery's lowest point is z = -1.78 (iDb-A*'s reference solution: -1.54) and
  // it reaches the goal in 4.2 s; the law before it fell to the floor.
  const Scenario sc = load_scenario(dynobench_problem_file("quad2d_v0/quad2d_recovery_wo_obs"));
  const Quad2d s = cli::Quad2dRobot::make(sc);
  const auto validity = cli::Quad2dRobot::validity(sc, s);
  const Quad2d::State start = s.from_config({0, 1, 3.14});
  const Quad2d::Config goal(1, 1, 0);
  const auto [lowest, reached] = lowest_height(s, Quad2dReaching(s), start, goal, validity);
  CHECK(reached);
  CHECK(lowest > -1.85);
  const auto [lowest_before, reached_before] =
      lowest_height(s, Quad2dReaching(s, {}, Quad2dRecoveryParams::off()), start, goal, validity);
  MESSAGE("lowest z: " << lowest << " with the recovery, " << lowest_before << " without");
  CHECK_FALSE(reached_before);
  CHECK(lowest_before < lowest - 0.2);
}

TEST_CASE("RoGuE plans quad2d's recoveries and fall_through, accepted by Dynobench's checker") {
  // Iteration caps a few times what the seeds needed when this was written (recovery with an
  // obstacle: 102 iterations with seed 1; fall_through: seed 1 did not solve in 20000, seed 2 in
  // 13923).
  plans_and_checks<cli::Quad2dRobot>("quad2d_v0/quad2d_recovery_obs", 1, 2000);
  plans_and_checks<cli::Quad2dRobot>("quad2d_v0/quad2d_recovery_wo_obs", 1, 2000);
  plans_and_checks<cli::Quad2dRobot>("quad2d_v0/fall_through", 2, 20000);
}

TEST_CASE("Quad2dRecoveryParams: describe names every knob; a bad one is refused by name") {
  const Quad2d s;
  const std::string d = Quad2dReaching(s).describe();
  CHECK(d.find("lateral_reserve=0.2 flip_tie=0.01 full_thrust_error=0.6 fast_flip=1 "
               "sooner_way=1") != std::string::npos);
  CHECK(Quad2dReaching(s, {}, Quad2dRecoveryParams::off()).describe() != d);
  CHECK_THROWS_WITH_AS(Quad2dReaching(s, {}, {.lateral_reserve = 1.0}),
                       doctest::Contains("Quad2dRecoveryParams.lateral_reserve"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Quad2dReaching(s, {}, {.flip_tie = -1.0}),
                       doctest::Contains("Quad2dRecoveryParams.flip_tie"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(Quad2dReaching(s, {}, {.full_thrust_error = std::nan("")}),
                       doctest::Contains("Quad2dRecoveryParams.full_thrust_error"),
                       std::invalid_argument);
}
