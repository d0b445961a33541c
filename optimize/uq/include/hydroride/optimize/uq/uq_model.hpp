// The hydroride model as the sensitivity and uncertainty studies see it: a row of input
// values (the design variables' unit-cube coordinates, then the uncertain parameters'
// values, in that order) becomes one candidate, and a sample of rows becomes one batch
// through the SimulatorEvaluator (the cell executor: this process's threads or the
// ranks of an MPI job), every candidate on every evaluated scenario. Outputs are metrics
// aggregated over the scenarios with their weights.
//
// Scenario keys are carried by the candidate (uq_spec.hpp explains how), so the study's
// scenarios are adjusted once here: with an uncertain payload they drive the candidate's
// "uncertain_payload" load case, with an uncertain gas temperature they leave the
// temperature to the candidate's struts.
//
// Deterministic: a row's candidate depends on the row alone and the evaluation on the
// candidate alone, so results do not depend on the batch, thread or rank.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <openturns/OT.hxx>

#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/uq/uq_spec.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::optimize::uq {

inline constexpr const char* kUncertainPayloadCase = "uncertain_payload";

class UqModel {
 public:
  // `design_inputs`: the [design] variables are inputs (uniform in their unit coordinate);
  // otherwise the candidate keeps the study's values of them. Throws InputError when an
  // uncertain payload meets a scenario with a lateral payload offset.
  UqModel(const studies::Study& study, const OptimizeSpec& spec, std::vector<UncertainParameter> uncertain,
          bool design_inputs);
  UqModel(const UqModel&) = delete;
  UqModel& operator=(const UqModel&) = delete;

  const std::vector<std::string>& input_names() const { return input_names_; }
  // The joint law of the inputs (independent): Uniform(0, 1) per design variable, then
  // each uncertain parameter's distribution.
  OT::Distribution input_distribution() const;
  const DesignProblem& problem() const { return *problem_; }
  const std::vector<UncertainParameter>& uncertain() const { return uncertain_; }
  int design_inputs() const { return design_inputs_ ? problem_->dimension() : 0; }

  // The candidate of one input row, or "" in `problem` and the base candidate when the
  // row cannot make one (a payload the truck's load cases cannot scale to).
  Candidate candidate(const double* row, std::string& problem) const;
  // The physical value of input i at row value `value` (design variables: from unit).
  double physical_value(int input, double value) const;
  // Every row on every evaluated scenario through `executor` (SimulatorEvaluator),
  // `threads` per process (<= 0: all cores).
  std::vector<PointResult> evaluate(const OT::Sample& rows, cluster::CellExecutor& executor, int threads) const;
  // The output of a point: its metric aggregated over the scenarios; NaN unless it ran.
  double output(const OutputSpec& output, const PointResult& point) const;

 private:
  studies::Study study_;  // the study's scenarios adjusted for the scenario keys
  OptimizeSpec spec_;
  std::vector<UncertainParameter> uncertain_;
  bool design_inputs_;
  std::unique_ptr<DesignProblem> problem_;
  std::vector<std::string> input_names_;
};

// The candidate with the gas of every strut at temperature `temperature_K`: the same
// charge (moles from the precharge at its temperature), the precharge re-stated at T.
void set_gas_temperature(Candidate& candidate, double temperature_K);

}  // namespace hydroride::optimize::uq
