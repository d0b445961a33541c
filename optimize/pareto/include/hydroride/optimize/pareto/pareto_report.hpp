// The results of a Pareto study, for people and for other tools:
//   front.csv   one row per front point: the design variables (physical values), then
//               obj_<name> per objective, then where it was found (search, eval, phase)
//   front.json  objectives (name, label, combine, reference), hypervolume,
//               reference_point, evaluations (the method's), front_points, spread, the
//               points themselves, the marker designs (and whether the front dominates
//               each, by which point), the subproblems, and, when the peer ran, peer:
//               algorithm, population, generations, evaluations, hypervolume, front_points,
//               its points as ours are written (design, objectives, validation), and
//               comparison: per front (ours, peer) its hypervolume, widest gap and the
//               points the other front dominates, on training and validation roads;
//               with [validation], each point's and marker's objectives, constraints and
//               paired improvements on the held-out scenarios, and the warnings; for a
//               spectral study, time_domain_confirmation: each front point simulated,
//               its objectives with objectives_ci95 (per objective [low, high] over the
//               roads, or null) and, with [validation], validation_objectives,
//               validation_objectives_ci95 and validation_feasible
//   summary.md  the same for reading
// None of it depends on the machine, the thread count or interruptions, but the Cost
// section's line "Cost of this session: ..." (the run times are in evaluations.csv).
#pragma once

#include <filesystem>
#include <string>

#include "hydroride/optimize/pareto/pareto_run.hpp"
#include "hydroride/optimize/pareto/pareto_spec.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::optimize {

void write_front_csv(const std::filesystem::path& file, const ParetoSpec& spec, const ParetoRun& run);
void write_front_json(const std::filesystem::path& file, const studies::Study& study, const ParetoSpec& spec,
                      const ParetoRun& run);
// The summary's comparison of the method (labelled `method`) with the peer: both fronts'
// hypervolume, widest gap and mutual dominance on training and validation roads.
std::string comparison_markdown(const std::string& method, const ParetoRun& run);
// The summary's Cost section: designs and scenario runs per stage, and this session's
// wall-clock time (the only line of the summary that depends on the machine).
std::string cost_markdown(const std::string& method, const ParetoRun& run);
std::string pareto_summary_markdown(const studies::Study& study, const ParetoSpec& spec, const ParetoRun& run);

// Writes the three into `dir`.
void write_pareto_outputs(const std::filesystem::path& dir, const studies::Study& study, const ParetoSpec& spec,
                          const ParetoRun& run);

}  // namespace hydroride::optimize
