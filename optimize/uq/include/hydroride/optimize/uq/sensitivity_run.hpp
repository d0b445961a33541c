// `hydroride sensitivity`: Morris screening and Sobol indices of a study's outputs over
// its design variables and uncertain parameters (uq_spec.hpp), on the real model. Each
// design of experiments goes to the model as one OpenTURNS function call (a
// BatchEvaluation), which the sample recorder cuts into batches for the cell executor and
// records in DIR/evaluations.csv (search 0: Morris, 1: Sobol), so a killed run resumes.
//
// Every sample must run: a design region where the truck cannot stand (a static stroke
// outside the free stroke) has no metric to apportion, and the run stops with an
// InputError counting the samples that did not run and naming the first one's reason.
// Deterministic for a seed at any thread count, batch size or rank count.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hydroride/optimize/uq/morris.hpp"
#include "hydroride/optimize/uq/sample_run.hpp"
#include "hydroride/optimize/uq/sobol_analysis.hpp"
#include "hydroride/optimize/uq/uq_spec.hpp"

namespace hydroride::optimize::uq {

struct InputInfo {
  std::string name;
  std::string law;   // "design: uniform over [0.0005, 0.006] (log)", or the uncertain law
  std::string keys;  // the keys it sets, comma-separated
};

struct SensitivityRun {
  std::string study;
  std::vector<InputInfo> inputs;
  std::vector<std::string> outputs;     // output_name of each
  std::vector<std::string> scenarios;   // the evaluated scenarios
  SensitivitySpec spec;
  std::optional<MorrisResult> morris;
  std::optional<SobolResult> sobol;
  int session_evaluations = 0, replayed = 0;  // samples x scenarios are the runs
  double session_time_s = 0.0;
};

SensitivityRun run_sensitivity(const studies::StudyDocument& document, const studies::Study& study,
                               const OptimizeSpec& spec, SampleRunOptions options);

// The inputs of a model, described for reports.
std::vector<InputInfo> describe_inputs(const UqModel& model, const OptimizeSpec& spec);

// The model's outputs of every point as an OpenTURNS sample (columns: output_name); throws
// InputError when a point did not run, counting them and naming the first, in `what`.
OT::Sample output_sample(const UqModel& model, const std::vector<OutputSpec>& outputs,
                         const std::vector<PointResult>& points, const std::string& what);

}  // namespace hydroride::optimize::uq
