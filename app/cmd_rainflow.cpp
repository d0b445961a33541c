// `hydroride rainflow`: rainflow-count one column of a CSV (a `simulate --timeseries` run,
// or a measured strut-pressure log) with the simulator's own counter (ASTM E1049-85 5.4.4,
// core/include/hydroride/rainflow.hpp). Writes every cycle exactly, or, when bins are
// asked for, the range-mean matrix; prints the DEL and the cycle count.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/rainflow.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/csv_table.hpp"
#include "hydroride/studies/run_budget.hpp"

namespace hydroride::app {

namespace {

struct RainflowOptions {
  std::string csv, column = "twist_load_N", time_column = "time_s", out;
  double from_s = -std::numeric_limits<double>::infinity();
  bool from_given = false;  // --from-s given: then it must be a finite time
  int range_bins = 0, mean_bins = 0;
  double exponent = 3.0, reference_cycles = 1.0e6;
  double budget = 1.0;
};

// Bytes a range x mean matrix takes to count and print: 8 for the count, and at most 24
// for its text (17 significant digits, an exponent and the comma).
constexpr double kMatrixBytesPerCell = 32.0;

std::string number(double value) {
  std::ostringstream text;
  text << std::setprecision(17) << value;
  return text.str();
}

// Every option checked before the CSV is read: a count that would make a table past the
// budget is refused before a byte of it is taken.
void check_options(const RainflowOptions& o) {
  if (!(o.exponent > 0.0 && o.exponent <= 100.0))
    throw InputError("--exponent = " + number(o.exponent) + ": must be in (0, 100] (a Woehler exponent)");
  if (!(o.reference_cycles > 0.0 && std::isfinite(o.reference_cycles)))
    throw InputError("--reference-cycles = " + number(o.reference_cycles) + ": must be a finite number > 0");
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

void run_rainflow(const RainflowOptions& o) {
  check_options(o);
  studies::CsvOptions options;
  options.required_columns = {o.column};
  if (o.from_given) options.required_columns.push_back(o.time_column);
  options.parse_other_columns = false;
  const studies::CsvTable table = studies::read_csv_table(o.csv, options);
  const std::vector<double>& values = table.column(o.column);
  std::vector<double> signal;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (!o.from_given || table.column(o.time_column)[r] >= o.from_s - 1e-12) signal.push_back(values[r]);
  }
  if (signal.empty()) throw InputError(o.csv + ": no row at or after --from-s = " + number(o.from_s));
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
  studies::write_file_atomically(o.out, cycles_text(o, cycles));
  std::cout << o.column << ": " << signal.size() << " samples, " << count << " cycles (" << cycles.size()
            << " ranges); DEL at m = " << o.exponent << ", N_ref = " << o.reference_cycles << ": " << del
            << "\nWrote " << o.out << "\n";
}

}  // namespace

void register_rainflow_command(CLI::App& app, cluster::CellExecutor& /*executor: evaluates nothing*/) {
  auto o = std::make_shared<RainflowOptions>();
  CLI::App* cmd = app.add_subcommand("rainflow", R"(Rainflow-count one column of a CSV (ASTM E1049-85 5.4.4, residue as half cycles).
The column is e.g. a `simulate --timeseries` run's twist_load_N. Writes every cycle
(range, mean, count: 1 or 0.5) exactly, or with --range-bins/--mean-bins the range-mean
matrix (one row per range bin, one column per mean bin, in the column's unit), and
prints the DEL.)");
  cmd->add_option("csv", o->csv, "The CSV file")->required();
  cmd->add_option("--column", o->column, "The column to count")->capture_default_str();
  cmd->add_option("--from-s", o->from_s, "Count only rows whose time is at or after this (s), e.g. the warm-up");
  cmd->add_option("--time-column", o->time_column, "The time column --from-s reads")->capture_default_str();
  cmd->add_option("--range-bins", o->range_bins, "Range bins of the matrix over [0, max range]")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--mean-bins", o->mean_bins, "Mean bins of the matrix over [min mean, max mean]")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--exponent", o->exponent, "Wöhler exponent m of the printed DEL")->capture_default_str();
  cmd->add_option("--reference-cycles", o->reference_cycles, "N_ref of the printed DEL")->capture_default_str();
  cmd->add_option("--out", o->out, "Output CSV")->required();
  cmd->add_option("--budget", o->budget, "Factor on every limit of the work a run may take (docs/limits.md)")
      ->capture_default_str();
  cmd->callback([o, cmd] {
    o->from_given = cmd->count("--from-s") > 0;
    run_rainflow(*o);
  });
}

}  // namespace hydroride::app
