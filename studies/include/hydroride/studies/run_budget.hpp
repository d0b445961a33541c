// The budget a command checks before it works: what a study (or a command line) asks
// for is estimated from its counts (scenarios, road samples, cells, steps) and refused
// with one line when it is past the limit, so a small input (a name listed 2 000 000
// times, a seed range of 20 000 roads, a 10^5 x 10^5 matrix) cannot make a run that
// grows without bound. Every limit is its default times `--budget` (Python: budget=), so
// one option raises them all together; docs/limits.md gives the formulas.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "hydroride/scenario.hpp"

namespace hydroride::studies {

struct RunBudget {
  double scale = 1.0;                  // --budget
  const char* option = "--budget ";    // how a refusal says to raise it (Python: "budget=")

  // Scenarios of the study, and of its validation (each a road held in memory).
  double max_scenarios() const { return 10000.0 * scale; }
  // Bytes of the sampled roads (16 a sample: two tracks of doubles), all held at once.
  double max_road_bytes() const { return 2.0 * (1 << 30) * scale; }
  // Runs (one candidate on one scenario) of one batch a command asks for at once.
  double max_cells() const { return 1.0e6 * scale; }
  // Core-seconds of simulation estimated from the step counts (scenario_limits.hpp's
  // per-step costs): 24 hours of one core.
  double max_core_s() const { return 86400.0 * scale; }
  // Bytes of a table a command builds from counts it was given (rainflow's matrix of
  // range x mean bins; a study's record of its evaluations, its sample designs), 8 bytes
  // a number.
  double max_table_bytes() const { return 1.0 * (1 << 30) * scale; }
};

// Throws InputError "--budget = <scale>: must be a finite number >= 1" (a budget lowers
// no limit: the defaults are what a run may do unasked).
void check_budget_scale(double scale, const std::string& what = "--budget");

// Throws InputError "<what>: <amount text>, past the budget of <limit text>; raise it with
// --budget <k>" when `amount` > `limit` (also when it is not a number). `unit` names the
// quantity ("cells", "bytes of roads"); `k` is the smallest whole budget that would do.
void check_within_budget(const std::string& what, double amount, double limit, const std::string& unit,
                         const RunBudget& budget);

struct Study;

// What running `candidates` candidates on every scenario of `study` (and of its validation
// when `with_validation`) costs: cells = scenarios x candidates; core-seconds = sum over
// the scenarios of steps x candidates x the per-step cost of a block
// (kEstimatedBlockStepCost_s / 8 per candidate, kEstimatedStepCost_s for a lone one).
struct WorkEstimate {
  double cells = 0.0;
  double core_s = 0.0;
};
WorkEstimate estimate_work(const Study& study, double candidates, bool with_validation);
WorkEstimate estimate_work(const std::vector<Scenario>& scenarios, double candidates);

// Throws InputError "<what>: ..." (check_within_budget) when `work` has more cells or
// core-seconds than `budget` allows.
void check_work(const std::string& what, const WorkEstimate& work, const RunBudget& budget);

// What a whole study run asks for, estimated from its counts once its driver has read
// them (an evaluation: one candidate on every scenario of `scenarios`):
//   core-seconds = evaluations x estimate_work(scenarios, evaluations) per candidate,
//   bytes        = evaluations x numbers_per_evaluation x 8 (what the run keeps of each).
// Throws InputError "<what>: ..." (check_within_budget) past max_core_s() or
// max_table_bytes(). A spectral study is costed as its time-domain runs: an upper bound.
void check_study_run(const std::string& what, double evaluations, double numbers_per_evaluation,
                     const std::vector<Scenario>& scenarios, const RunBudget& budget);

}  // namespace hydroride::studies
