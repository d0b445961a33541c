// What one run can honestly do, checked where a scenario is read, so that a slip of a
// unit or an exponent (dt_s = 1e-12, duration_s = 1e12) is an input error naming the key
// in well under a second instead of a run that would go on for days or fail deep inside.
//
// The limits and why:
// - dt_s >= 1e-6 s. The fastest dynamics of the model (the wheel hop at 4-7 Hz, the
//   valve's 100 Hz band, the bump stops' contact) are resolved a thousand times over at
//   1e-5 s; a finer step only costs time.
// - duration_s / dt_s <= 1e9 steps per run. Time: a step of one candidate costs about
//   0.2 us on a fast core (`hydroride bench`: 7 ms for the 40 000 steps of 40 s), so 1e9
//   steps is some 3 minutes of one core for each candidate on each scenario, hours for a
//   design study. The metrics accumulate as the run goes, so the step count costs no
//   memory (the time series of simulate --timeseries are bounded there).
// - road length / road_dx_m <= 1e8 samples. Memory: a road is two tracks of doubles,
//   16 bytes a sample, held for the whole run and sent to every MPI rank: 1e8 samples is
//   1.6 GB (the length a run needs is speed x duration_s plus the lead-in).
#pragma once

#include <string>

#include "hydroride/scenario.hpp"
#include "hydroride/studies/table_reader.hpp"

namespace hydroride::studies {

inline constexpr double kMinStep_s = 1e-6;
inline constexpr double kMaxRunSteps = 1e9;
inline constexpr double kMaxRoadSamples = 1e8;
// For estimates of a run's time only (never to decide a result), seconds of one core per
// step, measured on this project's 2-core VM: a lone candidate (`hydroride bench`: 7 ms
// for 40 000 steps, rounded up); a block of 2..16 candidates run together (0.4-0.6 us,
// whatever the lanes used); a run that records its time series (0.8 us).
inline constexpr double kEstimatedStepCost_s = 2e-7;
inline constexpr double kEstimatedBlockStepCost_s = 6e-7;
inline constexpr double kEstimatedRecordedStepCost_s = 1e-6;

// Throws InputError through `table` naming dt_s or duration_s when the step is too fine
// or the run has too many steps.
void check_run_steps(const TableReader& table, double duration_s, double dt_s);
// Throws InputError naming road_dx_m (when the table gives it and it is the cause) or
// duration_s when a road of `length_m` at `dx_m` has too many samples. A flat road is
// two samples whatever its length.
void check_road_samples(const TableReader& table, const std::string& road, double length_m, double dx_m);

// The steps of one run of `scenario`.
double run_steps(const Scenario& scenario);

}  // namespace hydroride::studies
