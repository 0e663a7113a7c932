// Loading a roadmap file against its size (issue 37): the synthetic grid roadmaps of
// bench_roadmap (20 out-edges a milestone) of 10^4 to 10^6 milestones, saved once (so read from
// the page cache, as a roadmap used again is):
//   - ReadFile: the version-5 file's bytes copied from the page cache into a buffer touched
//     before (pread): the page cache's bandwidth, the baseline of the others;
//   - MapRoadmap: map_roadmap of the version-5 file (mmap, the header's checks, one streaming pass
//     over the arrays, the index checked against the milestones): what `rogue plan` does now;
//   - LoadRoadmap: load_roadmap of the version-3 file (read, every check, the CSR graph with its
//     in-edges and the KD-tree): what `rogue plan` did before;
//   - MapRoadmapThenGraph: map_roadmap, then roadmap_from_rows (a Boost Roadmap from it);
//   - KdTreeOverMilestones: a KdTree built over the mapped milestones (what a mapped roadmap
//     would cost on load without its stored index); FlatKdTreeBuild: the stored index's build
//     (at save time); NearestKdTree / NearestFlatKdTree: one nearest-milestone query on each.
//
//   build/bin/bench_roadmap_file --benchmark_counters_tabular=true
//
// The files live only as long as the process: each is opened and unlinked as soon as it is
// written, and read back through /proc/self/fd/N, so nothing is left behind however the run ends.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "rogue/nn/flat_kd_tree.hpp"
#include "rogue/nn/kd_tree.hpp"
#include "rogue/roadmap/mapped_roadmap.hpp"
#include "rogue/roadmap/roadmap_io.hpp"
#include "synthetic_roadmap.hpp"

namespace {

using rogue::bench::Config;
using rogue::bench::synthetic;
namespace fs = std::filesystem;

const auto kMetric = rogue::se2_metric(1.0, 0.5);

/// The synthetic roadmap of n milestones saved in format 3 (mapped = false) or 5, once per run,
/// as an unlinked file: its path is /proc/self/fd/N.
const fs::path& saved(std::size_t n, bool mapped) {
  static std::map<std::pair<std::size_t, bool>, fs::path> files;
  fs::path& p = files[{n, mapped}];
  if (!p.empty()) return p;
  const fs::path real =
      fs::temp_directory_path() / ("rogue_bench_roadmap_file_" + std::to_string(getpid()) + "_" +
                                   std::to_string(n) + (mapped ? ".v5" : ".v3") + ".roadmap");
  if (mapped)
    rogue::save_mapped_roadmap(real, synthetic(n));
  else
    rogue::save_roadmap(real, synthetic(n));
  const int fd = open(real.c_str(), O_RDONLY | O_CLOEXEC);
  fs::remove(real);  // gone from the directory now; the data lives while the descriptor does
  if (fd < 0) throw std::runtime_error("bench_roadmap_file: cannot reopen " + real.string());
  p = "/proc/self/fd/" + std::to_string(fd);
  return p;
}

void report(benchmark::State& state, const fs::path& p) {
  const auto bytes = static_cast<std::int64_t>(fs::file_size(p));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * bytes);
  state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
}

void BM_ReadFile(benchmark::State& state) {
  const fs::path& p = saved(static_cast<std::size_t>(state.range(0)), true);
  // Into one buffer, touched before: the page cache's copy bandwidth, without the page faults of
  // fresh memory (which read_file_bytes pays, and a mapping does not).
  std::vector<char> buffer(fs::file_size(p), 1);
  const int fd = open(p.c_str(), O_RDONLY | O_CLOEXEC);
  for (auto _ : state) {
    std::size_t done = 0;
    while (done < buffer.size()) {
      const ssize_t got =
          pread(fd, buffer.data() + done, buffer.size() - done, static_cast<off_t>(done));
      if (got <= 0) break;
      done += static_cast<std::size_t>(got);
    }
    benchmark::DoNotOptimize(buffer.data());
  }
  close(fd);
  report(state, p);
}

void BM_MapRoadmap(benchmark::State& state) {
  const fs::path& p = saved(static_cast<std::size_t>(state.range(0)), true);
  for (auto _ : state) {
    const auto r = rogue::map_roadmap<Config>(p, {}, kMetric);
    benchmark::DoNotOptimize(r.num_edges());
  }
  report(state, p);
}

void BM_LoadRoadmap(benchmark::State& state) {
  const fs::path& p = saved(static_cast<std::size_t>(state.range(0)), false);
  for (auto _ : state) {
    const auto r = rogue::load_roadmap<Config>(p, {}, kMetric);
    benchmark::DoNotOptimize(r.num_edges());
  }
  report(state, p);
}

void BM_MapRoadmapThenGraph(benchmark::State& state) {
  const fs::path& p = saved(static_cast<std::size_t>(state.range(0)), true);
  for (auto _ : state) {
    const auto mapped = rogue::map_roadmap<Config>(p, {}, kMetric);
    const auto r = rogue::roadmap_from_rows(mapped, kMetric);
    benchmark::DoNotOptimize(r.num_edges());
  }
  report(state, p);
}

const rogue::MappedRoadmap<Config>& mapped(std::size_t n) {
  static std::map<std::size_t, rogue::MappedRoadmap<Config>> maps;
  if (auto it = maps.find(n); it != maps.end()) return it->second;
  return maps.emplace(n, rogue::map_roadmap<Config>(saved(n, true), {}, kMetric)).first->second;
}

void BM_KdTreeOverMilestones(benchmark::State& state) {
  const auto& m = mapped(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    rogue::KdTree<Config, rogue::WeightedMetric<3>> tree(kMetric);
    tree.reserve(m.num_milestones());
    for (std::size_t v = 0; v < m.num_milestones(); ++v) tree.insert(m.milestone(v));
    benchmark::DoNotOptimize(tree.size());
  }
}

void BM_FlatKdTreeBuild(benchmark::State& state) {
  const auto& m = mapped(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    const auto a = rogue::build_flat_kd_tree(
        m.num_milestones(), [&](std::size_t v) { return m.milestone(v); }, kMetric);
    benchmark::DoNotOptimize(a.ids.data());
  }
}

/// Queries near the roadmap's milestones, with random headings.
std::vector<Config> queries(std::size_t n) {
  std::mt19937_64 rng(7);
  const double side = std::ceil(std::sqrt(static_cast<double>(n)));
  std::uniform_real_distribution<double> x(0, side), theta(-M_PI, M_PI);
  std::vector<Config> qs(4096);
  for (auto& q : qs)
    q = Config(x(rng), x(rng) * (static_cast<double>(n) / side / side), theta(rng));
  return qs;
}

void BM_NearestKdTree(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& r = synthetic(n);  // a Roadmap's KdTree
  const auto qs = queries(n);
  std::size_t i = 0, sink = 0;
  for (auto _ : state) sink += r.nearest_milestone(qs[i++ & 4095])->id;
  benchmark::DoNotOptimize(sink);
}

void BM_NearestFlatKdTree(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& m = mapped(n);
  const auto qs = queries(n);
  std::size_t i = 0, sink = 0;
  for (auto _ : state) sink += m.nearest_milestone(qs[i++ & 4095])->id;
  benchmark::DoNotOptimize(sink);
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(10000)
      ->Arg(100000)
      ->Arg(400000)
      ->Arg(1000000)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}
void index_sizes(benchmark::internal::Benchmark* b) {
  b->Arg(110000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK(BM_ReadFile)->Apply(sizes);
BENCHMARK(BM_MapRoadmap)->Apply(sizes);
BENCHMARK(BM_LoadRoadmap)->Apply(sizes);
BENCHMARK(BM_MapRoadmapThenGraph)->Apply(sizes);
BENCHMARK(BM_KdTreeOverMilestones)->Apply(index_sizes);
BENCHMARK(BM_FlatKdTreeBuild)->Apply(index_sizes);
BENCHMARK(BM_NearestKdTree)->Arg(110000)->Arg(1000000);
BENCHMARK(BM_NearestFlatKdTree)->Arg(110000)->Arg(1000000);

}  // namespace
