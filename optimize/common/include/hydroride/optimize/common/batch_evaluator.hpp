// The one seam between the drivers and the simulator. Every driver (design studies,
// Pareto fronts and their NSGA-II peer, sensitivity and uncertainty studies) hands its
// candidates to a BatchEvaluator as one batch of labelled rows and gets each row's
// PointResult back; none of them simulates, or knows where the runs go.
//
// - SimulatorEvaluator runs a batch on the design problem's scenarios through the cell
//   executor it was given (this process's threads, or the ranks of an MPI job). The
//   core's numbers depend neither on the batch, nor on the thread count, nor on the rank,
//   so a row's result depends on its candidate alone. A candidate that cannot stand
//   statically in some load case of its truck is answered infeasible without running.
// - LoggedEvaluator decorates any BatchEvaluator with the run's record: every new row is
//   scored and appended to evaluations.csv as it is evaluated, and on --resume the rows
//   the log already holds are answered from it, in order per search, after checking that
//   the point asked for is the point recorded. A driver that evaluates through it resumes
//   after a kill with no code of its own: run again with the same study and seed, it asks
//   for the same points in the same order.
//
// Cost: SimulatorEvaluator, one simulation per candidate and scenario; LoggedEvaluator adds
// one formatted row and one write() per new evaluation. Both throw what a run threw;
// LoggedEvaluator throws InputError when a search asks for another point than the log
// recorded (the study or the program changed) or leaves recorded rows unasked for.
#pragma once

#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <vector>

#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/common/evaluation_log.hpp"

namespace hydroride::optimize {

class BatchEvaluator {
 public:
  virtual ~BatchEvaluator() = default;
  // Fills rows[k].result (and time_s) with candidates[k] on every scenario of the
  // problem; the rows carry the labels (search, eval, phase, algorithm, values). Called
  // from one thread at a time.
  virtual void evaluate(std::vector<LoggedEvaluation>& rows, const std::vector<Candidate>& candidates) = 0;
};

class SimulatorEvaluator final : public BatchEvaluator {
 public:
  // `threads` per process (<= 0: all cores). The problem and executor must outlive it.
  SimulatorEvaluator(const DesignProblem& problem, cluster::CellExecutor& executor, int threads)
      : problem_(problem), executor_(executor), threads_(threads) {}

  // Every candidate on every scenario of the problem: one PointResult each, in order.
  std::vector<PointResult> run(const std::vector<Candidate>& candidates) const;
  void evaluate(std::vector<LoggedEvaluation>& rows, const std::vector<Candidate>& candidates) override;

  const DesignProblem& problem() const { return problem_; }

 private:
  const DesignProblem& problem_;
  cluster::CellExecutor& executor_;
  int threads_;
};

class LoggedEvaluator final : public BatchEvaluator {
 public:
  // Fills row.score (and a front's row.objectives) from row.result; called for every row,
  // replayed or new, before a new row is written (the log holds the scores).
  using Scoring = std::function<void(LoggedEvaluation& row)>;

  // `recorded`: the log's rows from an earlier session (empty for a new run). The inner
  // evaluator and the log must outlive it.
  LoggedEvaluator(BatchEvaluator& inner, EvaluationLog& log, std::vector<LoggedEvaluation> recorded);

  // The scoring of the rows to come. A driver whose scores are normalised by a reference
  // design sets a scoring that builds its scorer from the first row it sees.
  void score_with(Scoring scoring) { scoring_ = std::move(scoring); }

  void evaluate(std::vector<LoggedEvaluation>& rows, const std::vector<Candidate>& candidates) override;

  // Seconds since the run first started (earlier sessions included), and this session's.
  double now_s() const { return offset_s_ + session_s(); }
  double session_s() const;
  int session_evaluations() const { return session_evaluations_; }
  // How many rows of `search` the log still holds to replay (read it before evaluating).
  int recorded_rows(int search) const;
  // Throws InputError when some search left recorded rows unasked for.
  void check_replay_complete() const;

 private:
  BatchEvaluator& inner_;
  EvaluationLog& log_;
  std::map<int, std::deque<LoggedEvaluation>> replay_;
  Scoring scoring_;
  double offset_s_ = 0.0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  int session_evaluations_ = 0;
};

}  // namespace hydroride::optimize
