#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/propagation/propagator.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/car.hpp"
#include "rogue/systems/unicycle.hpp"
#include "rogue/testing/conformance.hpp"

using namespace rogue;

namespace {

/// An empty world.
struct Free {
  template <class State>
  bool is_valid(const State&) const {
    return true;
  }
};

const auto goal_metric = se2_metric(1.0, 0.5);

/// A goal at distance r and bearing b from the origin (heading 0), with heading h.
Eigen::Vector3d polar_goal(double r, double b, double h) {
  return {r * std::cos(b), r * std::sin(b), h};
}

/// Fraction of `n` random goals (distance in [r_min, r_max], bearing of magnitude in
/// [b_min, b_max] and either sign, heading uniform) that rollouts from rest at the origin reach.
/// The controller's tracking period matches the rollout's control period, as its documentation
/// asks.
template <class S>
double success_rate(const S& system, PoseReachingParams p, double period, double t_max, int n,
                    double r_min, double r_max, double b_min, double b_max, std::uint64_t seed) {
  p.tracking_period = period;
  PoseReaching<S> c(system, p);
  StepPropagator<S, Free> prop(system, Free{});
  const RolloutParams rp{.control_period = period, .max_duration = t_max, .goal_radius = 0.5};
  Rng rng(seed);
  int reached = 0;
  for (int i = 0; i < n; ++i) {
    const double r = rng.uniform(r_min, r_max);
    const double b = rng.uniform(b_min, b_max) * (rng.uniform01() < 0.5 ? -1.0 : 1.0);
    const double h = rng.angle();
    const auto res =
        prop.rollout(system.from_config({0, 0, 0}), c, polar_goal(r, b, h), goal_metric, rp);
    reached += res.reached ? 1 : 0;
  }
  return static_cast<double>(reached) / n;
}

std::vector<Unicycle> unicycles() {
  return {Unicycle(UnicycleParams::treaded()), Unicycle(UnicycleParams::unicycle2())};
}

}  // namespace

TEST_CASE("pose_reaching: controls stay within bounds from random states toward random goals") {
  Rng rng(11);
  // The defaults, and deliberately aggressive gains with a short tracking period, which ask for
  // far more than the bounds allow: the projection must catch all of it.
  PoseReachingParams wild;
  wild.k_rho = 5.0;
  wild.k_alpha = 20.0;
  wild.k_beta = -8.0;
  wild.tracking_period = 0.05;
  auto check = [&](const auto& system, const PoseReachingParams& p) {
    const PoseReaching c(system, p);
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3d q0(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.angle());
      const auto x = system.sample_state(q0, rng);
      // Goals far, near, and exactly on the start position.
      const double scale = i % 3 == 0 ? 10.0 : (i % 3 == 1 ? 0.3 : 0.0);
      const Eigen::Vector3d q(q0[0] + scale * rng.uniform(-1, 1),
                              q0[1] + scale * rng.uniform(-1, 1), rng.angle());
      const auto u = c.control(x, q);
      REQUIRE_MESSAGE(system.control_in_bounds(u), system.name(), " control ", u.transpose(),
                      " from ", x.transpose(), " toward ", q.transpose());
    }
  };
  for (const auto& s : unicycles()) {
    check(s, PoseReachingParams::unicycle());
    check(s, wild);
  }
  check(Car{}, PoseReachingParams::car());
  check(Car{}, wild);
  PoseReachingParams car_reverse = PoseReachingParams::car();
  car_reverse.allow_reverse = true;
  check(Car{}, car_reverse);
}

TEST_CASE("pose_reaching: closes the distance to goals 1 to 3 m ahead within T_max = 20 s") {
  // "Ahead": bearing within +-45 degrees; the goal heading is uniform. Measured on this seed:
  // treaded 97.5%, unicycle2 100%, car 99%; the thresholds leave room for harmless retuning.
  const double ahead = std::numbers::pi / 4;
  for (const auto& s : unicycles()) {
    const double rate =
        success_rate(s, PoseReachingParams::unicycle(), 1.0, 20.0, 200, 1.0, 3.0, 0.0, ahead, 3);
    CHECK_MESSAGE(rate >= 0.93, s.name(), " reached ", rate);
  }
  const double rate =
      success_rate(Car{}, PoseReachingParams::car(), 1.0, 20.0, 200, 1.0, 3.0, 0.0, ahead, 3);
  CHECK_MESSAGE(rate >= 0.93, "car reached ", rate);
}

TEST_CASE("pose_reaching: a goal straight ahead is approached monotonically") {
  auto check = [](const auto& system) {
    using S = std::decay_t<decltype(system)>;
    PoseReaching<S> c(system);
    StepPropagator<S, Free> prop(system, Free{});
    for (const double d : {1.0, 2.5, 4.0}) {
      const Eigen::Vector3d q(d, 0.0, 0.0);
      std::vector<typename S::State> traj;
      const RolloutParams rp{.control_period = 1.0, .max_duration = 20.0, .goal_radius = 0.5};
      const auto res = prop.rollout(system.from_config({0, 0, 0}), c, q, goal_metric, rp, &traj);
      REQUIRE_MESSAGE(res.reached, system.name(), " did not reach ", d, " m ahead");
      double previous = goal_metric.distance(Eigen::Vector3d(0, 0, 0), q);
      for (const auto& x : traj) {
        const double now = goal_metric.distance(system.to_config(x), q);
        CHECK_MESSAGE(now <= previous + 1e-9, system.name(), " moved away from a goal ", d,
                      " m ahead");
        previous = now;
        // Straight ahead stays straight: no lateral drift, no turning.
        CHECK(std::abs(x[1]) < 1e-9);
        CHECK(std::abs(x[2]) < 1e-9);
      }
    }
  };
  for (const auto& s : unicycles()) check(s);
  check(Car{});
}

TEST_CASE("pose_reaching: deterministic, and copies answer alike") {
  Rng rng(5);
  auto check = [&](const auto& system) {
    const PoseReaching c(system);
    const auto copy = c;
    for (int i = 0; i < 200; ++i) {
      const auto x =
          system.sample_state({rng.uniform(-3, 3), rng.uniform(-3, 3), rng.angle()}, rng);
      const Eigen::Vector3d q(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.angle());
      const auto u = c.control(x, q);
      CHECK(c.control(x, q) == u);
      CHECK(copy.control(x, q) == u);
    }
  };
  for (const auto& s : unicycles()) check(s);
  check(Car{});
}

TEST_CASE("pose_reaching: a goal equal to the current pose gives no motion") {
  auto check = [](const auto& system) {
    const PoseReaching c(system);
    for (const Eigen::Vector3d& q : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.5, -2.0, 2.0),
                                     Eigen::Vector3d(-1.0, 3.0, -3.1)}) {
      auto x = system.from_config(q);
      CHECK(c.control(x, q).norm() < 1e-12);
      // Held for several periods, the robot stays where it is.
      for (int k = 0; k < 50; ++k) x = system.step(x, c.control(x, q), system.time_step());
      CHECK(goal_metric.distance(system.to_config(x), q) < 1e-9);
    }
  };
  for (const auto& s : unicycles()) check(s);
  check(Car{});
}

TEST_CASE("pose_reaching: drives backwards to a goal behind when allowed") {
  const Unicycle s(UnicycleParams::treaded());
  const PoseReaching c(s);  // reverse on by default for the unicycle
  const auto x = s.from_config({0, 0, 0});
  CHECK(c.control(x, Eigen::Vector3d(-2.0, 0.0, 0.0))[0] < 0);  // accelerate backwards
  PoseReachingParams forward_only;
  forward_only.allow_reverse = false;
  const PoseReaching f(s, forward_only);
  const auto u = f.control(x, Eigen::Vector3d(-2.0, 0.1, 0.0));
  CHECK(std::abs(u[1]) > 0.1);  // turns round instead
  // The car's preset never reverses.
  const PoseReaching car{Car{}};
  CHECK_FALSE(car.params().allow_reverse);
  CHECK(car.control(Car{}.from_config({0, 0, 0}), Eigen::Vector3d(-2.0, 0.0, 0.0))[1] >= 0);
}

TEST_CASE("pose_reaching: parameters are validated and described") {
  const Unicycle s;
  auto bad = [&](auto change) {
    PoseReachingParams p;
    change(p);
    CHECK_THROWS_AS(PoseReaching(s, p), std::invalid_argument);
  };
  bad([](PoseReachingParams& p) { p.k_rho = 0; });
  bad([](PoseReachingParams& p) { p.k_beta = 0.1; });
  bad([](PoseReachingParams& p) { p.k_alpha = p.k_rho; });
  bad([](PoseReachingParams& p) { p.tracking_period = 0; });
  bad([](PoseReachingParams& p) { p.lookahead = -1; });
  bad([](PoseReachingParams& p) { p.reverse_hysteresis = 2.0; });
  bad([](PoseReachingParams& p) { p.k_alpha = std::nan(""); });
  // The messages name the field, the rule and the value (NumberRule, base/finite.hpp).
  auto message = [&](auto change) {
    PoseReachingParams p;
    change(p);
    try {
      PoseReaching c(s, p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(message([](PoseReachingParams& p) { p.k_beta = 0; }) ==
        "PoseReachingParams.k_beta: expected a number < 0, got 0");
  CHECK(message([](PoseReachingParams& p) { p.k_alpha = 0.5; }) ==
        "PoseReachingParams.k_alpha (> k_rho): expected a number > 0.7, got 0.5");
  CHECK(
      message([](PoseReachingParams& p) { p.reverse_hysteresis = 2.0; }) ==
      "PoseReachingParams.reverse_hysteresis: expected a number in [0, 1.5707963267948966), got 2");
  CHECK(message([](PoseReachingParams& p) { p.lookahead = std::nan(""); }) ==
        "PoseReachingParams.lookahead: expected a number >= 0, got nan");

  const PoseReaching c(s);
  CHECK(PoseReaching<Unicycle>::name() == "pose_reaching");
  const std::string d = c.describe();
  CHECK(d.rfind("pose_reaching k_rho=0.7 k_alpha=3 k_beta=-0.7 reverse=1", 0) == 0);
  PoseReachingParams other;
  other.k_beta = -0.71;
  CHECK(PoseReaching(s, other).describe() != d);  // fingerprints tell parameters apart
  CHECK(PoseReaching(Car{}).describe().find("steering_slowdown=1.5") != std::string::npos);
}

TEST_CASE("check_controller: passes the pose-reaching law, flags broken controllers") {
  for (const auto& s : unicycles()) {
    const auto report = check_controller(s, PoseReaching(s));
    CHECK_MESSAGE(report.ok(), report.str());
  }
  const auto report = check_controller(Car{}, PoseReaching(Car{}));
  CHECK_MESSAGE(report.ok(), report.str());

  // A controller that never moves makes no progress; one that ignores the bounds is caught.
  struct Idle {
    Unicycle::Control control(const Unicycle::State&, const Unicycle::Config&) const {
      return Unicycle::Control::Zero();
    }
  };
  struct Wild {
    Unicycle::Control control(const Unicycle::State&, const Unicycle::Config&) const {
      return {10.0, 0.0};
    }
  };
  const Unicycle s(UnicycleParams::treaded());
  const auto idle = check_controller(s, Idle{}, {.trials = 20, .rollouts = 20});
  CHECK_FALSE(idle.ok());
  CHECK(idle.str().find("remains") != std::string::npos);
  const auto wild = check_controller(s, Wild{}, {.trials = 20, .rollouts = 5});
  CHECK_FALSE(wild.ok());
  CHECK(wild.str().find("out of bounds") != std::string::npos);
  CHECK(wild.str().find(", u = [10, 0]") != std::string::npos);  // the values that break it
}

// The numbers in the header comment of include/rogue/controllers/pose_reaching.hpp come from here:
// rollouts from rest at the origin toward 1000 goals 1 to 5 m away, bearing and heading uniform,
// eps = 0.5 in se2_metric(1.0, 0.5), empty world, the default preset of each system, the
// controller's tracking period equal to the control period. Run with `-s` to print them. The
// checks sit 3 to 5 points below the measured rates, so a regression shows.
TEST_CASE("pose_reaching: success rates for random goals 1 to 5 m away") {
  struct Row {
    const char* system;
    double period, t_max;
    double b_min, b_max;  // bearing magnitude range
    double at_least;      // a few points below the measured rate
  };
  const double pi = std::numbers::pi;
  const std::vector<Row> rows = {
      {"treaded", 1.0, 10.0, 0, pi, 0.73},
      {"treaded", 1.0, 20.0, 0, pi, 0.96},
      {"treaded", 0.5, 10.0, 0, pi, 0.76},
      {"treaded", 0.5, 20.0, 0, pi, 0.97},
      {"unicycle2", 1.0, 10.0, 0, pi, 0.63},
      {"unicycle2", 1.0, 20.0, 0, pi, 0.98},
      {"unicycle2", 0.5, 10.0, 0, pi, 0.61},
      {"unicycle2", 0.5, 20.0, 0, pi, 0.98},
      {"car", 1.0, 10.0, 0, pi, 0.73},
      {"car", 1.0, 20.0, 0, pi, 0.95},
      {"car", 0.5, 10.0, 0, pi, 0.70},
      {"car", 0.5, 20.0, 0, pi, 0.96},
      {"car", 1.0, 10.0, 0, pi / 2, 0.86},
      {"car", 1.0, 10.0, pi / 2, pi, 0.60},
      {"car", 1.0, 20.0, 0, pi / 2, 0.95},
      {"car", 1.0, 20.0, pi / 2, pi, 0.94},
      {"car-reverse", 1.0, 10.0, 0, pi, 0.50},
      {"car-reverse", 1.0, 20.0, 0, pi, 0.78},
      {"car-reverse", 1.0, 10.0, pi / 2, pi, 0.13},
      {"car-reverse", 1.0, 20.0, pi / 2, pi, 0.60},
  };
  for (const auto& row : rows) {
    const std::string name = row.system;
    double rate;
    if (name == "car" || name == "car-reverse") {
      PoseReachingParams p = PoseReachingParams::car();
      p.allow_reverse = name == "car-reverse";
      rate = success_rate(Car{}, p, row.period, row.t_max, 1000, 1, 5, row.b_min, row.b_max, 7);
    } else {
      const Unicycle s(name == "treaded" ? UnicycleParams::treaded() : UnicycleParams::unicycle2());
      rate = success_rate(s, PoseReachingParams::unicycle(), row.period, row.t_max, 1000, 1, 5,
                          row.b_min, row.b_max, 7);
    }
    char line[160];
    std::snprintf(line, sizeof line,
                  "%-11s period %.1f s  T_max %2.0f s  |bearing| in [%.2f, %.2f]: %5.1f%%",
                  row.system, row.period, row.t_max, row.b_min, row.b_max, 100 * rate);
    CHECK_MESSAGE(rate >= row.at_least, line);  // -s prints every line
  }
}
