// Placeholder while the strut command is written.
#include "commands.hpp"
namespace hydroride::app {
void register_strut_command(CLI::App&) {}
}  // namespace hydroride::app
