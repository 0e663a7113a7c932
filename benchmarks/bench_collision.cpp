// Collision checking against the number of obstacles: PlanarWorld::is_free and
// PlanarValidity::is_valid_motion for 10 to 10^6 random boxes at constant density (one box of
// 0.2-2 m a side per 10 m^2 on average, about 12% of the floor covered; the world grows with the
// box count: 10 m to 3.2 km a side), and the time to build the world and to load a scenario file.
// Poses are uniform over the world, the body is the treaded vehicle's 0.9 x 0.6 m rectangle, a
// motion is one 0.1 s integration step (0.1 m and 0.05 rad); the walk variant asks along a path.
// tools/bench_ratios.py prints each family as ratios to its first (10-box) row:
//
//   build/bin/bench_collision --benchmark_format=json > collision.json
//   tools/python.sh tools/bench_ratios.py collision.json
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rogue/base/random.hpp"
#include "rogue/environment/planar_world.hpp"
#include "rogue/io/scenario_reader.hpp"
#include "rogue/io/scenario_writer.hpp"

namespace {

constexpr double kAreaPerBox = 10.0;  // m^2

struct Pose3System {
  using State = Eigen::Vector3d;
  Eigen::Vector3d to_config(const State& x) const { return x; }
};

double side_for(std::size_t n) {
  return std::sqrt(kAreaPerBox * static_cast<double>(n));
}

std::vector<rogue::Box> random_boxes(std::size_t n, std::uint64_t seed = 1) {
  rogue::Rng rng(seed);
  const double side = side_for(n);
  std::vector<rogue::Box> boxes(n);
  for (rogue::Box& b : boxes)
    b = {{rng.uniform(0, side), rng.uniform(0, side)}, {rng.uniform(0.2, 2), rng.uniform(0.2, 2)}};
  return boxes;
}

// Worlds are shared between the benchmarks (a 10^6-box world takes a while to make).
const std::shared_ptr<const rogue::PlanarWorld>& world_of(std::size_t n) {
  static std::map<std::size_t, std::shared_ptr<const rogue::PlanarWorld>> worlds;
  auto& w = worlds[n];
  if (!w)
    w = std::make_shared<const rogue::PlanarWorld>(
        Eigen::Vector2d(0, 0), Eigen::Vector2d::Constant(side_for(n)), random_boxes(n));
  return w;
}

std::vector<Eigen::Vector3d> random_poses(std::size_t n, std::size_t count) {
  rogue::Rng rng(7);
  std::vector<Eigen::Vector3d> poses(count);
  for (auto& p : poses) p = {rng.uniform(0, side_for(n)), rng.uniform(0, side_for(n)), rng.angle()};
  return poses;
}

void BM_is_free(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const rogue::PlanarWorld& world = *world_of(n);
  const auto poses = random_poses(n, 4096);
  const auto body = rogue::Footprint::rectangle(0.9, 0.6);
  std::size_t i = 0, free = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& p = poses[i++ & 4095];
    free += world.is_free(body, {p.x(), p.y(), p.z()}) ? 1 : 0;
  }
  benchmark::DoNotOptimize(free);
  state.counters["free"] =
      benchmark::Counter(static_cast<double>(free), benchmark::Counter::kAvgIterations);
}

// Poses along a random walk (steps of 0.1 m, heading drifting, turned back at the walls): what a
// propagator asks, each check near the last one, so the boxes it reads are mostly in cache.
void BM_is_free_walk(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const rogue::PlanarWorld& world = *world_of(n);
  const double side = side_for(n);
  rogue::Rng rng(3);
  std::vector<Eigen::Vector3d> poses{{0.5 * side, 0.5 * side, 0.0}};
  while (poses.size() < 4096) {
    Eigen::Vector3d p = poses.back();
    p.z() += rng.uniform(-0.2, 0.2);
    p.head<2>() += 0.1 * Eigen::Vector2d(std::cos(p.z()), std::sin(p.z()));
    if (p.x() < 0 || p.y() < 0 || p.x() > side || p.y() > side) p = poses.back(), p.z() += 3.0;
    poses.push_back(p);
  }
  const auto body = rogue::Footprint::rectangle(0.9, 0.6);
  std::size_t i = 0, free = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& p = poses[i++ & 4095];
    free += world.is_free(body, {p.x(), p.y(), p.z()}) ? 1 : 0;
  }
  benchmark::DoNotOptimize(free);
}

void BM_is_valid_motion(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const rogue::PlanarValidity<Pose3System> validity(
      world_of(n), rogue::Footprint::rectangle(0.9, 0.6), Pose3System{});
  const auto starts = random_poses(n, 4096);
  std::vector<Eigen::Vector3d> ends;
  for (const auto& p : starts)
    ends.push_back(p + Eigen::Vector3d(0.1 * std::cos(p.z()), 0.1 * std::sin(p.z()), 0.05));
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 4095;
    valid += validity.is_valid_motion(starts[k], ends[k]) ? 1 : 0;
  }
  benchmark::DoNotOptimize(valid);
}

void BM_build_world(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto boxes = random_boxes(n);
  for (auto _ : state) {
    rogue::PlanarWorld world({0, 0}, Eigen::Vector2d::Constant(side_for(n)), boxes);
    benchmark::DoNotOptimize(world);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void BM_load_scenario(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  rogue::Scenario sc;
  sc.name = "random";
  sc.robot_type = "treaded";
  sc.world = *world_of(n);
  sc.queries = {{Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(2, 2, 0)}};
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("rogue_bench_collision_" + std::to_string(n) + ".yaml");
  rogue::write_scenario(file, sc);
  for (auto _ : state) benchmark::DoNotOptimize(rogue::load_scenario(file.string()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
  std::filesystem::remove(file);
}

}  // namespace

BENCHMARK(BM_is_free)->RangeMultiplier(10)->Range(10, 1000000);
BENCHMARK(BM_is_free_walk)->RangeMultiplier(10)->Range(10, 1000000);
BENCHMARK(BM_is_valid_motion)->RangeMultiplier(10)->Range(10, 1000000);
BENCHMARK(BM_build_world)->RangeMultiplier(10)->Range(10, 1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_load_scenario)->RangeMultiplier(10)->Range(10, 1000000)->Unit(benchmark::kMillisecond);
