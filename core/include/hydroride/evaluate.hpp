// evaluate(scenarios, candidates) -> MetricsTable: the engine every study, fit and front
// comes down to. A pure function of its inputs: the same candidate on the same scenario
// gives the same numbers bit for bit, whatever else is in the batch, its position, the
// block size or the thread count, so work can be split across processes freely.
#pragma once

#include <string>
#include <vector>

#include "hydroride/metrics.hpp"
#include "hydroride/scenario.hpp"
#include "hydroride/simulate.hpp"

namespace hydroride {

// candidate x scenario x metric values, with a status and reason per cell. A cell that is
// not ok has no values (they read as NaN); check status() first.
class MetricsTable {
 public:
  MetricsTable() = default;
  MetricsTable(int candidates, int scenarios, std::vector<std::string> metric_names);

  int candidates() const { return candidates_; }
  int scenarios() const { return scenarios_; }
  const std::vector<std::string>& metric_names() const { return metric_names_; }
  // Index of a metric name, -1 when the table has none of that name.
  int metric_index(const std::string& name) const;

  double value(int candidate, int scenario, int metric) const {
    return values_[(static_cast<std::size_t>(candidate) * scenarios_ + scenario) * metric_names_.size() + metric];
  }
  RunStatus status(int candidate, int scenario) const { return status_[cell(candidate, scenario)]; }
  const std::string& reason(int candidate, int scenario) const { return reason_[cell(candidate, scenario)]; }

  // Stores one run's result in its cell.
  void set(int candidate, int scenario, const RunResult& result);

 private:
  std::size_t cell(int candidate, int scenario) const {
    return static_cast<std::size_t>(candidate) * scenarios_ + scenario;
  }
  int candidates_ = 0, scenarios_ = 0;
  std::vector<std::string> metric_names_;
  std::vector<double> values_;
  std::vector<RunStatus> status_;
  std::vector<std::string> reason_;
};

struct EvaluateOptions {
  int threads = 0;  // <= 0: all cores
};

// The metric names a candidate's runs report: kMetricKeys, then its body points' keys.
std::vector<std::string> metric_names_of(const Candidate& candidate);

// Every candidate on every scenario. Roads are the scenarios' own (sampled once, shared);
// infeasible candidates are answered without simulating; no trajectory is kept.
MetricsTable evaluate(const std::vector<Scenario>& scenarios, const std::vector<Candidate>& candidates,
                      const EvaluateOptions& options = {});

}  // namespace hydroride
