// Held-out validation of a design study, and the statistics of a design over a
// scenario set. A search sees only its training scenarios; at the end the designs it
// found are run on the validation scenarios (roads it never saw) and both are reported
// side by side, each figure a mean over the set's members with its 95% interval, and
// improvements paired over the same roads.
#pragma once

#include <string>
#include <vector>

#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/studies/set_statistics.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::optimize {

// The study and spec as they read on the validation scenarios: the study's scenarios
// are its validation scenarios of the evaluated kinds, and every term and constraint
// runs on the validation scenarios of its own kinds. Empty (no scenarios) without
// [validation].
struct ValidationView {
  studies::Study study;
  OptimizeSpec spec;
  bool empty() const { return spec.scenarios.empty(); }
};
ValidationView validation_view(const studies::Study& study, const OptimizeSpec& spec);

// A candidate's statistics over some of a problem's scenarios, against a baseline's.
struct MetricStatistics {
  std::string metric;
  studies::MeanInterval value, baseline;
  studies::MeanInterval improvement_pct;  // paired: 100 (1 - value / baseline) per scenario
  bool has_improvement = false;           // lower is better and the baseline is never 0
};
// One row per metric of `metrics`, over `scenarios` (positions in the results) with
// `weights` (per position in the results). Both results must have run.
std::vector<MetricStatistics> metric_statistics(const PointResult& design, const PointResult& baseline,
                                                const std::vector<std::string>& metrics,
                                                const std::vector<int>& scenarios, const std::vector<double>& weights);

// The scenarios of each group (a set, or a lone scenario) of a problem's scenarios, in
// order: positions in `names`.
struct ScenarioGroup {
  std::string name;
  std::vector<int> members;
};
std::vector<ScenarioGroup> scenario_groups(const std::vector<std::string>& groups);

// The plain warning of a validation that falls short of training: the training
// improvement lies above the validation interval. Empty when it does not.
std::string overfitting_warning(const std::string& what, const studies::MeanInterval& training,
                                const studies::MeanInterval& validation);

// True for the metrics where lower is better, so an improvement in percent means
// something (not min_stroke_use, energy_dissipated_J nor bumpstop_hits).
bool lower_is_better(const std::string& metric);

}  // namespace hydroride::optimize
