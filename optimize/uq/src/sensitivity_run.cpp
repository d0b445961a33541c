// Morris and Sobol designs through the recorded batch evaluator.
#include "hydroride/optimize/uq/sensitivity_run.hpp"

#include <chrono>
#include <cstdio>

#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/uq/batch_function.hpp"
#include "hydroride/optimize/uq/uq_model.hpp"

namespace hydroride::optimize::uq {

std::vector<InputInfo> describe_inputs(const UqModel& model, const OptimizeSpec& spec) {
  std::vector<InputInfo> inputs;
  const auto join = [](const std::vector<std::string>& keys) {
    std::string text;
    for (const auto& k : keys) text += (text.empty() ? "" : ", ") + k;
    return text;
  };
  for (int i = 0; i < model.design_inputs(); ++i) {
    const auto& v = spec.variables[i];
    char law[160];
    std::snprintf(law, sizeof law, "design: uniform over [%.6g, %.6g]%s", v.lower, v.upper,
                  v.scale == Scale::log ? " in log" : "");
    inputs.push_back({v.name, law, join(v.keys)});
  }
  for (const auto& p : model.uncertain())
    inputs.push_back({p.name, (p.factor ? "factor " : "") + p.law, join(p.keys)});
  return inputs;
}

OT::Sample output_sample(const UqModel& model, const std::vector<OutputSpec>& outputs,
                         const std::vector<PointResult>& points, const std::string& what) {
  OT::Sample sample(points.size(), outputs.size());
  int failed = 0;
  std::string first;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].status != RunStatus::ok) {
      if (failed++ == 0) first = "sample " + std::to_string(i) + ": " + points[i].reason;
      continue;
    }
    for (std::size_t o = 0; o < outputs.size(); ++o) sample(i, o) = model.output(outputs[o], points[i]);
  }
  if (failed > 0)
    throw InputError(std::to_string(failed) + " of " + std::to_string(points.size()) + " " + what +
                     " samples did not run (first, " + first + "): the indices need every sample to run; "
                     "narrow the [design] bounds or the [uncertain] laws to where the truck stands");
  OT::Description names(outputs.size());
  for (std::size_t o = 0; o < outputs.size(); ++o) names[o] = output_name(outputs[o]);
  sample.setDescription(names);
  return sample;
}

SensitivityRun run_sensitivity(const studies::StudyDocument& document, const studies::Study& study,
                               const OptimizeSpec& spec, SampleRunOptions options) {
  const auto start = std::chrono::steady_clock::now();
  const Candidate base = base_candidate(study, spec);
  std::vector<UncertainParameter> uncertain = read_uncertain(document, base, spec);
  SensitivityRun run;
  run.study = study.name;
  run.spec = read_sensitivity_spec(document, problem_metric_names(base, spec), !uncertain.empty(), !spec.variables.empty());
  const UqModel model(study, spec, std::move(uncertain), run.spec.design);
  run.inputs = describe_inputs(model, spec);
  run.scenarios = model.problem().scenario_names();
  for (const auto& o : run.spec.outputs) run.outputs.push_back(output_name(o));
  options.batch = run.spec.batch;
  // Morris: r (d + 1) samples; Sobol: N (d + 2); checked before a design is drawn.
  const double d = static_cast<double>(run.inputs.size());
  const double samples = (run.spec.morris ? run.spec.morris_settings.trajectories * (d + 1.0) : 0.0) +
                         (run.spec.sobol ? run.spec.sobol_settings.base_samples * (d + 2.0) : 0.0);
  const DesignProblem& problem = model.problem();
  studies::check_study_run(document.name() + ": sensitivity, the whole run", samples,
                           d + static_cast<double>(problem.metric_names().size() * problem.scenarios().size()),
                           problem.scenarios(), options.budget);
  SampleRecorder recorder(options, document, "sensitivity", model, run.spec.outputs);
  const OT::Distribution inputs = model.input_distribution();

  // One OpenTURNS function per design: its batch call runs the whole design, recorded.
  const auto model_function = [&](int search, const std::string& phase) {
    return batch_function(
        [&, search, phase](const OT::Sample& rows) {
          return output_sample(model, run.spec.outputs, recorder.run(model, rows, search, phase), phase);
        },
        model.input_names(), run.outputs);
  };
  if (run.spec.morris) run.morris = morris_analysis(inputs, model_function(0, "morris"), run.spec.morris_settings);
  if (run.spec.sobol) run.sobol = sobol_analysis(inputs, model_function(1, "sobol"), run.spec.sobol_settings);
  run.session_evaluations = recorder.session_evaluations();
  run.replayed = recorder.replayed_evaluations();
  run.session_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace hydroride::optimize::uq
