// The plan-duration lower bound: exact where the answer is known (open space, one wall), never
// above a brute-force oracle's path (a fine grid search for the disc), and infinite when the
// free space is cut in two.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "rogue/base/random.hpp"
#include "rogue/environment/lower_bound.hpp"
#include "rogue/systems/car.hpp"
#include "rogue/systems/unicycle.hpp"

using namespace rogue;

namespace {

/// The oracle: the shortest 8-connected path on a grid of spacing h over the points whose
/// distance to every box and wall is at least r (each step's midpoint checked too). It is a
/// real path of the disc up to the midpoint test, so never shorter than the true shortest one.
double grid_path(const PlanarWorld& w, double r, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 double h) {
  auto distance_to_box = [](const Eigen::Vector2d& p, const Box& box) {
    const Eigen::Vector2d d =
        (box.lo() - p).cwiseMax(Eigen::Vector2d::Zero()).cwiseMax(p - box.hi());
    return d.norm();
  };
  auto free = [&](const Eigen::Vector2d& p) {
    if ((p - w.min()).minCoeff() < r || (w.max() - p).minCoeff() < r) return false;
    for (const Box& box : w.boxes())
      if (distance_to_box(p, box) < r) return false;
    return true;
  };
  const int nx = static_cast<int>(std::floor((w.max().x() - w.min().x()) / h)) + 1;
  const int ny = static_cast<int>(std::floor((w.max().y() - w.min().y()) / h)) + 1;
  auto point = [&](int i, int j) {
    return Eigen::Vector2d(w.min().x() + i * h, w.min().y() + j * h);
  };
  auto cell = [&](const Eigen::Vector2d& p) {
    return std::pair<int, int>(static_cast<int>(std::lround((p.x() - w.min().x()) / h)),
                               static_cast<int>(std::lround((p.y() - w.min().y()) / h)));
  };
  const auto [ai, aj] = cell(a);
  const auto [bi, bj] = cell(b);
  std::vector<double> dist(static_cast<std::size_t>(nx * ny),
                           std::numeric_limits<double>::infinity());
  using E = std::pair<double, int>;
  std::priority_queue<E, std::vector<E>, std::greater<>> heap;
  const int start = ai * ny + aj;
  dist[static_cast<std::size_t>(start)] = (point(ai, aj) - a).norm();
  heap.push({dist[static_cast<std::size_t>(start)], start});
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > dist[static_cast<std::size_t>(u)]) continue;
    const int i = u / ny, j = u % ny;
    if (i == bi && j == bj) return d + (point(i, j) - b).norm();
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const int k = i + di, l = j + dj;
        if ((di == 0 && dj == 0) || k < 0 || l < 0 || k >= nx || l >= ny) continue;
        const Eigen::Vector2d p = point(k, l);
        if (!free(p) || !free(0.5 * (p + point(i, j)))) continue;
        const double nd = d + (p - point(i, j)).norm();
        if (nd < dist[static_cast<std::size_t>(k * ny + l)]) {
          dist[static_cast<std::size_t>(k * ny + l)] = nd;
          heap.push({nd, k * ny + l});
        }
      }
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

TEST_CASE("shortest_path_lower_bound: open space and one wall, exactly") {
  const PlanarWorld open({-10, -10}, {10, 10}, {});
  CHECK(shortest_path_lower_bound(open, 0.3, {-5, 1}, {4, -2}) ==
        doctest::Approx(std::hypot(9.0, 3.0)));
  // A 1 x 4 wall across the straight line: over one of its corners pairs.
  const PlanarWorld wall({-10, -10}, {10, 10}, {Box{{0, 0}, {1, 4}}});
  CHECK(shortest_path_lower_bound(wall, 0.0, {-5, 0}, {5, 0}) ==
        doctest::Approx(2 * std::hypot(4.5, 2.0) + 1.0));
  // With clearance r the wall grows by r / sqrt(2) on each side.
  const double g = 0.4 / std::sqrt(2.0);
  CHECK(shortest_path_lower_bound(wall, 0.4, {-5, 0}, {5, 0}) ==
        doctest::Approx(2 * std::hypot(4.5 - g, 2.0 + g) + 1.0 + 2 * g));
  // A wall from side to side: no way through.
  const PlanarWorld cut({-10, -10}, {10, 10}, {Box{{0, 0}, {1, 20}}});
  CHECK(std::isinf(shortest_path_lower_bound(cut, 0.1, {-5, 0}, {5, 0})));
  CHECK_THROWS_WITH_AS(shortest_path_lower_bound(open, -1.0, {0, 0}, {1, 1}),
                       "shortest_path_lower_bound: clearance: expected a number >= 0, got -1",
                       std::invalid_argument);
}

TEST_CASE("shortest_path_lower_bound: never above a fine grid search, and close to it") {
  Rng rng(3);
  int compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<Box> boxes;
    for (int k = 0; k < 5; ++k)
      boxes.push_back(Box{{rng.uniform(-6, 6), rng.uniform(-6, 6)},
                          {rng.uniform(0.5, 4), rng.uniform(0.5, 4)}});
    const PlanarWorld w({-8, -8}, {8, 8}, boxes);
    const double r = 0.15;
    const Eigen::Vector2d a(rng.uniform(-7, 7), rng.uniform(-7, 7)),
        b(rng.uniform(-7, 7), rng.uniform(-7, 7));
    const double grid = grid_path(w, r, a, b, 0.05);
    if (std::isinf(grid)) continue;  // a or b not free for the disc, or cut off on the grid
    const double bound = shortest_path_lower_bound(w, r, a, b);
    CAPTURE(trial);
    CHECK(bound <= grid + 1e-9);
    CHECK(bound >= (a - b).norm() - 1e-9);
    CHECK(bound >= 0.85 * grid);  // 8-connected grids run up to 8% long; boxes are few
    ++compared;
  }
  CHECK(compared >= 6);
}

TEST_CASE("min_time_to_travel: inverts the travel bound; plan_duration_lower_bound combines") {
  const Unicycle treaded(UnicycleParams::treaded());
  for (const double d : {0.05, 1.0, 5.74, 20.0}) {
    const double t = min_time_to_travel(treaded, d);
    CHECK(treaded.max_travel_from_rest(t) >= d);
    CHECK(treaded.max_travel_from_rest(t - 1e-6) < d);  // the least such t (bound is stepwise)
  }
  CHECK(min_time_to_travel(treaded, 0.0) == 0.0);
  // Far enough, top speed dominates: about d / v_max plus the time lost speeding up.
  const double far = min_time_to_travel(treaded, 100.0);
  CHECK(far > 100.0 / treaded.max_speed());
  CHECK(far < 100.0 / treaded.max_speed() + 5.0);
  // The goal region's radius comes off the path.
  const PlanarWorld open({-10, -10}, {10, 10}, {});
  const Car car;
  CHECK(plan_duration_lower_bound(car, open, footprint_of(car), {-5, 0}, {5, 0}, 0.5) ==
        doctest::Approx(min_time_to_travel(car, 9.5)));
}
