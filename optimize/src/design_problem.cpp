// Points of the design space to candidates, and batches of candidates to PointResults
// through core::evaluate, cell by cell over threads.
#include "hydroride/optimize/design_problem.hpp"

#include <omp.h>

#include <algorithm>
#include <exception>
#include <limits>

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

  // Cells of (scenario, block of runnable candidates); each cell writes only its own
  // candidates' entries for its scenario.
  // A block costs about the same however few of its lanes are used, so cells are as
  // full as they can be while still giving every thread one.
  const int team = threads > 0 ? threads : omp_get_max_threads();
  const int n = static_cast<int>(runnable.size());
  const int wanted = std::min(n, (team + scenario_count - 1) / std::max(1, scenario_count));
  const int blocks = std::max((n + kBlockSize - 1) / kBlockSize, wanted);
  const int chunk = blocks > 0 ? (n + blocks - 1) / blocks : 1;
  struct Cell { int scenario, first, size; };
  std::vector<Cell> cells;
  for (int s = 0; s < scenario_count; ++s) {
    for (int first = 0; first < n; first += chunk) cells.push_back({s, first, std::min(chunk, n - first)});
  }
  std::vector<RunStatus> status(static_cast<std::size_t>(count) * scenario_count, RunStatus::ok);
  std::vector<std::string> reason(status.size());
  std::vector<std::exception_ptr> errors(cells.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (int k = 0; k < static_cast<int>(cells.size()); ++k) {
    // An exception must not leave an OpenMP region: keep it for after the loop.
    try {
      const Cell& cell = cells[k];
      std::vector<Candidate> block;
      block.reserve(cell.size);
      for (int m = 0; m < cell.size; ++m) block.push_back(candidates[runnable[cell.first + m]]);
      const MetricsTable table = hydroride::evaluate({scenarios_[cell.scenario]}, block, {1});
      for (int m = 0; m < cell.size; ++m) {
        const int c = runnable[cell.first + m];
        const std::size_t at = static_cast<std::size_t>(c) * scenario_count + cell.scenario;
        status[at] = table.status(m, 0);
        reason[at] = table.reason(m, 0);
        if (status[at] != RunStatus::ok) continue;
        for (std::size_t i = 0; i < metric_names_.size(); ++i) {
          const int column = table.metric_index(metric_names_[i]);
          if (column >= 0) results[c].metrics[cell.scenario][i] = table.value(m, 0, column);
        }
      }
    } catch (...) {
      errors[k] = std::current_exception();
    }
  }
  for (const auto& error : errors) {
    if (error) std::rethrow_exception(error);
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
