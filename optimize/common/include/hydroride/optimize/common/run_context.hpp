// The run's shared state and each search's source of points (internal to
// optimize_run.cpp): RunContext holds what every search thread shares, SearchPoints
// answers one search's points from memory or through the broker, whose batches go to
// the logged evaluator (batch_evaluator.hpp: recorded rows replayed, new ones run and
// logged, in search order).
#pragma once

#include <atomic>
#include <cstdio>
#include <exception>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "hydroride/optimize/common/batch_broker.hpp"
#include "hydroride/optimize/common/batch_evaluator.hpp"
#include "hydroride/optimize/common/evaluation_log.hpp"
#include "hydroride/optimize/common/progress_line.hpp"
#include "hydroride/optimize/common/search.hpp"

namespace hydroride::optimize::detail {

// What every search thread shares: the rows, the clock, the stop flag, the progress line.
class RunContext {
 public:
  RunContext(const LoggedEvaluator& logged, const SearchSettings& settings, bool progress, long call_budget)
      : logged_(logged), settings_(settings), progress_(progress), budget_(call_budget) {}

  double now_s() const { return logged_.now_s(); }
  double session_s() const { return logged_.session_s(); }
  bool out_of_time() const { return settings_.max_time_s > 0.0 && now_s() > settings_.max_time_s; }
  bool failed() const { return failed_.load(); }
  void count_call() { ++calls_; }

  // A row the logged evaluator answered (from the log or a new run).
  void record(const LoggedEvaluation& row) {
    std::lock_guard lock(mutex_);
    rows_.push_back(row);
    if (row.search >= 0 && (!has_best_ || better(row.score, best_))) {
      has_best_ = true;
      best_ = row.score;
      best_search_ = row.search;
    }
  }

  void fail(std::exception_ptr error) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = error;
    failed_ = true;
  }
  std::exception_ptr error() const { return error_; }

  void draw_progress(bool force) {
    std::lock_guard lock(mutex_);
    const double elapsed = session_s();
    const long calls = calls_.load();
    const int session_evaluations = logged_.session_evaluations();
    const double rate = elapsed > 0.0 ? session_evaluations / elapsed : 0.0;
    const double call_rate = elapsed > 0.0 ? calls / elapsed : 0.0;
    char best[96];
    if (!has_best_) std::snprintf(best, sizeof best, "no point yet");
    else if (best_.feasible) std::snprintf(best, sizeof best, "best %.5g (search %d)", best_.objective, best_search_);
    else std::snprintf(best, sizeof best, "no feasible point yet");
    char text[256];
    std::snprintf(text, sizeof text, "optimize: %ld/%ld calls, %zu evaluations (%d this run), %s, %.1f/s, ETA %s",
                  calls, budget_, rows_.size(), session_evaluations, best, rate,
                  format_duration(call_rate > 0.0 ? (budget_ - calls) / call_rate : -1.0).c_str());
    progress_.update(text, force);
  }
  void end_progress() { progress_.finish(); }

  std::vector<LoggedEvaluation> take_rows() { return std::move(rows_); }

 private:
  const LoggedEvaluator& logged_;
  const SearchSettings& settings_;
  ProgressLine progress_;
  long budget_;
  std::mutex mutex_;
  std::vector<LoggedEvaluation> rows_;
  std::atomic<long> calls_{0};
  std::atomic<bool> failed_{false};
  std::exception_ptr error_;
  bool has_best_ = false;
  Score best_;
  int best_search_ = -1;
};

// A search's new row goes to the broker with its values set and comes back evaluated,
// scored and recorded.
using RowBroker = BatchBroker<LoggedEvaluation, LoggedEvaluation>;

// The points of one search: a point seen before in this search is answered from memory
// (NLopt asks for the objective and the constraints separately, AUGLAG restarts revisit
// points), any other by the broker.
class SearchPoints final : public PointSource {
 public:
  // `recorded_rows`: how many of this search's rows the log holds from earlier sessions.
  SearchPoints(int search, const DesignProblem& problem, RowBroker& broker, RunContext& run, int recorded_rows)
      : search_(search), problem_(problem), broker_(broker), run_(run), recorded_rows_(recorded_rows) {}

  Score evaluate(const std::vector<double>& unit, const std::string& phase, const std::string& algorithm) override {
    // NLopt asks for the objective and then the constraints at the same point: one call.
    if (unit != last_unit_) run_.count_call();
    last_unit_ = unit;
    if (const auto seen = memo_.find(unit); seen != memo_.end()) return seen->second;
    LoggedEvaluation row;
    row.search = search_;
    row.eval = next_eval_++;
    row.phase = phase;
    row.algorithm = algorithm;
    row.values = problem_.values_of_unit(unit);
    row = broker_.submit(std::move(row), search_);
    memo_.emplace(unit, row.score);
    return row.score;
  }

  // A replay always runs to its end: the recorded rows were within the budget.
  bool should_stop() override { return run_.failed() || (next_eval_ >= recorded_rows_ && run_.out_of_time()); }

 private:
  int search_;
  const DesignProblem& problem_;
  RowBroker& broker_;
  RunContext& run_;
  int recorded_rows_;
  std::map<std::vector<double>, Score> memo_;
  std::vector<double> last_unit_;
  int next_eval_ = 0;
};

}  // namespace hydroride::optimize::detail
