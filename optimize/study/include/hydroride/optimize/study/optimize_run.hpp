// The whole design study: the reference designs, every planned search running in its
// own thread with the evaluations batched across them, every evaluation appended to
// DIR/evaluations.csv as it completes, and, with resume, a killed run continued by
// replaying its searches against the rows already recorded. A run is a function of the
// study (and its --set overrides) alone: the thread count and the interruptions change
// how long it takes, not what it finds, unless max_time_s stops it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/optimize/common/confirmation.hpp"
#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/common/evaluation_log.hpp"
#include "hydroride/optimize/common/score.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/optimize/common/run_directory.hpp"
#include "hydroride/optimize/common/search.hpp"
#include "hydroride/studies/study.hpp"
#include "hydroride/studies/study_document.hpp"

namespace hydroride::optimize {

struct SearchReport {
  SearchSpec spec;
  SearchOutcome outcome;
  int evaluations = 0;  // rows of this search
};

// What the run evaluates once the searches are done (not logged: a resumed run
// evaluates it again, with the same numbers).
struct EndEvaluations {
  // The best design's hardware with the valve held at the passive opening (the passive
  // controller of the study): how the truck rides when the controller fails. Only when
  // the design changes hardware (a variable outside controller.*) and the study runs a
  // passive controller.
  bool has_failsafe = false;
  PointResult failsafe;             // on the training scenarios
  // The best design and the reference designs on the validation scenarios (empty
  // without [validation]), scored there.
  bool validated = false;
  PointResult best, reference, passive, failsafe_validation;
  Score best_score, reference_score;
};

// A spectral study's designs simulated at the end (not logged: a resumed run simulates
// them again, with the same numbers): the best design and others spread over the
// spectral ranking of the search rows, scored against the simulated reference.
struct Confirmation {
  bool ran = false;
  std::vector<int> rows;            // indices into OptimizeRun::evaluations, best first
  std::vector<int> spectral_ranks;  // 1-based, among the search rows that ran, by `better`
  std::vector<PointResult> results; // simulated, parallel to rows
  std::vector<Score> scores;        // against the simulated reference
  // The simulated objective's 95% interval over the roads, paired with the reference
  // (Scorer::objective_interval); none where the objective's terms do not allow it.
  std::vector<std::optional<studies::MeanInterval>> intervals;
  PointResult reference;
  double reference_objective = 0.0;
  // With [validation]: the same designs and the reference simulated on the validation
  // roads, scored against the reference there (parallel to rows).
  bool validated = false;
  PointResult validation_reference;
  double validation_reference_objective = 0.0;
  std::vector<Score> validation_scores;
  std::vector<std::optional<studies::MeanInterval>> validation_intervals;
  std::vector<int> time_ranks;      // 1-based, among the confirmed designs by `better`
  double rank_correlation = 0.0;    // Spearman of the two rankings (feasibility first)
  double objective_correlation = 0.0;  // Spearman of the two objectives, feasibility aside
  int same_verdict = 0;             // designs feasible both ways or infeasible both ways
};
inline constexpr int kDefaultConfirmations = 9;

struct OptimizeRun {
  std::vector<LoggedEvaluation> evaluations;  // every row, sorted by (search, eval)
  int best = -1;                              // index of the best design (searches only)
  int reference = -1, passive = -1, start = -1;  // indices of the reference designs; -1 if absent
  std::vector<SearchReport> searches;
  double reference_objective = 0.0, failure_objective = 0.0;
  double total_time_s = 0.0;    // over every session of the run
  double session_time_s = 0.0;  // this session
  int session_evaluations = 0;  // rows this session evaluated
  int replayed_evaluations = 0; // rows taken from an earlier session
  EndEvaluations end;
  Confirmation confirmation;    // a spectral study's
  FidelitySpeed speed;          // this session's evaluations per fidelity
  double cpu_time_s = 0.0;      // this process's CPU time (all threads), this session
};

// The candidate of `values` with its valve held at the study's passive opening, or
// nothing (false) when the design changes no hardware or the study runs no passive law.
bool failsafe_candidate(const studies::Study& study, const OptimizeSpec& spec, const Candidate& design,
                        Candidate& failsafe);

// The fingerprint of a study document: a resumed run must come from the same one.
std::string study_fingerprint(const studies::StudyDocument& document);

// Runs the study into options.out, every candidate on `executor` (this process's threads
// or an MPI job's ranks: the same numbers). Throws InputError for a bad output directory
// or an evaluations.csv that does not belong to this study.
OptimizeRun run_optimization(const studies::StudyDocument& document, const studies::Study& study,
                             const OptimizeSpec& spec, const RunOptions& options, cluster::CellExecutor& executor);

}  // namespace hydroride::optimize
