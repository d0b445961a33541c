// `hydroride rainflow`: rainflow-count one column of a CSV (a `simulate --timeseries` run,
// or a measured strut-pressure log) with the simulator's own counter (ASTM E1049-85 5.4.4,
// core/include/hydroride/rainflow.hpp). Writes every cycle exactly, or, when bins are
// asked for, the range-mean matrix; prints the DEL and the cycle count. The DEL is the
// one `simulate` reports (<channel>_del_N): the truck's Wöhler exponent of the column's
// channel and N_ref = del_reference_cycles_per_hour over the counted window, from a
// study's [truck.fatigue] (--study) or the reference truck's.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "hydroride/frame_loads.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/rainflow.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/csv_table.hpp"
#include "hydroride/studies/run_budget.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

namespace {

struct RainflowOptions {
  std::string csv, column = "twist_load_N", time_column = "time_s", out, study;
  double from_s = -std::numeric_limits<double>::infinity();
  bool from_given = false;  // --from-s given: then it must be a finite time
  int range_bins = 0, mean_bins = 0;
  // NaN: the study's (or the reference truck's) fatigue settings.
  double exponent = std::numeric_limits<double>::quiet_NaN();
  double reference_cycles_per_hour = std::numeric_limits<double>::quiet_NaN();
  double reference_cycles = std::numeric_limits<double>::quiet_NaN();
  double budget = 1.0;
};

// Bytes a range x mean matrix takes to count and print: 8 for the count, and at most 24
// for its text (17 significant digits, an exponent and the comma).
constexpr double kMatrixBytesPerCell = 32.0;

// The fatigue channel whose S-N settings a column takes: the twist for twist_load_N, a
// corner's strut force for <corner>_strut_force_N, else the twist's.
int channel_of(const std::string& column) {
  for (int k = 0; k < kFatigueChannels; ++k) {
    const std::string name = kFatigueChannelNames[k];  // strut_FL_force
    if (name.rfind("strut_", 0) == 0 && column == name.substr(6, 2) + "_strut_force_N") return k;
  }
  return kTwistChannel;
}

// The unit of a column, from its name's last part (twist_load_N: N).
std::string unit_of(const std::string& column) {
  const auto at = column.rfind('_');
  return at == std::string::npos ? "" : " " + column.substr(at + 1);
}

std::string number(double value, int digits = 17) {
  std::ostringstream text;
  text << std::setprecision(digits) << value;
  return text.str();
}

// Every option checked before the CSV is read (the fatigue defaults filled in first): a
// count that would make a table past the budget is refused before a byte of it is taken.
void check_options(const RainflowOptions& o) {
  if (!(o.exponent > 0.0 && o.exponent <= 100.0))
    throw InputError("--wohler-exponent = " + number(o.exponent) + ": must be in (0, 100] (a Woehler exponent)");
  if (!(o.reference_cycles_per_hour > 0.0 && std::isfinite(o.reference_cycles_per_hour)))
    throw InputError("--del-reference-cycles-per-hour = " + number(o.reference_cycles_per_hour) +
                     ": must be a finite number > 0");
  if (!std::isnan(o.reference_cycles) && !(o.reference_cycles > 0.0 && std::isfinite(o.reference_cycles)))
    throw InputError("--del-reference-cycles = " + number(o.reference_cycles) + ": must be a finite number > 0");
  if (o.from_given && !std::isfinite(o.from_s))
    throw InputError("--from-s = " + number(o.from_s) + ": must be a finite time (s)");
  if ((o.range_bins > 0) != (o.mean_bins > 0))
    throw InputError("--range-bins and --mean-bins: give both (a matrix) or neither (every cycle)");
  studies::check_budget_scale(o.budget);
  const studies::RunBudget budget{o.budget};
  studies::check_within_budget("--range-bins x --mean-bins (" + std::to_string(o.range_bins) + " x " +
                                   std::to_string(o.mean_bins) + " cells of " + number(kMatrixBytesPerCell) + " bytes)",
                               kMatrixBytesPerCell * o.range_bins * o.mean_bins, budget.max_table_bytes(), "bytes",
                               budget);
}

// The whole output text: the cycles, or the matrix.
std::string cycles_text(const RainflowOptions& o, const std::vector<rainflow::Cycle>& cycles) {
  std::ostringstream out;
  out << std::setprecision(17);
  if (o.range_bins > 0) {
    const rainflow::Matrix m = rainflow::bin_cycles(cycles, o.range_bins, o.mean_bins);
    // One row per range bin: its lower and upper edges, then the counts per mean bin.
    const double range_step = m.range_max / o.range_bins, mean_step = (m.mean_max - m.mean_min) / o.mean_bins;
    out << "range_lo,range_hi";
    for (int k = 0; k < o.mean_bins; ++k) out << ",mean_" << m.mean_min + (k + 0.5) * mean_step;
    out << "\n";
    for (int r = 0; r < o.range_bins; ++r) {
      out << r * range_step << "," << (r + 1) * range_step;
      for (const double n : m.counts[r]) out << "," << n;
      out << "\n";
    }
  } else {
    out << "range,mean,count\n";
    for (const auto& c : cycles) out << c.range << "," << c.mean << "," << c.count << "\n";
  }
  return out.str();
}

void run_rainflow(RainflowOptions o) {
  const FatigueParams fatigue = studies::load_study(o.study, {}).truck.fatigue;
  const SnCurve& curve = fatigue.channels[channel_of(o.column)];
  if (std::isnan(o.exponent)) o.exponent = curve.wohler_exponent;
  if (std::isnan(o.reference_cycles_per_hour)) o.reference_cycles_per_hour = fatigue.del_reference_cycles_per_hour;
  check_options(o);
  studies::CsvOptions options;
  options.required_columns = {o.column};
  // N_ref from the window needs its duration, from the time column.
  const bool window_reference = std::isnan(o.reference_cycles);
  if (o.from_given || window_reference) options.required_columns.push_back(o.time_column);
  options.parse_other_columns = false;
  const studies::CsvTable table = studies::read_csv_table(o.csv, options);
  const std::vector<double>& values = table.column(o.column);
  std::vector<double> signal;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (!o.from_given || table.column(o.time_column)[r] >= o.from_s - 1e-12) signal.push_back(values[r]);
  }
  if (signal.empty()) throw InputError(o.csv + ": no row at or after --from-s = " + number(o.from_s));
  if (window_reference) {
    // As simulate: each counted row stands for one step of the window.
    const std::vector<double>& time = table.column(o.time_column);
    if (time.size() < 2 || !(time[1] > time[0]))
      throw InputError(o.csv + ": " + o.time_column + " does not increase from its first row to its second, so "
                       "the window's duration is unknown: give --del-reference-cycles");
    const double window_s = static_cast<double>(signal.size()) * (time[1] - time[0]);
    o.reference_cycles = o.reference_cycles_per_hour * window_s / 3600.0;
  }
  const auto cycles = rainflow::count_cycles(signal);
  double count = 0.0;
  for (const auto& c : cycles) count += c.count;
  const double del = rainflow::damage_equivalent_load(rainflow::damage_sum(cycles, o.exponent), o.exponent,
                                                      o.reference_cycles);
  // A range whose m-th power overflows is no load a structure saw: refused, not printed as inf.
  if (!std::isfinite(del))
    throw InputError(o.csv + ": column " + o.column + ": the DEL at m = " + number(o.exponent) +
                     " is not finite (a range^m overflows): the values are out of any physical range");
  // Everything is computed before the file is touched; it is then written whole or not at all.
  const std::filesystem::path dir =
      output_directory(o.out, "rainflow", std::filesystem::path(o.csv).stem().string());
  const std::filesystem::path file = dir / (o.column + (o.range_bins > 0 ? "_matrix.csv" : "_cycles.csv"));
  studies::write_file_atomically(file, cycles_text(o, cycles));
  std::cout << o.column << ": " << signal.size() << " samples, " << count << " cycles (" << cycles.size()
            << " ranges)\nDEL (m = " << number(o.exponent, 6) << ", N_ref = " << number(o.reference_cycles, 6)
            << " cycles): " << number(del, 6) << unit_of(o.column) << "\nWrote " << file.string() << "\n";
}

}  // namespace

void register_rainflow_command(CLI::App& app, cluster::CellExecutor& /*executor: evaluates nothing*/) {
  auto o = std::make_shared<RainflowOptions>();
  CLI::App* cmd = app.add_subcommand("rainflow", R"(Rainflow-count one column of a CSV (ASTM E1049-85 5.4.4, residue as half cycles).
The column is e.g. a `simulate --timeseries` run's twist_load_N. Writes every cycle
(range, mean, count: 1 or 0.5) exactly, or with --range-bins/--mean-bins the range-mean
matrix (one row per range bin, one column per mean bin, in the column's unit), and
prints the damage-equivalent load with its unit and N_ref: the range that, N_ref times,
does the counted damage, with the study's settings as `simulate` reports it
(<channel>_del_N): the Wöhler exponent of the column's channel ([truck.fatigue.twist]
for twist_load_N, strut_<corner>_force for <corner>_strut_force_N, the twist's for any
other column) and N_ref = del_reference_cycles_per_hour x the counted window (rows x
the time step) / 3600 s. --study takes them from a study file, else the reference
truck's. For simulate's number give --from-s the scenario's warmup_s (and record the
run with --record-every 1). The CSV is DIR/<column>_cycles.csv, or with the bins
DIR/<column>_matrix.csv; DIR is --out, by default runs/rainflow/<CSV file's stem>.)");
  cmd->add_option("csv", o->csv, "The CSV file")->required()->check(existing_file());
  cmd->add_option("--study", o->study,
                  "Study (or truck) file whose [truck.fatigue] gives the DEL's settings; default: the "
                  "reference truck's")
      ->check(existing_file());
  cmd->add_option("--column", o->column, "The column to count")->capture_default_str();
  cmd->add_option("--from-s", o->from_s, "Count only rows whose time is at or after this (s), e.g. the warm-up");
  cmd->add_option("--time-column", o->time_column, "The time column --from-s reads")->capture_default_str();
  cmd->add_option("--range-bins", o->range_bins, "Range bins of the matrix over [0, max range]")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--mean-bins", o->mean_bins, "Mean bins of the matrix over [min mean, max mean]")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--wohler-exponent", o->exponent,
                  "Wöhler exponent m of the DEL (default: the study's wohler_exponent of the column's channel)");
  cmd->add_option("--del-reference-cycles-per-hour", o->reference_cycles_per_hour,
                  "N_ref per hour of the counted window (default: the study's del_reference_cycles_per_hour)");
  cmd->add_option("--del-reference-cycles", o->reference_cycles,
                  "N_ref itself, in place of the rate over the window (no time column needed)");
  add_deprecated_option(cmd, "--exponent", "--wohler-exponent", o->exponent);
  add_deprecated_option(cmd, "--reference-cycles", "--del-reference-cycles", o->reference_cycles);
  cmd->add_option("--out", o->out,
                  "Output directory: DIR/<column>_cycles.csv or _matrix.csv (default: runs/rainflow/<CSV stem>)");
  cmd->add_option("--budget", o->budget, "Factor on every limit of the work a run may take (docs/limits.md)")
      ->capture_default_str();
  cmd->callback([o, cmd] {
    o->from_given = cmd->count("--from-s") > 0;
    run_rainflow(*o);
  });
}

}  // namespace hydroride::app
