// plan, demo and bench for our robots (program.hpp; their per-robot bodies are compiled elsewhere).
#include "commands.hpp"
#include "program.hpp"

namespace rogue::examples {

void add_plan_command(CLI::App& app, cli::Commands& commands) {
  cli::add_plan<Robots>(app, commands);
}
void add_demo_command(CLI::App& app, cli::Commands& commands) {
  cli::add_demo<Robots>(app, commands);
}
void add_bench_command(CLI::App& app, cli::Commands& commands) {
  cli::add_bench<Robots>(app, commands);
}

}  // namespace rogue::examples
