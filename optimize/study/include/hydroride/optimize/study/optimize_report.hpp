// The results of a design study for people and for the next command:
//   best.json       {"design": {"<key>": value, ...}, ...}: every key the best design
//                   sets (a tie lists each of its keys), so `hydroride simulate <study>
//                   --design DIR/best.json` can apply it as --set key=value; then its
//                   objective, constraints, metrics and where it was found. Nothing in it
//                   depends on the machine, the thread count or interruptions.
//                   With [validation], also the best design on the held-out scenarios:
//                   its objective, constraints and statistics there, and the
//                   overfitting warnings; the failsafe design's when it changes hardware.
//   summary.md      the best design against the reference, the passive truck and the
//                   start, per scenario or set (means with 95% intervals, improvements
//                   paired road by road) beside the paper's; validation beside training;
//                   the cost (evaluations, wall and CPU time)
//   convergence.svg the best feasible objective so far against evaluations, per search
#pragma once

#include <filesystem>
#include <string>

#include "hydroride/optimize/study/optimize_run.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::optimize {

void write_best_json(const std::filesystem::path& file, const studies::Study& study, const OptimizeSpec& spec,
                     const OptimizeRun& run);
std::string summary_markdown(const studies::Study& study, const OptimizeSpec& spec, const OptimizeRun& run);
void write_summary_markdown(const std::filesystem::path& file, const studies::Study& study,
                            const OptimizeSpec& spec, const OptimizeRun& run);
void write_convergence_svg(const std::filesystem::path& file, const OptimizeRun& run);

// Writes all three into `dir`.
void write_optimize_outputs(const std::filesystem::path& dir, const studies::Study& study,
                            const OptimizeSpec& spec, const OptimizeRun& run);

// Why a point is not feasible: the run's reason, or the constraints it violates.
std::string infeasibility(const OptimizeSpec& spec, const LoggedEvaluation& row);


}  // namespace hydroride::optimize
