// The linear model behind a spectral study, and the evaluator a study's fidelity picks.
#include "hydroride/optimize/common/spectral_evaluator.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>

#include "hydroride/linear_model.hpp"
#include "hydroride/spectral.hpp"
#include "hydroride/thread_team.hpp"

namespace hydroride::optimize {

namespace {

// One cell's answer: the spectral metrics in spectral_metrics' order, or why not.
struct Cell {
  RunStatus status = RunStatus::ok;
  std::string reason;
  std::vector<double> values;
};

Cell spectral_cell(const Candidate& candidate, const Scenario& scenario, const RoadSpectrum& road) {
  Cell cell;
  // The readers refuse such a law where it is designed or scores; a marker beside a
  // spectral term may still bring one, and gets no spectral figure rather than an abort.
  if (!has_linear_form(candidate.controller.law)) {
    cell.status = RunStatus::infeasible;
    cell.reason = "controller " + candidate.controller.name + ": " + control_law_name(candidate.controller.law) +
                  " has no linear form";
    return cell;
  }
  const LinearTruck truck = linear_truck(candidate, scenario.load_case, scenario.gas_temperature_K);
  if (!truck.feasible) {
    cell.status = RunStatus::infeasible;
    cell.reason = truck.reason;
    return cell;
  }
  const EquivalentLinearSystem linear = equivalent_linear_system(truck, road, scenario.speed_mps);
  if (!linear.converged) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the statistical linearisation of the dampers did not settle (last relative change %.3g after %d "
                  "iterations)",
                  linear.last_change, linear.iterations);
    cell.status = RunStatus::diverged;
    cell.reason = text;
    return cell;
  }
  for (const auto& [name, value] : spectral_metrics(truck, linear.rms)) cell.values.push_back(value);
  return cell;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

SpectralEvaluator::SpectralEvaluator(const DesignProblem& problem, int threads, const std::string& column_prefix)
    : problem_(problem), threads_(threads) {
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
  std::vector<std::pair<int, int>> work;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    if (results[c].status != RunStatus::ok) continue;
    for (std::size_t s = 0; s < scenarios.size(); ++s) {
      if (roads[s] && twin[s] == static_cast<int>(s)) work.emplace_back(static_cast<int>(c), static_cast<int>(s));
    }
  }
  std::vector<Cell> cells(work.size());
  std::vector<std::exception_ptr> errors(work.size());
  const int team = thread_team(threads_);
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (long k = 0; k < static_cast<long>(work.size()); ++k) {
    // An exception must not leave an OpenMP region: keep it for after the loop.
    try {
      const auto [c, s] = work[k];
      cells[k] = spectral_cell(candidates[c], scenarios[s], *roads[s]);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  }
  for (const auto& error : errors) {
    if (error) std::rethrow_exception(error);
  }
  // Work is in (candidate, scenario) order: the first failure of a candidate is its
  // first failing scenario, as the simulator reports it.
  for (std::size_t k = 0; k < work.size(); ++k) {
    const auto [c, s] = work[k];
    PointResult& result = results[c];
    const Cell& cell = cells[k];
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
        if (source_[i] >= 0) result.metrics[t][i] = cell.values[source_[i]];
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
      whole_(problem, threads, ""),
      beside_(problem, threads, kSpectralColumnPrefix) {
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
