// `hydroride strut`: the curves of one axle's strut (damper force against velocity per
// valve opening, or the static gas spring over the stroke) as CSV, and each load case's
// static state on stdout, so a strut design can be checked before any simulation.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "hydroride/constants.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/strut.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/study_document.hpp"
#include "hydroride/studies/truck_loader.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride::app {

namespace {

struct StrutOptions {
  std::string truck_file;
  std::vector<std::string> overrides;
  std::string axle = "front";
  std::string curve;
  std::string out;
  std::vector<double> openings{0.05, 0.25, 0.5, 0.75, 1.0};
  std::string load_case = "loaded";
  double velocity_max_mps = 1.5;
  int points = 301;
};

std::string number_text(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// Damper force only (no spring, no stop), velocity swept symmetrically through zero.
void write_force_velocity(std::ostream& csv, const StrutModel& strut, const StrutOptions& options) {
  csv << "velocity_m_per_s";
  for (const double x : options.openings) csv << ",force_N_opening_" << number_text("%g", x);
  csv << "\n";
  for (int i = 0; i < options.points; ++i) {
    const double v = options.velocity_max_mps * (2.0 * i / (options.points - 1) - 1.0);
    csv << number_text("%.10g", v);
    for (const double x : options.openings) csv << "," << number_text("%.10g", strut.damper_force_N(v, x));
    csv << "\n";
  }
}

// The static spring over the free stroke and 10 % of it into each stop (at rest, v = 0).
void write_force_stroke(std::ostream& csv, const StrutModel& strut, const StrutOptions& options) {
  csv << "stroke_m,gas_force_N,gas_pressure_Pa,spring_rate_Npm,stop_force_N\n";
  const double margin_m = 0.1 * strut.stroke_max_m();
  const double first_m = -margin_m;
  const double span_m = strut.stroke_max_m() + 2.0 * margin_m;
  for (int i = 0; i < options.points; ++i) {
    const double s = first_m + span_m * i / (options.points - 1);
    csv << number_text("%.10g", s) << "," << number_text("%.10g", strut.spring_force_N(s)) << ","
        << number_text("%.10g", strut.gas_pressure_Pa(s)) << ","
        << number_text("%.10g", strut.spring_rate_Npm(s)) << ","
        << number_text("%.10g", strut.stop_force_N(s, 0.0)) << "\n";
  }
}

void run_strut(const StrutOptions& options) {
  using studies::StudyDocument;
  StudyDocument document = options.truck_file.empty() ? StudyDocument::embedded_reference_truck()
                                                      : StudyDocument::from_file(options.truck_file);
  for (const auto& assignment : options.overrides) document.apply_override(assignment);
  const TruckParams truck = studies::read_truck(document);
  const Axle axle = options.axle == "rear" ? Axle::rear : Axle::front;
  const StrutParams& params = truck.strut(axle);
  const std::string table = std::string("strut.") + axle_name(axle);

  const LoadCase* chosen = nullptr;
  std::string known;
  for (const auto& load : truck.load_cases) {
    if (load.name == options.load_case) chosen = &load;
    known += (known.empty() ? "" : ", ") + load.name;
  }
  if (!chosen)
    throw InputError("--load-case " + options.load_case + ": not a load case of " + document.name() +
                     " (defined: " + known + ")");
  if (options.points < 3) throw InputError("--points " + std::to_string(options.points) + ": must be >= 3");
  if (!(options.velocity_max_mps > 0.0))
    throw InputError("--velocity-max " + number_text("%g", options.velocity_max_mps) + ": must be > 0 m/s");
  for (const double x : options.openings) {
    if (!(x >= params.valve_min_opening && x <= 1.0))
      throw InputError("--openings " + number_text("%g", x) + ": must be within [" +
                       number_text("%g", params.valve_min_opening) + ", 1] (" + table +
                       ".valve_min_opening up to fully open)");
  }

  // The curve: for the chosen load case (the gas law of a polytropic strut is taken
  // through that load's static state; the damper does not depend on the load).
  const StrutModel curve_strut(params, static_strut_load_N(*chosen, axle), params.precharge_temperature_K);
  studies::AtomicFile csv(options.out);
  if (options.curve == "force-velocity") {
    write_force_velocity(csv.stream(), curve_strut, options);
  } else {
    write_force_stroke(csv.stream(), curve_strut, options);
  }
  csv.commit();

  std::cout << table << " of " << document.name() << ": " << options.curve << " curve ("
            << options.load_case << ") written to " << options.out << "\n";
  std::cout << "load case, static load [kN], static stroke [m], stroke use [-], "
               "spring rate at static [N/m], corner frequency on the strut alone [Hz], "
               "with the tyre in series [Hz]\n";
  const double tyre_Npm = truck.axle(axle).tyre_stiffness_Npm;
  std::string reasons;
  int feasible = 0;
  for (const auto& load : truck.load_cases) {
    const double load_N = static_strut_load_N(load, axle);
    const StrutModel strut(params, load_N, params.precharge_temperature_K);
    std::cout << load.name << ", " << number_text("%.1f", load_N / 1000.0) << ", ";
    if (!strut.feasible()) {
      std::cout << "infeasible: " << strut.reason() << "\n";
      reasons += (reasons.empty() ? "" : "; ") + load.name + ": " + strut.reason();
      continue;
    }
    ++feasible;
    const double rate_Npm = strut.spring_rate_Npm(strut.static_stroke_m());
    // sqrt(k/m) with m the sprung mass the strut carries: a quick estimate of the body
    // modes, which the tyre in series lowers.
    const double corner_mass_kg = load_N / kGravity_mps2;
    const double series_Npm = rate_Npm * tyre_Npm / (rate_Npm + tyre_Npm);
    std::cout << number_text("%.4f", strut.static_stroke_m()) << ", "
              << number_text("%.3f", strut.static_stroke_m() / strut.stroke_max_m()) << ", "
              << number_text("%.4g", rate_Npm) << ", "
              << number_text("%.3f", std::sqrt(rate_Npm / corner_mass_kg) / (2.0 * kPi)) << ", "
              << number_text("%.3f", std::sqrt(series_Npm / corner_mass_kg) / (2.0 * kPi)) << "\n";
  }
  if (feasible == 0) {
    const std::string key = table + ".precharge_Pa";
    throw InputError(document.origin(key) + ": " + key + " = " + number_text("%g", params.precharge_Pa) +
                     ": the strut is infeasible in every load case (" + reasons + ")");
  }
}

}  // namespace

void register_strut_command(CLI::App& app) {
  auto options = std::make_shared<StrutOptions>();
  CLI::App* command = app.add_subcommand(
      "strut",
      "Curves of one axle's strut as CSV, and the static state of every load case.\n"
      "  force-velocity: damper force [N] against compression velocity [m/s] (> 0 when\n"
      "    the strut shortens), one column per valve opening x_e (relative, 0..1).\n"
      "  force-stroke: the static gas spring over the free stroke and 10% beyond it into\n"
      "    each bump stop: stroke [m] (0 = fully extended), gas force [N], absolute gas\n"
      "    pressure [Pa], spring rate [N/m], bump-stop force at rest [N].\n"
      "stdout lists, per load case, the strut's static load [kN], static stroke [m] and\n"
      "its share of the free stroke, the spring rate there [N/m] and the corner frequency\n"
      "sqrt(k/m)/(2 pi) [Hz] (m = static load / g), on the strut alone and with the tyre\n"
      "in series, or why the strut cannot sit inside its stroke. The CSV is always\n"
      "written; the exit status is non-zero only when the strut is infeasible in every\n"
      "load case. The CSV is written whole or not at all (a temporary file renamed over the\n"
      "old one); a failed write names the file and the reason, exit code 2.");
  command->add_option("--truck", options->truck_file,
                      "Truck file (TOML with [truck] and [strut.*]); default: the embedded "
                      "reference truck")
      ->check(CLI::ExistingFile);
  command->add_option("--set", options->overrides,
                      "Override a value of the truck file, e.g. strut.front.precharge_Pa=3.2e6 "
                      "(repeatable)");
  command->add_option("--axle", options->axle, "Which axle's strut: front or rear")
      ->required()
      ->check(CLI::IsMember({"front", "rear"}));
  command->add_option("--curve", options->curve, "force-velocity or force-stroke")
      ->required()
      ->check(CLI::IsMember({"force-velocity", "force-stroke"}));
  command->add_option("--out", options->out, "CSV file to write")->required();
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
