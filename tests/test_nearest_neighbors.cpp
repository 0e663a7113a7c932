#include <doctest/doctest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "rogue/base/random.hpp"
#include "rogue/concepts/nearest_neighbors.hpp"
#include "rogue/nn/kd_tree.hpp"
#include "rogue/nn/linear_scan.hpp"
#include "rogue/spaces/weighted_metric.hpp"

using namespace rogue;

namespace {

using P2 = Eigen::Vector2d;
using P3 = Eigen::Vector3d;
using P5 = Eigen::Matrix<double, 5, 1>;
using M2 = EuclideanMetric<2>;
using M3 = WeightedMetric<3>;
using M5 = WeightedMetric<5>;

static_assert(NearestNeighbors<KdTree<P2, M2>, P2>);
static_assert(NearestNeighbors<KdTree<P3, M3>, P3>);
static_assert(NearestNeighbors<KdTree<P5, M5>, P5>);
static_assert(NearestNeighbors<LinearScan<P3, M3>, P3>);
static_assert(NearestNeighbors<LinearScan<P5, M5>, P5>);

constexpr double pi = std::numbers::pi;

/// (x, y, wrapped theta, v, omega) with unequal weights, as a car-like system would use.
M5 car_metric() {
  return M5({1.0, 1.0, 0.5, 0.8, 0.3}, {false, false, true, false, false});
}

/// A KdTree and the LinearScan oracle fed the same history; every query is answered by both and
/// compared. Distances are compared exactly: both structures compute sqrt(squared_distance(q, p))
/// on the same coordinates, so equal inputs give equal bits. That makes ids deterministic too
/// (ties go to the smallest id), so ids are compared as well, except where `compare_ids` is off
/// because a coordinate outside [-pi, pi] is wrapped differently by the two.
template <class Point, class Metric>
struct Pair {
  KdTree<Point, Metric> tree;
  LinearScan<Point, Metric> oracle;
  bool compare_ids = true;
  std::vector<Neighbor> a, b;  // reused result buffers

  explicit Pair(const Metric& m) : tree(m), oracle(m) {}

  std::size_t insert(const Point& p) {
    const std::size_t i = tree.insert(p);
    REQUIRE(oracle.insert(p) == i);
    return i;
  }
  void remove(std::size_t id) {
    tree.remove(id);
    oracle.remove(id);
    REQUIRE(tree.size() == oracle.size());
  }
  void close(double x, double y) const {
    if (compare_ids)
      CHECK(x == y);
    else
      CHECK(x == doctest::Approx(y).epsilon(1e-12));
  }
  void nearest(const Point& q) {
    const auto x = tree.nearest(q), y = oracle.nearest(q);
    REQUIRE(x.has_value() == y.has_value());
    if (!x) return;
    close(x->distance, y->distance);
    if (compare_ids) CHECK(x->id == y->id);
  }
  void k_nearest(const Point& q, std::size_t k) {
    tree.k_nearest(q, k, a);
    oracle.k_nearest(q, k, b);
    REQUIRE(a.size() == b.size());
    // One assertion per query, not per element: these run millions of times.
    if (compare_ids) {
      CHECK(a == b);
    } else {
      for (std::size_t i = 0; i < a.size(); ++i) close(a[i].distance, b[i].distance);
    }
    CHECK(std::is_sorted(a.begin(), a.end(), [](const Neighbor& u, const Neighbor& v) {
      return u.distance < v.distance || (u.distance == v.distance && u.id < v.id);
    }));
  }
  void within(const Point& q, double r) {
    tree.within(q, r, a);
    oracle.within(q, r, b);
    auto by_id = [](const Neighbor& u, const Neighbor& v) { return u.id < v.id; };
    std::sort(a.begin(), a.end(), by_id);
    std::sort(b.begin(), b.end(), by_id);
    if (compare_ids) {
      CHECK(a == b);
    } else {
      // A point exactly at distance r could fall either side of r after re-wrapping; none of the
      // random radii lands on one.
      REQUIRE(a.size() == b.size());
      for (std::size_t i = 0; i < a.size(); ++i) close(a[i].distance, b[i].distance);
    }
    CHECK(std::all_of(a.begin(), a.end(), [r](const Neighbor& n) { return n.distance <= r; }));
  }
  void set_reach(std::size_t id, double r) {
    tree.set_reach(id, r);
    oracle.set_reach(id, r);
  }
  void containing(const Point& q) {
    tree.containing(q, a);
    oracle.containing(q, b);
    auto by_id = [](const Neighbor& u, const Neighbor& v) { return u.id < v.id; };
    std::sort(a.begin(), a.end(), by_id);
    std::sort(b.begin(), b.end(), by_id);
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      CHECK(a[i].id == b[i].id);
      close(a[i].distance, b[i].distance);
    }
  }
  void all_queries(const Point& q, Rng& rng, double typical_radius) {
    nearest(q);
    k_nearest(q, static_cast<std::size_t>(rng.uniform_int(1, 12)));
    within(q, typical_radius * rng.uniform(0.2, 2.0));
    containing(q);
  }
};

/// Interleaves inserts (drawn by `sample`), removals (about one in `remove_every` steps) and
/// queries, comparing the tree with the oracle throughout.
template <class Point, class Metric>
void interleaved(const Metric& m, Rng& rng, int steps, int remove_every, double radius,
                 const std::function<Point()>& sample) {
  Pair<Point, Metric> pair(m);
  std::size_t inserted = 0;
  for (int step = 0; step < steps; ++step) {
    const std::size_t id = pair.insert(sample());
    ++inserted;
    // Region radii as DIRT sets them: a new point's starts at up to 1.5 typical radii, and
    // existing ones mostly shrink (and sometimes grow, which the structure must also follow).
    pair.set_reach(id, radius * rng.uniform(0.0, 1.5));
    for (int k = 0; k < 2; ++k) {
      const auto j =
          static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(inserted) - 1));
      pair.set_reach(j, rng.uniform01() < 0.8 ? pair.oracle.reach(j) * rng.uniform01()
                                              : radius * rng.uniform(0.0, 2.0));
    }
    if (remove_every > 0 && rng.uniform_int(0, remove_every - 1) == 0)
      pair.remove(
          static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(inserted) - 1)));
    pair.all_queries(sample(), rng, radius);
    if (step % 17 == 0) pair.k_nearest(sample(), inserted + 3);  // k beyond size
  }
  CHECK(pair.tree.size() == pair.oracle.size());
}

P3 se2_sample(Rng& rng) {
  return P3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.angle());
}
P5 car_sample(Rng& rng) {
  P5 p;
  p << rng.uniform(-10, 10), rng.uniform(-10, 10), rng.angle(), rng.uniform(-2, 2),
      rng.uniform(-1, 1);
  return p;
}

}  // namespace

TEST_CASE("KdTree: set_reach on points removed before a rebuild changes nothing else") {
  // After removing over half the points the tree rebuilds without them; their leaf bookkeeping
  // is then stale, and following it would rewrite other leaves' region bounds.
  Rng rng(11);
  for (int n : {150, 700, 2900}) {
    INFO("n = " << n);
    Pair<P2, EuclideanMetric<2>> pair{EuclideanMetric<2>()};
    for (int i = 0; i < n; ++i) {
      pair.insert(P2(rng.uniform(-5, 5), rng.uniform(-5, 5)));
      pair.set_reach(static_cast<std::size_t>(i), rng.uniform(0.0, 0.8));
    }
    for (int i = 0; i < n / 2 + 30; ++i) pair.remove(static_cast<std::size_t>(i));
    for (int i = 0; i < n / 2 + 30; i += 3) {
      pair.set_reach(static_cast<std::size_t>(i), 3.0);
      pair.set_reach(static_cast<std::size_t>(i), 0.0);
    }
    for (int q = 0; q < 200; ++q) pair.containing(P2(rng.uniform(-5, 5), rng.uniform(-5, 5)));
  }
}

TEST_CASE("KdTree matches the linear scan on random 2-D Euclidean points, interleaved") {
  Rng rng(11);
  interleaved<P2>(M2(), rng, 3000, 5, 0.3,
                  [&] { return P2(rng.uniform(0, 10), rng.uniform(0, 10)); });
}

TEST_CASE("KdTree matches the linear scan on random SE(2) points, heading weights 1 and 0.3") {
  for (const double w : {1.0, 0.3}) {
    CAPTURE(w);
    Rng rng(w == 1.0 ? 21 : 22);
    interleaved<P3>(se2_metric(1.0, w), rng, 3000, 4, 0.8, [&] { return se2_sample(rng); });
  }
}

TEST_CASE("KdTree matches the linear scan on random 5-D car states with a wrapped heading") {
  Rng rng(31);
  interleaved<P5>(car_metric(), rng, 3000, 6, 3.0, [&] { return car_sample(rng); });
}

TEST_CASE("KdTree matches the linear scan on a larger set, queries after the build") {
  Rng rng(41);
  Pair<P5, M5> pair(car_metric());
  for (int i = 0; i < 20000; ++i) pair.insert(car_sample(rng));
  for (int i = 0; i < 2000; ++i) pair.remove(static_cast<std::size_t>(rng.uniform_int(0, 19999)));
  for (int i = 0; i < 200; ++i) pair.all_queries(car_sample(rng), rng, 1.5);
}

TEST_CASE("grid-ordered points: many ties and equal coordinates, ids follow the tie rule") {
  // Integer coordinates make the distances exact, so ties between grid neighbours are true ties.
  Rng rng(51);
  Pair<P2, M2> pair{M2()};
  for (int copy = 0; copy < 2; ++copy)  // the second copy duplicates every point
    for (int x = 0; x < 40; ++x)
      for (int y = 0; y < 40; ++y) pair.insert(P2(x, y));
  for (int i = 0; i < 400; ++i) {
    const P2 on(static_cast<double>(rng.uniform_int(-2, 41)),
                static_cast<double>(rng.uniform_int(-2, 41)));
    const P2 half = on + P2(0.5, 0.5);
    pair.nearest(on);
    pair.nearest(half);
    pair.k_nearest(on, 9);
    pair.k_nearest(half, 16);
    pair.within(on, 2.0);  // exactly at distance 2 lie grid points: r is inclusive
    pair.within(half, std::sqrt(0.5));
  }
  // The nearest to a grid point is the point itself, first copy (the smaller id).
  const auto n = pair.tree.nearest(P2(3, 7));
  REQUIRE(n);
  CHECK(n->id == 3 * 40 + 7);
  CHECK(n->distance == 0.0);
  pair.remove(3 * 40 + 7);
  CHECK(pair.tree.nearest(P2(3, 7))->id == 1600 + 3 * 40 + 7);
}

TEST_CASE("grid-ordered SE(2) milestones: the tree stays shallow and exact") {
  Rng rng(52);
  Pair<P3, M3> pair(se2_metric(1.0, 0.5));
  for (int x = 0; x < 30; ++x)
    for (int y = 0; y < 30; ++y)
      for (int h = -4; h < 4; ++h) pair.insert(P3(0.5 * x, 0.5 * y, h * pi / 4));
  for (int i = 0; i < 300; ++i) {
    const P3 q(0.5 * static_cast<double>(rng.uniform_int(0, 29)),
               0.5 * static_cast<double>(rng.uniform_int(0, 29)),
               static_cast<double>(rng.uniform_int(-4, 3)) * pi / 4);
    pair.nearest(q);
    pair.k_nearest(q, 10);
    pair.within(q, 0.8);
    pair.all_queries(se2_sample(rng), rng, 0.8);
  }
  // 7200 points in buckets of up to 24 need about 10 levels; a sorted-insert chain, hundreds.
  CHECK(pair.tree.depth() <= 20);
}

TEST_CASE("sorted insertion keeps the depth logarithmic") {
  KdTree<P2, M2> tree;
  for (int i = 0; i < 100000; ++i) tree.insert(P2(i, 0.0));  // a 1-D sorted sequence
  // About log2(100000 / 18) = 12.4 levels when balanced; a sorted-insert chain would need
  // thousands.
  CHECK(tree.depth() <= 3 * 14);
  const auto n = tree.nearest(P2(54321.2, 1.0));
  REQUIRE(n);
  CHECK(n->id == 54321);
}

TEST_CASE("region queries stay exact through splits and rebuilds of sorted input") {
  // Grid-ordered inserts trigger partial rebuilds; reaches set before and after them must still
  // bound every subtree (the oracle is the linear scan's containing()).
  Pair<P2, WeightedMetric<2>> pair(WeightedMetric<2>{});
  Rng rng(21);
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) {
      const std::size_t id = pair.insert(P2(i * 0.5, j * 0.5));
      pair.set_reach(id, rng.uniform(0.0, 2.0));
      if (id % 7 == 0) pair.set_reach(id / 2, rng.uniform(0.0, 0.3));
      if (id % 97 == 0) pair.remove(id / 3);
      if (id % 13 == 0) pair.containing(P2(rng.uniform(-2, 32), rng.uniform(-2, 32)));
    }
  for (int k = 0; k < 300; ++k) pair.containing(P2(rng.uniform(-2, 32), rng.uniform(-2, 32)));
}

TEST_CASE("headings near the wrap: neighbours across theta = +-pi are found") {
  for (const double w : {1.0, 0.3}) {
    CAPTURE(w);
    Rng rng(w == 1.0 ? 61 : 62);
    auto near_wrap = [&] {
      const double t = rng.uniform(0.0, 0.05);
      return P3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform01() < 0.5 ? pi - t : -pi + t);
    };
    Pair<P3, M3> pair(se2_metric(1.0, w));
    for (int i = 0; i < 1500; ++i) {
      pair.insert(i % 50 == 0 ? P3(rng.uniform(-1, 1), rng.uniform(-1, 1), i % 100 == 0 ? pi : -pi)
                              : near_wrap());
      pair.all_queries(near_wrap(), rng, 0.1);
    }
    // A point at theta = pi - e is at distance 2 e w from a query at -pi + e.
    const auto n = pair.tree.nearest(P3(0.1, 0.1, -pi + 1e-3));
    REQUIRE(n);
    CHECK(std::abs(pair.tree.point(n->id)[2]) > 3.0);
  }
  // The smallest example: one point each side of the wrap.
  KdTree<P3, M3> tree(se2_metric());
  for (int i = 0; i < 40; ++i) tree.insert(P3(0, 0, -2.0 + 0.1 * i));  // headings in [-2, 1.9]
  const std::size_t across = tree.insert(P3(0, 0, pi - 0.01));
  CHECK(tree.nearest(P3(0, 0, -pi + 0.01))->id == across);
}

TEST_CASE("headings outside [-pi, pi] are wrapped for the tree; point() returns them as inserted") {
  Rng rng(71);
  Pair<P5, M5> pair(car_metric());
  pair.compare_ids = false;
  auto sample = [&] {
    P5 p = car_sample(rng);
    p[2] += 2 * pi * static_cast<double>(rng.uniform_int(-2, 2));
    return p;
  };
  for (int i = 0; i < 2000; ++i) {
    pair.insert(sample());
    pair.all_queries(sample(), rng, 3.0);
  }
  P5 p = car_sample(rng);
  p[2] = 7.0;
  const std::size_t id = pair.tree.insert(p);
  CHECK(pair.tree.point(id)[2] == 7.0);
}

TEST_CASE("empty structure, single point, all removed, clear() restarts ids") {
  KdTree<P3, M3> tree(se2_metric());
  std::vector<Neighbor> out{{5, 1.0}};
  CHECK(tree.size() == 0);
  CHECK(tree.depth() == 0);
  CHECK_FALSE(tree.nearest(P3::Zero()));
  tree.k_nearest(P3::Zero(), 3, out);
  CHECK(out.empty());
  out.push_back({5, 1.0});
  tree.within(P3::Zero(), 100.0, out);
  CHECK(out.empty());

  CHECK(tree.insert(P3(3, 4, 0)) == 0);
  CHECK(tree.size() == 1);
  CHECK(tree.nearest(P3::Zero()) == Neighbor{0, 5.0});  // a true distance, not squared
  tree.k_nearest(P3::Zero(), 4, out);
  CHECK(out == std::vector<Neighbor>{{0, 5.0}});
  tree.k_nearest(P3::Zero(), 0, out);
  CHECK(out.empty());
  tree.within(P3::Zero(), 5.0, out);  // inclusive
  CHECK(out.size() == 1);
  tree.within(P3::Zero(), std::nextafter(5.0, 0.0), out);
  CHECK(out.empty());
  tree.within(P3::Zero(), -1.0, out);
  CHECK(out.empty());

  CHECK(tree.insert(P3(1, 0, 0)) == 1);
  tree.remove(0);
  tree.remove(0);   // twice: a no-op
  tree.remove(99);  // never issued: a no-op
  CHECK(tree.size() == 1);
  tree.remove(1);
  CHECK(tree.size() == 0);
  CHECK_FALSE(tree.nearest(P3::Zero()));
  tree.within(P3::Zero(), std::numeric_limits<double>::infinity(), out);
  CHECK(out.empty());
  CHECK(tree.point(0) == P3(3, 4, 0));  // removed points keep their coordinates

  tree.clear();
  CHECK(tree.size() == 0);
  CHECK(tree.insert(P3(0, 0, 1)) == 0);
  CHECK(tree.nearest(P3::Zero()) == Neighbor{0, 1.0});

  LinearScan<P3, M3> scan(se2_metric());
  CHECK_FALSE(scan.nearest(P3::Zero()));
  CHECK(scan.insert(P3(3, 4, 0)) == 0);
  scan.remove(0);
  CHECK_FALSE(scan.nearest(P3::Zero()));
  scan.clear();
  CHECK(scan.insert(P3(0, 0, 0)) == 0);
}

TEST_CASE("removing most points, then inserting again, stays exact") {
  Rng rng(81);
  Pair<P3, M3> pair(se2_metric(1.0, 0.3));
  for (int i = 0; i < 5000; ++i) pair.insert(se2_sample(rng));
  for (std::size_t id = 0; id < 5000; ++id)
    if (id % 10 != 3) pair.remove(id);  // triggers the rebuild that drops removed points
  for (int i = 0; i < 300; ++i) pair.all_queries(se2_sample(rng), rng, 1.0);
  for (int i = 0; i < 2000; ++i) {
    pair.insert(se2_sample(rng));
    pair.all_queries(se2_sample(rng), rng, 1.0);
  }
}

TEST_CASE("duplicates of one point: ties go to the smallest live id") {
  KdTree<P2, M2> tree;
  for (int i = 0; i < 100; ++i) tree.insert(P2(1, 1));
  CHECK(tree.nearest(P2(0, 0))->id == 0);
  std::vector<Neighbor> out;
  tree.k_nearest(P2(0, 0), 5, out);
  REQUIRE(out.size() == 5);
  for (std::size_t i = 0; i < 5; ++i) CHECK(out[i].id == i);
  for (std::size_t id = 0; id < 50; ++id) tree.remove(id);
  CHECK(tree.nearest(P2(0, 0))->id == 50);
  tree.within(P2(1, 1), 0.0, out);
  CHECK(out.size() == 50);
}

TEST_CASE("squared_bound admits every square whose root rounds to at most d, and little more") {
  Rng rng(91);
  constexpr double inf = std::numeric_limits<double>::infinity();
  auto largest_square = [](double d) {  // the largest s with sqrt(s) <= d, by search
    double s = d * d;
    while (s > 0.0 && std::sqrt(s) > d) s = std::nextafter(s, 0.0);
    while (std::sqrt(std::nextafter(s, inf)) <= d) s = std::nextafter(s, inf);
    return s;
  };
  for (int i = 0; i < 20000; ++i) {
    const double d = i % 2 == 0 ? rng.uniform(0.0, 10.0)
                                : std::ldexp(rng.uniform(1.0, 2.0),
                                             static_cast<int>(rng.uniform_int(-500, 500)));
    const double s = detail::squared_bound(d);
    CHECK(largest_square(d) <= s);
    CHECK(s <= d * d * (1 + 1e-14) + 1e-320);
  }
  CHECK(detail::squared_bound(0.0) < std::numeric_limits<double>::min());
  CHECK(detail::squared_bound(-1.0) < 0.0);
  CHECK(detail::squared_bound(std::numeric_limits<double>::quiet_NaN()) < 0.0);
  CHECK(detail::squared_bound(std::numeric_limits<double>::infinity()) ==
        std::numeric_limits<double>::infinity());
}
