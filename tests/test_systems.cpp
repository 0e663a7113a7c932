#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "rogue/systems/car.hpp"
#include "rogue/systems/unicycle.hpp"
#include "rogue/testing/conformance.hpp"

using namespace rogue;

TEST_CASE("example systems pass the conformance kit") {
  for (const auto& p : {UnicycleParams::treaded(), UnicycleParams::unicycle2()}) {
    const auto report = check_system(Unicycle(p));
    CHECK_MESSAGE(report.ok(), report.str());
  }
  const auto report = check_system(Car{});
  CHECK_MESSAGE(report.ok(), report.str());
}

// A system that breaks one law: a step of zero duration moves the robot 0.3 m along x.
struct DriftingCar : Unicycle {
  DriftingCar() : Unicycle(UnicycleParams::unicycle2()) {}
  std::string_view name() const { return "my_car"; }
  State step(const State& x, const Control& u, double dt) const {
    State n = Unicycle::step(x, u, dt);
    if (dt == 0) n[0] += 0.3;
    return n;
  }
};

TEST_CASE("conformance kit: a failure carries the state, control, expected and got, distance") {
  const DriftingCar s;
  const auto report = check_system(s, {.trials = 3});
  REQUIRE(report.failures.size() == 3);  // one per trial: only that law is broken
  // Trial 0's values, drawn as the kit draws them: q, then x at q, then u.
  Rng rng(1);
  const auto q = detail::random_vector(Unicycle::Config{}, rng, 5.0);
  const auto x = s.sample_state(q, rng);
  const auto u = s.sample_control(rng);
  Unicycle::State got = x;
  got[0] += 0.3;
  const std::string want = "my_car trial 0: step(x, u, 0) is not x: x = " + detail::law_values(x) +
                           ", u = " + detail::law_values(u) + ", got " + detail::law_values(got) +
                           ", distance 0.3";
  CHECK(report.failures[0] == want);
  CHECK(detail::law_values(Unicycle::Control(0.25, -0.2000001)) == "[0.25, -0.2000001]");
  MESSAGE(report.failures[0]);
}

TEST_CASE("unicycle2 is Dynobench's explicit Euler model") {
  const Unicycle s(UnicycleParams::unicycle2());
  Unicycle::State x;
  x << 1.0, 2.0, 0.3, 0.2, -0.1;
  const Unicycle::Control u(0.25, -0.2);
  const auto n = s.step(x, u, 0.1);
  CHECK(n[0] == doctest::Approx(1.0 + 0.1 * 0.2 * std::cos(0.3)));
  CHECK(n[1] == doctest::Approx(2.0 + 0.1 * 0.2 * std::sin(0.3)));
  CHECK(n[2] == doctest::Approx(0.3 - 0.01));
  CHECK(n[3] == doctest::Approx(0.225));
  CHECK(n[4] == doctest::Approx(-0.12));
}

// unicycle2 used to saturate v and omega at 0.5; it now follows Dynobench (velocity bounds as
// constraints, tests/test_dynobench.cpp). The saturating variant is still one parameter away.
TEST_CASE("unicycle2 with velocity_bounds = saturate saturates speed and turn rate at 0.5") {
  auto p = UnicycleParams::unicycle2();
  p.velocity_bounds = UnicycleParams::VelocityBounds::saturate;
  const Unicycle s(p);
  Unicycle::State x = s.from_config({0, 0, 0});
  for (int i = 0; i < 100; ++i) x = s.step(x, {0.25, 0.25}, 0.1);
  CHECK(x[3] == doctest::Approx(0.5));
  CHECK(x[4] == doctest::Approx(0.5));
  CHECK_FALSE(s.control_in_bounds({0.3, 0.0}));
}

TEST_CASE("treaded vehicle respects its wheel limits") {
  const auto p = UnicycleParams::treaded();
  const Unicycle s(p);
  Rng rng(11);
  for (int t = 0; t < 200; ++t) {
    auto x = s.sample_state({0, 0, 0}, rng);
    for (int k = 0; k < 30; ++k) {
      const auto u = s.sample_control(rng);
      // Wheel accelerations within +-0.2 m/s^2.
      CHECK(std::abs(u[0] - 0.3 * u[1]) <= 0.2 + 1e-9);
      CHECK(std::abs(u[0] + 0.3 * u[1]) <= 0.2 + 1e-9);
      x = s.step(x, u, 0.1);
      CHECK(std::abs(x[3] - 0.3 * x[4]) <= 0.7 + 1e-9);  // left wheel speed
      CHECK(std::abs(x[3] + 0.3 * x[4]) <= 0.7 + 1e-9);  // right wheel speed
    }
  }
  // Full acceleration on both wheels reaches 0.7 m/s and no more.
  auto x = s.from_config({0, 0, 0});
  for (int i = 0; i < 60; ++i) x = s.step(x, {0.2, 0.0}, 0.1);
  CHECK(x[3] == doctest::Approx(0.7));
  CHECK(s.clamp_control({1.0, 0.0})[0] == doctest::Approx(0.2));
  CHECK(s.control_in_bounds(s.clamp_control({0.5, 3.0})));
}

TEST_CASE("car follows the bicycle model and keeps phi and v in bounds") {
  const Car car;
  Car::State x;
  x << 0, 0, 0, 0.2, 0.5;
  const auto n = car.step(x, {0.0, 0.0}, 0.1);
  CHECK(n[2] == doctest::Approx(0.1 * 0.5 * std::tan(0.2) / 0.6));
  auto y = car.from_config({0, 0, 0});
  for (int i = 0; i < 100; ++i) y = car.step(y, {0.5, -0.2}, 0.1);
  CHECK(y[3] == doctest::Approx(std::numbers::pi / 3));
  CHECK(y[4] == doctest::Approx(-0.2));
}

TEST_CASE("bad system parameters are refused with the parameter's name") {
  auto p = UnicycleParams::treaded();
  p.max_wheel_speed = -1;
  CHECK_THROWS_WITH_AS(Unicycle{p}, doctest::Contains("max_wheel_speed"), std::invalid_argument);
  CarParams c;
  c.wheelbase = std::nan("");
  CHECK_THROWS_WITH_AS(Car{c}, doctest::Contains("wheelbase"), std::invalid_argument);
}
