// FirstOrderPoseReaching backing the car with trailer (car1_v0) up to its goal
// (controllers/first_order_pose.hpp): the hitch angle held while reversing where the unsteered
// trailer jackknifes; when it backs up and when it drives forward; reach rates into Dynobench's
// goal (the full state within 0.03) from seeded starts near the goal, with and without reversing,
// every control and state within the bounds; a seeded, iteration-capped RoGuE plan on
// parallelpark_0 that Dynobench's checker accepts. Run with -s to print the measured rates.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "dynobench_plan_check.hpp"
#include "rogue/cli/dynobench_robots.hpp"
#include "rogue/controllers/first_order_pose.hpp"
#include "rogue/systems/dynobench/car1.hpp"

using namespace rogue;
using namespace rogue::test;

namespace {

using Car1 = CarWithTrailer;
using Law = FirstOrderPoseReaching<Car1>;

constexpr double kPeriod = 0.5;  ///< s: the program's decisions for car1 (RobotDefaults)

/// What one drive did.
struct Drive {
  double time = -1;  ///< s, when the state entered the goal (-1: never)
  bool controls_in_bounds = true, states_in_bounds = true;
  int reversing = 0;       ///< decisions with v < 0
  double worst_hitch = 0;  ///< largest |hitch angle| on the way, rad
  Car1::State end;
};

/// Law c from x toward q (the trailer in line at the goal), each control held kPeriod, at most
/// t_max, stopping inside Dynobench's goal (0.03 in its distance).
Drive drive(const Car1& s, const Law& c, Car1::State x, const Car1::Config& q, double t_max) {
  const Car1::State goal = s.from_config(q);
  const CarWithTrailerDistance d(s.params().distance_weights);
  const int hold = static_cast<int>(std::lround(kPeriod / s.time_step()));
  Drive r;
  for (int k = 0; k * kPeriod < t_max; ++k) {
    const Car1::Control u = c.control(x, q);
    r.controls_in_bounds = r.controls_in_bounds && s.control_in_bounds(u);
    r.reversing += u[0] < 0;
    for (int j = 1; j <= hold; ++j) {
      x = s.step(x, u, s.time_step());
      r.worst_hitch = std::max(r.worst_hitch, std::abs(Car1::hitch_angle(x)));
      r.states_in_bounds = r.states_in_bounds && s.state_in_bounds(x);
      if (d.distance(x, goal) < 0.03) {
        r.time = k * kPeriod + j * s.time_step();
        r.end = x;
        return r;
      }
    }
  }
  r.end = x;
  return r;
}

/// The car placed relative to goal pose q: `ahead` of it along its heading and `lateral` to its
/// left, turned by `turn`, its hitch angle `hitch`.
Car1::State placed(const Car1::Config& q, double ahead, double lateral, double turn, double hitch) {
  const double c = std::cos(q[2]), sn = std::sin(q[2]);
  Car1::State x;
  x[0] = q[0] + ahead * c - lateral * sn;
  x[1] = q[1] + ahead * sn + lateral * c;
  x[2] = wrap_angle(q[2] + turn);
  x[3] = wrap_angle(x[2] - hitch);
  return x;
}

/// Ranges of the starts of a rate test, relative to the goal.
struct StartSet {
  const char* what;
  double ahead_lo, ahead_hi, lateral, turn, hitch;
};

struct DriveRates {
  int runs = 0, reached = 0, reversed = 0, control_violations = 0, state_violations = 0;
  double total_time = 0;
  std::string line(const char* what) const {
    char b[240];
    std::snprintf(b, sizeof b,
                  "%-46s %3d/%d reached (mean %4.1f s), %3d backed up, %d left the "
                  "bounds",
                  what, reached, runs, reached ? total_time / reached : 0.0, reversed,
                  state_violations);
    return b;
  }
};

/// 200 seeded starts of `set` toward goals of random heading, 60 s each.
DriveRates rates(const Car1& s, const Law& c, const StartSet& set) {
  Rng rng(3);
  DriveRates r;
  for (int i = 0; i < 200; ++i) {
    const Car1::Config q(3, 3, rng.angle());
    // Drawn last argument first, as g++ evaluates a call's arguments (the order is
    // unspecified): the same starts, and rates, under every compiler.
    const double hitch = rng.uniform(-set.hitch, set.hitch),
                 turn = rng.uniform(-set.turn, set.turn);
    const double lateral = rng.uniform(-set.lateral, set.lateral);
    const Car1::State x = placed(q, rng.uniform(set.ahead_lo, set.ahead_hi), lateral, turn, hitch);
    const Drive dr = drive(s, c, x, q, 60.0);
    ++r.runs;
    r.reached += dr.time >= 0;
    r.total_time += std::max(dr.time, 0.0);
    r.reversed += dr.reversing > 0;
    r.control_violations += !dr.controls_in_bounds;
    r.state_violations += !dr.states_in_bounds;
  }
  return r;
}

}  // namespace

TEST_CASE(
    "car1 reversing: backing up, the hitch angle is held; unsteered, the trailer jackknifes") {
  const Car1 s;
  const Law c(s, {.control_period = kPeriod});
  // The goal 1.2 m straight behind, the trailer on its goal line and in line with the goal, the
  // car bent 0.3 rad off it: the law backs up, straightens the hitch and keeps the trailer on the
  // line, never past the hitch angle of its planned turns (0.8 of the limit).
  const Car1::Config q(0, 0, 0);
  const Car1::State start = placed(q, 1.2, 0.0, 0.3, 0.3);
  const Drive dr = drive(s, c, start, q, 8.0);
  MESSAGE("worst hitch " << dr.worst_hitch << ", at the end " << Car1::hitch_angle(dr.end)
                         << ", end " << dr.end.transpose());
  CHECK(dr.reversing == 16);  // every decision of the 8 s
  CHECK(dr.states_in_bounds);
  CHECK(dr.worst_hitch <= 0.8 * s.params().max_hitch_angle + 1e-9);
  CHECK(std::abs(Car1::hitch_angle(dr.end)) < 0.05);
  CHECK(std::abs(dr.end[1] - s.params().hitch_length * std::sin(dr.end[3])) < 0.02);  // trailer
  // The same start backing up unsteered: the hitch angle grows until the trailer jackknifes
  // (leaves the hitch limit, pi / 4).
  Car1::State x = start;
  bool jackknifed = false;
  for (int k = 0; k < 80 && !jackknifed; ++k) {
    x = s.step(x, Car1::Control(s.params().min_vel, 0.0), s.time_step());
    jackknifed = !s.state_in_bounds(x);
  }
  CHECK(jackknifed);
}

TEST_CASE("car1 reversing: a goal close behind is backed into, one ahead or far behind driven to") {
  const Car1 s;
  const Law c(s, {.control_period = kPeriod});
  const Car1::State x = s.from_config({0, 0, 0});
  CHECK(c.control(x, {-0.8, 0, 0})[0] < 0);    // 8 s backing up, a loop forward takes 14 s
  CHECK(c.control(x, {-0.8, 0.3, 0})[0] < 0);  // aside too: a park
  CHECK(c.control(x, {2.0, 0, 0})[0] > 0);     // ahead
  CHECK(c.control(x, {-3.0, 0, 0})[0] > 0);    // 30 s backing up: the loop is sooner
  CHECK(c.control(x, {-0.8, 1.5, 0})[0] > 0);  // outside the cone behind the trailer
  const Law forward(s, {.control_period = kPeriod, .allow_reverse = false});
  CHECK(forward.control(x, {-0.8, 0, 0})[0] > 0);
}

TEST_CASE("car1 reversing: reach rates into Dynobench's goal from starts near it") {
  // Measured (seed 3), with reversing / forward only: a parallel park (1 m ahead, up to 0.45 m
  // aside) 92 / 4 of 200; 0.05-0.4 m ahead with small errors 52 / 2; anywhere within 3 m 17 / 7
  // (the rest is the planner's: the law has no back-and-forth shuffle for a large offset aside
  // in a short distance). No control or state out of bounds (the hitch limit) in any.
  const Car1 s;
  const Law with(s, {.control_period = kPeriod}),
      without(s, {.control_period = kPeriod, .allow_reverse = false});
  const StartSet park{"1 m ahead, up to 0.45 m aside", 0.8, 1.2, 0.45, 0.1, 0.1};
  const StartSet near{"0.05-0.4 m ahead, small errors", 0.05, 0.4, 0.1, 0.2, 0.3};
  const StartSet any{"anywhere within 3 m", -3, 3, 3, 3.14, 0.7};
  for (const StartSet& set : {park, near, any}) {
    CAPTURE(set.what);
    const DriveRates a = rates(s, with, set), b = rates(s, without, set);
    if (set.what == park.what) {  // backing up is what parks it
      CHECK(a.reached >= 70);
      CHECK(b.reached <= 20);
    }
    MESSAGE(a.line((std::string("reversing, ") + set.what).c_str()));
    MESSAGE(b.line((std::string("forward only, ") + set.what).c_str()));
    CHECK(a.control_violations == 0);
    CHECK(b.control_violations == 0);
    CHECK(a.state_violations == 0);
    CHECK(b.state_violations == 0);
    CHECK(a.reached >= b.reached);
    CHECK(b.reversed == 0);
  }
}

TEST_CASE("RoGuE parks car1 (parallelpark_0), accepted by Dynobench's checker") {
  // The program's roadmap but pairs tried within 1.5 m (not the 3 m the car covers in T_max):
  // half the build, which keeps this test short under the sanitizers. When this was written seed
  // 1 did not solve in 20000 iterations on it, seed 2 did in 422 (on the program's roadmap, seed
  // 1 in 1068).
  cli::RoadmapOptions o = cli::roadmap_options(cli::Car1Robot::defaults);
  o.reach_radius = 1.5;
  plans_and_checks<cli::Car1Robot>("car1_v0/parallelpark_0", 2, 5000, o);
}

TEST_CASE("FirstOrderPoseParams' reversing knobs: described, a bad one refused by name") {
  const Car1 s;
  const std::string d = Law(s).describe();
  CHECK(d.find("hitch_gain=15") != std::string::npos);
  CHECK(d.find("reverse_cone=0.5") != std::string::npos);
  CHECK(d.find("reverse=1") != std::string::npos);
  CHECK_THROWS_WITH_AS(Law(s, {.hitch_gain = 0.0}),
                       doctest::Contains("FirstOrderPoseParams.hitch_gain"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(Law(s, {.reverse_intercept = 2.0}),
                       doctest::Contains("FirstOrderPoseParams.reverse_intercept"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Law(s, {.reverse_cone = -1.0}),
                       doctest::Contains("FirstOrderPoseParams.reverse_cone"),
                       std::invalid_argument);
}
