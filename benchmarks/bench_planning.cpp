// Micro-benchmarks of the planning hot path on Narrow with the treaded vehicle:
//   - raw dynamics steps/s, and steps/s with collision checking (the practical limit for any
//     planner that checks every step);
//   - planner iterations/s and the planner's own dynamics steps/s, with the ratio planner/limit,
//     where the limit is measured in the same process just before.
//
//   build/bin/bench_planning --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "rogue/io/scenario_problem.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/planners/rrt.hpp"
#include "rogue/systems/unicycle.hpp"

using P = rogue::PlanarProblem<rogue::Unicycle>;

namespace {

const P& narrow_problem() {
  static const P p = [] {
    const auto sc = rogue::load_scenario(std::string(ROGUE_SCENARIO_DIR) + "/narrow.yaml");
    return rogue::planar_problem(sc, 0, rogue::Unicycle(rogue::UnicycleParams::treaded()),
                                 {.radius = 0.5});
  }();
  return p;
}

/// Random controls held for 0.1-1 s from random free states, the way the planners propagate;
/// returns steps per second. With `check`, every state is collision-checked.
double propagation_rate(bool check, int segments) {
  const P& p = narrow_problem();
  rogue::Rng rng(1);
  std::uint64_t steps = 0;
  double sink = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < segments; ++i) {
    auto x = p.sample_state(rng);
    const auto u = p.system.sample_control(rng);
    const auto n = rng.uniform_int(1, 10);
    for (std::int64_t k = 0; k < n; ++k) {
      x = p.system.step(x, u, 0.1);
      ++steps;
      if (check && !p.validity.is_valid(x)) break;
    }
    sink += x[0];
  }
  benchmark::DoNotOptimize(sink);
  return static_cast<double>(steps) /
         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The practical limit, measured once per process.
double checked_limit() {
  static const double limit = [] {
    propagation_rate(true, 200000);  // warm up
    return propagation_rate(true, 2000000);
  }();
  return limit;
}

void BM_DynamicsStep(benchmark::State& state) {
  const auto& s = narrow_problem().system;
  auto x = s.from_config({0, 0, 0});
  const rogue::Unicycle::Control u(0.1, 0.05);
  for (auto _ : state) {
    x = s.step(x, u, 0.1);
    benchmark::DoNotOptimize(x);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DynamicsStep);

void BM_StepWithCollisionCheck(benchmark::State& state) {
  const P& p = narrow_problem();
  rogue::Rng rng(2);
  std::vector<rogue::Unicycle::State> starts;
  for (int i = 0; i < 4096; ++i) starts.push_back(p.sample_state(rng));
  const rogue::Unicycle::Control u(0.1, 0.05);
  std::size_t i = 0;
  bool valid = false;
  for (auto _ : state) {
    const auto x = p.system.step(starts[i++ & 4095], u, 0.1);
    valid ^= p.validity.is_valid(x);
  }
  benchmark::DoNotOptimize(valid);
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepWithCollisionCheck);

template <class Planner>
void planner_benchmark(benchmark::State& state, int planner_iterations) {
  const double limit = checked_limit();
  std::uint64_t steps = 0, iterations = 0;
  double seconds = 0;
  for (auto _ : state) {
    Planner planner(narrow_problem(), {}, rogue::RandomExpansion{}, 1);
    const auto t0 = std::chrono::steady_clock::now();
    const auto s = planner.solve({.iterations = static_cast<std::uint64_t>(planner_iterations)});
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    steps += s.stats.dynamics_steps;
    iterations += s.stats.iterations;
  }
  state.counters["iterations_per_s"] = static_cast<double>(iterations) / seconds;
  state.counters["steps_per_s"] = static_cast<double>(steps) / seconds;
  state.counters["limit_steps_per_s"] = limit;
  state.counters["ratio_to_limit"] = static_cast<double>(steps) / seconds / limit;
}

void BM_DirtRandom(benchmark::State& state) {
  planner_benchmark<rogue::Dirt<P>>(state, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_DirtRandom)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_RrtRandom(benchmark::State& state) {
  planner_benchmark<rogue::Rrt<P>>(state, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_RrtRandom)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);

/// Tree insertion: n random states into the KD-tree, one at a time, as the planners insert.
void BM_TreeInsert(benchmark::State& state) {
  rogue::Rng rng(5);
  std::vector<rogue::Unicycle::State> states;
  for (std::int64_t i = 0; i < state.range(0); ++i)
    states.push_back(narrow_problem().sample_state(rng));
  for (auto _ : state) {
    rogue::KdTree<rogue::Unicycle::State, rogue::WeightedMetric<5>> nn(
        narrow_problem().system.state_metric());
    for (const auto& x : states) nn.insert(x);
    benchmark::DoNotOptimize(nn.size());
  }
  state.SetComplexityN(state.range(0));
  state.counters["inserts_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TreeInsert)
    ->RangeMultiplier(10)
    ->Range(1000, 100000)
    ->Complexity(benchmark::oNLogN)
    ->Unit(benchmark::kMillisecond);

/// DIRT's selection on a tree of n nodes: sample a state, find the nodes whose dominance region
/// holds it, pick one, or fall back to the nearest node. Region radii shrink with density as
/// DIRT's do: each is U(0.5, 1.5) times the mean spacing of n points in the 5-D sampling box,
/// except one node in a thousand that keeps a large radius (as the root and frontier nodes do).
/// Two ways to find the regions, in the same process: the KD-tree's region query (containing,
/// each subtree bounded by its largest radius: what Dirt does) and a radius query at the largest
/// radius of all followed by a filter (what Dirt did before).
void dirt_selection(benchmark::State& state, bool region_query) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const P& problem = narrow_problem();
  rogue::Rng rng(9);
  rogue::KdTree<rogue::Unicycle::State, rogue::WeightedMetric<5>> nn(problem.system.state_metric());
  const double spacing = 6.0 * std::pow(static_cast<double>(n), -1.0 / 5.0);
  double max_radius = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t id = nn.insert(problem.sample_state(rng));
    const double r = (i % 1000 == 0 ? 10.0 : 1.0) * spacing * rng.uniform(0.5, 1.5);
    nn.set_reach(id, r);
    max_radius = std::max(max_radius, r);
  }
  std::vector<rogue::Neighbor> found;
  std::vector<std::size_t> holders;
  std::size_t fallbacks = 0, held = 0;
  for (auto _ : state) {
    const auto x = problem.sample_state(rng);
    holders.clear();
    if (region_query) {
      nn.containing(x, found);
      for (const auto& nb : found) holders.push_back(nb.id);
    } else {
      nn.within(x, max_radius, found);
      for (const auto& nb : found)
        if (nb.distance <= nn.reach(nb.id)) holders.push_back(nb.id);
    }
    held += holders.size();
    if (holders.empty()) {
      ++fallbacks;
      benchmark::DoNotOptimize(nn.nearest(x));
    } else {
      benchmark::DoNotOptimize(holders[static_cast<std::size_t>(
          rng.uniform_int(0, static_cast<std::int64_t>(holders.size()) - 1))]);
    }
  }
  state.SetComplexityN(state.range(0));
  const auto iters = static_cast<double>(state.iterations());
  state.counters["fallback_fraction"] = static_cast<double>(fallbacks) / iters;
  state.counters["regions_holding"] = static_cast<double>(held) / iters;
}
void BM_DirtSelection(benchmark::State& state) {
  dirt_selection(state, true);
}
void BM_DirtSelectionByMaxRadius(benchmark::State& state) {
  dirt_selection(state, false);
}
BENCHMARK(BM_DirtSelection)->RangeMultiplier(10)->Range(1000, 100000)->Complexity();
BENCHMARK(BM_DirtSelectionByMaxRadius)->RangeMultiplier(10)->Range(1000, 100000)->Complexity();

}  // namespace
