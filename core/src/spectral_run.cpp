// The spectral cell (spectral_run.hpp).
#include "hydroride/spectral_run.hpp"

#include <cstdio>
#include <exception>

#include "hydroride/linear_model.hpp"
#include "hydroride/spectral.hpp"
#include "hydroride/thread_team.hpp"

namespace hydroride {

RunResult spectral_run(const Scenario& scenario, const RoadSpectrum& road, const Candidate& candidate) {
  RunResult run;
  // The readers refuse such a law where it is designed or scores; a marker beside a
  // spectral term may still bring one, and gets no spectral figure rather than an abort.
  if (!has_linear_form(candidate.controller.law)) {
    run.status = RunStatus::infeasible;
    run.reason = "controller " + candidate.controller.name + ": " + control_law_name(candidate.controller.law) +
                 " has no linear form";
    return run;
  }
  const LinearTruck truck = linear_truck(candidate, scenario.load_case, scenario.gas_temperature_K);
  if (!truck.feasible) {
    run.status = RunStatus::infeasible;
    run.reason = truck.reason;
    return run;
  }
  const EquivalentLinearSystem linear = equivalent_linear_system(truck, road, scenario.speed_mps);
  if (!linear.converged) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the statistical linearisation of the dampers did not settle (last relative change %.3g after %d "
                  "iterations)",
                  linear.last_change, linear.iterations);
    run.status = RunStatus::diverged;
    run.reason = text;
    return run;
  }
  run.metrics = spectral_metrics(truck, linear.rms);
  return run;
}

std::vector<RunResult> spectral_batch(const Scenario& scenario, const RoadSpectrum& road,
                                      const std::vector<Candidate>& candidates, int threads) {
  std::vector<RunResult> runs(candidates.size());
  std::vector<std::exception_ptr> errors(candidates.size());
  const int team = thread_team(threads);
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (long k = 0; k < static_cast<long>(candidates.size()); ++k) {
    // An exception must not leave an OpenMP region: keep it for after the loop.
    try {
      runs[k] = spectral_run(scenario, road, candidates[k]);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  }
  for (const auto& error : errors) {
    if (error) std::rethrow_exception(error);
  }
  return runs;
}

}  // namespace hydroride
