// Points of the design space to candidates, and the static check of a candidate.
#include "hydroride/optimize/common/design_problem.hpp"

#include <algorithm>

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


}  // namespace hydroride::optimize
