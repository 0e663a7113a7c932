#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "rogue/roadmap/builder.hpp"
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

TEST_CASE("max_travel_from_rest: full forward acceleration from rest reaches it exactly") {
  // The bound is the farthest the vehicles can go: driving straight at full acceleration from rest
  // (speed ramps up by a dt a step, then holds at the top speed) covers exactly that distance
  // after every number of steps, on both sides of the ramp's end.
  struct Case {
    const char* name;
    double accel, speed;
  };
  // u is projected onto what keeps the next state admissible (unicycle2 constrains its speed).
  auto drive = [](const auto& s, const auto& u, double accel, double speed) {
    const double dt = s.time_step();
    auto x = s.from_config(typename std::decay_t<decltype(s)>::Config(1, 2, 0.3));
    double v = 0, travelled = 0;  // the closed form, step by step
    for (int k = 1; k <= 150; ++k) {
      if constexpr (requires { s.admissible_control(x, u); })
        x = s.step(x, s.admissible_control(x, u), dt);
      else
        x = s.step(x, u, dt);
      REQUIRE(state_admissible(s, x));
      travelled += v * dt;
      v = std::min(speed, v + accel * dt);
      const double got = std::hypot(x[0] - 1, x[1] - 2);
      REQUIRE(got == doctest::Approx(travelled).epsilon(1e-12));
      REQUIRE(s.max_travel_from_rest(k * dt) == doctest::Approx(got).epsilon(1e-12));
      // Between two steps the bound is the next step's.
      REQUIRE(s.max_travel_from_rest((k - 0.5) * dt) == s.max_travel_from_rest(k * dt));
    }
  };
  const Unicycle treaded(UnicycleParams::treaded()), unicycle2(UnicycleParams::unicycle2());
  drive(treaded, Unicycle::Control(0.2, 0.0), 0.2, 0.7);      // wheels: 0.2 m/s^2, 0.7 m/s
  drive(unicycle2, Unicycle::Control(0.25, 0.0), 0.25, 0.5);  // body: 0.25 m/s^2, 0.5 m/s
  const Car car;
  drive(car, Car::Control(0.0, 0.2), 0.2, 0.7);
  CHECK(treaded.max_travel_from_rest(0.0) == 0.0);
  // 10 s from rest: 100 steps, the speed before step k is 0.02 k up to k = 35, then 0.7 m/s:
  // 1.26 m + 64 x 0.07 m = 5.74 m, not 0.7 x 10 = 7 m.
  CHECK(treaded.max_travel_from_rest(10.0) == doctest::Approx(5.74).epsilon(1e-12));
}

// A system whose declared travel bound is too small: the kit must catch it.
struct OptimisticCar : Unicycle {
  OptimisticCar() : Unicycle(UnicycleParams::treaded()) {}
  std::string_view name() const { return "optimistic"; }
  double max_travel_from_rest(double t) const { return 0.5 * Unicycle::max_travel_from_rest(t); }
};

TEST_CASE("conformance kit: a travel bound the motion exceeds is reported") {
  const auto report = check_system(OptimisticCar{}, {.trials = 20});
  REQUIRE_FALSE(report.ok());
  CHECK(report.str().find("more than max_travel_from_rest(") != std::string::npos);
  MESSAGE(report.failures[0]);
}

// A system whose declared travel bound is NaN (say, from an unset parameter).
struct NanTravelCar : Unicycle {
  NanTravelCar() : Unicycle(UnicycleParams::treaded()) {}
  std::string_view name() const { return "nan-travel"; }
  double max_travel_from_rest(double) const { return std::numeric_limits<double>::quiet_NaN(); }
};

TEST_CASE("a NaN travel bound is refused by name, not taken as 'no edges'; +inf means none") {
  // NaN compares false, so the kit's "exceeds the bound" test and the builder's reach radius
  // would both have let it through: the kit reports it, and every use of it throws.
  const auto report = check_system(NanTravelCar{}, {.trials = 5});
  REQUIRE_FALSE(report.ok());
  CHECK(report.str().find("max_travel_from_rest(") != std::string::npos);
  const NanTravelCar sys;
  CHECK_THROWS_WITH_AS(
      max_travel_from_rest(sys, 10.0),
      "nan-travel.max_travel_from_rest(10): expected a number >= 0 or inf, got nan",
      std::invalid_argument);
  CHECK_THROWS_WITH_AS(reach_radius(sys, sys.config_metric(), RoadmapBuildParams{}),
                       doctest::Contains("nan-travel.max_travel_from_rest(10)"),
                       std::invalid_argument);
  struct Unbounded : Unicycle {
    Unbounded() : Unicycle(UnicycleParams::treaded()) {}
    double max_travel_from_rest(double) const { return std::numeric_limits<double>::infinity(); }
  };
  CHECK(std::isinf(max_travel_from_rest(Unbounded{}, 10.0)));
  CHECK(check_system(Unbounded{}, {.trials = 5}).ok());
}
