// The checks of a run's budget (run_budget.hpp).
#include "hydroride/studies/run_budget.hpp"

#include <cmath>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/number_text.hpp"
#include "hydroride/studies/scenario_limits.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::studies {

namespace {

// Budgets and amounts to three figures: enough to see how far past the limit a run is.
std::string text(double value) { return number_text("%.3g", value); }

}  // namespace

void check_budget_scale(double scale, const std::string& what) {
  if (!(std::isfinite(scale) && scale >= 1.0 && scale <= 1e6))
    throw InputError(what + " = " + text(scale) + ": must be a number in [1, 1e6] (the factor on every limit)");
}

void check_within_budget(const std::string& what, double amount, double limit, const std::string& unit,
                         const RunBudget& budget) {
  if (amount <= limit) return;
  const double base = limit / budget.scale;
  const std::string raise = std::isfinite(amount) && amount / base <= 1e6
                                ? "raise it with " + std::string(budget.option) + text(std::ceil(amount / base))
                                : "no budget allows it";
  throw InputError(what + ": " + text(amount) + " " + unit + ", past the budget of " + text(limit) + " " + unit +
                   " (" + raise + ")");
}

WorkEstimate estimate_work(const std::vector<Scenario>& scenarios, double candidates) {
  // A lone candidate runs alone; more share blocks of 8 lanes (the kernel's narrower width).
  const double per_candidate_step_s =
      candidates <= 1.0 ? kEstimatedStepCost_s : kEstimatedBlockStepCost_s / 8.0;
  WorkEstimate work;
  for (const auto& scenario : scenarios) {
    work.cells += candidates;
    work.core_s += run_steps(scenario) * candidates * per_candidate_step_s;
  }
  return work;
}

WorkEstimate estimate_work(const Study& study, double candidates, bool with_validation) {
  WorkEstimate work = estimate_work(study.scenarios, candidates);
  if (with_validation) {
    const WorkEstimate validation = estimate_work(study.validation.scenarios, candidates);
    work.cells += validation.cells;
    work.core_s += validation.core_s;
  }
  return work;
}

void check_work(const std::string& what, const WorkEstimate& work, const RunBudget& budget) {
  check_within_budget(what + " (scenarios x candidates)", work.cells, budget.max_cells(), "runs", budget);
  check_within_budget(what + " (estimated from the step counts)", work.core_s, budget.max_core_s(), "core-seconds",
                      budget);
}

void check_study_run(const std::string& what, double evaluations, double numbers_per_evaluation,
                     const std::vector<Scenario>& scenarios, const RunBudget& budget) {
  check_within_budget(what + " (" + text(evaluations) + " evaluations, estimated from the step counts)",
                      estimate_work(scenarios, evaluations).core_s, budget.max_core_s(), "core-seconds", budget);
  check_within_budget(what + " (the record of " + text(evaluations) + " evaluations)",
                      evaluations * numbers_per_evaluation * 8.0, budget.max_table_bytes(), "bytes", budget);
}

}  // namespace hydroride::studies
