// `hydroride params`: every parameter a truck or study file can set, printed from the
// parameter tables (core/include/hydroride/parameter_tables.hpp), so the list cannot fall
// behind the loader.
#include <iostream>

#include "commands.hpp"
#include "hydroride/parameter_tables.hpp"

namespace hydroride::app {

void register_params_command(CLI::App& app, cluster::CellExecutor& /*executor: evaluates nothing*/) {
  auto* command = app.add_subcommand(
      "params", "List every strut, truck, axle, load-case and controller parameter: unit, default, bounds, meaning");
  command->callback([] { std::cout << parameter_reference(); });
}

}  // namespace hydroride::app
