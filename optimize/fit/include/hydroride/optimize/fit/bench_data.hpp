// Damper bench data: rows of compression velocity, damper force and (optionally) valve
// opening from a test rig, read from CSV, or made from a strut model for tests and demos.
//
//   velocity_m_per_s, valve_opening, force_N     # or velocity_mm_per_s, force_kN
//   -0.5, 0.25, -312000
//
// Signs as in strut.hpp: v > 0 in compression (the strut shortens), and the damper force
// then pushes the body up (F > 0): "compression-positive". Many dynamometers record the
// other way round, v > 0 and F > 0 in rebound ("rebound-positive"); such a file says so
// in a comment line `# convention = rebound-positive` (or the caller does), and the
// reader negates both columns, so BenchData is always compression-positive. Units as
// the column names say. `valve_opening` is the relative opening x_e in [0, 1];
// without the column every sample is taken at one opening given by the caller.
// `stroke_m` and `temperature_K` may be present; they are checked and kept, but the
// orifice model does not depend on them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hydroride/strut.hpp"

namespace hydroride::optimize {

enum class SignConvention { compression_positive, rebound_positive };
// "compression-positive" or "rebound-positive"; InputError naming `where` otherwise.
SignConvention parse_sign_convention(std::string_view text, const std::string& where);
const char* sign_convention_name(SignConvention convention);

struct BenchData {
  std::string source;                      // the file, as messages name it
  std::vector<double> velocity_mps;        // converted to SI whatever the file's unit
  std::vector<double> force_N;
  std::vector<double> opening;             // x_e of each sample
  std::vector<std::size_t> line_numbers;   // file line of each sample (1-based; 0: synthetic)
  std::vector<double> stroke_m;            // empty unless the file has the column
  std::vector<double> temperature_K;       // empty unless the file has the column
  bool opening_measured = false;           // false: every sample at the caller's opening
  std::size_t rejected_rows = 0;           // rows left out by skip_bad_rows
  std::string first_rejection;             // why the first of them was left out
  std::vector<std::string> notes;          // unit conversions, columns the model ignores
  SignConvention convention = SignConvention::compression_positive;  // of the file (data: always compression-positive)
  // Several files fitted together (merge_bench_data): the file of each sample, an index
  // into `files`. One file: `files` = {source} and every index 0.
  std::vector<std::string> files;
  std::vector<std::size_t> file_index;

  std::size_t size() const { return velocity_mps.size(); }
};

struct BenchReadOptions {
  // Leave out (and count) rows with a bad, missing or non-finite cell instead of failing.
  bool skip_bad_rows = false;
  // The opening of every sample when the file has no valve_opening column.
  double opening_when_absent = 0.5;
  // The temperature of every sample when the file has no temperature_K column (none:
  // the data carry no temperature).
  std::optional<double> temperature_when_absent_K;
  // The sign convention the caller says the file has (--convention); none: what the file
  // says, else compression-positive. A file that says otherwise is an InputError.
  std::optional<SignConvention> convention;
};

// Throws InputError, one line naming the file, the row and the column (or the missing
// column), for an empty file, a missing column, a bad or non-finite cell, an opening
// outside [0, 1] or a temperature <= 0.
BenchData read_bench_csv(const std::filesystem::path& path, const BenchReadOptions& options = {});
// The same from text in memory; `source` stands for the file in messages.
BenchData parse_bench_csv(std::string_view text, std::string source,
                          const BenchReadOptions& options = {});

// The samples of several files as one data set, each sample keeping its file (for
// valve openings or temperatures measured apart); `source` names them all.
BenchData merge_bench_data(const std::vector<BenchData>& parts);
// The same data with velocity and force negated (the other sign convention).
BenchData mirrored(const BenchData& data);

// A synthetic bench run: at each opening, `points_per_opening` velocities evenly from
// -velocity_max to +velocity_max; force = StrutModel::damper_force_N + Gaussian noise of
// standard deviation noise_N; then round(outlier_fraction * samples) samples, drawn at
// random, get a gross error (a load-cell glitch) of either sign, of a size uniform
// between 10 % and 30 % of the largest |force| of the run. Deterministic in `seed`.
struct BenchSweep {
  std::vector<double> openings{0.05, 0.25, 0.5, 0.75, 1.0};
  double velocity_max_mps = 1.0;
  int points_per_opening = 41;
  double noise_N = 0.0;
  double outlier_fraction = 0.0;
  std::uint64_t seed = 1;
};
BenchData synthesize_bench_data(const StrutModel& strut, const BenchSweep& sweep);

// Writes velocity_m_per_s, valve_opening, force_N (12 significant digits), after
// `comment` lines prefixed with '#', in `convention` (rebound-positive: both columns
// negated and the `# convention = rebound-positive` line written). Throws InputError when
// the file cannot be written.
void write_bench_csv(const std::filesystem::path& path, const BenchData& data,
                     const std::vector<std::string>& comment = {},
                     SignConvention convention = SignConvention::compression_positive);

}  // namespace hydroride::optimize
