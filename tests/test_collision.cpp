#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <utility>
#include <vector>

#include "rogue/base/random.hpp"
#include "rogue/concepts/validity.hpp"
#include "rogue/environment/geometry.hpp"
#include "rogue/environment/planar_world.hpp"

using namespace rogue;

namespace {

constexpr double pi = std::numbers::pi;

// Points on the footprint's boundary, spaced at most `h` apart.
std::vector<Eigen::Vector2d> boundary_samples(const Footprint& f, const Pose2& p, double h) {
  std::vector<Eigen::Vector2d> out;
  if (f.is_disc()) {
    const int n = static_cast<int>(std::ceil(2.0 * pi * f.radius() / h));
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * pi * k / n;
      out.emplace_back(p.x + f.radius() * std::cos(a), p.y + f.radius() * std::sin(a));
    }
    return out;
  }
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const double hl = f.half_length(), hw = f.half_width();
  const Eigen::Vector2d corners[4] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
  for (int e = 0; e < 4; ++e) {
    const Eigen::Vector2d a = corners[e], b = corners[(e + 1) % 4];
    const int n = static_cast<int>(std::ceil((b - a).norm() / h));
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d l = a + (b - a) * (static_cast<double>(k) / n);
      out.emplace_back(p.x + c * l.x() - s * l.y(), p.y + s * l.x() + c * l.y());
    }
  }
  return out;
}

// Signed distance-like value of a point to the box: < 0 inside, > 0 outside (the Chebyshev form is
// enough: its sign and its magnitude near the boundary are what the oracle needs).
double box_sd(const Eigen::Vector2d& q, const Box& b) {
  const Eigen::Vector2d d = (q - b.center).cwiseAbs() - 0.5 * b.size;
  return std::max(d.x(), d.y());
}

// Same for the footprint at a pose.
double footprint_sd(const Eigen::Vector2d& q, const Footprint& f, const Pose2& p) {
  const Eigen::Vector2d d(q.x() - p.x, q.y() - p.y);
  if (f.is_disc()) return d.norm() - f.radius();
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const double u = c * d.x() + s * d.y(), v = -s * d.x() + c * d.y();
  return std::max(std::abs(u) - f.half_length(), std::abs(v) - f.half_width());
}

Footprint random_footprint(Rng& rng) {
  if (rng.uniform01() < 0.4) return Footprint::disc(rng.uniform(0.1, 1.0));
  return Footprint::rectangle(rng.uniform(0.1, 2.0), rng.uniform(0.1, 2.0));
}

// The naive world check the broad phase must agree with.
bool naive_free(const PlanarWorld& w, const Footprint& f, const Pose2& p) {
  if (!inside(f, p, w.min(), w.max())) return false;
  for (const Box& b : w.boxes())
    if (overlaps(f, p, b)) return false;
  return true;
}

struct PlanarTestSystem {
  using State = Eigen::Matrix<double, 5, 1>;  // x, y, heading, speed, turn rate
  using Config = Eigen::Vector3d;
  Config to_config(const State& x) const { return x.head<3>(); }
};

}  // namespace

TEST_CASE("footprints: factories, dimensions and bounding radius") {
  const auto disc = Footprint::disc(0.3);
  CHECK(disc.is_disc());
  CHECK(disc.radius() == 0.3);
  CHECK(disc.bounding_radius() == 0.3);
  const auto rect = Footprint::rectangle(0.9, 0.6);
  CHECK_FALSE(rect.is_disc());
  CHECK(rect.length() == doctest::Approx(0.9));
  CHECK(rect.width() == doctest::Approx(0.6));
  CHECK(rect.bounding_radius() == doctest::Approx(0.5408326913));
  CHECK_THROWS_AS(Footprint::disc(0.0), std::invalid_argument);
  CHECK_THROWS_AS(Footprint::rectangle(1.0, -1.0), std::invalid_argument);
  CHECK_THROWS_AS(Footprint::rectangle(std::numeric_limits<double>::quiet_NaN(), 1.0),
                  std::invalid_argument);
}

TEST_CASE("disc vs box: touching counts, the corner region is round") {
  const Box box{{2.0, 0.0}, {2.0, 2.0}};  // [1, 3] x [-1, 1]
  const auto disc = Footprint::disc(0.5);
  CHECK(overlaps(disc, {0.5, 0.0, 0.0}, box));  // touches the left edge exactly
  CHECK_FALSE(overlaps(disc, {0.5 - 1e-9, 0.0, 0.0}, box));
  CHECK(overlaps(disc, {2.0, 0.0, 0.0}, box));  // centre inside
  // Near the corner (1, 1): the bounding boxes overlap, the disc does not reach the corner.
  CHECK_FALSE(overlaps(disc, {0.6, 1.4, 0.0}, box));  // corner distance 0.566 > 0.5
  CHECK(overlaps(disc, {0.7, 1.3, 0.0}, box));        // corner distance 0.424 < 0.5
  // Heading is irrelevant for a disc.
  CHECK(overlaps(disc, {0.7, 1.3, 2.0}, box));
}

TEST_CASE("rotated rectangle vs box: the rectangle's own axes separate") {
  const auto square = Footprint::rectangle(2.0, 2.0);
  const Pose2 diamond{0.0, 0.0, pi / 4};  // |x| + |y| <= sqrt(2)
  // The bounding boxes overlap in both cases; only the rectangle's axes tell them apart.
  CHECK_FALSE(overlaps(square, diamond, Box{{1.55, 1.55}, {0.9, 0.9}}));  // corner 1.1 + 1.1 > 1.41
  CHECK(overlaps(square, diamond, Box{{1.3, 1.3}, {1.4, 1.4}}));          // corner 0.6 + 0.6 < 1.41
  // Along the heading vs across it.
  const auto rect = Footprint::rectangle(2.0, 0.5);
  const Box right{{1.5, 0.0}, {0.2, 0.2}};                 // x in [1.4, 1.6]
  CHECK_FALSE(overlaps(rect, {0.0, 0.0, 0.0}, right));     // nose at x = 1
  CHECK(overlaps(rect, {0.5, 0.0, 0.0}, right));           // nose reaches x = 1.5
  CHECK_FALSE(overlaps(rect, {0.5, 0.0, pi / 2}, right));  // turned: only 0.25 wide in x
  CHECK(overlaps(rect, {0.5, 0.0, pi / 2}, right) ==
        overlaps(rect, {0.5, 0.0, pi / 2 + 2 * pi}, right));
  // pi/2 equals the swapped rectangle at heading 0, everywhere.
  Rng rng(11);
  const auto swapped = Footprint::rectangle(0.5, 2.0);
  for (int i = 0; i < 500; ++i) {
    const Pose2 p{rng.uniform(-2, 3), rng.uniform(-2, 2), pi / 2};
    CHECK(overlaps(rect, p, right) == overlaps(swapped, {p.x, p.y, 0.0}, right));
  }
}

TEST_CASE("overlaps agrees with dense boundary sampling away from touching (brute force)") {
  // Two convex sets intersect iff the footprint's boundary meets the box or the box lies inside the
  // footprint (then so does its centre). The oracle samples the boundary every 1e-4 m; a case is
  // "clear" when the sampled separation or penetration is above 1e-3 m, and there no disagreement
  // is allowed.
  Rng rng(2024);
  constexpr double h = 1e-4, margin = 1e-3;
  int clear = 0, hits = 0, disagreements = 0;
  for (int i = 0; i < 1500; ++i) {
    const Footprint f = random_footprint(rng);
    const Box box{{rng.uniform(-1, 1), rng.uniform(-1, 1)},
                  {rng.uniform(0.05, 2.0), rng.uniform(0.05, 2.0)}};
    const double reach = f.bounding_radius() + 0.5 * box.size.norm();
    const Pose2 pose{box.center.x() + rng.uniform(-reach, reach),
                     box.center.y() + rng.uniform(-reach, reach), rng.uniform(-4, 4)};
    double min_sd = std::numeric_limits<double>::infinity();
    for (const auto& q : boundary_samples(f, pose, h)) min_sd = std::min(min_sd, box_sd(q, box));
    const double centre_sd = footprint_sd(box.center, f, pose);
    const bool oracle = min_sd <= 0.0 || centre_sd <= 0.0;
    const bool is_clear = std::abs(min_sd) > margin || centre_sd < -margin;
    if (!is_clear) continue;
    ++clear;
    hits += oracle ? 1 : 0;
    if (overlaps(f, pose, box) != oracle) ++disagreements;
  }
  CHECK(disagreements == 0);
  CHECK(clear > 1400);
  CHECK(hits > 300);  // both outcomes are well represented
  CHECK(clear - hits > 300);
}

TEST_CASE("inside agrees with boundary sampling; touching the border from inside is inside") {
  const Eigen::Vector2d lo(-10, -10), hi(10, 10);
  const auto disc = Footprint::disc(1.0);
  CHECK(inside(disc, {9.0, 0.0, 0.0}, lo, hi));
  CHECK_FALSE(inside(disc, {9.0 + 1e-9, 0.0, 0.0}, lo, hi));
  const auto treaded = Footprint::rectangle(0.9, 0.6);
  CHECK(inside(treaded, {9.6, 0.0, pi / 2}, lo, hi));     // 0.3 to the border in x
  CHECK_FALSE(inside(treaded, {9.6, 0.0, 0.0}, lo, hi));  // nose at 10.05
  CHECK_FALSE(inside(treaded, {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}, lo, hi));
  CHECK_FALSE(inside(treaded, {0.0, 0.0, std::numeric_limits<double>::infinity()}, lo, hi));

  Rng rng(5);
  constexpr double margin = 1e-3;
  int clear = 0, in = 0, disagreements = 0;
  const Eigen::Vector2d wlo(-2, -1), whi(2, 1);
  for (int i = 0; i < 3000; ++i) {
    const Footprint f = random_footprint(rng);
    const Pose2 p{rng.uniform(-2.5, 2.5), rng.uniform(-1.5, 1.5), rng.uniform(-4, 4)};
    double worst = -std::numeric_limits<double>::infinity();  // > 0: a sample is outside
    for (const auto& q : boundary_samples(f, p, 1e-3)) {
      worst = std::max({worst, wlo.x() - q.x(), q.x() - whi.x(), wlo.y() - q.y(), q.y() - whi.y()});
    }
    if (std::abs(worst) <= margin) continue;
    ++clear;
    const bool oracle = worst < 0.0;
    in += oracle ? 1 : 0;
    if (inside(f, p, wlo, whi) != oracle) ++disagreements;
  }
  CHECK(disagreements == 0);
  CHECK(in > 100);
  CHECK(clear - in > 100);
}

TEST_CASE("PlanarWorld validates its input") {
  const Eigen::Vector2d lo(-1, -1), hi(1, 1);
  CHECK_NOTHROW(PlanarWorld(lo, hi, {}));
  CHECK_THROWS_AS(PlanarWorld(hi, lo, {}), std::invalid_argument);
  CHECK_THROWS_AS(PlanarWorld(lo, hi, {Box{{0, 0}, {0, 1}}}), std::invalid_argument);
  const PlanarWorld none;
  CHECK_FALSE(none.is_free(Footprint::disc(0.1), {0, 0, 0}));
}

TEST_CASE("PlanarWorld::is_free agrees with a naive loop: 100 random boxes (grid broad phase)") {
  Rng rng(99);
  std::vector<Box> boxes;
  for (int i = 0; i < 100; ++i) {
    // Mostly small boxes, a few large ones spanning many cells, some sticking out of the world.
    const double big = i % 17 == 0 ? 6.0 : 1.5;
    boxes.push_back(Box{{rng.uniform(-11, 11), rng.uniform(-11, 11)},
                        {rng.uniform(0.05, big), rng.uniform(0.05, big)}});
  }
  // Far outside the world: clamped into the border cells, never hit, never an overflow.
  boxes.push_back(Box{{1e12, -3e11}, {1.0, 1.0}});
  boxes.push_back(Box{{0.0, 0.0}, {1e13, 0.1}});  // a sliver crossing every column
  const PlanarWorld world({-10, -10}, {10, 10}, boxes);
  REQUIRE(world.uses_grid());
  const Footprint footprints[] = {Footprint::disc(0.3), Footprint::rectangle(0.9, 0.6),
                                  Footprint::rectangle(3.0, 0.2), Footprint::disc(2.5)};
  int free = 0, mismatches = 0;
  for (int i = 0; i < 40000; ++i) {
    const Footprint& f = footprints[i % 4];
    const Pose2 p{rng.uniform(-10.5, 10.5), rng.uniform(-10.5, 10.5), rng.uniform(-4, 4)};
    const bool expected = naive_free(world, f, p);
    free += expected ? 1 : 0;
    if (world.is_free(f, p) != expected) ++mismatches;
  }
  CHECK(mismatches == 0);
  CHECK(free > 2000);
  CHECK(free < 38000);
}

TEST_CASE("PlanarWorld::is_free agrees with a naive loop: thousands of tiny, huge and far boxes") {
  // Worlds of every shape the grid meets: elongated, clustered, square; boxes from 1 mm to walls
  // of kilometres (those covering more than 256 cells are kept out of the grid), boxes far outside
  // the world, and footprints from 2 cm to 20 m.
  struct Case {
    Eigen::Vector2d lo, hi;
    double spread;  // boxes' centres in [lo, lo + spread (hi - lo)]
  };
  const Case cases[] = {
      {{-150, -100}, {150, 100}, 1.0}, {{0, 0}, {1000, 20}, 1.0}, {{-50, -50}, {50, 50}, 0.1}};
  const Footprint footprints[] = {Footprint::disc(0.02), Footprint::rectangle(0.9, 0.6),
                                  Footprint::disc(5.0), Footprint::rectangle(20.0, 0.1)};
  Rng rng(2024);
  for (const Case& c : cases) {
    std::vector<Box> boxes;
    const Eigen::Vector2d span = c.hi - c.lo;
    for (int i = 0; i < 4000; ++i) {
      const double kind = rng.uniform01();
      Eigen::Vector2d size;
      if (kind < 0.3)  // tiny
        size = {rng.uniform(0.001, 0.05), rng.uniform(0.001, 0.05)};
      else if (kind < 0.99)  // crates and shelves
        size = {rng.uniform(0.2, 3.0), rng.uniform(0.2, 3.0)};
      else  // walls from 20 m to 2 km long, along x or y
        size = {rng.uniform(20.0, 2000.0), rng.uniform(0.05, 0.5)};
      if (kind >= 0.99 && rng.uniform01() < 0.5) std::swap(size.x(), size.y());
      const Eigen::Vector2d centre(c.lo.x() + c.spread * span.x() * rng.uniform01(),
                                   c.lo.y() + c.spread * span.y() * rng.uniform01());
      boxes.push_back(Box{centre, size});
    }
    boxes.push_back(Box{{1e9, -1e9}, {1.0, 1.0}});   // far outside
    boxes.push_back(Box{{-3e5, 0.0}, {1e3, 1e3}});   // outside, in the border cells' rows
    boxes.push_back(Box{{0.0, 0.0}, {1e7, 0.004}});  // a sliver across the world
    const PlanarWorld world(c.lo, c.hi, boxes);
    REQUIRE(world.uses_grid());
    int free = 0, mismatches = 0;
    for (int i = 0; i < 20000; ++i) {
      const Footprint& f = footprints[i % 4];
      const Pose2 p{c.lo.x() - 1 + (span.x() + 2) * rng.uniform01(),
                    c.lo.y() - 1 + (span.y() + 2) * rng.uniform01(), rng.uniform(-4, 4)};
      const bool expected = naive_free(world, f, p);
      free += expected ? 1 : 0;
      if (world.is_free(f, p) != expected) ++mismatches;
    }
    INFO("world " << span.x() << " x " << span.y() << ", spread " << c.spread);
    CHECK(mismatches == 0);
    CHECK(free > 200);
    CHECK(free < 19800);
  }
}

TEST_CASE("PlanarWorld::is_free agrees with a naive loop: few boxes (linear scan)") {
  Rng rng(7);
  std::vector<Box> boxes;
  for (int i = 0; i < 10; ++i)
    boxes.push_back(
        Box{{rng.uniform(-5, 5), rng.uniform(-3, 3)}, {rng.uniform(0.2, 3), rng.uniform(0.2, 3)}});
  const PlanarWorld world({-5, -3}, {5, 3}, boxes);
  CHECK_FALSE(world.uses_grid());
  const auto f = Footprint::rectangle(0.9, 0.6);
  int mismatches = 0;
  for (int i = 0; i < 20000; ++i) {
    const Pose2 p{rng.uniform(-5.5, 5.5), rng.uniform(-3.5, 3.5), rng.uniform(-4, 4)};
    if (world.is_free(f, p) != naive_free(world, f, p)) ++mismatches;
  }
  CHECK(mismatches == 0);
}

TEST_CASE("PlanarWorld diagnostics: first_collision and in_bounds") {
  const PlanarWorld world({-10, -10}, {10, 10},
                          {Box{{5, 5}, {1, 1}}, Box{{0, 0}, {2, 2}}, Box{{0.5, 0}, {2, 2}}});
  const auto disc = Footprint::disc(0.5);
  CHECK(world.first_collision(disc, {0, 0, 0}) == std::optional<std::size_t>(1));
  CHECK(world.first_collision(disc, {-5, -5, 0}) == std::nullopt);
  CHECK(world.in_bounds(disc, {-5, -5, 0}));
  CHECK_FALSE(world.in_bounds(disc, {-9.6, -5, 0}));
  CHECK(world.is_free(disc, {-5, -5, 0}));
  CHECK_FALSE(world.is_free(disc, {-9.6, -5, 0}));
}

TEST_CASE("PlanarValidity models ValidityChecker, rejects non-finite states, shares its world") {
  using V = PlanarValidity<PlanarTestSystem>;
  static_assert(ValidityChecker<V, PlanarTestSystem::State>);
  const V v(PlanarWorld({-10, -10}, {10, 10}, {Box{{0, 0}, {2, 2}}}),
            Footprint::rectangle(0.9, 0.6), PlanarTestSystem{});
  PlanarTestSystem::State x;
  x << -5, 0, 0, 0.5, 0;
  CHECK(v.is_valid(x));
  x[0] = -1.46;  // nose at -1.01, the box starts at -1
  CHECK(v.is_valid(x));
  x[0] = -1.44;  // nose at -0.99
  CHECK_FALSE(v.is_valid(x));
  x << -5, 0, 0, std::numeric_limits<double>::quiet_NaN(), 0;  // pose fine, velocity NaN
  CHECK_FALSE(v.is_valid(x));
  x << -5, 0, 0, 0, std::numeric_limits<double>::infinity();
  CHECK_FALSE(v.is_valid(x));
  x << -5, 0, std::numeric_limits<double>::quiet_NaN(), 0, 0;
  CHECK_FALSE(v.is_valid(x));
  const V copy = v;
  CHECK(copy.shared_world().get() == v.shared_world().get());
  CHECK_THROWS_AS(V(std::shared_ptr<const PlanarWorld>(), Footprint::disc(1), PlanarTestSystem{}),
                  std::invalid_argument);
}
