// A query's preparation and first plan on a real site (issue 37), in one process: on the loaded
// Roadmap (Boost's CSR graph and a KdTree, built from the file) with the eager and the lazy
// wavefront, and on the mapped one (MappedRoadmap: the version-5 file's arrays where they lie)
// with the lazy wavefront, the program's way now. DIRT-RoGuE (RogueTree, the treaded vehicle and
// the pose-reaching controller the program builds with) from its construction (connection,
// wavefront, the root's guidance) to its first plan, capped at 200 000 iterations. Far queries are
// the scenario's own (far apart by construction); a near query keeps a query's goal and starts at
// the first roadmap milestone (in id order) whose cost-to-go is 10 to 15 s. Counters: prep_ms (the
// query's own preparation record), settled (milestones the wavefront settled by the first plan),
// solved; and once per site, load_ms: load_roadmap (a Boost Roadmap, what planning on it needs)
// and map_roadmap (a mapped one) of the roadmap file. Sites are given as SCENARIO:ROADMAP pairs
// (made by `rogue world generate` and `rogue roadmap build`; a roadmap of format 5, which both
// read):
//
//   build/bin/bench_site_query --benchmark_counters_tabular=true
//       out/sites/warehouse_200.yaml:out/sites/dense_200.roadmap ...
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/io/scenario_problem.hpp"
#include "rogue/roadmap/mapped_roadmap.hpp"
#include "rogue/roadmap/roadmap_io.hpp"
#include "rogue/rogue_tree.hpp"
#include "rogue/systems/unicycle.hpp"

namespace {

using Config = Eigen::Vector3d;
using P = rogue::PlanarProblem<rogue::Unicycle>;
using Pose = rogue::PoseReaching<rogue::Unicycle>;

using Mapped = rogue::MappedRoadmap<Config>;

struct Site {
  rogue::Scenario scenario;
  std::shared_ptr<const rogue::Roadmap<Config>> roadmap;
  std::shared_ptr<const Mapped> mapped;
  double load_seconds = 0, map_seconds = 0;
  rogue::RogueTreeParams params;  ///< the connection the roadmap was built with
};

enum class Kind { loaded_eager, loaded_lazy, mapped_lazy };

double recorded(const rogue::Fingerprint& fp, const char* key, double fallback) {
  const std::string* v = fp.find(key);
  return v ? std::stod(*v) : fallback;
}

/// Query q of the site (far), or its near variant.
P problem_of(const Site& site, std::size_t q, bool near) {
  const rogue::Unicycle sys(rogue::UnicycleParams::treaded());
  P p = rogue::planar_problem(site.scenario, q, sys, {.radius = 0.5});
  if (!near) return p;
  const rogue::Roadmap<Config>& r = *site.roadmap;
  const rogue::Wavefront w = rogue::compute_wavefront(r, r.nearest_milestone(p.goal)->id);
  for (std::size_t v = 0; v < r.num_milestones(); ++v)
    if (w.cost_to_go[v] >= 10 && w.cost_to_go[v] <= 15) {
      p.start = sys.from_config(r.milestone(v));
      break;
    }
  return p;
}

template <class Tree, class Map>
void first_plan(benchmark::State& state, const P& p, const std::shared_ptr<const Map>& roadmap,
                const rogue::RogueTreeParams& params, double& prep, double& solved,
                std::size_t& settled) {
  for (auto _ : state) {
    Tree tree(p, Pose(p.system), roadmap, params, 1);
    const auto s = tree.solve({.iterations = 200000, .stop_at_first_solution = true});
    prep = tree.query().seconds;
    settled = tree.query().wavefront.settled_count();
    solved = s.solved;
  }
}

void run(benchmark::State& state, const Site* site, std::size_t q, bool near, Kind kind) {
  const P p = problem_of(*site, q, near);
  rogue::RogueTreeParams params = site->params;
  params.dirt.front_share = 0.5;
  params.wavefront =
      kind == Kind::loaded_eager ? rogue::WavefrontMode::eager : rogue::WavefrontMode::lazy;
  double prep = 0, solved = 0;
  std::size_t settled = 0;
  if (kind == Kind::mapped_lazy)
    first_plan<rogue::RogueTree<P, Pose, rogue::roadmap_type<Mapped>>>(
        state, p, site->mapped, params, prep, solved, settled);
  else
    first_plan<rogue::RogueTree<P, Pose>>(state, p, site->roadmap, params, prep, solved, settled);
  state.counters["load_ms"] =
      1e3 * (kind == Kind::mapped_lazy ? site->map_seconds : site->load_seconds);
  state.counters["prep_ms"] = prep * 1e3;
  state.counters["settled"] = static_cast<double>(settled);
  state.counters["milestones"] = static_cast<double>(site->roadmap->num_milestones());
  state.counters["solved"] = solved;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::vector<std::unique_ptr<Site>> sites;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto colon = arg.find(':');
    if (colon == std::string::npos) {
      std::fprintf(stderr, "bench_site_query: expected SCENARIO:ROADMAP, got %s\n", argv[i]);
      return 2;
    }
    auto site = std::make_unique<Site>();
    site->scenario = rogue::load_scenario(arg.substr(0, colon));
    const std::string file = arg.substr(colon + 1);
    const auto t0 = std::chrono::steady_clock::now();
    site->roadmap = std::make_shared<const rogue::Roadmap<Config>>(
        rogue::load_roadmap<Config>(file, {}, rogue::se2_metric(1.0, 0.5)));
    const auto t1 = std::chrono::steady_clock::now();
    site->mapped = std::make_shared<const Mapped>(
        rogue::map_roadmap<Config>(file, {}, rogue::se2_metric(1.0, 0.5)));
    const auto t2 = std::chrono::steady_clock::now();
    site->load_seconds = std::chrono::duration<double>(t1 - t0).count();
    site->map_seconds = std::chrono::duration<double>(t2 - t1).count();
    const rogue::Fingerprint& fp = site->roadmap->fingerprint();
    auto& rollout = site->params.connection.rollout;
    rollout.goal_radius = recorded(fp, "eps", rollout.goal_radius);
    rollout.max_duration = recorded(fp, "T_max", rollout.max_duration);
    rollout.control_period = recorded(fp, "control_period", rollout.control_period);
    for (std::size_t q = 0; q < site->scenario.queries.size(); ++q)
      for (const bool near : {true, false})
        for (const Kind kind : {Kind::loaded_eager, Kind::loaded_lazy, Kind::mapped_lazy})
          benchmark::RegisterBenchmark(
              (site->scenario.name + "/q" + std::to_string(q) + (near ? "/near" : "/far") +
               (kind == Kind::loaded_eager  ? "/loaded_eager"
                : kind == Kind::loaded_lazy ? "/loaded_lazy"
                                            : "/mapped_lazy"))
                  .c_str(),
              run, site.get(), q, near, kind)
              ->Unit(benchmark::kMillisecond)
              ->Iterations(3)
              ->UseRealTime();
    sites.push_back(std::move(site));
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
