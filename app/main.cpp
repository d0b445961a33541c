// hydroride: design the semi-active hydro-pneumatic suspension of a mining truck.
// Every error a user can cause ends here as one line on stderr and a non-zero exit.
#include <csignal>
#include <cstdio>
#include <exception>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "hydroride/cluster/launch.hpp"
#include "hydroride/input_error.hpp"

namespace {

// `hydroride --help` lists each command in one line, as git and cargo do; the paragraphs
// are in `hydroride <command> --help`. A command missing here shows its description's
// first line.
const std::map<std::string, std::string> kCommandSummaries = {
    {"strut", "Curves of one axle's strut (CSV) and the static state of every load case"},
    {"road", "An ISO 8608 random road or the long-slope bump as a CSV profile"},
    {"simulate", "Run every controller of a study on every scenario and compare them"},
    {"optimize", "Search a study's design space for its best design (NLopt), resumable"},
    {"pareto", "The Pareto front of 2 or 3 objectives, with its NSGA-II peer, resumable"},
    {"fit", "Fit one axle's damper coefficients to bench data (Ceres)"},
    {"bench-data", "Synthetic damper bench data from a strut model, as `fit` reads it"},
    {"modes", "Modes, frequency responses and spectral RMS of the linearised truck"},
    {"bench", "Time the batched evaluator; writes its figures to results/bench"},
    {"rainflow", "Rainflow-count one column of a CSV (ASTM E1049), e.g. the frame twist"},
    {"sensitivity", "Which parameters matter: Morris and Sobol indices (OpenTURNS), resumable"},
    {"uncertainty", "Propagate uncertain parameters through one or two designs, resumable"},
};

class CommandListFormatter final : public CLI::Formatter {
 public:
  static constexpr int kNameWidth = 12;  // "bench-data" and two spaces

  std::string make_subcommand(const CLI::App* sub) const override {
    const auto summary = kCommandSummaries.find(sub->get_name());
    const std::string& description = sub->get_description();
    const std::string line = summary != kCommandSummaries.end() ? summary->second
                                                                 : description.substr(0, description.find('\n'));
    std::stringstream out;
    out << "  " << std::left << std::setw(kNameWidth) << sub->get_name() << line << "\n";
    return out.str();
  }
};

int run_command_line(int argc, char** argv, hydroride::cluster::CellExecutor& executor) {
  CLI::App app{
      "hydroride: simulate, tune and fit the semi-active hydro-pneumatic suspension of a\n"
      "mining truck (7-DOF truck, van der Waals struts, ISO 8608 roads, skyhook control).\n"
      "SI units throughout; pressures are absolute. `hydroride <command> --help` explains\n"
      "each command."};
  app.require_subcommand(1);
  app.formatter(std::make_shared<CommandListFormatter>());
  hydroride::app::register_strut_command(app);
  hydroride::app::register_road_command(app);
  hydroride::app::register_simulate_command(app, executor);
  hydroride::app::register_optimize_command(app, executor);
  hydroride::app::register_pareto_command(app, executor);
  hydroride::app::register_fit_command(app);
  hydroride::app::register_bench_data_command(app);
  hydroride::app::register_modes_command(app);
  hydroride::app::register_bench_command(app);
  hydroride::app::register_rainflow_command(app);
  hydroride::app::register_sensitivity_command(app, executor);
  hydroride::app::register_uncertainty_command(app, executor);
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
