// The Pareto study on the simulator: the reference and marker designs, the method
// (pareto_method.hpp) and, as a peer to beat at the same budget, NSGA-II from pagmo2,
// every evaluation appended to DIR/evaluations.csv as it completes (with one obj_<name>
// column per objective) and, with resume, a killed run continued by replaying the
// recorded rows. A run is a function of the study (and its --set overrides) alone: the
// thread count and the interruptions change how long it takes, not what it finds.
//
// Search ids in the log: -1 the reference and marker designs (eval k = k-th of them,
// algorithm = the controller), 0 the screen, 1..K the subproblems, K + 1 the peer.
#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/optimize/common/confirmation.hpp"
#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/common/evaluation_log.hpp"
#include "hydroride/optimize/common/run_directory.hpp"
#include "hydroride/optimize/pareto/front_comparison.hpp"
#include "hydroride/optimize/pareto/pareto_method.hpp"
#include "hydroride/optimize/pareto/pareto_spec.hpp"
#include "hydroride/studies/set_statistics.hpp"
#include "hydroride/studies/study.hpp"
#include "hydroride/studies/study_document.hpp"

namespace hydroride::optimize {

// Per objective: its 95% interval over the roads, paired with the reference
// (Scorer::objective_interval); none for a "rms" objective (an RMS of means is not a mean
// over roads) or one whose terms do not allow it, or a point that did not run.
using ObjectiveIntervals = std::vector<std::optional<studies::MeanInterval>>;

// A front and its quality against the study's reference point.
struct FrontQuality {
  std::vector<int> points;     // indices into ParetoRun::evaluations, by the first objective
  double hypervolume = 0.0;
  // Nearest-neighbour distances between front points, each objective scaled to the
  // front's range: their mean and largest (the widest gap); NaN below two points.
  double spread = std::numeric_limits<double>::quiet_NaN();
  double widest_gap = std::numeric_limits<double>::quiet_NaN();
  int beyond_reference = 0;    // front points not better than the reference point in all
};

struct MarkerReport {
  std::string name;            // the controller
  int row = -1;                // index into ParetoRun::evaluations
  int dominated_by = -1;       // a front point dominating it (index into evaluations), or -1
};

struct PeerReport {
  bool ran = false;
  std::string algorithm;
  int population = 0, generations = 0, evaluations = 0;
  FrontQuality front;
};

// The front points, the peer's and the marker designs on the held-out validation
// scenarios, scored there with the same objectives and constraints (empty without
// [validation]).
struct ParetoValidation {
  bool ran = false;
  std::vector<PointResult> points, markers;     // parallel to front.points and markers
  std::vector<MultiScore> point_scores, marker_scores;
  std::vector<MultiScore> peer_scores;          // parallel to peer.front.points
  std::vector<ObjectiveIntervals> point_intervals;  // parallel to points
  std::vector<std::string> metric_names, scenario_names, groups;
  std::vector<double> weights;
};

// A spectral study's front simulated at the end (not logged): each front point and the
// reference on the training scenarios, scored against the simulated reference. Its
// validation side is ParetoValidation: the validation roads are always simulated, so the
// front's points there are already the confirmation's.
struct FrontConfirmation {
  bool ran = false;
  PointResult reference;
  std::vector<PointResult> points;        // parallel to front.points
  std::vector<MultiScore> scores;
  std::vector<ObjectiveIntervals> intervals;  // parallel to points
  int still_front = 0;                    // simulated points no other simulated point dominates
  int feasible = 0;                       // simulated points that keep every constraint
  std::vector<double> rank_correlation;   // per objective: Spearman, spectral against simulated
};

struct ParetoRun {
  std::vector<LoggedEvaluation> evaluations;  // every row, by (search, eval)
  FrontQuality front;                         // the method's archive
  int method_evaluations = 0;                 // rows of the screen and subproblems
  std::vector<MarkerReport> markers;          // the reference first
  std::vector<SubproblemReport> subproblems;
  PeerReport peer;
  double total_time_s = 0.0, session_time_s = 0.0;
  int session_evaluations = 0;
  std::vector<std::string> metric_names;      // of the results' metrics
  ParetoValidation validation;
  FrontComparison comparison;                 // the method's front against the peer's, when it ran
  FrontConfirmation confirmation;             // a spectral study's
  FidelitySpeed speed;                        // this session's evaluations per fidelity
};

// Runs the study into options.out, every candidate on `executor` (this process's threads
// or an MPI job's ranks: the same numbers). Throws InputError for a bad output directory
// or a log that does not belong to this study or does not replay identically (the
// reference point is checked where the spec is read, pareto_spec.hpp).
ParetoRun run_pareto(const studies::StudyDocument& document, const studies::Study& study, const ParetoSpec& spec,
                     const RunOptions& options, cluster::CellExecutor& executor);

}  // namespace hydroride::optimize
