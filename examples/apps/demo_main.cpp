// `rogue-demo`: `rogue demo` alone, for the paper's treaded vehicle: what the Quick start's first
// command builds (a third of the whole program's compile time: the treaded robot's planners and
// roadmap, the unicycle's improver parts; CMakeLists.txt). Its options are `rogue demo`'s, and
// so is its output, byte for byte (tests: demo_program).
//
//   rogue-demo                        # = rogue demo
//   rogue-demo --seeds 1 --time 1     # = rogue demo --seeds 1 --time 1
#include <vector>

#include "program.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  rogue::cli::setup_app(app);
  app.description("rogue-demo: `rogue demo` for the treaded vehicle (the whole program: rogue)");
  rogue::cli::Commands commands;
  rogue::cli::add_demo<rogue::cli::RobotList<rogue::examples::Treaded>>(app, commands);
  std::vector<char*> args(argv, argv + argc);
  char demo[] = "demo";
  args.insert(args.begin() + 1, demo);
  return rogue::cli::parse_and_run(app, commands, static_cast<int>(args.size()), args.data());
}
