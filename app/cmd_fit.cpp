// `hydroride fit`: fits one axle's damper coefficients to bench data with Ceres and writes
// the estimates with their uncertainty (fit.json), a truck file carrying the fitted strut
// that studies use directly, and the data and curves scripts/plot_fit.py draws.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/fit/bench_data.hpp"
#include "hydroride/optimize/fit/damper_fit.hpp"
#include "hydroride/optimize/fit/damper_fit_output.hpp"
#include "hydroride/optimize/fit/damper_fit_truck.hpp"
#include "hydroride/studies/run_lock.hpp"

namespace hydroride::app {

namespace {

struct FitCommandOptions {
  std::vector<std::string> benches;
  std::string strut_file;
  std::vector<std::string> overrides;
  std::string axle;
  std::string model = "orifice";
  std::vector<std::string> free, fix;
  std::string loss = "none";
  bool skip_bad_rows = false;
  std::vector<double> openings{0.5};  // of a file without a valve_opening column
  std::vector<double> temperatures_K;
  std::string convention;
  bool single_start = false;
  bool opening_given = false;  // --opening on the command line
  int max_iterations = 200;
  std::string out;  // empty: runs/fit/<first bench file's stem>
};

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

void print_summary(const optimize::DamperFit& fit, const optimize::BenchData& data) {
  std::cout << "coefficient, value, standard error, 95% interval\n";
  for (const auto& c : fit.coefficients) {
    std::cout << c.key << ", " << format("%.6g", c.value);
    if (!c.free) {
      std::cout << ", fixed\n";
    } else if (!std::isfinite(c.std_error)) {
      std::cout << ", not determined\n";
    } else {
      std::cout << ", " << format("%.3g", c.std_error) << ", [" << format("%.6g", c.ci95_low) << ", "
                << format("%.6g", c.ci95_high) << "]\n";
    }
  }
  std::cout << "rmse " << format("%.4g", fit.rmse_N) << " N (" << format("%.4g", fit.rmse_inliers_N)
            << " N within 3 sigma), R^2 " << format("%.6f", fit.r2)
            << ", max |residual| " << format("%.4g", fit.max_residual_N) << " N, residual sigma "
            << format("%.4g", fit.residual_sigma_N) << " N; " << fit.samples_used << " samples used, "
            << fit.samples_rejected << " rows rejected, " << fit.outliers << " beyond 3 sigma; "
            << fit.termination << " (start " << fit.best_start + 1 << " of " << fit.starts.size() << ")\n";
  if (data.rejected_rows > 0) std::cout << "first rejected row: " << data.first_rejection << "\n";
  for (const auto& note : fit.notes) std::cout << "note: " << note << "\n";
  // Warnings go to stderr: a fit with one still succeeds, but must not pass unread.
  for (const auto& warning : fit.warnings) std::cerr << "hydroride: warning: " << warning << "\n";
}

// The value of a per-file option for file `k`: the one value given, or the k-th.
double per_file(const std::vector<double>& values, std::size_t k) { return values.size() == 1 ? values[0] : values[k]; }

void check_per_file(const std::vector<double>& values, std::size_t files, const char* option) {
  if (values.size() > 1 && values.size() != files)
    throw InputError(std::string(option) + ": " + std::to_string(values.size()) + " values for " +
                     std::to_string(files) + " bench files; give one for all, or one per file");
}

// Each bench file with its own opening and temperature (when it has no such column),
// read in the convention the command line or the file gives, then as one data set.
optimize::BenchData read_bench_files(const FitCommandOptions& options, optimize::FitProvenance& from) {
  check_per_file(options.openings, options.benches.size(), "--opening");
  check_per_file(options.temperatures_K, options.benches.size(), "--temperature-K");
  for (const double x : options.openings) {
    if (!(x >= 0.0 && x <= 1.0)) throw InputError("--opening " + format("%g", x) + ": must be within [0, 1]");
  }
  for (const double t : options.temperatures_K) {
    if (!(t > 0.0 && std::isfinite(t)))
      throw InputError("--temperature-K " + format("%g", t) + ": must be > 0 K (absolute temperature)");
  }
  std::vector<optimize::BenchData> parts;
  for (std::size_t k = 0; k < options.benches.size(); ++k) {
    optimize::BenchReadOptions read;
    read.skip_bad_rows = options.skip_bad_rows;
    read.opening_when_absent = per_file(options.openings, k);
    if (!options.temperatures_K.empty()) read.temperature_when_absent_K = per_file(options.temperatures_K, k);
    if (!options.convention.empty())
      read.convention = optimize::parse_sign_convention(options.convention, "--convention");
    parts.push_back(optimize::read_bench_csv(options.benches[k], read));
    if (k > 0 && parts[k].convention != parts[0].convention)
      throw InputError(options.benches[k] + ": convention " + optimize::sign_convention_name(parts[k].convention) +
                       ", but " + options.benches[0] + " is " + optimize::sign_convention_name(parts[0].convention) +
                       ": say each file's convention in it (# convention = ...) or give --convention");
    optimize::FitProvenance::BenchFile file;
    file.file = options.benches[k];
    file.samples = parts[k].size();
    if (!parts[k].opening_measured) {
      file.opening = read.opening_when_absent;
      // An assumption the fit rests on: said where it cannot pass unread.
      std::cerr << "hydroride: note: " << options.benches[k] << " has no valve_opening column: its samples are "
                << "taken at the opening " << format("%g", read.opening_when_absent)
                << (options.opening_given ? " (--opening)" : " (the default; say otherwise with --opening)") << "\n";
    }
    if (read.temperature_when_absent_K && parts[k].temperature_K.size() == parts[k].size())
      file.temperature_K = *read.temperature_when_absent_K;
    from.bench_files.push_back(file);
    from.bench_file += (k ? " + " : "") + options.benches[k];
  }
  return optimize::merge_bench_data(parts);
}

void run_fit(const FitCommandOptions& options) {
  if (options.max_iterations < 1)
    throw InputError("--max-iterations " + std::to_string(options.max_iterations) + ": must be >= 1");

  optimize::FitOptions fit_options;
  fit_options.model = optimize::FitModel::named(options.model);
  for (const auto& key : options.free) fit_options.model.set_free(key, true, "--free");
  for (const auto& key : options.fix) fit_options.model.set_free(key, false, "--fix");
  fit_options.loss = optimize::LossSpec::parse(options.loss);
  fit_options.multi_start = !options.single_start;
  fit_options.max_iterations = options.max_iterations;

  optimize::TruckSource source = optimize::load_truck_source(options.strut_file, options.overrides);
  const Axle axle = options.axle == "rear" ? Axle::rear : Axle::front;
  optimize::FitProvenance from{"", {}, source.name, axle_name(axle)};
  const optimize::BenchData data = read_bench_files(options, from);

  const std::filesystem::path out =
      output_directory(options.out, "fit", std::filesystem::path(options.benches.front()).stem().string());
  const studies::RunDirectoryLock lock(out, "fit");
  optimize::DamperFit fit = optimize::fit_damper(source.truck.strut(axle), data, fit_options);
  optimize::check_sign_convention(source.truck.strut(axle), data, fit_options, fit);

  const std::string table = std::string("strut.") + axle_name(axle);
  optimize::write_fit_json(out / "fit.json", fit, from);
  TruckParams fitted_truck = source.truck;
  (axle == Axle::front ? fitted_truck.strut_front : fitted_truck.strut_rear) = fit.fitted;
  optimize::write_fitted_truck_toml(
      out / "fitted_strut.toml", source.document, fitted_truck,
      {"Written by `hydroride fit`: " + table + " of " + source.name + " with its damper fitted to " +
           from.bench_file + " (model " + fit.model_name + ", loss " + fit.loss + "; see fit.json).",
       "The whole truck, so `hydroride strut --truck` reads it and a study can include it."});
  optimize::write_fit_samples_csv(out / "fit_samples.csv", data, fit);

  double velocity_max_mps = 0.0;
  for (const double v : data.velocity_mps) velocity_max_mps = std::max(velocity_max_mps, std::abs(v));
  const StrutModel fitted(fit.fitted, static_strut_load_N(source.truck.load_cases.front(), axle),
                          fit.fitted.precharge_temperature_K);
  optimize::write_fit_curve_csv(out / "fit_curve.csv", fitted, optimize::curve_openings(data), velocity_max_mps, 401);

  std::cout << table << " of " << source.name << " fitted to " << data.size() << " samples of " << from.bench_file
            << " (model " << fit.model_name << ", loss " << fit.loss << ", " << fit.convention << ")\n";
  print_summary(fit, data);
  std::cout << "Wrote " << (out / "fit.json").string() << ", fitted_strut.toml, fit_samples.csv and fit_curve.csv;"
            << " plot them with /usr/bin/python3 scripts/plot_fit.py " << out.string() << "\n";
}

}  // namespace

void register_fit_command(CLI::App& app, cluster::CellExecutor& /*executor: evaluates nothing*/) {
  auto options = std::make_shared<FitCommandOptions>();
  CLI::App* command = app.add_subcommand("fit", R"(Fit one axle's damper coefficients (docs/model.md 3.2, 8) to bench data with Ceres.
The bench CSV has a header with velocity_m_per_s (or velocity_mm_per_s), force_N (or
force_kN) and optionally valve_opening (x_e, 0..1), stroke_m, temperature_K.
Signs: compression-positive (v > 0 and F > 0 in compression, hydroride's) unless the
file has a line `# convention = rebound-positive` or --convention says so (v > 0 and
F > 0 in rebound, as many dynamometers record); such data are negated on reading.
The fit is repeated on the mirrored data, and when that fits markedly better a warning
(and fit.json's "mirrored") asks whether the table is in the other convention.
Several bench files (openings or temperatures measured apart) are fitted together;
--opening and --temperature-K take one value for all or one per file. A file without
a valve_opening column is taken at --opening (default 0.5), said on stderr.
The geometry comes from the --truck file; the model says which
coefficients are free: orifice = orifice_discharge_coeff, check_discharge_coeff,
valve_discharge_coeff; full = those and flow_exponent, laminar_damping_Nspm,
friction_force_N, relief_pressure_Pa. Writes DIR/fit.json (value, std_error and ci95
of each coefficient, rmse_N, r2, max_residual_N, samples_used, samples_rejected,
termination, the solver's report, correlations, warnings), DIR/fitted_strut.toml (the
truck with the fitted strut: `strut --truck` and studies accept it), and
DIR/fit_samples.csv, DIR/fit_curve.csv for scripts/plot_fit.py. Coefficients the data
cannot determine or tell apart are named in a warning on stderr. Every file is written
whole or not at all (a temporary file renamed over the old one), and DIR/hydroride.lock
is held while the fit runs: a second command on DIR stops at once (exit code 2).)");
  command->add_option("bench", options->benches, "Bench CSV files, fitted together")
      ->required()
      ->check(existing_file());
  add_strut_file_option(command, options->strut_file);
  command->add_option("--set", options->overrides,
                      "Override a value of the strut file, e.g. strut.front.orifice_diameter_m=0.0042 "
                      "(repeatable)");
  add_axle_option(command, options->axle);
  command->add_option("--model", options->model, "orifice or full")->capture_default_str();
  command->add_option("--free", options->free, "Also fit these coefficients (comma separated keys)")
      ->delimiter(',');
  command->add_option("--fix", options->fix,
                      "Hold these coefficients at the strut file's values (comma separated keys)")
      ->delimiter(',');
  command->add_option("--loss", options->loss,
                      "none, or a robust loss with its scale in N: huber:2000, cauchy:2000, soft_l1:2000")
      ->capture_default_str();
  command->add_flag("--skip-bad-rows", options->skip_bad_rows,
                    "Leave out rows with a bad, missing or non-finite cell (counted in the report) "
                    "instead of stopping");
  command->add_option("--opening", options->openings,
                      "Valve opening x_e of the samples of a file without a valve_opening column: one "
                      "value, or one per bench file (comma separated)")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--temperature-K", options->temperatures_K,
                      "Oil temperature of a file without a temperature_K column, one value or one per file "
                      "(recorded in fit.json; the orifice model does not depend on it)")
      ->delimiter(',');
  command->add_option("--convention", options->convention,
                      "Sign convention of the bench files: compression-positive (the default, unless a file "
                      "says `# convention = ...`) or rebound-positive");
  command->add_flag("--single-start", options->single_start,
                    "One start from the strut file's values instead of several");
  command->add_option("--max-iterations", options->max_iterations, "Solver iterations per start")
      ->capture_default_str();
  command->add_option("--out", options->out, "Output directory (default: runs/fit/<first bench file's stem>)");
  command->callback([command, options] {
    options->opening_given = command->count("--opening") > 0;
    run_fit(*options);
  });
}

}  // namespace hydroride::app
