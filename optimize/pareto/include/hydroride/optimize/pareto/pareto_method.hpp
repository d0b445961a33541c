// The method behind `hydroride pareto`, on any problem with 2 or 3 objectives: the
// points come from a BatchObjectiveSource, so the same code runs the simulator and the
// closed-form test problems (ZDT1, convex quadratic pairs).
//
// 1. Screen: a seeded space-filling design of the unit cube (Sobol or Latin hypercube),
//    evaluated as batches.
// 2. Weighted sums (and with them the anchors, the weights at the simplex's corners):
//    for weights w on the simplex lattice, minimise sum_i (w_i + rho) n_i with n_i the
//    objective normalised by the screen's front (0 at its best, 1 at its worst) and
//    rho = 0.01 (the augmentation keeps the anchors off weakly dominated points).
// 3. Epsilon constraints: minimise objective a subject to n_b <= eps_b for the others
//    (each bound a steep quadratic penalty 1000 max(0, n_b - eps_b)^2, smooth for the
//    local search), over a grid of bounds spanning the front found so far and reaching
//    `epsilon_reach` of its span beyond its best end, so that a sweep fills in the front,
//    non-convex parts included, and pushes its end; `epsilon_sweeps` sweeps, each from
//    the archive the one before left.
// 4. Chebyshev (Pascoletti-Serafini) sweeps: minimise max_i (n_i - z_i) + rho sum_i n_i
//    for reference points z on the simplex lattice sum_i z_i = 1, stretched by
//    `chebyshev_reach` beyond the front's ends: each subproblem moves the front point
//    on the ray z + t (1, ..., 1) toward the ideal, straight into area the front does
//    not yet dominate, where an epsilon bound may slide along the front instead.
// 5. Ends: each objective minimised alone (with the augmentation rho) on a budget of its
//    own, from the best archived point for it: the end points bound the most area.
// Each subproblem is a local NLopt search from the archived point that best suits it,
// with the study's constraints as penalties (constraint_penalty max(0, g + margin)^2
// per normalised constraint value g; a steep penalty keeps the search's optimum, which
// lies where the penalty's slope meets the objective's, inside the limit, where a
// front bounded by a constraint lies); the subproblems of a stage run at once, their
// points evaluated together in batches. The front is the archive: every feasible
// evaluated point that no other feasible evaluated point dominates.
//
// Search ids: 0 is the screen (eval = index in the design), 1, 2, ... the subproblems
// in plan order (weighted, epsilon, Chebyshev, ends). A run is a function of the
// settings and the source's answers alone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hydroride::optimize {

// The scores of one point: objectives minimised, constraints <= 0 when they hold.
struct MultiScore {
  std::vector<double> objectives;
  std::vector<double> constraints;
  bool ran = false;       // the point could be evaluated at all
  bool feasible = false;  // ran, and every constraint holds
};

// A point asked for, with the labels its row in a log carries.
struct PointRequest {
  int search = 0;
  int eval = 0;            // index within the search
  std::string phase;       // "screen", "weighted", "epsilon", "peer", ...
  std::string algorithm;   // "sobol", "LN_COBYLA", ...
  std::vector<double> unit;
};

struct EvaluatedPoint {
  PointRequest request;
  MultiScore score;
};

class BatchObjectiveSource {
 public:
  virtual ~BatchObjectiveSource() = default;
  // One score per request, in order. Called from one thread at a time.
  virtual std::vector<MultiScore> evaluate(const std::vector<PointRequest>& batch) = 0;
};

enum class Sampler { sobol, latin_hypercube };
const char* sampler_name(Sampler sampler);

struct ParetoMethodSettings {
  int dimension = 1;
  int objectives = 2;
  std::uint64_t seed = 1;

  Sampler sampler = Sampler::sobol;
  int screen_points = 128;       // 0: no screen (the subproblems start at the cube's centre)
  int screen_batch = 256;        // points per batch of the screen

  int weight_divisions = 4;      // simplex lattice: H + 1 weight vectors for 2 objectives; 0: none
  std::string weighted_algorithm = "LN_BOBYQA";
  int epsilon_bounds = 8;        // per bounded objective; 0: no epsilon sweep
  int epsilon_sweeps = 1;        // sweeps, each from the archive the one before left
  double epsilon_reach = 0.3;    // the bounds span [-reach, 1] of the front's normalised range
  int epsilon_objective = 0;     // the objective the sweep minimises
  std::string epsilon_algorithm = "LN_BOBYQA";
  int chebyshev_divisions = 0;   // reference points on the simplex lattice; 0: no Chebyshev sweep
  int chebyshev_sweeps = 1;
  double chebyshev_reach = 0.3;  // the lattice spans [-reach, 1 + reach] of the normalised front
  int chebyshev_evaluations = 0; // per Chebyshev subproblem; 0: subproblem_evaluations
  std::string chebyshev_algorithm = "LN_BOBYQA";
  int end_evaluations = 0;       // per end subproblem (one per objective); 0: no end stage
  int subproblem_evaluations = 100;
  int weighted_evaluations = 0;  // per weighted subproblem; 0: subproblem_evaluations
  double local_step = 0.1;       // initial step of the local searches, unit-cube coordinates
  double xtol_rel = 1e-4;
  double constraint_penalty = 1e5;     // weight of a constraint's squared excess
  double constraint_margin = 1e-4;     // the excess counts from this far inside the limit
  double failure_objective = 1e4;  // scalarised objective of a point that did not run
};

struct SubproblemReport {
  int search = 0;
  std::string kind;                 // "weighted" or "epsilon"
  std::vector<double> parameters;   // the weights, or the bounds (normalised; NaN for a)
  std::string algorithm, result;    // as NLopt ran and ended it
  int evaluations = 0;              // new points it asked for
};

struct ParetoMethodResult {
  std::vector<EvaluatedPoint> points;  // every evaluation, by (search, eval)
  std::vector<int> front;              // indices into points, by the first objective
  std::vector<SubproblemReport> subproblems;
};

// Runs screen, weighted sums and epsilon sweep. Throws std::invalid_argument for bad
// settings; rethrows what the source threw.
ParetoMethodResult run_pareto_method(const ParetoMethodSettings& settings, BatchObjectiveSource& source);

// The evaluations run_pareto_method may spend with `settings`: every stage's subproblems
// times their budgets, plus the screen (in doubles: a budget is checked before it runs).
double planned_evaluations(const ParetoMethodSettings& settings);

// Indices of the feasible points no other feasible point dominates (exact duplicates:
// the first one), ordered by the first objective then the next.
std::vector<int> feasible_front(const std::vector<EvaluatedPoint>& points);

}  // namespace hydroride::optimize
