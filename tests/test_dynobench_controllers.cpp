// The analytic goal-reaching controllers of Dynobench's rotors and acrobot
// (controllers/quad2d_reaching.hpp, quad3d_reaching.hpp, quad2dpole_lqr.hpp,
// acrobot_swing_up.hpp) and the discrete LQR they share (controllers/lqr.hpp): the LQR against
// closed forms, each controller's equilibrium, and reach rates from 50 seeded random starts at
// rest in an empty world, with every control and every visited state checked against the
// system's bounds. Run with -s to print the measured rates (the report's tables).
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "rogue/controllers/acrobot_swing_up.hpp"
#include "rogue/controllers/lqr.hpp"
#include "rogue/controllers/quad2d_reaching.hpp"
#include "rogue/controllers/quad2dpole_lqr.hpp"
#include "rogue/controllers/quad3d_reaching.hpp"
#include "rollout_rates.hpp"

using namespace rogue;
using namespace rogue::test;

namespace {

constexpr double pi = std::numbers::pi;
/// A uniformly distributed unit quaternion (x, y, z, w) (Shoemake's method).
Eigen::Vector4d random_attitude(Rng& rng) {
  const double u1 = rng.uniform01(), u2 = rng.uniform(0, 2 * pi), u3 = rng.uniform(0, 2 * pi);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return {a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)};
}

}  // namespace

TEST_CASE("spectral_radius_bound: at or above the largest eigenvalue modulus, within 1e-4 of it") {
  // Oracle: Eigen's eigenvalue solver, on seeded random matrices of sizes 1 to 8 (stable and
  // unstable ones, complex pairs), a rotation (complex eigenvalues of modulus 1) and a Jordan
  // block (a defective matrix, whose powers grow polynomially).
  Rng rng(7);
  for (int t = 0; t < 400; ++t) {
    const int n = 1 + t % 8;
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n * n; ++i) a.data()[i] = rng.uniform(-1.0, 1.0) * (t % 3 == 0 ? 0.1 : 1.0);
    const double exact = a.eigenvalues().cwiseAbs().maxCoeff();
    const double bound = spectral_radius_bound(a);
    CHECK(bound >= exact * (1 - 1e-12));
    CHECK(bound <= exact * (1 + 1e-4));
  }
  Eigen::Matrix2d rotation;
  rotation << 0.6, -0.8, 0.8, 0.6;
  CHECK(spectral_radius_bound(rotation) >= 1.0);
  CHECK(spectral_radius_bound(rotation) <= 1.0 + 1e-4);
  Eigen::Matrix2d jordan;
  jordan << 0.5, 1.0, 0.0, 0.5;
  CHECK(spectral_radius_bound(jordan) == doctest::Approx(0.5).epsilon(1e-3));
  CHECK(spectral_radius_bound(Eigen::Matrix3d::Zero().eval()) == 0.0);
}

TEST_CASE("discrete_lqr: the scalar Riccati equation's closed form") {
  // x+ = a x + b u, cost q x^2 + r u^2: P solves b^2 P^2 + (r (1 - a^2) - q b^2) P - q r = 0.
  const double a = 1.2, b = 0.5, q = 2.0, r = 0.3;
  const double qb = r * (1 - a * a) - q * b * b;
  const double p = (-qb + std::sqrt(qb * qb + 4 * b * b * q * r)) / (2 * b * b);
  const auto s = discrete_lqr<1, 1>(Eigen::Matrix<double, 1, 1>(a), Eigen::Matrix<double, 1, 1>(b),
                                    Eigen::Matrix<double, 1, 1>(q), Eigen::Matrix<double, 1, 1>(r));
  CHECK(s.cost_to_go(0, 0) == doctest::Approx(p).epsilon(1e-10));
  CHECK(s.gain(0, 0) == doctest::Approx(b * p * a / (r + b * b * p)).epsilon(1e-10));
  CHECK(std::abs(a - b * s.gain(0, 0)) < 1.0);
}

TEST_CASE(
    "discrete_lqr: a double integrator at dt = 0.01 satisfies the DARE; no gain for an "
    "unstabilisable system") {
  Eigen::Matrix2d A;
  A << 1, 0.01, 0, 1;
  const Eigen::Vector2d B(0, 0.01);
  const Eigen::Matrix2d Q = Eigen::Vector2d(10, 1).asDiagonal();
  const Eigen::Matrix<double, 1, 1> R(0.1);
  const auto s = discrete_lqr<2, 1>(A, B, Q, R);
  const Eigen::Matrix2d& P = s.cost_to_go;
  const Eigen::Matrix2d residual =
      Q + A.transpose() * P * A -
      A.transpose() * P * B * (R + B.transpose() * P * B).inverse() * B.transpose() * P * A - P;
  CHECK(residual.norm() < 1e-8 * P.norm());
  // Continuous-time LQR of the double integrator: K = (sqrt(q1 / r), sqrt(2 sqrt(q1 r) + q2) /
  // sqrt(r)) = (10, 5.48); the discrete gain at a small step is close to it (measured: 9.73,
  // 5.47).
  CHECK(s.gain(0, 0) == doctest::Approx(10.0).epsilon(0.05));
  CHECK(s.gain(0, 1) ==
        doctest::Approx(std::sqrt(2 * std::sqrt(10 * 0.1) + 1) / std::sqrt(0.1)).epsilon(0.02));
  // An unstable mode no input reaches.
  Eigen::Matrix2d unstable = Eigen::Matrix2d::Identity() * 1.1;
  auto unstabilisable = [&] { return discrete_lqr<2, 1>(unstable, Eigen::Vector2d(1, 0), Q, R); };
  CHECK_THROWS_AS(unstabilisable(), std::invalid_argument);
}

TEST_CASE("step_jacobians: differences across the angle wrap are taken the short way round") {
  // The acrobot's first joint at pi: a step from q1 = pi + h wraps to -pi + h. The Jacobian there
  // must match the one a hair away from the wrap, not see a 2 pi jump.
  const Acrobot s;
  const auto at_wrap = step_jacobians(s, Acrobot::State(pi, 0, 0, 0), Acrobot::Control(0.0), 0.01);
  const auto near =
      step_jacobians(s, Acrobot::State(pi - 1e-3, 0, 0, 0), Acrobot::Control(0.0), 0.01);
  CHECK((at_wrap.A - near.A).cwiseAbs().maxCoeff() < 1e-3);
  CHECK(at_wrap.A(0, 0) == doctest::Approx(1.0));
  CHECK(at_wrap.A(0, 2) == doctest::Approx(0.01));
  CHECK(at_wrap.B(3, 0) > 0);  // torque speeds the elbow up
}

TEST_CASE("rotor controllers: at the target they return the hover control") {
  const Quad2d quad2d;
  const Quad2dReaching c2(quad2d);
  const Quad2d::Config q2(1.5, 2.0, 0.7);  // the yaw is ignored: the target is level
  CHECK(c2.target(q2) == Quad2d::State(1.5, 2.0, 0, 0, 0, 0));
  const Quad2d::Control u2 = c2.control(c2.target(q2), q2);
  CHECK(u2[0] == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(u2[1] == doctest::Approx(1.0).epsilon(1e-12));

  for (const Quad3dParams& p : {Quad3dParams::quad3d_v0(), Quad3dParams::quad3d_omplapp()}) {
    CAPTURE(p.name);
    const Quad3d s(p);
    const Quad3dReaching c(s);
    const Quad3d::Config q(1, 2, 3, 0.8);
    const Quad3d::Control u = c.control(c.target(q), q);
    CHECK((u - s.hover_control()).cwiseAbs().maxCoeff() < 1e-9);
    // The hover control holds the target: one step leaves it where it was.
    CHECK((s.step(c.target(q), u, s.time_step()) - c.target(q)).cwiseAbs().maxCoeff() < 1e-12);
  }

  const Quad2dPole pole;
  const Quad2dPoleLqr cp(pole);
  for (const double angle : {0.0, 3.14}) {
    const Quad2dPole::Config q(0.5, 1.0, 0.3, angle);
    const Quad2dPole::Control u = cp.control(cp.target(q), q);
    CHECK(u[0] == doctest::Approx(1.1).epsilon(1e-9));  // (m + m_p) / m
    CHECK(u[1] == doctest::Approx(1.1).epsilon(1e-9));
    CHECK((pole.step(cp.target(q), u, 0.01) - cp.target(q)).cwiseAbs().maxCoeff() < 1e-12);
  }
  CHECK(Quad2dPoleLqr::pole_up({0, 0, 0, 3.14}));
  CHECK_FALSE(Quad2dPoleLqr::pole_up({0, 0, 0, 0.2}));

  const AcrobotSwingUp ca{Acrobot{}};
  for (const double q1 : {0.0, 3.1415926}) {
    const Acrobot::Config q(q1, 0.4);  // q2 is ignored: the targets are straight
    CHECK(ca.control(ca.target(q), q)[0] == doctest::Approx(0.0).scale(1.0));
  }
}

TEST_CASE("controllers: describe names every parameter; bad parameters are refused by name") {
  RotorCascadeParams cascade;
  const std::string before = Quad2dReaching(Quad2d{}, cascade).describe();
  CHECK(before.rfind("quad2d_reaching k_position=1.5 ", 0) == 0);
  cascade.max_tilt = 0.5;
  CHECK(Quad2dReaching(Quad2d{}, cascade).describe() != before);
  CHECK(Quad3dReaching(Quad3d{}).describe().find("velocity_guard=0.97") != std::string::npos);
  CHECK(Quad2dPoleLqr(Quad2dPole{}).describe().find("max_position_error=0.5") != std::string::npos);
  CHECK(AcrobotSwingUp(Acrobot{}).describe().find("lqr_basin_down=1e+05") != std::string::npos);

  cascade.speed_fraction = 1.5;
  CHECK_THROWS_WITH_AS(Quad2dReaching(Quad2d{}, cascade),
                       doctest::Contains("RotorCascadeParams.speed_fraction"),
                       std::invalid_argument);
  RotorCascadeParams slow_rate;
  slow_rate.rate_time_constant = 0.005;  // below the 0.01 s step: one step would overshoot
  CHECK_THROWS_AS(Quad3dReaching(Quad3d{}, slow_rate), std::invalid_argument);
  Quad2dPoleLqrParams pole;
  pole.control_weight = 0;
  CHECK_THROWS_WITH_AS(Quad2dPoleLqr(Quad2dPole{}, pole),
                       doctest::Contains("Quad2dPoleLqrParams.control_weight"),
                       std::invalid_argument);
  AcrobotSwingUpParams acrobot;
  acrobot.energy_scale = std::nan("");
  CHECK_THROWS_WITH_AS(AcrobotSwingUp(Acrobot{}, acrobot),
                       doctest::Contains("AcrobotSwingUpParams.energy_scale"),
                       std::invalid_argument);
  // A rotor that cannot lift itself has no hover to aim at.
  Quad2dParams weak;
  weak.max_thrust = 0.9;
  CHECK_THROWS_AS(Quad2dReaching(Quad2d(weak)), std::invalid_argument);
  Quad2dPoleParams weak_pole;
  weak_pole.max_thrust = 1.05;  // below (m + m_p) / m = 1.1
  CHECK_THROWS_AS(Quad2dPoleLqr(Quad2dPole(weak_pole)), std::invalid_argument);
}

TEST_CASE("quad2d_reaching: reach rates from rest, level and at any tilt") {
  // Starts and goals uniform in [0, 5]^2 m, starts at rest with yaw 0 or uniform in [-pi, pi)
  // (the yaw is free in quad2d's state bounds), 10 s. Measured (seed 1): level 50/50 within 0.1
  // and 0.03 (worst 3.2 s); any tilt 50/50 and 50/50 (worst 4.8 s); no control or state out of
  // bounds in either.
  const Quad2d s;
  const Quad2dReaching c(s);
  for (const bool any_tilt : {false, true}) {
    Rng rng(1);
    Rates rates;
    for (int i = 0; i < 50; ++i) {
      // Each coordinate drawn last to first (g++'s order for the call's arguments, which C++
      // leaves unspecified): the rates measured stay those of every compiler.
      const double start_yaw = any_tilt ? rng.angle() : 0, start_z = rng.uniform(0, 5);
      const Quad2d::Config start(rng.uniform(0, 5), start_z, start_yaw);
      const double goal_z = rng.uniform(0, 5);
      const Quad2d::Config goal(rng.uniform(0, 5), goal_z, 0);
      rates.add(roll(s, c, s.from_config(start), goal, c.target(goal), 10.0));
    }
    const std::string line =
        rates.line(any_tilt ? "quad2d_v0, start at any tilt" : "quad2d_v0, start level");
    CHECK_MESSAGE(rates.goal_rate() >= 0.96, line);
    CHECK(rates.control_violations == 0);
    CHECK(rates.state_violations == 0);
  }
}

TEST_CASE("quad3d_reaching: reach rates from rest, level and at any attitude, both models") {
  // Starts and goals uniform in [0, 5]^3 m with uniform yaw; starts at rest, level or with a
  // uniformly random attitude (upside down included); 10 s. Measured (seed 2): see the report;
  // every rollout reached 0.03, with no control or state out of bounds.
  for (const Quad3dParams& p : {Quad3dParams::quad3d_v0(), Quad3dParams::quad3d_omplapp()}) {
    const Quad3d s(p);
    const Quad3dReaching c(s);
    for (const bool any_attitude : {false, true}) {
      Rng rng(2);
      Rates rates;
      for (int i = 0; i < 50; ++i) {
        // Drawn last coordinate first, as g++ evaluates the constructor's arguments (the order
        // is unspecified): the same starts and goals under every compiler.
        auto config = [&rng] {
          const double yaw = rng.angle(), z = rng.uniform(0, 5), y = rng.uniform(0, 5);
          return Quad3d::Config(rng.uniform(0, 5), y, z, yaw);
        };
        const Quad3d::Config start = config();
        const Quad3d::Config goal = config();
        Quad3d::State x = s.from_config(start);
        if (any_attitude) x.segment<4>(3) = random_attitude(rng);
        rates.add(roll(s, c, x, goal, c.target(goal), 10.0));
      }
      const std::string what =
          p.name + (any_attitude ? ", start at any attitude" : ", start level");
      CHECK_MESSAGE(rates.goal_rate() >= 0.96, rates.line(what.c_str()));
      CHECK(rates.control_violations == 0);
      CHECK(rates.state_violations == 0);
    }
  }
}

TEST_CASE("rotor controllers: a far goal is flown to at the capped speed, not faster") {
  // The velocity reference saturates at speed_fraction (0.6) of max_vel per axis, so far goals
  // keep the inner loops where they were tuned: the planar rotor cruises at 0.61 of the bound and
  // takes 13.9 s for 30 m along x (30 / 2.4 = 12.5 s plus the braking); the 3-D ones, 37 m away,
  // 15.2 s (v0) and 14.0 s (omplapp), their peak share (0.89, 0.88) the body rates of the first
  // tilt.
  const Quad2d s2;
  const Quad2dReaching c2(s2);
  const Quad2d::Config g2(30, -10, 0);
  const Rollout r2 = roll(s2, c2, s2.from_config({0, 0, 0}), g2, c2.target(g2), 20.0);
  CHECK(r2.goal_time > 0);
  CHECK(r2.goal_time < 16.0);
  CHECK(r2.peak_share < 0.7);
  for (const Quad3dParams& p : {Quad3dParams::quad3d_v0(), Quad3dParams::quad3d_omplapp()}) {
    CAPTURE(p.name);
    const Quad3d s(p);
    const Quad3dReaching c(s);
    const Quad3d::Config g(30, -20, 10, 2.0);
    const Rollout r = roll(s, c, s.from_config({0, 0, 0, 0}), g, c.target(g), 20.0);
    CHECK(r.goal_time > 0);
    CHECK(r.goal_time < 16.0);
    CHECK(r.peak_share < 0.95);  // the body rates of the first turn reach 0.9 of their bound
    CHECK(r.controls_in_bounds);
  }
}

TEST_CASE("rotor controllers: Dynobench's own quad2d and quadrotor problems in an empty world") {
  // Each problem's start and goal, obstacles and world bounds ignored (the controllers know
  // nothing of them). The recovery problems start upside down at rest.
  struct Case2 {
    const char* name;
    Quad2d::State start;
    Quad2d::Config goal;
  };
  const Quad2d s2;
  const Quad2dReaching c2(s2);
  for (const Case2& k : {Case2{"empty_0", {0, 0, 0, 0, 0, 0}, {0, 1, 0}},
                         Case2{"empty_1", {0, 0, 0, 0, 0, 0}, {1, 1, 0}},
                         Case2{"fall_through", {1, 4, 0, 0, 0, 0}, {4, 1, 0}},
                         Case2{"quad2d_recovery_obs", {0, 1, -3.14, 0, 0, 0}, {0, 2, 0}},
                         Case2{"quad2d_recovery_wo_obs", {0, 1, 3.14, 0, 0, 0}, {1, 1, 0}},
                         Case2{"quad_bugtrap", {3.8, 3, 0, 0, 0, 0}, {5.2, 3, 0}},
                         Case2{"quad_obs_column", {2, 1, 0, 0, 0, 0}, {4, 1, 0}}}) {
    const Rollout r = roll(s2, c2, k.start, k.goal, c2.target(k.goal), 10.0);
    const std::string line =
        std::string("quad2d_v0 ") + k.name + ": reached 0.03 at " + std::to_string(r.goal_time);
    CHECK_MESSAGE(r.goal_time > 0, line);
    CHECK(r.controls_in_bounds);
    CHECK(r.states_in_bounds);
  }
  struct Case3 {
    const char* name;
    Eigen::Vector3d start, goal;
    Eigen::Vector4d attitude;  // x, y, z, w
  };
  const Eigen::Vector4d level(0, 0, 0, 1), flipped(-0.9990482, 0, 0, 0.0436194);
  for (const Quad3dParams& p : {Quad3dParams::quad3d_v0(), Quad3dParams::quad3d_omplapp()}) {
    const Quad3d s(p);
    const Quad3dReaching c(s);
    const double recovery_y = p.motor_forces() ? 0.8 : 0.15;  // the two recovery goals differ
    for (const Case3& k : {Case3{"empty_0_easy", {0, 0, 1}, {0, 0, 2}, level},
                           Case3{"empty_1_easy", {0, 0, 1}, {0.5, 0.5, 2}, level},
                           Case3{"quad_one_obs", {1, 1, 3}, {5, 5, 3}, level},
                           Case3{"recovery", {0, 0, 1}, {0, recovery_y, 1}, flipped},
                           Case3{"recovery_with_obs", {0, 0, 0.8}, {0, 0, 2.5}, flipped},
                           Case3{"window", {4, 1, 2}, {4, 5, 2}, level}}) {
      Quad3d::State x = Quad3d::State::Zero();
      x.head<3>() = k.start;
      x.segment<4>(3) = k.attitude.normalized();
      const Quad3d::Config goal(k.goal[0], k.goal[1], k.goal[2], 0.0);
      const Rollout r = roll(s, c, x, goal, c.target(goal), 10.0);
      const std::string line =
          p.name + " " + k.name + ": reached 0.03 at " + std::to_string(r.goal_time);
      CHECK_MESSAGE(r.goal_time > 0, line);
      CHECK(r.controls_in_bounds);
      CHECK(r.states_in_bounds);
    }
  }
}

TEST_CASE("quad2dpole_lqr: reach rates about the pole hanging down and standing up") {
  // Starts and goals uniform in [0, 3]^2 m, starts at rest; 15 s. The rows and what they show
  // are in the report; the swing-up row (pole down to up) is printed, not asserted: the LQR has
  // no swing-up and reaches none of those goals.
  const Quad2dPole s;
  const Quad2dPoleLqr c(s);
  struct Row {
    const char* what;
    double start_pole, pole_spread, yaw_spread, goal_pole, at_least;
    bool clean;  // every rollout within the state bounds
  };
  for (const Row& row :
       {Row{"pole down, start |pole| <= 1.5 level", 0.0, 1.5, 0.0, 0.0, 0.96, true},
        Row{"pole down, start |pole|, |yaw| <= 0.5", 0.0, 0.5, 0.5, 0.0, 0.96, true},
        Row{"pole down, start |pole| <= pi level", 0.0, pi, 0.0, 0.0, 0.70, false},
        Row{"pole up, start within 0.05 of up, level", pi, 0.05, 0.0, 3.14, 0.96, true},
        Row{"pole up, start within 0.15 of up, level", pi, 0.15, 0.0, 3.14, 0.44, false},
        Row{"swing-up: start pole down, goal up", 0.0, 0.0, 0.0, 3.14, -1, false}}) {
    Rng rng(3);
    Rates rates;
    for (int i = 0; i < 50; ++i) {
      // Drawn last coordinate first, as g++ evaluates the constructor's arguments (the order is
      // unspecified): the same starts and goals under every compiler.
      const double pole = row.start_pole + rng.uniform(-row.pole_spread, row.pole_spread);
      const double yaw = rng.uniform(-row.yaw_spread, row.yaw_spread), z = rng.uniform(0, 3);
      const Quad2dPole::Config start(rng.uniform(0, 3), z, yaw, pole);
      const double goal_z = rng.uniform(0, 3);
      const Quad2dPole::Config goal(rng.uniform(0, 3), goal_z, 0, row.goal_pole);
      rates.add(roll(s, c, s.from_config(start), goal, c.target(goal), 15.0));
    }
    CHECK(rates.control_violations == 0);
    if (row.at_least < 0) {
      MESSAGE(rates.line(row.what));
      continue;
    }
    CHECK_MESSAGE(rates.goal_rate() >= row.at_least, rates.line(row.what));
    if (row.clean) CHECK(rates.state_violations == 0);
  }
}

TEST_CASE("quad2dpole_lqr: Dynobench's quad2dpole problems in an empty world") {
  // Each problem's start and goal (all at rest, level). The two that keep the pole where it is
  // are reached; the rest need a swing the LQR does not have (printed, not asserted).
  const Quad2dPole s;
  const Quad2dPoleLqr c(s);
  struct Case {
    const char* name;
    Quad2dPole::Config start, goal;
    bool reached;
  };
  for (const Case& k : {Case{"move_with_down", {0, 0, 0, 0}, {1, 0, 0, 0}, true},
                        Case{"move_with_up", {0, 0, 0, 3.14}, {1, 0, 0, 3.14}, true},
                        Case{"down", {0, 0, 0, 3.14}, {0, 0, 0, 0}, false},
                        Case{"up", {0, 0, 0, 0}, {0.6, 0, 0, 3.14}, false},
                        Case{"up_obs", {0, 0, 0, 0.1}, {0, 2, 0, 3.14}, false},
                        Case{"window", {0, 1, 0, 0}, {3.5, 1, 0, 3.14}, false},
                        Case{"window_easy", {0, 0, 0, 0}, {3, 0, 0, 3.14}, false},
                        Case{"window_hard", {0, 1, 0, 0}, {4, 1, 0, 3.14}, false}}) {
    const Rollout r = roll(s, c, s.from_config(k.start), k.goal, c.target(k.goal), 15.0);
    const std::string line = std::string("quad2dpole_v0 ") + k.name + ": reached 0.03 at " +
                             std::to_string(r.goal_time) + " s (-1: not in 15 s); states " +
                             (r.states_in_bounds ? "within" : "OUTSIDE") + " the bounds";
    CHECK(r.controls_in_bounds);
    if (k.reached) {
      CHECK_MESSAGE(r.goal_time > 0, line);
      CHECK(r.states_in_bounds);
    } else {
      MESSAGE(line);
    }
  }
}

TEST_CASE("acrobot_swing_up: reach rates for the upright and the hanging goal") {
  // Starts at rest; 60 s (the swing-up pumps for many periods, and the hanging LQR's slowest mode
  // decays in 11.7 s: see the report). Up: starts with |q1|, |q2| <= 0.3 (near Dynobench's
  // (0, 0)); down: starts anywhere. A rollout counts only while it stays within the joint-rate
  // bounds.
  const Acrobot s;
  const AcrobotSwingUp c(s);
  struct Row {
    const char* what;
    double spread, goal_q1, at_least;
  };
  for (const Row& row : {Row{"acrobot up, start |q1|, |q2| <= 0.3", 0.3, pi, 0.74},
                         Row{"acrobot down, start anywhere", pi, 0.0, 0.52}}) {
    Rng rng(4);
    Rates rates;
    for (int i = 0; i < 50; ++i) {
      const Acrobot::Config start(rng.uniform(-row.spread, row.spread),
                                  rng.uniform(-row.spread, row.spread));
      const Acrobot::Config goal(row.goal_q1, 0);
      rates.add(roll(s, c, s.from_config(start), goal, c.target(goal), 60.0));
    }
    CHECK(rates.control_violations == 0);
    CHECK_MESSAGE(rates.goal_rate() >= row.at_least, rates.line(row.what));
  }
  // Dynobench's acrobot problems (empty world): swing_up_* start at (0, 0), swing_down at the top,
  // swing_down_easy at (1.55, 0), all at rest.
  for (const auto& [name, start, goal] :
       {std::tuple{"swing_up", Acrobot::Config(0, 0), Acrobot::Config(3.141593, 0)},
        std::tuple{"swing_down", Acrobot::Config(3.141593, 0), Acrobot::Config(0, 0)},
        std::tuple{"swing_down_easy", Acrobot::Config(1.55, 0), Acrobot::Config(0, 0)}}) {
    const Rollout r = roll(s, c, s.from_config(start), goal, c.target(goal), 60.0);
    const std::string line = std::string("acrobot ") + name + ": reached 0.03 at " +
                             std::to_string(r.goal_time) + " s (-1: not in 60 s); states " +
                             (r.states_in_bounds ? "within" : "OUTSIDE") + " the bounds";
    MESSAGE(line);
  }
}
