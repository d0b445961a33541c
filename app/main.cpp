// hydroride: design the semi-active hydro-pneumatic suspension of a mining truck.
// Every error a user can cause ends here as one line on stderr and a non-zero exit.
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "hydroride/cluster/launch.hpp"
#include "hydroride/input_error.hpp"

namespace {

int run_command_line(int argc, char** argv) {
  CLI::App app{
      "hydroride: simulate, tune and fit the semi-active hydro-pneumatic suspension of a\n"
      "mining truck (7-DOF truck, van der Waals struts, ISO 8608 roads, skyhook control).\n"
      "SI units throughout; pressures are absolute. `hydroride <command> --help` explains\n"
      "each command."};
  app.require_subcommand(1);
  hydroride::app::register_strut_command(app);
  hydroride::app::register_road_command(app);
  hydroride::app::register_simulate_command(app);
  hydroride::app::register_optimize_command(app);
  hydroride::app::register_pareto_command(app);
  hydroride::app::register_fit_command(app);
  hydroride::app::register_bench_data_command(app);
  hydroride::app::register_modes_command(app);
  hydroride::app::register_bench_command(app);
  hydroride::app::register_rainflow_command(app);
  hydroride::app::register_sensitivity_command(app);
  hydroride::app::register_uncertainty_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const hydroride::InputError& error) {
    std::cerr << "hydroride: error: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "hydroride: internal error: " << error.what() << "\n";
    return 3;
  }
  return 0;
}

}  // namespace

// Under mpirun the command runs on rank 0 and the other ranks serve its evaluations.
int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which the writers
  // report naming the file, instead of killing the process with no word.
  std::signal(SIGXFSZ, SIG_IGN);
  return hydroride::cluster::run_main(argc, argv, run_command_line);
}
