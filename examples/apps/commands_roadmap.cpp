// check, bound, roadmap, naive and world for our robots (program.hpp); check's body, which
// brings every Dynobench model, here only (rogue/cli/commands/check_body.hpp).
#include "commands.hpp"
#include "program.hpp"
#include "rogue/cli/commands/check_body.hpp"

namespace rogue::examples {

void add_check_command(CLI::App& app, cli::Commands& commands) {
  cli::add_check<Robots>(app, commands);
}
void add_bound_command(CLI::App& app, cli::Commands& commands) {
  cli::add_bound<Robots>(app, commands);
}
void add_roadmap_command(CLI::App& app, cli::Commands& commands) {
  cli::add_roadmap<Robots, RoadmapBuild>(app, commands);
}
void add_naive_command(CLI::App& app, cli::Commands& commands) {
  cli::add_naive<Robots>(app, commands);
}
void add_world_command(CLI::App& app, cli::Commands& commands) {
  cli::add_world<Robots>(app, commands);
}

}  // namespace rogue::examples
