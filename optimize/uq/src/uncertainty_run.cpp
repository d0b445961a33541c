// One sample of the uncertain inputs through one or two designs, and its statistics.
#include "hydroride/optimize/uq/uncertainty_run.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/uq/propagation.hpp"

namespace hydroride::optimize::uq {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

DesignOutcome outcome_of(const std::string& label, const UqModel& model, const UncertaintySpec& spec,
                         const std::vector<PointResult>& points) {
  DesignOutcome d;
  d.label = label;
  const std::size_t n = points.size();
  d.outputs.assign(spec.outputs.size(), std::vector<double>(n, kNaN));
  d.events.assign(spec.events.size(), std::vector<double>(n, kNaN));
  for (std::size_t i = 0; i < n; ++i) {
    if (points[i].status != RunStatus::ok) {
      if (d.failed++ == 0) d.first_failure = "sample " + std::to_string(i) + ": " + points[i].reason;
      continue;
    }
    for (std::size_t o = 0; o < spec.outputs.size(); ++o) d.outputs[o][i] = model.output(spec.outputs[o], points[i]);
    for (std::size_t e = 0; e < spec.events.size(); ++e) {
      studies::AggregateSpec event{studies::AggregateKind::probability};
      event.event_op = spec.events[e].op;
      event.event_threshold = spec.events[e].threshold;
      d.events[e][i] = studies::event_holds(event, model.output(spec.events[e].value, points[i])) ? 1.0 : 0.0;
    }
  }
  d.failure = studies::wilson_interval(static_cast<double>(d.failed) / n, static_cast<double>(n));
  const auto ran = [](const std::vector<double>& values) {
    std::vector<double> kept;
    for (const double v : values) {
      if (!std::isnan(v)) kept.push_back(v);
    }
    return kept;
  };
  if (n - d.failed < 2)
    throw InputError(std::to_string(d.failed) + " of " + std::to_string(n) + " samples of " + label +
                     " did not run (first, " + d.first_failure + "): too few ran for any statistic");
  for (const auto& values : d.outputs) d.summaries.push_back(summarize_output(ran(values), kReportedQuantiles));
  for (const auto& values : d.events) d.event_rates.push_back(event_rate(ran(values), studies::EventOp::greater, 0.5));
  return d;
}

// design - baseline over the samples both ran.
studies::MeanInterval paired(const std::vector<double>& design, const std::vector<double>& baseline) {
  std::vector<double> a, b;
  for (std::size_t i = 0; i < design.size(); ++i) {
    if (std::isnan(design[i]) || std::isnan(baseline[i])) continue;
    a.push_back(design[i]);
    b.push_back(baseline[i]);
  }
  return studies::paired_difference_interval(a, b);
}

}  // namespace

UncertaintyRun run_uncertainty(const std::vector<DesignUnderStudy>& designs, SampleRunOptions options) {
  const auto start = std::chrono::steady_clock::now();
  if (designs.empty() || designs.size() > 2) throw std::invalid_argument("run_uncertainty: one or two designs");
  UncertaintyRun run;
  const DesignUnderStudy& first = designs.front();
  run.study = first.study->name;
  std::vector<std::unique_ptr<UqModel>> models;
  for (const auto& d : designs) {
    const Candidate base = base_candidate(*d.study, *d.spec);
    auto uncertain = read_uncertain(*d.document, base, *d.spec);
    if (uncertain.empty())
      throw InputError(d.document->name() + ": the study has no [uncertain.<name>] table: nothing to propagate");
    if (models.empty()) run.spec = read_uncertainty_spec(*d.document, problem_metric_names(base, *d.spec));
    models.push_back(std::make_unique<UqModel>(*d.study, *d.spec, std::move(uncertain), false));
  }
  if (models.size() == 2 && models[0]->input_names() != models[1]->input_names())
    throw InputError("the baseline's [uncertain] parameters differ from the design's");
  if (models.size() == 2 && models[0]->problem().scenario_names() != models[1]->problem().scenario_names())
    throw InputError("the baseline evaluates other scenarios than the design");
  const UqModel& model = *models.front();
  run.inputs = describe_inputs(model, *first.spec);
  run.scenarios = model.problem().scenario_names();
  for (const auto& o : run.spec.outputs) run.outputs.push_back(output_name(o));
  for (const auto& e : run.spec.events) run.events.push_back(e.name);
  options.batch = run.spec.batch;
  // Every design on every sample, checked before the sample is drawn.
  const DesignProblem& problem = model.problem();
  studies::check_study_run(first.document->name() + ": uncertainty, the whole run",
                           static_cast<double>(run.spec.samples) * static_cast<double>(models.size()),
                           static_cast<double>(run.inputs.size() +
                                               problem.metric_names().size() * problem.scenarios().size()),
                           problem.scenarios(), options.budget);

  const OT::Sample sample =
      propagation_sample(model.input_distribution(), run.spec.samples, run.spec.latin_hypercube, run.spec.seed);
  run.sample.assign(sample.getSize(), std::vector<double>(sample.getDimension()));
  for (std::size_t i = 0; i < sample.getSize(); ++i) {
    for (std::size_t j = 0; j < sample.getDimension(); ++j) run.sample[i][j] = sample(i, j);
  }
  SampleRecorder recorder(options, *first.document, "uncertainty", model, run.spec.outputs);
  for (std::size_t k = 0; k < models.size(); ++k) {
    const auto points = recorder.run(*models[k], sample, static_cast<int>(k), designs[k].label);
    run.designs.push_back(outcome_of(designs[k].label, *models[k], run.spec, points));
  }
  if (run.designs.size() == 2) {
    for (std::size_t o = 0; o < run.outputs.size(); ++o)
      run.output_differences.push_back(paired(run.designs[0].outputs[o], run.designs[1].outputs[o]));
    for (std::size_t e = 0; e < run.events.size(); ++e)
      run.event_differences.push_back(paired(run.designs[0].events[e], run.designs[1].events[e]));
  }
  run.session_evaluations = recorder.session_evaluations();
  run.replayed = recorder.replayed_evaluations();
  run.session_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace hydroride::optimize::uq
