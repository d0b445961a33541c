// `hydroride strut`: the curves of one axle's strut (damper force against velocity per
// valve opening, or the static gas spring over the stroke) as CSV, and each load case's
// static state on stdout, so a strut design can be checked before any simulation.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/strut_curves.hpp"

namespace hydroride::app {

namespace {

// The request (studies/strut_curves.hpp) and the directory to write its curve to.
struct StrutOptions : studies::StrutRequest {
  std::string out;
};

std::string number_text(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

void write_curve(std::ostream& csv, const studies::StrutCurve& curve) {
  for (std::size_t k = 0; k < curve.columns.size(); ++k) csv << (k ? "," : "") << curve.columns[k];
  csv << "\n";
  for (std::size_t row = 0; row < curve.values.front().size(); ++row) {
    for (std::size_t k = 0; k < curve.columns.size(); ++k)
      csv << (k ? "," : "") << number_text("%.10g", curve.values[k][row]);
    csv << "\n";
  }
}

// DIR/strut_<axle>_<curve>.csv, e.g. strut_front_force_velocity.csv.
std::filesystem::path curve_file(const StrutOptions& options) {
  std::string name = "strut_" + options.axle + "_" + options.curve + ".csv";
  for (char& c : name) c = c == '-' ? '_' : c;
  return output_directory(options.out, "strut", "strut") / name;
}

void run_strut(const StrutOptions& options) {
  const studies::StrutReport report = studies::strut_report(options, studies::command_line_option);
  const std::filesystem::path file = curve_file(options);
  std::filesystem::create_directories(file.parent_path());
  studies::AtomicFile csv(file);
  write_curve(csv.stream(), report.curve);
  csv.commit();

  std::cout << report.table << " of " << report.truck_name << ": " << options.curve << " curve ("
            << options.load_case << ") written to " << file.string() << "\n";
  std::cout << "load case, static load [kN], static stroke [m], stroke use [-], "
               "spring rate at static [N/m], corner frequency on the strut alone [Hz], "
               "with the tyre in series [Hz]\n";
  for (const auto& state : report.load_cases) {
    std::cout << state.name << ", " << number_text("%.1f", state.load_N / 1000.0) << ", ";
    if (!state.feasible) {
      std::cout << "infeasible: " << state.reason << "\n";
      continue;
    }
    std::cout << number_text("%.4f", state.static_stroke_m) << ", " << number_text("%.3f", state.stroke_use) << ", "
              << number_text("%.4g", state.spring_rate_Npm) << ", " << number_text("%.3f", state.strut_frequency_Hz)
              << ", " << number_text("%.3f", state.series_frequency_Hz) << "\n";
  }
  if (!report.infeasible_message.empty()) throw InputError(report.infeasible_message);
}

}  // namespace

void register_strut_command(CLI::App& app, cluster::CellExecutor& /*executor: evaluates nothing*/) {
  auto options = std::make_shared<StrutOptions>();
  CLI::App* command = app.add_subcommand("strut", R"(Curves of one axle's strut as CSV, and the static state of every load case.
  force-velocity: damper force [N] against compression velocity [m/s] (> 0 when
    the strut shortens), one column per valve opening x_e (relative, 0..1).
  force-stroke: the static gas spring over the free stroke and 10% beyond it into
    each bump stop: stroke [m] (0 = fully extended), gas force [N], absolute gas
    pressure [Pa], spring rate [N/m], bump-stop force at rest [N].
stdout lists, per load case, the strut's static load [kN], static stroke [m] and
its share of the free stroke, the spring rate there [N/m] and the corner frequency
sqrt(k/m)/(2 pi) [Hz] (m = static load / g), on the strut alone and with the tyre
in series, or why the strut cannot sit inside its stroke. The CSV is
DIR/strut_<axle>_<curve>.csv (e.g. strut_front_force_velocity.csv); DIR is --out, by
default runs/strut/strut. The CSV is always
written; the exit status is non-zero only when the strut is infeasible in every
load case. The CSV is written whole or not at all (a temporary file renamed over the
old one); a failed write names the file and the reason, exit code 2.)");
  command->add_option("--truck", options->truck_file,
                      "Truck file (TOML with [truck] and [strut.*]); default: the embedded "
                      "reference truck")
      ->check(existing_file());
  command->add_option("--set", options->overrides,
                      "Override a value of the truck file, e.g. strut.front.precharge_Pa=3.2e6 "
                      "(repeatable)");
  add_axle_option(command, options->axle);
  command->add_option("--curve", options->curve, "force-velocity or force-stroke")
      ->required()
      ->check(CLI::IsMember({"force-velocity", "force-stroke"}));
  command->add_option("--out", options->out,
                      "Output directory: DIR/strut_<axle>_<curve>.csv (default: runs/strut/strut)");
  command->add_option("--openings", options->openings,
                      "Valve openings x_e for force-velocity, comma separated, each within "
                      "[valve_min_opening, 1]")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--load-case", options->load_case,
                      "Load case whose static load the curve uses (the polytropic gas law "
                      "passes through its static state)")
      ->capture_default_str();
  command->add_option("--velocity-max", options->velocity_max_mps,
                      "force-velocity sweeps -v..v [m/s]")
      ->capture_default_str();
  command->add_option("--points", options->points, "Rows of the CSV (>= 3)")->capture_default_str();
  command->callback([options] { run_strut(*options); });
}

}  // namespace hydroride::app
