// Points of the design space to candidates, and batches of candidates to PointResults
// through the cell executor (threads, or MPI ranks).
#include "hydroride/optimize/common/design_problem.hpp"

#include <algorithm>
#include <limits>

#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/strut.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride::optimize {

DesignProblem::DesignProblem(const studies::Study& study, const OptimizeSpec& spec)
    : study_(&study), base_(base_candidate(study, spec)), space_(spec.variables, base_) {
  for (const int s : spec.scenarios) {
    scenarios_.push_back(study.scenarios[s]);
    scenario_names_.push_back(study.scenarios[s].name);
  }
  metric_names_ = metric_names_of(base_);
}

std::vector<double> DesignProblem::values_of_unit(const std::vector<double>& unit) const {
  std::vector<double> values(unit.size());
  for (int i = 0; i < dimension(); ++i) values[i] = space_.value_of_unit(i, unit[i]);
  return values;
}

std::vector<double> DesignProblem::unit_of_values(const std::vector<double>& values) const {
  std::vector<double> unit(values.size());
  for (int i = 0; i < dimension(); ++i) unit[i] = std::clamp(space_.unit_of_value(i, values[i]), 0.0, 1.0);
  return unit;
}

Candidate DesignProblem::candidate(const std::vector<double>& values) const {
  return space_.apply(base_, values.data());
}

Candidate DesignProblem::study_candidate(const std::string& controller) const {
  for (const auto& c : study_->controllers) {
    if (c.name == controller) return {study_->truck, c};
  }
  throw InputError("the study runs no controller '" + controller + "'");
}

std::string static_infeasibility(const Candidate& candidate) {
  const TruckParams& truck = candidate.truck;
  for (const auto& load : truck.load_cases) {
    for (const Axle axle : {Axle::front, Axle::rear}) {
      const StrutParams& strut = truck.strut(axle);
      const StrutModel model(strut, static_strut_load_N(load, axle), strut.precharge_temperature_K);
      if (!model.feasible())
        return std::string("strut ") + axle_name(axle) + ", load case " + load.name + ": " + model.reason();
    }
  }
  return "";
}

std::vector<PointResult> DesignProblem::evaluate(const std::vector<Candidate>& candidates, int threads) const {
  const int count = static_cast<int>(candidates.size());
  const int scenario_count = static_cast<int>(scenarios_.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<PointResult> results(candidates.size());
  std::vector<int> runnable;
  for (int c = 0; c < count; ++c) {
    results[c].metrics.assign(scenario_count, std::vector<double>(metric_names_.size(), nan));
    const std::string problem = static_infeasibility(candidates[c]);
    if (problem.empty()) {
      runnable.push_back(c);
    } else {
      results[c].status = RunStatus::infeasible;
      results[c].reason = problem;
    }
  }

  // The runnable candidates on every scenario, cell by cell wherever the executor runs
  // them (this process's threads, or the ranks of an MPI job): no number depends on that.
  std::vector<Candidate> batch;
  batch.reserve(runnable.size());
  for (const int c : runnable) batch.push_back(candidates[c]);
  const cluster::RunGrid grid = cluster::evaluate_grid(scenarios_, batch, threads);
  std::vector<RunStatus> status(static_cast<std::size_t>(count) * scenario_count, RunStatus::ok);
  std::vector<std::string> reason(status.size());
  for (int s = 0; s < scenario_count; ++s) {
    for (std::size_t m = 0; m < runnable.size(); ++m) {
      const RunResult& run = grid[s][m];
      const int c = runnable[m];
      const std::size_t at = static_cast<std::size_t>(c) * scenario_count + s;
      status[at] = run.status;
      reason[at] = run.reason;
      if (run.status != RunStatus::ok) continue;
      for (std::size_t i = 0; i < metric_names_.size(); ++i) {
        for (const auto& [name, value] : run.metrics) {
          if (name == metric_names_[i]) results[c].metrics[s][i] = value;
        }
      }
    }
  }
  for (const int c : runnable) {
    for (int s = 0; s < scenario_count; ++s) {
      const std::size_t at = static_cast<std::size_t>(c) * scenario_count + s;
      if (status[at] == RunStatus::ok || results[c].status != RunStatus::ok) continue;
      results[c].status = status[at];
      results[c].reason = "scenario " + scenario_names_[s] + ": " + reason[at];
    }
  }
  return results;
}

}  // namespace hydroride::optimize
