// A UQ study's samples for the Python module (study_samples.hpp): the same model, rows and
// outputs as `hydroride sensitivity` and `hydroride uncertainty`.
#include "study_samples.hpp"

#include <cmath>

#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/uq/uq_spec.hpp"
#include "number_text.hpp"

namespace hydroride::python {

StudySamples::StudySamples(const studies::StudyDocument& document, const studies::Study& study,
                           const optimize::OptimizeSpec& spec) {
  const Candidate base = optimize::base_candidate(study, spec);
  std::vector<optimize::uq::UncertainParameter> uncertain = optimize::uq::read_uncertain(document, base, spec);
  const std::vector<std::string> metrics = optimize::problem_metric_names(base, spec);
  // The analysis the study runs: sensitivity when it has that table (it decides whether
  // the design varies), else uncertainty (the design held at the study's values).
  bool design_inputs = false;
  if (document.root().contains("sensitivity")) {
    const optimize::uq::SensitivitySpec s =
        optimize::uq::read_sensitivity_spec(document, metrics, !uncertain.empty(), !spec.variables.empty());
    design_inputs = s.design;
    outputs_ = s.outputs;
  } else {
    outputs_ = optimize::uq::read_uncertainty_spec(document, metrics).outputs;
  }
  model_ = std::make_unique<optimize::uq::UqModel>(study, spec, std::move(uncertain), design_inputs);
  for (const auto& o : outputs_) output_names_.push_back(optimize::uq::output_name(o));
}

StudySamples::Answers StudySamples::evaluate(const std::vector<double>& values, int rows, int columns, int threads,
                                             const studies::RunBudget& budget) const {
  const auto& names = input_names();
  const int d = static_cast<int>(names.size());
  if (columns != d)
    throw InputError("X has " + std::to_string(columns) + " columns: expected " + std::to_string(d) +
                     " (one per input of the study's samples: see Study.sample_inputs)");
  const optimize::DesignProblem& p = problem();
  const std::string what = "evaluate_samples: X of " + std::to_string(rows) + " rows";
  studies::check_work(what, studies::estimate_work(p.scenarios(), rows), budget);
  const double bytes = static_cast<double>(rows) *
                       (sizeof(Candidate) + p.scenarios().size() * (p.metric_names().size() * sizeof(double) + 64));
  studies::check_within_budget(what + " (candidates and cells in memory)", bytes, budget.max_table_bytes(), "bytes",
                               budget);
  const OT::Distribution law = model_->input_distribution();
  const OT::Interval range = law.getRange();
  OT::Sample sample(static_cast<OT::UnsignedInteger>(rows), static_cast<OT::UnsignedInteger>(d));
  for (int r = 0; r < rows; ++r) {
    for (int i = 0; i < d; ++i) {
      const double x = values[static_cast<std::size_t>(r) * d + i];
      const double lower = range.getLowerBound()[i], upper = range.getUpperBound()[i];
      const bool below = range.getFiniteLowerBound()[i] && x < lower;
      const bool above = range.getFiniteUpperBound()[i] && x > upper;
      if (!std::isfinite(x) || below || above)
        throw InputError("X[" + std::to_string(r) + ", " + std::to_string(i) + "] (" + names[i] + ") = " +
                         number_text(x) + ": expected a finite value within its law's range [" +
                         number_text(lower) + ", " + number_text(upper) + "]" +
                         (i < model_->design_inputs() ? " (a design variable's unit coordinate)" : ""));
      sample(r, i) = x;
    }
  }
  Answers answers;
  if (rows == 0) return answers;
  cluster::LocalExecutor executor;
  answers.points = model_->evaluate(sample, executor, threads);
  for (const auto& point : answers.points) {
    for (const auto& o : outputs_) answers.outputs.push_back(model_->output(o, point));
  }
  return answers;
}

}  // namespace hydroride::python
