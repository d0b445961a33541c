// The seam's spectral side: a batch answered by the linear model (linear_model.hpp,
// spectral.hpp) instead of the simulator, in the same shape (per candidate, per scenario,
// the problem's metric columns; a status and the first failure's reason).
//
// - SpectralEvaluator: each (candidate, scenario) is the truck linearised about its static
//   state under the scenario's load case and gas temperature, its orifice dampers
//   statistically linearised on the scenario's ISO 8608 road and speed (iterated to the
//   fixed point, equivalent_linear_system), and the RMS metrics of spectral_metrics from
//   the road's two-track spectrum: the expectation over every road realization, so the
//   road seed plays no part. Passive and linear struts are linearised; skyhook-type laws
//   enter as their ideal linear (active) counterpart, not as the semi-active law (the
//   study readers refuse the laws without one, has_linear_form()). A candidate that cannot stand is
//   infeasible with the simulator's reason; a linearisation that does not reach its fixed
//   point is `diverged`. Each cell depends on its candidate and scenario alone, so the
//   numbers are the same at any thread count and batch. Scenarios that differ only in
//   their road seed (a set's members) have one answer, computed once per candidate.
// - StudyEvaluator: the evaluator a study's fidelity asks for. A spectral study runs the
//   spectral evaluator alone (no simulation); a time-domain study the simulator, and, when
//   some terms are spectral, the spectral evaluator too for their spectral_<metric>
//   columns. It keeps the time each side took, for the run's report of speed.
//
// Cost: one spectral run is about a millisecond on the reference truck (the damper
// iteration's passes, then one RMS integral of every output: equivalent_linear_system).
// The runs are cells of the cell executor (CellExecutor::run_spectral, each one
// hydroride::spectral_run), spread over `threads` or, under mpirun, over the ranks.
// Throws what the linear model threw (std::exception), after every cell has finished.
#pragma once

#include <string>
#include <vector>

#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/optimize/common/batch_evaluator.hpp"
#include "hydroride/optimize/common/design_problem.hpp"

namespace hydroride::optimize {

class SpectralEvaluator final : public BatchEvaluator {
 public:
  // Fills the problem's columns named `column_prefix` + a spectral metric ("" for a
  // spectral study, kSpectralColumnPrefix beside the simulator). Every scenario the
  // columns are read on needs a road spectrum (the spec readers check it); a scenario
  // without one is left NaN. `threads` <= 0: all cores. The problem must outlive it.
  SpectralEvaluator(const DesignProblem& problem, cluster::CellExecutor& executor, int threads,
                    const std::string& column_prefix = "");
  // On this process's threads (a local executor).
  SpectralEvaluator(const DesignProblem& problem, int threads, const std::string& column_prefix = "");

  std::vector<PointResult> run(const std::vector<Candidate>& candidates) const;
  // Writes its columns into results[k] (already sized [scenario][metric]) for every
  // candidate whose result is still ok, turning it infeasible or diverged where the
  // linear model fails.
  void fill(const std::vector<Candidate>& candidates, std::vector<PointResult>& results) const;
  void evaluate(std::vector<LoggedEvaluation>& rows, const std::vector<Candidate>& candidates) override;

 private:
  const DesignProblem& problem_;
  cluster::CellExecutor* executor_;
  int threads_;
  std::vector<int> source_;  // per problem column: index into spectral_metrics' list, or -1
};

class StudyEvaluator final : public BatchEvaluator {
 public:
  StudyEvaluator(const DesignProblem& problem, cluster::CellExecutor& executor, int threads);

  std::vector<PointResult> run(const std::vector<Candidate>& candidates);
  void evaluate(std::vector<LoggedEvaluation>& rows, const std::vector<Candidate>& candidates) override;

  // The simulator on the same problem and columns: the time-domain confirmation.
  const SimulatorEvaluator& simulator() const { return simulator_; }
  bool simulates() const { return problem_.fidelity() == Fidelity::time; }
  bool spectral() const { return problem_.fidelity() == Fidelity::spectral || !prefixed_.empty(); }

  // Candidates evaluated and seconds spent, per side, over this object's life.
  struct Tally {
    long candidates = 0;
    double seconds = 0.0;
  };
  const Tally& time_tally() const { return time_; }
  const Tally& spectral_tally() const { return spectral_; }

 private:
  const DesignProblem& problem_;
  SimulatorEvaluator simulator_;
  SpectralEvaluator whole_;                // a spectral study's columns
  std::vector<std::string> prefixed_;      // a time-domain study's spectral columns
  SpectralEvaluator beside_;               // and their evaluator
  Tally time_, spectral_;
};

}  // namespace hydroride::optimize
