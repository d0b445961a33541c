// `hydroride bench-data`: synthetic damper bench data from one axle's strut model (a
// velocity sweep at several valve openings, with optional noise and gross outliers), the
// input `hydroride fit` reads, for tests and demos.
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
#include "hydroride/optimize/fit/damper_fit_force.hpp"
#include "hydroride/optimize/fit/damper_fit_truck.hpp"

namespace hydroride::app {

namespace {

struct BenchDataOptions {
  std::string strut_file;
  std::vector<std::string> overrides;
  std::string axle;
  optimize::BenchSweep sweep;
  std::string convention = "compression-positive";
  std::string out;
};

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

void check_sweep(const optimize::BenchSweep& sweep) {
  if (sweep.openings.empty()) throw InputError("--openings: give at least one opening");
  for (const double x : sweep.openings) {
    if (!(x >= 0.0 && x <= 1.0)) throw InputError("--openings " + format("%g", x) + ": must be within [0, 1]");
  }
  if (!(sweep.velocity_max_mps > 0.0 && std::isfinite(sweep.velocity_max_mps)))
    throw InputError("--velocity-max " + format("%g", sweep.velocity_max_mps) + ": must be > 0 m/s");
  if (sweep.points_per_opening < 2)
    throw InputError("--points " + std::to_string(sweep.points_per_opening) + ": must be >= 2 per opening");
  if (!(sweep.noise_N >= 0.0 && std::isfinite(sweep.noise_N)))
    throw InputError("--noise-N " + format("%g", sweep.noise_N) + ": must be >= 0 N");
  if (!(sweep.outlier_fraction >= 0.0 && sweep.outlier_fraction < 1.0))
    throw InputError("--outliers " + format("%g", sweep.outlier_fraction) + ": must be within [0, 1)");
}

void run_bench_data(const BenchDataOptions& options) {
  check_sweep(options.sweep);
  const auto convention = optimize::parse_sign_convention(options.convention, "--convention");
  const optimize::TruckSource source = optimize::load_truck_source(options.strut_file, options.overrides);
  const Axle axle = options.axle == "rear" ? Axle::rear : Axle::front;
  const StrutParams& params = source.truck.strut(axle);
  if (params.type != StrutType::hydropneumatic)
    throw InputError(source.name + ": strut." + axle_name(axle) + ".type = \"linear\": bench data needs a "
                     "hydropneumatic strut's orifice damper");
  // The damper does not depend on the load; any load case prepares the model.
  const StrutModel strut(params, static_strut_load_N(source.truck.load_cases.front(), axle),
                         params.precharge_temperature_K);
  const optimize::BenchData data = optimize::synthesize_bench_data(strut, options.sweep);

  std::vector<std::string> comment{
      "Synthetic bench data from `hydroride bench-data`: strut." + std::string(axle_name(axle)) + " of " +
          source.name + ",",
      format("%g", options.sweep.points_per_opening) + " velocities from -" +
          format("%g", options.sweep.velocity_max_mps) + " to " + format("%g", options.sweep.velocity_max_mps) +
          " m/s per opening, Gaussian noise " + format("%g", options.sweep.noise_N) + " N, outliers " +
          format("%g", options.sweep.outlier_fraction) + ", seed " + std::to_string(options.sweep.seed) + ".",
      "The strut's damper coefficients (the answer a fit should find):"};
  const auto truth = optimize::coefficients_of(params);
  for (std::size_t k = 0; k < optimize::kCoefficients; ++k)
    comment.push_back("  " + std::string(optimize::coefficient_info(k).key) + " = " + format("%.10g", truth[k]));
  const std::filesystem::path out = output_directory(options.out, "bench-data", "bench-data");
  std::filesystem::create_directories(out);
  optimize::write_bench_csv(out / "bench.csv", data, comment, convention);
  std::cout << "Wrote " << data.size() << " bench samples (" << options.sweep.openings.size()
            << " openings) of strut." << axle_name(axle) << " of " << source.name << " to "
            << (out / "bench.csv").string() << " ("
            << options.convention << ")\n";
}

}  // namespace

void register_bench_data_command(CLI::App& app, cluster::CellExecutor& /*executor: evaluates nothing*/) {
  auto options = std::make_shared<BenchDataOptions>();
  CLI::App* command = app.add_subcommand("bench-data", R"(Synthetic damper bench data from one axle's strut model, as `fit` reads it.
Columns: velocity_m_per_s (> 0 in compression), valve_opening (x_e), force_N. At each
opening the velocity sweeps -v..v evenly; the force is the strut's damper force plus
Gaussian noise; then a share of the samples, drawn at random, gets a gross error of
either sign, 10-30% of the largest force. The strut's coefficients head the file as comments.
--convention rebound-positive writes v > 0 and F > 0 in rebound (both columns negated)
with a `# convention = rebound-positive` line that `fit` reads. The file is
DIR/bench.csv (DIR is --out, by default runs/bench-data/bench-data), written whole or
not at all (a temporary file renamed over the old one).)");
  add_strut_file_option(command, options->strut_file);
  command->add_option("--set", options->overrides,
                      "Override a strut value, e.g. strut.front.orifice_discharge_coeff=0.68 (repeatable)");
  add_axle_option(command, options->axle);
  command->add_option("--openings", options->sweep.openings, "Valve openings x_e, comma separated, each in [0, 1]")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--velocity-max", options->sweep.velocity_max_mps, "Sweep -v..v [m/s]")->capture_default_str();
  command->add_option("--points", options->sweep.points_per_opening, "Velocities per opening (>= 2)")
      ->capture_default_str();
  command->add_option("--noise-N", options->sweep.noise_N, "Standard deviation of the force noise [N]")
      ->capture_default_str();
  command->add_option("--outliers", options->sweep.outlier_fraction, "Share of samples with a gross error, [0, 1)")
      ->capture_default_str();
  command->add_option("--seed", options->sweep.seed, "Random seed")->capture_default_str();
  command->add_option("--convention", options->convention, "compression-positive or rebound-positive")
      ->capture_default_str();
  command->add_option("--out", options->out,
                      "Output directory: DIR/bench.csv (default: runs/bench-data/bench-data)");
  command->callback([options] { run_bench_data(*options); });
}

}  // namespace hydroride::app
