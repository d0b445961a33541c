// Input rows to candidates, and batches of rows through the design problem's evaluator.
#include "hydroride/optimize/uq/uq_model.hpp"

#include <cmath>
#include <limits>

#include "hydroride/design_space.hpp"
#include "hydroride/optimize/common/batch_evaluator.hpp"
#include "hydroride/optimize/common/spectral_evaluator.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/strut.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride::optimize::uq {

namespace {

bool has_target(const std::vector<UncertainParameter>& uncertain, UncertainTarget target) {
  for (const auto& p : uncertain) {
    if (p.target == target) return true;
  }
  return false;
}

}  // namespace

void set_gas_temperature(Candidate& candidate, double temperature_K) {
  for (StrutParams* strut : {&candidate.truck.strut_front, &candidate.truck.strut_rear}) {
    if (strut->type != StrutType::hydropneumatic) continue;
    const double moles = vdw_moles(strut->gas_constants, strut->precharge_Pa, strut->gas_volume_m3,
                                   strut->precharge_temperature_K);
    strut->precharge_Pa = vdw_pressure_Pa(strut->gas_constants, moles, strut->gas_volume_m3, temperature_K);
    strut->precharge_temperature_K = temperature_K;
  }
}

UqModel::UqModel(const studies::Study& study, const OptimizeSpec& spec, std::vector<UncertainParameter> uncertain,
                 bool design_inputs)
    : study_(study), spec_(spec), uncertain_(std::move(uncertain)), design_inputs_(design_inputs) {
  const bool payload = has_target(uncertain_, UncertainTarget::payload_fraction);
  const bool temperature = has_target(uncertain_, UncertainTarget::gas_temperature);
  for (const int s : spec_.scenarios) {
    Scenario& scenario = study_.scenarios[s];
    if (payload) {
      if (scenario.payload_offset_m != 0.0)
        throw InputError("scenario " + scenario.name + ": an uncertain payload needs scenarios without a lateral "
                         "payload offset (it has payload_offset_m = " + std::to_string(scenario.payload_offset_m) + ")");
      scenario.payload_fraction = -1.0;
      scenario.load_case = kUncertainPayloadCase;
    }
    if (temperature) scenario.gas_temperature_K = 0.0;
  }
  problem_ = std::make_unique<DesignProblem>(study_, spec_);
  if (design_inputs_) {
    for (const auto& v : spec_.variables) input_names_.push_back(v.name);
  }
  for (const auto& p : uncertain_) input_names_.push_back(p.name);
}

OT::Distribution UqModel::input_distribution() const {
  OT::Collection<OT::Distribution> marginals;
  for (int i = 0; i < design_inputs(); ++i) marginals.add(OT::Uniform(0.0, 1.0));
  for (const auto& p : uncertain_) marginals.add(p.distribution);
  OT::ComposedDistribution joint(marginals);
  OT::Description names(input_names_.size());
  for (std::size_t i = 0; i < input_names_.size(); ++i) names[i] = input_names_[i];
  joint.setDescription(names);
  return joint;
}

double UqModel::physical_value(int input, double value) const {
  return input < design_inputs() ? problem_->space().value_of_unit(input, value) : value;
}

Candidate UqModel::candidate(const double* row, std::string& problem) const {
  problem.clear();
  const int d = design_inputs();
  std::vector<double> design = spec_.start;
  for (int i = 0; i < d; ++i) design[i] = problem_->space().value_of_unit(i, row[i]);
  Candidate c = design_inputs_ ? problem_->candidate(design) : problem_->base();
  // Keys first, then the payload (the truck's load cases may carry uncertain keys), then
  // the gas temperature (it re-states the precharge a tolerance has already scaled).
  for (std::size_t k = 0; k < uncertain_.size(); ++k) {
    const auto& p = uncertain_[k];
    if (p.target != UncertainTarget::candidate_keys) continue;
    for (const auto& key : p.keys) {
      double* value = candidate_value(c, key);
      *value = p.factor ? *value * row[d + k] : row[d + k];
    }
  }
  for (std::size_t k = 0; k < uncertain_.size(); ++k) {
    if (uncertain_[k].target != UncertainTarget::payload_fraction) continue;
    try {
      LoadCase load = payload_body(c.truck, row[d + k], 0.0).load;
      load.name = kUncertainPayloadCase;
      c.truck.load_cases.push_back(load);
    } catch (const std::invalid_argument& error) {
      problem = std::string("payload fraction ") + std::to_string(row[d + k]) + ": " + error.what();
      return problem_->base();
    }
  }
  for (std::size_t k = 0; k < uncertain_.size(); ++k) {
    if (uncertain_[k].target != UncertainTarget::gas_temperature) continue;
    try {
      set_gas_temperature(c, row[d + k]);
    } catch (const std::exception& error) {
      problem = std::string("gas temperature ") + std::to_string(row[d + k]) + " K: " + error.what();
      return problem_->base();
    }
  }
  return c;
}

std::vector<PointResult> UqModel::evaluate(const OT::Sample& rows, cluster::CellExecutor& executor,
                                          int threads) const {
  const std::size_t n = rows.getSize();
  std::vector<Candidate> candidates;
  std::vector<std::size_t> runnable;
  std::vector<PointResult> results(n);
  std::vector<double> row(rows.getDimension());
  std::string problem;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < row.size(); ++j) row[j] = rows(i, j);
    Candidate c = candidate(row.data(), problem);
    if (!problem.empty()) {
      results[i].status = RunStatus::infeasible;
      results[i].reason = problem;
      results[i].metrics.assign(problem_->scenarios().size(),
                                std::vector<double>(problem_->metric_names().size(),
                                                    std::numeric_limits<double>::quiet_NaN()));
      continue;
    }
    runnable.push_back(i);
    candidates.push_back(std::move(c));
  }
  // The study's fidelity: simulated, or (fidelity = "spectral") the linear model's RMS.
  std::vector<PointResult> ran = StudyEvaluator(*problem_, executor, threads).run(candidates);
  for (std::size_t m = 0; m < runnable.size(); ++m) results[runnable[m]] = std::move(ran[m]);
  return results;
}

double UqModel::output(const OutputSpec& output, const PointResult& point) const {
  if (point.status != RunStatus::ok) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> values;
  for (const auto& scenario : point.metrics) values.push_back(scenario[output.metric_index]);
  return studies::aggregate(output.aggregate, values, spec_.scenario_weights);
}

}  // namespace hydroride::optimize::uq
