// train, baseline and controller for our robots (program.hpp).
#include "commands.hpp"
#include "program.hpp"

namespace rogue::examples {

void add_train_command(CLI::App& app, cli::Commands& commands) {
  cli::add_train<Robots>(app, commands);
}
void add_baseline_command(CLI::App& app, cli::Commands& commands) {
  cli::add_baseline<Robots>(app, commands);
}
void add_controller_command(CLI::App& app, cli::Commands& commands) {
  cli::add_controller<Robots>(app, commands);
}

}  // namespace rogue::examples
