// What `hydroride fit` writes: fit.json (coefficients with standard errors and 95 %
// intervals, goodness of fit, the solver's summary, warnings), the fitted truck file that
// `simulate`, `strut` and `optimize` accept, and the CSVs that scripts/plot_fit.py draws.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hydroride/optimize/fit/bench_data.hpp"
#include "hydroride/optimize/fit/damper_fit.hpp"
#include "hydroride/strut.hpp"
#include "hydroride/studies/study_document.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride::optimize {

// Where a fit came from, for the reports.
struct FitProvenance {
  std::string bench_file;  // every bench file, " + " between them
  // One entry per bench file: its samples, and the opening and temperature given for it
  // on the command line (NaN: from the file's column, or none).
  struct BenchFile {
    std::string file;
    std::size_t samples = 0;
    double opening = kNotAvailable;
    double temperature_K = kNotAvailable;
  };
  std::vector<BenchFile> bench_files;
  std::string strut_file;  // "<embedded reference truck>" when none was given
  std::string axle;        // "front" or "rear"
};

// Every file below throws InputError naming the file when it cannot be written; parent
// directories are created.

// { "bench_file", "strut_file", "axle", "model", "loss",
//   "coefficients": { key: { "symbol", "free", "initial", "value", "std_error",
//                            "ci95": [lo, hi], "at_bound" } },      (null where none)
//   "rmse_N", "rmse_inliers_N", "r2", "max_residual_N", "residual_sigma_N", "samples_used",
//   "samples_rejected", "outliers", "termination", "converged", "solver_report",
//   "starts": [...], "best_start" (index into starts), "correlation": { "keys", "matrix" }, "warnings", "notes",
//   "convention", "mirrored": { "r2", "rmse_N", "fits_better" },
//   "bench_files": [ { "file", "samples", "opening", "temperature_K" } ] }
void write_fit_json(const std::filesystem::path& file, const DamperFit& fit, const FitProvenance& from);

// The whole truck of `document` ([truck] as it is) with both struts written key by key
// from `truck`, whose strut on `axle` carries the fitted coefficients; comment lines
// first. Read back through StudyDocument and read_truck it gives `truck`'s struts exactly.
void write_fitted_truck_toml(const std::filesystem::path& file, const studies::StudyDocument& document,
                             const TruckParams& truck, const std::vector<std::string>& comment);
// One strut as TOML lines ("key = value"), every key the loader reads.
std::string strut_toml(const StrutParams& strut);

// Per sample: velocity_m_per_s, valve_opening, force_N (compression-positive whatever
// the file's convention), model_force_N, residual_N, outlier (1 when |residual| > 3 s),
// bench_file (the index of its file in fit.json's bench_files).
void write_fit_samples_csv(const std::filesystem::path& file, const BenchData& data, const DamperFit& fit);
// The fitted damper over -v..v at each opening (StrutModel::damper_force_N):
// velocity_m_per_s, force_N_opening_<x>...
void write_fit_curve_csv(const std::filesystem::path& file, const StrutModel& fitted,
                         const std::vector<double>& openings, double velocity_max_mps, int points);
// The openings to draw curves at: the data's distinct openings, or six quantiles of them
// when there are more than six.
std::vector<double> curve_openings(const BenchData& data);

}  // namespace hydroride::optimize
