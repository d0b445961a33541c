// The simulator behind every driver, and the log that records and replays its rows.
#include "hydroride/optimize/common/batch_evaluator.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "hydroride/input_error.hpp"

namespace hydroride::optimize {

std::vector<PointResult> SimulatorEvaluator::run(const std::vector<Candidate>& candidates) const {
  const auto& scenarios = problem_.scenarios();
  const auto& scenario_names = problem_.scenario_names();
  const auto& metric_names = problem_.metric_names();
  const int count = static_cast<int>(candidates.size());
  const int scenario_count = static_cast<int>(scenarios.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<PointResult> results(candidates.size());
  std::vector<int> runnable;
  for (int c = 0; c < count; ++c) {
    results[c].metrics.assign(scenario_count, std::vector<double>(metric_names.size(), nan));
    results[c].start_cells(scenarios.size());
    const std::string problem = static_infeasibility(candidates[c]);
    if (problem.empty()) {
      runnable.push_back(c);
    } else {
      results[c].fail_all(RunStatus::infeasible, problem);
    }
  }

  // The runnable candidates on every scenario, cell by cell wherever the executor runs
  // them (this process's threads, or the ranks of an MPI job): no number depends on that.
  std::vector<Candidate> batch;
  batch.reserve(runnable.size());
  for (const int c : runnable) batch.push_back(candidates[c]);
  const cluster::RunGrid grid = executor_.run(scenarios, batch, threads_);
  // Scenario by scenario for each candidate, so that its first failure is its first
  // failing scenario.
  for (std::size_t m = 0; m < runnable.size(); ++m) {
    PointResult& result = results[runnable[m]];
    for (int s = 0; s < scenario_count; ++s) {
      const RunResult& run = grid[s][m];
      if (run.status != RunStatus::ok) {
        result.fail_cell(s, scenario_names[s], run.status, run.reason);
        continue;
      }
      for (std::size_t i = 0; i < metric_names.size(); ++i) {
        for (const auto& [name, value] : run.metrics) {
          if (name == metric_names[i]) result.metrics[s][i] = value;
        }
      }
    }
  }
  return results;
}

void SimulatorEvaluator::evaluate(std::vector<LoggedEvaluation>& rows, const std::vector<Candidate>& candidates) {
  auto results = run(candidates);
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].result = std::move(results[k]);
}

namespace {

// The same values, a NaN (a design outside the design space) matching a NaN.
bool same_values(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i] && !(std::isnan(a[i]) && std::isnan(b[i]))) return false;
  }
  return true;
}

}  // namespace

LoggedEvaluator::LoggedEvaluator(BatchEvaluator& inner, EvaluationLog& log, std::vector<LoggedEvaluation> recorded)
    : inner_(inner), log_(log) {
  for (auto& row : recorded) {
    offset_s_ = std::max(offset_s_, row.time_s);
    replay_[row.search].push_back(std::move(row));
  }
}

double LoggedEvaluator::session_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void LoggedEvaluator::evaluate(std::vector<LoggedEvaluation>& rows, const std::vector<Candidate>& candidates) {
  std::vector<bool> replayed(rows.size(), false);
  std::vector<LoggedEvaluation> fresh;
  std::vector<Candidate> fresh_candidates;
  std::vector<std::size_t> fresh_index;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    LoggedEvaluation& row = rows[k];
    auto queue = replay_.find(row.search);
    if (queue != replay_.end() && !queue->second.empty()) {
      const LoggedEvaluation& recorded = queue->second.front();
      if (recorded.eval != row.eval || recorded.phase != row.phase || recorded.algorithm != row.algorithm ||
          !same_values(recorded.values, row.values))
        throw InputError(log_.file().string() + ": search " + std::to_string(row.search) + " asks at evaluation " +
                         std::to_string(row.eval) + " for another point than the log records: the run cannot be "
                         "replayed (the study or the program changed)");
      row.result = recorded.result;
      row.time_s = recorded.time_s;
      queue->second.pop_front();
      replayed[k] = true;
    } else {
      fresh.push_back(row);
      fresh_candidates.push_back(candidates[k]);
      fresh_index.push_back(k);
    }
  }
  if (!fresh.empty()) {
    inner_.evaluate(fresh, fresh_candidates);
    const double stamp = now_s();
    for (std::size_t j = 0; j < fresh.size(); ++j) {
      rows[fresh_index[j]].result = std::move(fresh[j].result);
      rows[fresh_index[j]].time_s = stamp;
    }
  }
  // In batch order, so the log is the same file on every run of the study.
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (scoring_) scoring_(rows[k]);
    if (replayed[k]) continue;
    log_.append(rows[k]);
    ++session_evaluations_;
  }
}

int LoggedEvaluator::recorded_rows(int search) const {
  const auto queue = replay_.find(search);
  return queue == replay_.end() ? 0 : static_cast<int>(queue->second.size());
}

void LoggedEvaluator::check_replay_complete() const {
  for (const auto& [search, queue] : replay_) {
    if (!queue.empty())
      throw InputError(log_.file().string() + ": search " + std::to_string(search) + " finished with " +
                       std::to_string(queue.size()) + " recorded evaluations left over: the run does not replay "
                       "identically");
  }
}

}  // namespace hydroride::optimize
