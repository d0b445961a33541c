// The run's shared state and each search's source of points (internal to
// optimize_run.cpp): RunContext holds what every search thread shares, SearchPoints
// answers one search's points from memory, from the replay of an earlier session, or
// through the broker, whose batches record every new evaluation in search order.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdio>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "hydroride/optimize/common/batch_broker.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/evaluation_log.hpp"
#include "hydroride/optimize/common/progress_line.hpp"
#include "hydroride/optimize/common/search.hpp"

namespace hydroride::optimize::detail {

using Clock = std::chrono::steady_clock;

// What every search thread shares: the log, the rows, the clock, the stop flag, the
// progress line.
class RunContext {
 public:
  RunContext(EvaluationLog& log, const SearchSettings& settings, double time_offset_s, bool progress,
             long call_budget)
      : log_(log), settings_(settings), offset_s_(time_offset_s), progress_(progress), budget_(call_budget) {}

  double now_s() const { return offset_s_ + session_s(); }
  double session_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  bool out_of_time() const { return settings_.max_time_s > 0.0 && now_s() > settings_.max_time_s; }
  bool failed() const { return failed_.load(); }
  void count_call() { ++calls_; }

  void record(const LoggedEvaluation& row, bool replayed) {
    std::lock_guard lock(mutex_);
    if (!replayed) {
      log_.append(row);
      ++session_evaluations_;
    }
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
    const double rate = elapsed > 0.0 ? session_evaluations_ / elapsed : 0.0;
    const double call_rate = elapsed > 0.0 ? calls / elapsed : 0.0;
    char best[96];
    if (!has_best_) std::snprintf(best, sizeof best, "no point yet");
    else if (best_.feasible) std::snprintf(best, sizeof best, "best %.5g (search %d)", best_.objective, best_search_);
    else std::snprintf(best, sizeof best, "no feasible point yet");
    char text[256];
    std::snprintf(text, sizeof text, "optimize: %ld/%ld calls, %zu evaluations (%d this run), %s, %.1f/s, ETA %s",
                  calls, budget_, rows_.size(), session_evaluations_, best, rate,
                  format_duration(call_rate > 0.0 ? (budget_ - calls) / call_rate : -1.0).c_str());
    progress_.update(text, force);
  }
  void end_progress() { progress_.finish(); }

  std::vector<LoggedEvaluation> take_rows() { return std::move(rows_); }
  int session_evaluations() const { return session_evaluations_; }

 private:
  EvaluationLog& log_;
  const SearchSettings& settings_;
  double offset_s_;
  Clock::time_point start_ = Clock::now();
  ProgressLine progress_;
  long budget_;
  std::mutex mutex_;
  std::vector<LoggedEvaluation> rows_;
  int session_evaluations_ = 0;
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
// points), a recorded one from the replay queue, any other by the broker.
class SearchPoints final : public PointSource {
 public:
  SearchPoints(int search, const DesignProblem& problem, const Scorer& scorer, RowBroker& broker,
               RunContext& run, std::deque<LoggedEvaluation> replay)
      : search_(search), problem_(problem), scorer_(scorer), broker_(broker), run_(run), replay_(std::move(replay)) {}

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
    const bool replayed = !replay_.empty();
    if (replayed) {
      const LoggedEvaluation& recorded = replay_.front();
      if (recorded.values != row.values || recorded.phase != row.phase)
        throw InputError("resume: search " + std::to_string(search_) + " asks at evaluation " +
                         std::to_string(row.eval) + " for another point than evaluations.csv records: "
                         "the run cannot be replayed (the study or the program changed)");
      row.result = recorded.result;
      row.time_s = recorded.time_s;
      replay_.pop_front();
      row.score = scorer_.score(row.result);
      run_.record(row, true);
    } else {
      row = broker_.submit(std::move(row), search_);
    }
    memo_.emplace(unit, row.score);
    return row.score;
  }

  // A replay always runs to its end: the recorded rows were within the budget.
  bool should_stop() override { return run_.failed() || (replay_.empty() && run_.out_of_time()); }

  std::size_t unreplayed() const { return replay_.size(); }

 private:
  int search_;
  const DesignProblem& problem_;
  const Scorer& scorer_;
  RowBroker& broker_;
  RunContext& run_;
  std::deque<LoggedEvaluation> replay_;
  std::map<std::vector<double>, Score> memo_;
  std::vector<double> last_unit_;
  int next_eval_ = 0;
};

}  // namespace hydroride::optimize::detail
