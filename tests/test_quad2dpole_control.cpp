// The rotor with a pole (Dynobench's quad2dpole_v0) reaching goals with the pole upright:
// Quad2dPoleSwingUp in closed loop with the system's own step (seeded starts, iteration-capped,
// every control and every state within the model's bounds), and RoGuE planning Dynobench's `up`
// with it, the plan accepted by Dynobench's checker.
#include <doctest/doctest.h>

#include "dynobench_plan_check.hpp"

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "rogue/base/random.hpp"
#include "rogue/cli/dynobench_robots.hpp"
#include "rogue/controllers/quad2dpole_lqr.hpp"
#include "rogue/controllers/quad2dpole_swing_up.hpp"
#include "rogue/systems/dynobench/quad2dpole.hpp"

using namespace rogue;
using namespace rogue::test;

namespace {

using State = Quad2dPole::State;
using Phase = Quad2dPoleSwingUp::Phase;

/// Dynobench's goal state: at rest at (x, z), level, the pole at the problem files' 3.14.
State upright_at(double x, double z) {
  State g = State::Zero();
  g << x, z, 0.0, 3.14, 0.0, 0.0, 0.0, 0.0;
  return g;
}

struct Run {
  bool reached = false;       ///< within Dynobench's 0.03 of the goal state
  bool in_bounds = true;      ///< every state within the model's yaw and velocity bounds
  double seconds = 0.0;       ///< until reached (or the cap)
  std::vector<Phase> phases;  ///< the swing-up's phases in the order they began (if recorded)
};

/// Controller c from x toward goal state g, step after step, at most `steps`; stops on reaching
/// the goal or leaving the bounds. Every control must be within the control box.
template <class C>
Run closed_loop(const Quad2dPole& s, const C& c, State x, const State& g, int steps) {
  const auto distance = s.dynobench_distance();
  const auto q = s.to_config(g);
  Run run;
  for (int k = 0; k < steps; ++k) {
    if constexpr (std::is_same_v<C, Quad2dPoleSwingUp>) {
      const Phase p = c.phase(x, q);
      if (run.phases.empty() || run.phases.back() != p) run.phases.push_back(p);
    }
    const auto u = c.control(x, q);
    REQUIRE(s.control_in_bounds(u));
    x = s.step(x, u, s.time_step());
    run.seconds = (k + 1) * s.time_step();
    if (!s.state_in_bounds(x)) {
      run.in_bounds = false;
      return run;
    }
    if (distance.distance(x, g) < 0.03) {
      run.reached = true;
      return run;
    }
  }
  return run;
}

/// x with its angles moved by up to `angle` and its rates by up to 2 `angle` per second.
State perturbed(State x, double angle, Rng& rng) {
  for (int i = 2; i < 8; ++i) x[i] += rng.uniform(-angle, angle) * (i < 4 ? 1.0 : 2.0);
  return x;
}

}  // namespace

TEST_CASE("Quad2dPoleSwingUp: a goal with the pole down is the LQR's, control for control") {
  const Quad2dPole s;
  const Quad2dPoleSwingUp swing(s);
  const Quad2dPoleLqr lqr(s);
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    // Each configuration drawn last coordinate first, as g++ evaluates a constructor's
    // arguments (the order is unspecified): the same states under every compiler.
    const double pole = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const double yaw = rng.uniform(-1, 1), z = rng.uniform(-2, 2);
    const State x = s.sample_state(Quad2dPole::Config(rng.uniform(-2, 2), z, yaw, pole), rng);
    const double down_pole = rng.uniform(-1.5, 1.5), down_z = rng.uniform(-2, 2);
    const Quad2dPole::Config down(rng.uniform(-2, 2), down_z, 0.0, down_pole);
    CHECK(swing.control(x, down) == lqr.control(x, down));
    CHECK(swing.phase(x, down) == Phase::down_lqr);
    const Quad2dPole::Config up(down[0], down[1], 0.0, 3.14);
    CHECK(swing.phase(x, up) != Phase::down_lqr);
    CHECK(s.control_in_bounds(swing.control(x, up)));
  }
}

TEST_CASE("Quad2dPoleSwingUp: parameters are refused by name, described in full") {
  Quad2dPoleSwingUpParams p;
  p.brake_angle = 0.0;
  CHECK_THROWS_WITH_AS(Quad2dPoleSwingUp(Quad2dPole{}, p),
                       doctest::Contains("Quad2dPoleSwingUpParams.brake_angle"),
                       std::invalid_argument);
  p = {};
  p.lqr.control_weight = -1.0;
  CHECK_THROWS_WITH_AS(Quad2dPoleSwingUp(Quad2dPole{}, p),
                       doctest::Contains("Quad2dPoleLqrParams.control_weight"),
                       std::invalid_argument);
  const std::string d = Quad2dPoleSwingUp(Quad2dPole{}).describe();
  CHECK(d.find("quad2dpole_swing_up pump_speed=4.7") == 0);
  CHECK(d.find("lqr_basin=300") != std::string::npos);
  CHECK(d.find("max_position_error=0.5") != std::string::npos);
}

TEST_CASE("Quad2dPoleSwingUp reaches seeded random goals near the upright, within the bounds") {
  // Starts upright at rest, angles within 0.05 rad and rates within 0.1 rad/s of it; goals
  // upright within 0.5 m in x and z; 10 s each. Measured: 20/20 (when written).
  const Quad2dPole s;
  const Quad2dPoleSwingUp c(s);
  Rng rng(11);
  int reached = 0;
  double seconds = 0.0;
  for (int i = 0; i < 20; ++i) {
    const State start = perturbed(upright_at(0, 0), 0.05, rng);
    const double goal_z = rng.uniform(-0.5, 0.5);  // drawn first, as g++ orders the arguments
    const State goal = upright_at(rng.uniform(-0.5, 0.5), goal_z);
    const Run run = closed_loop(s, c, start, goal, 1000);
    reached += run.reached && run.in_bounds;
    seconds += run.reached ? run.seconds : 0.0;
  }
  MESSAGE("near the upright: " << reached << "/20 reached, mean "
                               << (reached ? seconds / reached : 0.0) << " s");
  CHECK(reached >= 18);
}

TEST_CASE("Quad2dPoleSwingUp swings the pole up from hanging, within the bounds") {
  // Dynobench's `up`: hanging at rest at the origin, the goal upright 0.6 m away; the first run
  // exactly so, the others with angles within 0.05 rad and rates within 0.1 rad/s of it; 20 s.
  const Quad2dPole s;
  const Quad2dPoleSwingUp c(s);
  const State goal = upright_at(0.6, 0.0);
  const Run first = closed_loop(s, c, State::Zero(), goal, 2000);
  CHECK(first.reached);
  CHECK(first.in_bounds);
  // Through every phase of the file comment, the pump first (it may come back between swings).
  const std::set<Phase> seen(first.phases.begin(), first.phases.end());
  for (const Phase p : {Phase::pump, Phase::coast, Phase::brake, Phase::balance, Phase::up_lqr})
    CHECK(seen.count(p) == 1);
  REQUIRE(!first.phases.empty());
  CHECK(first.phases.front() == Phase::pump);
  Rng rng(5);
  int reached = first.reached && first.in_bounds;
  for (int i = 1; i < 10; ++i) {
    const Run run = closed_loop(s, c, perturbed(State::Zero(), 0.05, rng), goal, 2000);
    reached += run.reached && run.in_bounds;
  }
  MESSAGE("from hanging: " << reached << "/10 reached");
  CHECK(reached >= 6);
  // The LQR alone cannot: it holds the pole down.
  const Run lqr = closed_loop(s, Quad2dPoleLqr(s), State::Zero(), goal, 2000);
  CHECK_FALSE(lqr.reached);
}

TEST_CASE("RoGuE with Quad2dPoleSwingUp plans Dynobench's `up`, accepted by its checker") {
  plans_and_checks<cli::Quad2dPoleRobot>("quad2dpole_v0/up", 3, 20000);
}

TEST_CASE("RoGuE with Quad2dPoleSwingUp plans Dynobench's window_easy, accepted by its checker") {
  plans_and_checks<cli::Quad2dPoleRobot>("quad2dpole_v0/window_easy", 1, 30000);
}

// The measurement of docs/dynobench.md ("quad2dpole: upright goals"): every quad2dpole problem,
// seeds 1-3, each up to 200000 iterations to its first plan (wall-clock time printed, never
// asserted). Skipped by default: run with -tc='quad2dpole: every problem*' --no-skip.
TEST_CASE("quad2dpole: every problem, 3 seeds" * doctest::skip()) {
  for (const char* p : {"down", "move_with_down", "move_with_up", "up", "up_obs", "window",
                        "window_easy", "window_hard"}) {
    const auto runs =
        dynobench_plan<cli::Quad2dPoleRobot>(std::string("quad2dpole_v0/") + p, 3, 200000, false);
    for (std::size_t i = 0; i < runs.size(); ++i)
      MESSAGE(std::string(p) << " seed " << i + 1 << ": solved " << runs[i].solved << ", accepted "
                             << runs[i].accepted << ", " << runs[i].iterations
                             << " iterations, first plan " << runs[i].seconds << " s, cost "
                             << runs[i].cost << " s (" << runs[i].milestones << " milestones, "
                             << runs[i].edges << " edges)");
  }
}
