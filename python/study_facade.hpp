// The Python module's view of a study, in plain C++ types (no pybind11 here): the one
// place the module calls the study loader, the optimiser's design reader, its design
// problem and its scorer. Kept apart so that a change of those APIs touches this file
// and its .cpp only, and so that a C++ program (python/bench_evaluate.cpp) can run the
// very batch the module runs.
//
// Three kinds of batch:
//   - designs: a study with an [optimize] table (and its [design.<name>] tables, as
//     `hydroride optimize` reads them): each row of X sets the design variables on the
//     designed controller's candidate, run on the [optimize] scenarios, scored by the
//     [objective] and [[constraint]] tables against the reference, exactly as the
//     optimiser scores a point (the same numbers as evaluations.csv);
//   - samples: a sensitivity or uncertainty study's rows of inputs (study_samples.hpp),
//     the same numbers as that command's evaluations.csv;
//   - controllers: each controller of the study on the study's truck, on every scenario
//     of the study (the same numbers as `hydroride simulate`'s metrics.json).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/optimize/common/score.hpp"
#include "hydroride/simulate.hpp"
#include "hydroride/studies/study.hpp"
#include "study_samples.hpp"

namespace hydroride::python {

struct VariableInfo {
  std::string name;
  std::vector<std::string> keys;
  double lower = 0.0, upper = 0.0, start = 0.0;
  std::string scale;  // "linear" or "log"
};

// A batch's results, flat and row-major: cell (c, s) is c * scenarios + s.
struct Evaluation {
  int candidates = 0;
  std::vector<std::string> candidate_names;  // controllers; empty for designs
  std::vector<std::string> scenario_names;
  std::vector<std::string> metric_names;
  std::vector<double> metrics;       // [candidate][scenario][metric]; NaN where not ok
  std::vector<std::string> status;   // [candidate][scenario]: ok, infeasible, diverged
  std::vector<std::string> reason;   // [candidate][scenario]: "" when ok
  // Designs of a study with an objective only:
  bool scored = false;
  std::vector<std::string> constraint_names;
  std::vector<double> objective;    // [candidate]
  std::vector<double> constraints;  // [candidate][constraint], <= 0 holds
  std::vector<char> feasible, ran;  // [candidate]
  std::vector<double> violation;    // [candidate]
  // Samples of a sensitivity or uncertainty study only (else empty):
  std::vector<std::string> output_names;
  std::vector<double> outputs;  // [candidate][output]; NaN unless the sample ran
};

class StudyFacade {
 public:
  // Loads the study with `overrides` ("key=value"), and its design when it has an
  // [optimize] table. Throws InputError with the command line's one-line message.
  StudyFacade(const std::string& path, const std::vector<std::string>& overrides);

  const std::string& path() const { return path_; }
  const studies::Study& study() const { return study_; }
  std::vector<std::string> scenario_names() const;
  std::vector<std::string> controller_names() const;

  bool has_design() const { return spec_ != nullptr; }
  // The design (has_design() only; otherwise empty / "").
  std::string designed_controller() const;
  std::vector<VariableInfo> variables() const;
  std::vector<std::string> design_scenario_names() const;
  std::vector<std::string> constraint_names() const;
  std::string reference_controller() const;

  // Each row of `values` (row-major, rows x dimension(), physical units) as a design.
  // Throws InputError naming the row and variable of a value that is not finite or lies
  // outside the variable's bounds, and when the study has no design.
  // Refuses (InputError) a batch past `budget` (run_budget.hpp: its runs, core-seconds
  // and the memory of its candidates and cells) before any of it is built.
  Evaluation evaluate_designs(const std::vector<double>& values, int rows, int columns, int threads,
                              const studies::RunBudget& budget = {}) const;
  // The inputs of the study's samples (StudySamples: design unit coordinates, then the
  // uncertain parameters), empty unless it has [optimize] and [uncertain.<name>] tables.
  std::vector<std::string> sample_input_names() const;
  // Rows of samples exactly as `hydroride sensitivity` / `uncertainty` record them in
  // evaluations.csv: their metrics and the analysis' outputs. InputError without samples.
  Evaluation evaluate_samples(const std::vector<double>& values, int rows, int columns, int threads,
                              const studies::RunBudget& budget = {}) const;
  // Each named controller (empty: all of the study's) on every scenario of the study.
  Evaluation evaluate_controllers(const std::vector<std::string>& controllers, int threads) const;

  // One run with its time series: the designed controller with `design` set (when given),
  // else the named controller of the study ("" : the first, or the designed one).
  struct Run {
    RunResult result;
    TimeSeries series;
  };
  Run simulate(const std::vector<double>* design, const std::string& scenario,
               const std::string& controller) const;

 private:
  void check_design_values(const std::vector<double>& values, int rows, int columns) const;
  const optimize::Scorer& scorer() const;

  std::string path_;
  studies::Study study_;
  std::unique_ptr<optimize::OptimizeSpec> spec_;
  std::unique_ptr<optimize::DesignProblem> problem_;
  std::unique_ptr<StudySamples> samples_;  // a study with [uncertain.<name>] tables
  // The reference design is evaluated once, on first use.
  mutable std::once_flag scorer_once_;
  mutable std::unique_ptr<optimize::Scorer> scorer_;
};

}  // namespace hydroride::python
