// Points of the design space to candidates, and the static check of a candidate.
#include "hydroride/optimize/common/design_problem.hpp"

#include <algorithm>

#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/spectral.hpp"
#include "hydroride/strut.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride::optimize {

void PointResult::start_cells(std::size_t scenarios) {
  scenario_status.assign(scenarios, RunStatus::ok);
  scenario_reason.assign(scenarios, "");
}

void PointResult::fail_all(RunStatus why, const std::string& problem) {
  status = why;
  reason = problem;
  scenario_status.assign(scenario_status.size(), why);
  scenario_reason.assign(scenario_reason.size(), problem);
}

void PointResult::fail_cell(std::size_t scenario, const std::string& scenario_name, RunStatus why,
                            const std::string& problem) {
  if (scenario_status.empty()) start_cells(metrics.size());
  scenario_status[scenario] = why;
  scenario_reason[scenario] = problem;
  if (status != RunStatus::ok) return;
  status = why;
  reason = "scenario " + scenario_name + ": " + problem;
}

DesignProblem::DesignProblem(const studies::Study& study, const OptimizeSpec& spec)
    : study_(&study), base_(base_candidate(study, spec)), space_(spec.variables, base_) {
  for (const int s : spec.scenarios) {
    scenarios_.push_back(study.scenarios[s]);
    scenario_names_.push_back(study.scenarios[s].name);
    road_spectra_.push_back(study.road_spectra[s]);
  }
  for (std::size_t k = 0; k < spec.scenarios.size(); ++k) {
    std::size_t twin = 0;
    while (study.scenario_info[spec.scenarios[twin]].identity != study.scenario_info[spec.scenarios[k]].identity) ++twin;
    seed_free_twin_.push_back(static_cast<int>(twin));
  }
  metric_names_ = problem_metric_names(base_, spec);
  fidelity_ = spec.fidelity;
}

std::vector<std::string> problem_metric_names(const Candidate& base, const OptimizeSpec& spec) {
  if (spec.fidelity == Fidelity::spectral) return spectral_metric_names(base);
  std::vector<std::string> names = metric_names_of(base);
  names.insert(names.end(), spec.spectral_columns.begin(), spec.spectral_columns.end());
  return names;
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


}  // namespace hydroride::optimize
