#include <doctest/doctest.h>

#include <numbers>

#include "rogue/base/random.hpp"
#include "rogue/spaces/weighted_metric.hpp"

using namespace rogue;

TEST_CASE("SE(2) distance wraps the heading and is a true distance") {
  const auto d = se2_metric(1.0, 1.0);
  const Eigen::Vector3d a(0, 0, std::numbers::pi - 0.1), b(0, 0, -std::numbers::pi + 0.1);
  CHECK(d.distance(a, b) == doctest::Approx(0.2));
  const Eigen::Vector3d c(3, 4, 0), o(0, 0, 0);
  CHECK(d.distance(c, o) == doctest::Approx(5.0));  // not 25: not squared
  CHECK(d.squared_distance(c, o) == doctest::Approx(25.0));
}

TEST_CASE("position-only SE(2) ignores heading") {
  const auto d = se2_metric(1.0, 0.0);
  CHECK(d.distance(Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, 1, 3)) == 0.0);
}

TEST_CASE("weighted metric laws on random points: non-negative, symmetric, triangle") {
  Rng rng(7);
  const WeightedMetric<5> d({1, 1, 0.5, 2, 0.3}, {false, false, true, false, false});
  auto sample = [&] {
    Eigen::Matrix<double, 5, 1> p;
    p << rng.uniform(-5, 5), rng.uniform(-5, 5), rng.angle(), rng.uniform(-1, 1),
        rng.uniform(-1, 1);
    return p;
  };
  for (int i = 0; i < 2000; ++i) {
    const auto a = sample(), b = sample(), c = sample();
    CHECK(d.distance(a, b) >= 0.0);
    CHECK(d.distance(a, b) == doctest::Approx(d.distance(b, a)));
    CHECK(d.distance(a, a) == 0.0);
    CHECK(d.distance(a, c) <= d.distance(a, b) + d.distance(b, c) + 1e-12);
  }
}

TEST_CASE("axis gap is a lower bound of the per-axis term over the interval (brute force)") {
  Rng rng(3);
  const WeightedMetric<2> d({1.5, 2.0}, {false, true});
  for (int i = 0; i < 2000; ++i) {
    const int axis = static_cast<int>(rng.uniform_int(0, 1));
    double lo = axis == 1 ? rng.angle() : rng.uniform(-3, 3);
    double hi = axis == 1 ? rng.angle() : rng.uniform(-3, 3);
    if (lo > hi) std::swap(lo, hi);
    const double v = axis == 1 ? rng.angle() : rng.uniform(-4, 4);
    const double gap = d.squared_axis_gap(axis, v, lo, hi);
    double best = 1e300;
    for (int k = 0; k <= 400; ++k) {
      const double t = lo + (hi - lo) * k / 400.0;
      const double diff = d.weights()[axis] * d.axis_difference(axis, v, t);
      best = std::min(best, diff * diff);
    }
    CHECK(gap <= best + 1e-12);
    CHECK(gap >= best - 0.05);  // tight up to the brute-force grid resolution
  }
}

TEST_CASE("wrap_angle maps into [-pi, pi)") {
  CHECK(wrap_angle(std::numbers::pi) == doctest::Approx(-std::numbers::pi));
  CHECK(wrap_angle(3 * std::numbers::pi + 0.5) == doctest::Approx(-std::numbers::pi + 0.5));
  CHECK(wrap_angle(-0.3) == -0.3);
}
