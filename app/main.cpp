// hydroride: design the semi-active hydro-pneumatic suspension of a mining truck.
// Every error a user can cause ends here as one line on stderr and exit code 2; a fault
// of the program's own is exit code 3; help and --version exit 0 (docs/commands.md).
#include <csignal>
#include <cstdio>
#include <exception>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "hydroride/cluster/launch.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/studies/version.hpp"
#include "hydroride/kernel_path.hpp"

namespace {

// Every command with its line in `hydroride --help` (one line each, as git and cargo
// list theirs; the paragraphs are in `hydroride <command> --help`), in that order.
struct Command {
  const char* name;
  const char* summary;
  hydroride::app::RegisterCommand add;
};
const Command kCommands[] = {
    {"strut", "Curves of one axle's strut (CSV) and the static state of every load case",
     hydroride::app::register_strut_command},
    {"road", "An ISO 8608 random road or the long-slope bump as a CSV profile", hydroride::app::register_road_command},
    {"simulate", "Run every controller of a study on every scenario and compare them",
     hydroride::app::register_simulate_command},
    {"optimize", "Search a study's design space for its best design (NLopt), resumable",
     hydroride::app::register_optimize_command},
    {"pareto", "The Pareto front of 2 or 3 objectives, with its NSGA-II peer, resumable",
     hydroride::app::register_pareto_command},
    {"fit", "Fit one axle's damper coefficients to bench data (Ceres)", hydroride::app::register_fit_command},
    {"bench-data", "Synthetic damper bench data from a strut model, as `fit` reads it",
     hydroride::app::register_bench_data_command},
    {"modes", "Modes, frequency responses and spectral RMS of the linearised truck",
     hydroride::app::register_modes_command},
    {"bench", "Time the batched evaluator; writes its figures to DIR/bench.json", hydroride::app::register_bench_command},
    {"rainflow", "Rainflow-count one column of a CSV (ASTM E1049), e.g. the frame twist",
     hydroride::app::register_rainflow_command},
    {"sensitivity", "Which parameters matter: Morris and Sobol indices (OpenTURNS), resumable",
     hydroride::app::register_sensitivity_command},
    {"uncertainty", "Propagate uncertain parameters through one or two designs, resumable",
     hydroride::app::register_uncertainty_command},
    {"params", "Every parameter a truck or study file sets: unit, default, bounds, meaning",
     hydroride::app::register_params_command},
    {"metrics", "Every metric a run reports: key, unit, meaning", hydroride::app::register_metrics_command},
};

class CommandListFormatter final : public CLI::Formatter {
 public:
  static constexpr int kNameWidth = 13;  // "uncertainty" and two spaces

  std::string make_subcommand(const CLI::App* sub) const override {
    const std::string& description = sub->get_description();
    std::string line = description.substr(0, description.find('\n'));
    for (const Command& command : kCommands) {
      if (sub->get_name() == command.name) line = command.summary;
    }
    std::stringstream out;
    out << "  " << std::left << std::setw(kNameWidth) << sub->get_name() << line << "\n";
    return out.str();
  }
};

// CLI11's message as one line: its own codes (105, 106, ...) stay inside, and the user
// is pointed at the help of the command that was being parsed.
int usage_error(const CLI::App& app, const CLI::ParseError& error, int argc, char** argv) {
  std::string message = error.what();
  // `hydroride simulat ...`: CLI11 would only say that a subcommand is required.
  if (app.get_subcommands().empty() && argc > 1)
    message = std::string(argv[1]) + (argv[1][0] == '-' ? ": no such option of hydroride itself (a command comes first)"
                                                        : ": no such command");
  for (char& c : message) c = c == '\n' ? ' ' : c;
  std::string help = "hydroride --help";
  for (const CLI::App* command : app.get_subcommands()) help = "hydroride " + command->get_name() + " --help";
  std::cerr << "hydroride: error: " << message << " (see `" << help << "`)\n";
  return 2;
}

int run_command_line(int argc, char** argv, hydroride::cluster::CellExecutor& executor) {
  CLI::App app{
      "hydroride: simulate, tune and fit the semi-active hydro-pneumatic suspension of a\n"
      "mining truck (7-DOF truck, van der Waals struts, ISO 8608 roads, skyhook control).\n"
      "SI units throughout; pressures are absolute. `hydroride <command> --help` explains\n"
      "each command; `hydroride params` lists every parameter a truck or study file sets."};
  app.require_subcommand(1);
  app.set_version_flag("-V,--version", std::string("hydroride ") + hydroride::studies::project_version() + " (" +
                                           hydroride::studies::build_commit() + ")");
  app.formatter(std::make_shared<CommandListFormatter>());
  for (const Command& command : kCommands) command.add(app, executor);
  // `hydroride` alone asks what there is: the help, and success.
  if (argc <= 1) {
    std::cout << app.help();
    return 0;
  }
  try {
    hydroride::kernel_path();  // a bad HYDRORIDE_KERNEL is refused before any command starts
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // Help and --version are "errors" with code 0 in CLI11: printed on stdout.
    if (error.get_exit_code() == 0) return app.exit(error);
    return usage_error(app, error, argc, argv);
  } catch (const hydroride::InputError& error) {
    std::cerr << "hydroride: error: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "hydroride: internal error: " << error.what() << "\n";
    return 3;
  } catch (...) {
    std::cerr << "hydroride: internal error: an exception of unknown type\n";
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
