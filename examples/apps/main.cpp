// The `rogue` command-line program: plan queries of a scenario, build roadmaps, train and
// evaluate learned controllers, and the demo (rogue::cli over our robots, program.hpp).
//
//   rogue plan --scenario narrow --system treaded --planner dirt --seed 1 --time 10 --svg out.svg
//   rogue roadmap build --scenario narrow --system treaded --controller learned --out FILE
//   rogue train --system treaded --out examples/controllers/treaded.weights
//   rogue controller eval --system treaded --controller learned
//   rogue demo
//   rogue world generate --kind warehouse --size 200 --seed 1 --queries 4 --out site.yaml
//
// rogue::cli::run<Robots, RoadmapBuild>(argc, argv) is the whole program in one call; here its
// commands are added one by one from the units that compile them (commands.hpp), in its order.
#include "commands.hpp"
#include "rogue/cli/app.hpp"

int main(int argc, char** argv) {
  namespace ex = rogue::examples;
  CLI::App app;
  rogue::cli::setup_app(app);
  rogue::cli::Commands commands;
  for (auto add : {ex::add_plan_command, ex::add_check_command, ex::add_bound_command,
                   ex::add_demo_command, ex::add_roadmap_command, ex::add_train_command,
                   ex::add_baseline_command, ex::add_controller_command, ex::add_bench_command,
                   ex::add_naive_command, ex::add_world_command})
    add(app, commands);
  return rogue::cli::parse_and_run(app, commands, argc, argv);
}
