// What a spectral study reports of its time-domain confirmation, in every driver: how
// well the spectral ranking of the designs it kept holds when they are simulated (a rank
// correlation), and how fast each side evaluated in the same run.
//
// Cost: O(n log n). Throws nothing.
#pragma once

#include <string>
#include <vector>

#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/common/spectral_evaluator.hpp"

namespace hydroride::optimize {

// Spearman's rank correlation of a and b (same size >= 2; ties take their mean rank):
// 1 when the two orders agree, -1 when one reverses the other; NaN below two values or
// when one side is constant.
double spearman_rank_correlation(const std::vector<double>& a, const std::vector<double>& b);

// Evaluations (a candidate on every training scenario) and the seconds they took, per
// fidelity, in this session.
struct FidelitySpeed {
  long spectral_candidates = 0, time_candidates = 0;
  double spectral_seconds = 0.0, time_seconds = 0.0;
};

// The time-domain results of `candidates`, timed into speed.time_*.
std::vector<PointResult> simulate_timed(const SimulatorEvaluator& simulator, const std::vector<Candidate>& candidates,
                                        FidelitySpeed& speed);

// "Speed (this session): N spectral evaluations at R/s against M time-domain evaluations
// at R/s (the confirmation): K times faster." A line of summary.md: its figures depend on
// the machine, and tests/mpi/common.sh strips them from comparisons.
std::string speed_line(const FidelitySpeed& speed);

}  // namespace hydroride::optimize
