// Nearest-neighbour structures: rogue::KdTree against rogue::LinearScan and nanoflann's
// incremental index (KDTreeSingleIndexDynamicAdaptor, the pre-1.5 API of Debian's 1.4.3).
//
// nanoflann runs only on plain Euclidean points: its SO2 adaptor is not usable for a wrapped
// heading (see docs/nearest_neighbors.md). Every structure sees the same points and queries,
// drawn uniformly from the unit cube, except the grid case, whose points arrive in grid order as
// roadmap milestones do. Results of the docs come from
//   build/bin/bench_nearest_neighbors --benchmark_filter=...
// Counters: `per_op` is seconds per insert, query or insert+query step; `found` the mean number
// of points a radius query returns.

#include <benchmark/benchmark.h>

// nanoflann 1.4.3 copies trees whose root_bbox is still unset when it makes its empty forest;
// GCC's -Wmaybe-uninitialized reports that from the inlined code despite the system header.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <nanoflann.hpp>
#pragma GCC diagnostic pop

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "rogue/base/random.hpp"
#include "rogue/concepts/nearest_neighbors.hpp"
#include "rogue/nn/kd_tree.hpp"
#include "rogue/nn/linear_scan.hpp"
#include "rogue/spaces/weighted_metric.hpp"

namespace {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

/// nanoflann's incremental index behind the NearestNeighbors interface used below.
template <int D>
class Nanoflann {
 public:
  static constexpr int dimension = D;
  using Point = Vec<D>;

  explicit Nanoflann(std::size_t max_points = 1000000)
      : index_(std::make_unique<Index>(D, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(10),
                                       max_points)) {}

  std::size_t insert(const Point& p) {
    cloud_.points.push_back(p);
    const auto id = static_cast<std::uint32_t>(cloud_.points.size() - 1);
    index_->addPoints(id, id);
    return id;
  }
  std::optional<rogue::Neighbor> nearest(const Point& q) const {
    std::uint32_t id = 0;
    double sq = 0.0;
    nanoflann::KNNResultSet<double, std::uint32_t> result(1);
    result.init(&id, &sq);
    index_->findNeighbors(result, q.data(), nanoflann::SearchParams());
    if (result.size() == 0) return std::nullopt;
    return rogue::Neighbor{id, std::sqrt(sq)};
  }
  void k_nearest(const Point& q, std::size_t k, std::vector<rogue::Neighbor>& out) const {
    ids_.resize(k);
    squares_.resize(k);
    nanoflann::KNNResultSet<double, std::uint32_t> result(k);
    result.init(ids_.data(), squares_.data());
    index_->findNeighbors(result, q.data(), nanoflann::SearchParams());
    out.clear();
    for (std::size_t i = 0; i < result.size(); ++i)
      out.push_back(rogue::Neighbor{ids_[i], std::sqrt(squares_[i])});
  }
  void within(const Point& q, double r, std::vector<rogue::Neighbor>& out) const {
    nanoflann::RadiusResultSet<double, std::uint32_t> result(r * r, found_);
    index_->findNeighbors(result, q.data(), nanoflann::SearchParams());
    out.clear();
    for (const auto& [id, sq] : found_) out.push_back(rogue::Neighbor{id, std::sqrt(sq)});
  }

 private:
  struct Cloud {
    std::vector<Point> points;
    std::size_t kdtree_get_point_count() const { return points.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t d) const {
      return points[i][static_cast<Eigen::Index>(d)];
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Index =
      nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud,
                                                 D, std::uint32_t>;

  Cloud cloud_;  // declared before index_: the index keeps a reference to it
  std::unique_ptr<Index> index_;
  mutable std::vector<std::pair<std::uint32_t, double>> found_;
  mutable std::vector<std::uint32_t> ids_;
  mutable std::vector<double> squares_;
};

/// SE(2) with heading weight 0.3, as its own type: EuclideanMetric<3> is also a WeightedMetric<3>,
/// and the benchmark names and point sampling go by type.
struct Se2Metric : rogue::WeightedMetric<3> {
  Se2Metric() : rogue::WeightedMetric<3>(rogue::se2_metric(1.0, 0.3)) {}
};

using KdTree3 = rogue::KdTree<Vec<3>, rogue::EuclideanMetric<3>>;
using KdTree5 = rogue::KdTree<Vec<5>, rogue::EuclideanMetric<5>>;
using LinearScan3 = rogue::LinearScan<Vec<3>, rogue::EuclideanMetric<3>>;
using LinearScan5 = rogue::LinearScan<Vec<5>, rogue::EuclideanMetric<5>>;
using Nanoflann3 = Nanoflann<3>;
using Nanoflann5 = Nanoflann<5>;
using KdTreeSE2 = rogue::KdTree<Vec<3>, Se2Metric>;
using LinearScanSE2 = rogue::LinearScan<Vec<3>, Se2Metric>;

template <class S>
struct Traits;
template <class P, class M>
struct Traits<rogue::KdTree<P, M>> {
  using Point = P;
  static constexpr bool se2 = std::is_same_v<M, Se2Metric>;
};
template <class P, class M>
struct Traits<rogue::LinearScan<P, M>> {
  using Point = P;
  static constexpr bool se2 = std::is_same_v<M, Se2Metric>;
};
template <int D>
struct Traits<Nanoflann<D>> {
  using Point = Vec<D>;
  static constexpr bool se2 = false;
};
template <class S>
using PointOf = typename Traits<S>::Point;

/// Uniform points in the unit cube (headings in [-pi, pi) for SE(2)), cached per (n, seed).
template <class S>
const std::vector<PointOf<S>>& points(std::size_t n, std::uint64_t seed) {
  static std::map<std::pair<std::size_t, std::uint64_t>, std::vector<PointOf<S>>> cache;
  auto& v = cache[{n, seed}];
  if (v.empty()) {
    rogue::Rng rng(seed);
    v.resize(n);
    for (auto& p : v) {
      for (Eigen::Index i = 0; i < p.size(); ++i) p[i] = rng.uniform01();
      if constexpr (Traits<S>::se2) p[2] = rng.angle();
    }
  }
  return v;
}

// Nanoflann is neither copyable nor movable, so every structure lives behind a unique_ptr.
template <class S>
std::unique_ptr<S> new_structure() {
  return std::make_unique<S>();
}

constexpr std::size_t query_count = 4096;

void per_op(benchmark::State& state, std::size_t ops_per_iteration) {
  state.counters["per_op"] = benchmark::Counter(
      static_cast<double>(ops_per_iteration) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// Insert N points into an empty structure.
template <class S>
void BM_Build(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& pts = points<S>(n, 1);
  for (auto _ : state) {
    auto s = new_structure<S>();
    for (const auto& p : pts) s->insert(p);
    benchmark::DoNotOptimize(s.get());
  }
  per_op(state, n);
}

/// Nearest queries into a structure of N points built beforehand.
template <class S>
void BM_Nearest(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  auto s = new_structure<S>();
  for (const auto& p : points<S>(n, 1)) s->insert(p);
  const auto& queries = points<S>(query_count, 2);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s->nearest(queries[i]));
    i = (i + 1) % query_count;
  }
  per_op(state, 1);
}

/// The planner's pattern: insert a point, then ask for the nearest to a fresh sample; N steps
/// from empty.
template <class S>
void BM_Interleaved(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& pts = points<S>(n, 1);
  const auto& queries = points<S>(n, 2);
  for (auto _ : state) {
    auto s = new_structure<S>();
    for (std::size_t i = 0; i < n; ++i) {
      s->insert(pts[i]);
      benchmark::DoNotOptimize(s->nearest(queries[i]));
    }
  }
  per_op(state, n);
}

/// Radius queries into N points, with the radius chosen so that about 20 points answer.
template <class S>
void BM_Radius(benchmark::State& state) {
  constexpr int D = static_cast<int>(PointOf<S>::RowsAtCompileTime);
  const auto n = static_cast<std::size_t>(state.range(0));
  auto s = new_structure<S>();
  for (const auto& p : points<S>(n, 1)) s->insert(p);
  const auto& queries = points<S>(query_count, 2);
  // Volume of the unit D-ball is pi^(D/2) / Gamma(D/2 + 1).
  const double unit_ball = std::pow(std::numbers::pi, D / 2.0) / std::tgamma(D / 2.0 + 1.0);
  const double r = std::pow(20.0 / static_cast<double>(n) / unit_ball, 1.0 / D);
  std::vector<rogue::Neighbor> out;
  std::size_t i = 0, found = 0;
  for (auto _ : state) {
    s->within(queries[i], r, out);
    found += out.size();
    benchmark::DoNotOptimize(out.data());
    i = (i + 1) % query_count;
  }
  per_op(state, 1);
  state.counters["found"] =
      benchmark::Counter(static_cast<double>(found), benchmark::Counter::kAvgIterations);
}

/// Milestones on an x-y-heading lattice in grid order (x slowest, then y, then heading), the
/// input that degenerates a naive incremental KD-tree.
std::vector<Vec<3>> grid_milestones(std::size_t side) {
  std::vector<Vec<3>> pts;
  for (std::size_t x = 0; x < side; ++x)
    for (std::size_t y = 0; y < side; ++y)
      for (std::size_t h = 0; h < 8; ++h)
        pts.emplace_back(static_cast<double>(x) / static_cast<double>(side),
                         static_cast<double>(y) / static_cast<double>(side),
                         static_cast<double>(h) / 8.0);
  return pts;
}

/// The roadmap's pattern: insert each grid milestone, then find its 8 nearest earlier milestones
/// to connect to.
template <class S>
void BM_RoadmapGrid(benchmark::State& state) {
  const auto pts = grid_milestones(static_cast<std::size_t>(state.range(0)));
  std::vector<rogue::Neighbor> out;
  for (auto _ : state) {
    auto s = new_structure<S>();
    for (const auto& p : pts) {
      s->insert(p);
      s->k_nearest(p, 8, out);
      benchmark::DoNotOptimize(out.data());
    }
  }
  per_op(state, pts.size());
  state.counters["points"] = static_cast<double>(pts.size());
}

/// Grid milestones again, but each insert is followed by a nearest query for a uniform sample:
/// most samples lie beyond the frontier of the grid built so far, where many cells tie.
template <class S>
void BM_InterleavedGrid(benchmark::State& state) {
  const auto pts = grid_milestones(static_cast<std::size_t>(state.range(0)));
  const auto& queries = points<S>(pts.size(), 2);
  for (auto _ : state) {
    auto s = new_structure<S>();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      s->insert(pts[i]);
      benchmark::DoNotOptimize(s->nearest(queries[i]));
    }
  }
  per_op(state, pts.size());
  state.counters["points"] = static_cast<double>(pts.size());
}

constexpr std::int64_t small = 1000, large = 100000;

#define ROGUE_NN_BENCH(kind, type, lo, hi) \
  BENCHMARK_TEMPLATE(kind, type)->RangeMultiplier(10)->Range(lo, hi)->Unit(benchmark::kMicrosecond)

ROGUE_NN_BENCH(BM_Build, KdTree3, small, large);
ROGUE_NN_BENCH(BM_Build, Nanoflann3, small, large);
ROGUE_NN_BENCH(BM_Build, KdTree5, small, large);
ROGUE_NN_BENCH(BM_Build, Nanoflann5, small, large);

ROGUE_NN_BENCH(BM_Nearest, KdTree3, small, large);
ROGUE_NN_BENCH(BM_Nearest, Nanoflann3, small, large);
ROGUE_NN_BENCH(BM_Nearest, LinearScan3, small, large);
ROGUE_NN_BENCH(BM_Nearest, KdTree5, small, large);
ROGUE_NN_BENCH(BM_Nearest, Nanoflann5, small, large);
ROGUE_NN_BENCH(BM_Nearest, LinearScan5, small, large);
ROGUE_NN_BENCH(BM_Nearest, KdTreeSE2, small, large);
ROGUE_NN_BENCH(BM_Nearest, LinearScanSE2, small, large);

// LinearScan stops at 10^4: interleaved, it costs N^2 / 2 distance evaluations per iteration.
ROGUE_NN_BENCH(BM_Interleaved, KdTree3, small, large);
ROGUE_NN_BENCH(BM_Interleaved, Nanoflann3, small, large);
ROGUE_NN_BENCH(BM_Interleaved, LinearScan3, small, 10000);
ROGUE_NN_BENCH(BM_Interleaved, KdTree5, small, large);
ROGUE_NN_BENCH(BM_Interleaved, Nanoflann5, small, large);
ROGUE_NN_BENCH(BM_Interleaved, LinearScan5, small, 10000);
ROGUE_NN_BENCH(BM_Interleaved, KdTreeSE2, small, large);
ROGUE_NN_BENCH(BM_Interleaved, LinearScanSE2, small, 10000);

ROGUE_NN_BENCH(BM_Radius, KdTree3, small, large);
ROGUE_NN_BENCH(BM_Radius, Nanoflann3, small, large);
ROGUE_NN_BENCH(BM_Radius, LinearScan3, small, large);
ROGUE_NN_BENCH(BM_Radius, KdTree5, small, large);
ROGUE_NN_BENCH(BM_Radius, Nanoflann5, small, large);
ROGUE_NN_BENCH(BM_Radius, LinearScan5, small, large);

// Grid sides 12, 36, 112: 1152, 10368 and 100352 milestones.
BENCHMARK_TEMPLATE(BM_RoadmapGrid, KdTree3)
    ->Arg(12)
    ->Arg(36)
    ->Arg(112)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RoadmapGrid, Nanoflann3)
    ->Arg(12)
    ->Arg(36)
    ->Arg(112)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_InterleavedGrid, KdTree3)
    ->Arg(12)
    ->Arg(36)
    ->Arg(112)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_InterleavedGrid, Nanoflann3)
    ->Arg(12)
    ->Arg(36)
    ->Arg(112)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
