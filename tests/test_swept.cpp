// SweptPropagator: the motion between integration states is checked, so a thin wall cannot be
// jumped over between two 0.1 s states; selectable per planner with propagator<swept_check>.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "rogue/base/angles.hpp"
#include "rogue/base/random.hpp"
#include "rogue/environment/planar_world.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/problem/solution.hpp"
#include "rogue/propagation/propagator.hpp"
#include "rogue/systems/unicycle.hpp"

using namespace rogue;

namespace {

/// A unicycle fast enough to cover 0.1 m per step, with a small disc body.
Unicycle fast() {
  UnicycleParams p;
  p.name = "fast";
  p.max_speed = 1.0;
  p.max_accel = 1.0;
  return Unicycle(p);
}

constexpr double kBody = 0.02;  // disc radius, m

/// A 4 x 4 m world with a wall 0.05 m thick at x = 0 from y = -2 up to y = `wall_top`.
PlanarValidity<Unicycle> thin_wall(double wall_top = 2.0) {
  PlanarWorld w({-2, -2}, {2, 2}, {Box{{0.0, 0.5 * (wall_top - 2.0)}, {0.05, wall_top + 2.0}}});
  return PlanarValidity<Unicycle>(std::move(w), Footprint::disc(kBody), fast());
}

Unicycle::State moving_at(double x, double y, double v) {
  Unicycle::State s;
  s << x, y, 0.0, v, 0.0;
  return s;
}

}  // namespace

TEST_CASE("swept check: the state check lets a step jump a 0.05 m wall, the swept check does not") {
  const auto validity = thin_wall();
  const Unicycle::Control coast = Unicycle::Control::Zero();
  // At 1 m/s a step moves 0.1 m: from x = -0.05 to 0.05, both states clear of the wall
  // (|x| > 0.025 + 0.02), the motion between them through it.
  const auto start = moving_at(-0.05, 0.0, 1.0);
  StepPropagator per_state(fast(), validity);
  SweptPropagator<Unicycle, PlanarValidity<Unicycle>> swept(fast(), validity);
  const auto a = per_state.apply(start, coast, 5);
  CHECK(a.valid);
  CHECK(a.end[0] == doctest::Approx(0.45));
  const auto b = swept.apply(start, coast, 5);
  CHECK_FALSE(b.valid);
  CHECK(b.steps == 0);
  // Away from the wall both agree.
  CHECK(swept.apply(moving_at(0.5, 0.0, 1.0), coast, 5).valid);
}

TEST_CASE("swept check: a plan through the wall is accepted per state and refused when swept") {
  using P = Problem<Unicycle, PlanarValidity<Unicycle>>;
  const P problem{.system = fast(),
                  .validity = thin_wall(),
                  .goal_metric = se2_metric(1.0, 0.0),
                  .start = moving_at(-0.05, 0.0, 1.0),
                  .goal = {0.45, 0.0, 0.0},
                  .goal_radius = 0.1,
                  .sample_lower = {-2, -2, -std::numbers::pi},
                  .sample_upper = {2, 2, std::numbers::pi},
                  .heuristic_speed = 1.0};
  Solution<Unicycle::State, Unicycle::Control> s;
  s.solved = true;
  s.plan.push_back({Unicycle::Control::Zero(), 5});
  auto per_state = s;
  validate_solution<state_check>(problem, moving_at(0.45, 0.0, 1.0), per_state);
  CHECK(per_state.valid);
  auto swept = s;
  validate_solution<swept_check>(problem, moving_at(0.45, 0.0, 1.0), swept);
  CHECK_FALSE(swept.valid);
  CHECK(swept.validation_message.find("segment 0: invalid state after 0 of 5 steps") == 0);
}

TEST_CASE("swept check is conservative: every accepted motion is free at 1000 interpolated poses") {
  // Oracle: dense sampling of the linear pose interpolation, checked per state.
  PlanarWorld w(
      {-3, -3}, {3, 3},
      {Box{{0.0, 0.0}, {0.05, 2.0}}, Box{{1.5, 1.0}, {0.5, 0.5}}, Box{{-1.2, -1.5}, {1.0, 0.1}}});
  const PlanarValidity<Unicycle> validity(std::move(w), Footprint::rectangle(0.5, 0.25), fast());
  Rng rng(11);
  int accepted = 0, refused_but_free = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    auto from = moving_at(rng.uniform(-2.5, 2.5), rng.uniform(-2.5, 2.5), 0.0);
    from[2] = rng.uniform(-std::numbers::pi, std::numbers::pi);
    auto b = from;
    b[0] += rng.uniform(-0.3, 0.3);
    b[1] += rng.uniform(-0.3, 0.3);
    b[2] = wrap_angle(from[2] + rng.uniform(-0.5, 0.5));
    bool free = true;
    const double turn = std::remainder(b[2] - from[2], 2 * std::numbers::pi);
    for (int i = 0; i <= 1000 && free; ++i) {
      const double t = i / 1000.0;
      auto x = from;
      x[0] += t * (b[0] - from[0]);
      x[1] += t * (b[1] - from[1]);
      x[2] += t * turn;
      free = validity.is_valid(x);
    }
    if (validity.is_valid_motion(from, b)) {
      ++accepted;
      CHECK(free);
    } else if (free) {
      ++refused_but_free;  // allowed: the check is conservative
    }
  }
  CHECK(accepted > 500);               // the check is not trivially "no"
  CHECK(refused_but_free < accepted);  // nor far too cautious
}

TEST_CASE("DIRT with propagator<swept_check> never plans through the thin wall") {
  // The wall leaves a gap at the top (y > 1): every solution must pass there.
  using P = Problem<Unicycle, PlanarValidity<Unicycle>>;
  const P problem{.system = fast(),
                  .validity = thin_wall(1.0),
                  .goal_metric = se2_metric(1.0, 0.0),
                  .start = moving_at(-1.0, -1.0, 0.0),
                  .goal = {1.0, -1.0, 0.0},
                  .goal_radius = 0.3,
                  .sample_lower = {-2, -2, -std::numbers::pi},
                  .sample_upper = {2, 2, std::numbers::pi},
                  .heuristic_speed = 1.0};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    CAPTURE(seed);
    Dirt<P, propagator<swept_check>> planner(problem, {}, {}, seed);
    const auto s = planner.solve({.iterations = 40000, .stop_at_first_solution = true});
    REQUIRE(s.solved);
    CHECK(s.valid);
    for (std::size_t k = 1; k < s.trajectory.size(); ++k) {
      const auto& a = s.trajectory[k - 1];
      const auto& b = s.trajectory[k];
      if ((a[0] < 0) == (b[0] < 0)) continue;
      // Where the step crosses x = 0 it is above the wall by at least the body's radius.
      const double y = a[1] + (b[1] - a[1]) * (0.0 - a[0]) / (b[0] - a[0]);
      CHECK(y >= 1.0 + kBody - 1e-9);
    }
  }
}
