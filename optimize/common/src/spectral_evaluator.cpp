// The linear model behind a spectral study, and the evaluator a study's fidelity picks.
#include "hydroride/optimize/common/spectral_evaluator.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>

#include "hydroride/spectral.hpp"

namespace hydroride::optimize {

namespace {

// The executor of a SpectralEvaluator not given one: this process's threads.
cluster::LocalExecutor& process_executor() {
  static cluster::LocalExecutor executor;
  return executor;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

SpectralEvaluator::SpectralEvaluator(const DesignProblem& problem, int threads, const std::string& column_prefix)
    : SpectralEvaluator(problem, process_executor(), threads, column_prefix) {}

SpectralEvaluator::SpectralEvaluator(const DesignProblem& problem, cluster::CellExecutor& executor, int threads,
                                     const std::string& column_prefix)
    : problem_(problem), executor_(&executor), threads_(threads) {
  const auto keys = spectral_metric_names(problem.base());
  for (const auto& column : problem.metric_names()) {
    int source = -1;
    if (column.size() >= column_prefix.size() && column.compare(0, column_prefix.size(), column_prefix) == 0) {
      const std::string key = column.substr(column_prefix.size());
      for (std::size_t k = 0; k < keys.size(); ++k) {
        if (keys[k] == key) source = static_cast<int>(k);
      }
    }
    source_.push_back(source);
  }
}

std::vector<PointResult> SpectralEvaluator::run(const std::vector<Candidate>& candidates) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<PointResult> results(candidates.size());
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    results[c].metrics.assign(problem_.scenarios().size(), std::vector<double>(problem_.metric_names().size(), nan));
    results[c].start_cells(problem_.scenarios().size());
    // The simulator's check and words, so a spectral and a simulated log agree on it.
    const std::string problem = static_infeasibility(candidates[c]);
    if (!problem.empty()) results[c].fail_all(RunStatus::infeasible, problem);
  }
  fill(candidates, results);
  return results;
}

void SpectralEvaluator::fill(const std::vector<Candidate>& candidates, std::vector<PointResult>& results) const {
  const auto& scenarios = problem_.scenarios();
  const auto& roads = problem_.road_spectra();
  const auto& twin = problem_.seed_free_twin();
  // The cells to compute: candidates still ok, on scenarios with a spectrum; a scenario
  // that differs from an earlier one only in its seed is that one's answer again.
  std::vector<int> live, own;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    if (results[c].status == RunStatus::ok) live.push_back(static_cast<int>(c));
  }
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    if (roads[s] && twin[s] == static_cast<int>(s)) own.push_back(static_cast<int>(s));
  }
  std::vector<Candidate> batch;
  for (const int c : live) batch.push_back(candidates[c]);
  std::vector<Scenario> batch_scenarios;
  std::vector<RoadSpectrum> spectra;
  for (const int s : own) {
    batch_scenarios.push_back(scenarios[s]);
    spectra.push_back(*roads[s]);
  }
  const cluster::RunGrid grid = batch.empty() || own.empty()
                                    ? cluster::RunGrid{}
                                    : executor_->run_spectral(batch_scenarios, spectra, batch, threads_);
  // Candidate by candidate, scenario by scenario: the first failure of a candidate is its
  // first failing scenario, as the simulator reports it.
  const std::size_t answered = grid.empty() ? 0 : live.size();
  for (std::size_t k = 0; k < answered; ++k) {
    PointResult& result = results[live[k]];
    for (std::size_t j = 0; j < own.size(); ++j) {
      const int s = own[j];
      const RunResult& cell = grid[j][k];
      if (cell.status != RunStatus::ok) {
        // The answer of a seed-free twin is its twins' too.
        for (std::size_t t = 0; t < scenarios.size(); ++t) {
          if (twin[t] == s) result.fail_cell(t, problem_.scenario_names()[t], cell.status, cell.reason);
        }
        continue;
      }
      for (std::size_t t = 0; t < scenarios.size(); ++t) {
        if (twin[t] != s) continue;
        for (std::size_t i = 0; i < source_.size(); ++i) {
          if (source_[i] >= 0) result.metrics[t][i] = cell.metrics[source_[i]].second;
        }
      }
    }
  }
  for (auto& result : results) {
    if (result.status == RunStatus::ok) continue;
    // As the simulator leaves them: a failed point carries no metrics.
    for (std::size_t i = 0; i < source_.size(); ++i) {
      if (source_[i] < 0) continue;
      for (auto& row : result.metrics) row[i] = std::numeric_limits<double>::quiet_NaN();
    }
  }
}

void SpectralEvaluator::evaluate(std::vector<LoggedEvaluation>& rows, const std::vector<Candidate>& candidates) {
  auto results = run(candidates);
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].result = std::move(results[k]);
}

StudyEvaluator::StudyEvaluator(const DesignProblem& problem, cluster::CellExecutor& executor, int threads)
    : problem_(problem),
      simulator_(problem, executor, threads),
      whole_(problem, executor, threads, ""),
      beside_(problem, executor, threads, kSpectralColumnPrefix) {
  if (problem.fidelity() == Fidelity::time) {
    for (const auto& column : problem.metric_names()) {
      if (column.rfind(kSpectralColumnPrefix, 0) == 0) prefixed_.push_back(column);
    }
  }
}

std::vector<PointResult> StudyEvaluator::run(const std::vector<Candidate>& candidates) {
  const auto start = std::chrono::steady_clock::now();
  if (problem_.fidelity() == Fidelity::spectral) {
    auto results = whole_.run(candidates);
    spectral_.seconds += seconds_since(start);
    spectral_.candidates += static_cast<long>(candidates.size());
    return results;
  }
  auto results = simulator_.run(candidates);
  time_.seconds += seconds_since(start);
  time_.candidates += static_cast<long>(candidates.size());
  if (!prefixed_.empty()) {
    const auto beside = std::chrono::steady_clock::now();
    beside_.fill(candidates, results);
    spectral_.seconds += seconds_since(beside);
    spectral_.candidates += static_cast<long>(candidates.size());
  }
  return results;
}

void StudyEvaluator::evaluate(std::vector<LoggedEvaluation>& rows, const std::vector<Candidate>& candidates) {
  auto results = run(candidates);
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].result = std::move(results[k]);
}

}  // namespace hydroride::optimize
