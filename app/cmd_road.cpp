// Placeholder while the road command is written.
#include "commands.hpp"
namespace hydroride::app {
void register_road_command(CLI::App&) {}
}  // namespace hydroride::app
