// The validation view of a study, and a design's statistics over a scenario set.
#include "hydroride/optimize/common/validation.hpp"

#include <cmath>
#include <cstdio>

namespace hydroride::optimize {

bool lower_is_better(const std::string& metric) {
  return metric != "min_stroke_use" && metric != "energy_dissipated_J" && metric != "bumpstop_hits";
}

ValidationView validation_view(const studies::Study& study, const OptimizeSpec& spec) {
  ValidationView view{study, spec};
  view.study.scenarios.clear();
  view.study.scenario_descriptions.clear();
  view.study.scenario_info.clear();
  view.study.road_spectra.clear();
  view.spec.scenarios.clear();
  view.spec.scenario_weights = spec.validation_weights;
  for (std::size_t k = 0; k < spec.validation.size(); ++k) {
    const int v = spec.validation[k];
    view.study.scenarios.push_back(study.validation.scenarios[v]);
    view.study.scenario_descriptions.push_back(study.validation.descriptions[v]);
    view.study.scenario_info.push_back(study.validation.info[v]);
    view.study.road_spectra.push_back(study.validation.road_spectra[v]);
    view.spec.scenarios.push_back(static_cast<int>(k));
  }
  for (std::size_t t = 0; t < view.spec.objective.terms.size(); ++t)
    view.spec.objective.terms[t].scenarios = spec.validation_terms[t];
  for (std::size_t c = 0; c < view.spec.constraints.size(); ++c)
    view.spec.constraints[c].scenarios = spec.validation_constraints[c];
  view.study.validation = {};
  view.spec.validation.clear();
  return view;
}

std::vector<MetricStatistics> metric_statistics(const PointResult& design, const PointResult& baseline,
                                                const std::vector<std::string>& metrics,
                                                const std::vector<int>& scenarios, const std::vector<double>& weights) {
  std::vector<MetricStatistics> rows;
  std::vector<double> w;
  for (const int s : scenarios) w.push_back(weights[s]);
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    MetricStatistics row;
    row.metric = metrics[m];
    std::vector<double> d, b;
    bool divisible = lower_is_better(metrics[m]);
    for (const int s : scenarios) {
      d.push_back(design.metrics[s][m]);
      b.push_back(baseline.metrics[s][m]);
      divisible = divisible && b.back() != 0.0;
    }
    row.value = studies::mean_interval(d, w);
    row.baseline = studies::mean_interval(b, w);
    if (divisible) {
      row.improvement_pct = studies::paired_improvement_interval(d, b, w);
      row.has_improvement = true;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<ScenarioGroup> scenario_groups(const std::vector<std::string>& groups) {
  std::vector<ScenarioGroup> out;
  for (std::size_t s = 0; s < groups.size(); ++s) {
    ScenarioGroup* group = nullptr;
    for (auto& g : out) {
      if (g.name == groups[s]) group = &g;
    }
    if (!group) group = &out.emplace_back(ScenarioGroup{groups[s], {}});
    group->members.push_back(static_cast<int>(s));
  }
  return out;
}

std::string overfitting_warning(const std::string& what, const studies::MeanInterval& training,
                                const studies::MeanInterval& validation) {
  if (!validation.defined || !(training.mean > validation.high)) return "";
  char text[512];
  std::snprintf(text, sizeof text,
                "%s: %+.1f%% on the training roads but %+.1f%% (95%% interval %+.1f%% to %+.1f%%) on the validation "
                "roads: the design is tuned to its training roads (overfitting)",
                what.c_str(), training.mean, validation.mean, validation.low, validation.high);
  return text;
}

}  // namespace hydroride::optimize
