#include "hydroride/evaluate.hpp"

#include <limits>

namespace hydroride {

MetricsTable::MetricsTable(int candidates, int scenarios, std::vector<std::string> metric_names)
    : candidates_(candidates),
      scenarios_(scenarios),
      metric_names_(std::move(metric_names)),
      values_(static_cast<std::size_t>(candidates) * scenarios * metric_names_.size(),
              std::numeric_limits<double>::quiet_NaN()),
      status_(static_cast<std::size_t>(candidates) * scenarios, RunStatus::ok),
      reason_(static_cast<std::size_t>(candidates) * scenarios) {}

int MetricsTable::metric_index(const std::string& name) const {
  for (std::size_t m = 0; m < metric_names_.size(); ++m) {
    if (metric_names_[m] == name) return static_cast<int>(m);
  }
  return -1;
}

void MetricsTable::set(int candidate, int scenario, const RunResult& result) {
  const std::size_t at = cell(candidate, scenario);
  status_[at] = result.status;
  reason_[at] = result.reason;
  if (result.status != RunStatus::ok) return;
  double* row = &values_[at * metric_names_.size()];
  for (const auto& [name, value] : result.metrics) {
    const int m = metric_index(name);
    if (m >= 0) row[m] = value;
  }
}

std::vector<std::string> metric_names_of(const Candidate& candidate) {
  std::vector<std::string> names(kMetricKeys.begin(), kMetricKeys.end());
  for (const auto& point : candidate.truck.points) {
    for (const char* suffix : kPointMetricSuffixes) names.push_back(point.name + "_" + suffix);
  }
  if (candidate.truck.fatigue.enabled) {
    names.insert(names.end(), kFrameMetricKeys.begin(), kFrameMetricKeys.end());
    for (const auto& point : candidate.truck.points) names.push_back(point.name + "_" + kBodyPointDelSuffix);
  }
  return names;
}

MetricsTable evaluate(const std::vector<Scenario>& scenarios, const std::vector<Candidate>& candidates,
                      const EvaluateOptions& options) {
  MetricsTable table(static_cast<int>(candidates.size()), static_cast<int>(scenarios.size()),
                     candidates.empty() ? std::vector<std::string>{} : metric_names_of(candidates.front()));
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    const auto results = simulate_batch(scenarios[s], candidates, options.threads);
    for (std::size_t c = 0; c < candidates.size(); ++c)
      table.set(static_cast<int>(c), static_cast<int>(s), results[c]);
  }
  return table;
}

}  // namespace hydroride
