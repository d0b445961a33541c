// Placeholder while the simulate command is written.
#include "commands.hpp"
namespace hydroride::app {
void register_simulate_command(CLI::App&) {}
}  // namespace hydroride::app
