// The linear model's answer for one candidate on one scenario (docs/model.md 14), in the
// simulator's shape: a RunResult whose metrics are spectral_metrics' (the RMS figures
// expected over every realisation of the scenario's road, so its seed plays no part), or
// infeasible / diverged with the reason. This is the spectral cell every executor runs,
// beside simulate_batch's time-domain cell (cluster/cell_executor.hpp).
//
// The truck is linearised about its static state under the scenario's load case and gas
// temperature, its orifice dampers statistically linearised on the road spectrum at the
// scenario's speed; skyhook-type laws enter as their ideal linear counterpart (clipped_lq
// as its unclipped state feedback); a law without a linear form (has_linear_form():
// skyhook_onoff, add, sh_add) is infeasible here. Each run depends on its
// candidate, scenario and spectrum alone: the same bits at any thread count or rank.
#pragma once

#include <vector>

#include "hydroride/metrics.hpp"
#include "hydroride/road.hpp"
#include "hydroride/scenario.hpp"
#include "hydroride/simulate.hpp"

namespace hydroride {

RunResult spectral_run(const Scenario& scenario, const RoadSpectrum& road, const Candidate& candidate);

// Every candidate, spread over `threads` OpenMP threads (<= 0: all cores); results in
// input order. Throws what the linear model threw, after every thread has finished.
std::vector<RunResult> spectral_batch(const Scenario& scenario, const RoadSpectrum& road,
                                      const std::vector<Candidate>& candidates, int threads);

}  // namespace hydroride
