// One search: an NLopt algorithm over the unit cube from a start point, then a local
// polish of the best point it found. The points come from a PointSource, so the same
// code drives the simulator and the closed-form test problems.
//
// NLopt is used as its documentation asks: bounds on every variable, constraints given
// natively to the algorithms that take them (ISRES, ORIG_DIRECT, COBYLA) and through
// AUGLAG to the others, MLSL with its local optimiser, stopping on evaluations and
// tolerances. Its random numbers are per thread (NLopt keeps them thread-local) and
// seeded per search, so a search is repeatable whatever runs beside it. No exception
// leaves an NLopt callback: it is kept, the optimiser is stopped, and it is rethrown
// once NLopt has returned.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/optimize/common/score.hpp"

namespace hydroride::optimize {

class PointSource {
 public:
  virtual ~PointSource() = default;
  // The score of the point at unit-cube coordinates `unit`; `phase` ("global" or
  // "local") and `algorithm` label the evaluation.
  virtual Score evaluate(const std::vector<double>& unit, const std::string& phase,
                         const std::string& algorithm) = 0;
  // True when the search must end now (the time budget is spent, another search failed).
  virtual bool should_stop() = 0;
};

struct SearchSpec {
  int id = 0;
  std::string algorithm;      // the global phase's algorithm
  std::uint64_t seed = 1;     // NLopt's seed for this search
  std::vector<double> start;  // unit-cube start point
};

struct SearchOutcome {
  std::string global_algorithm, local_algorithm;  // as run: "AUGLAG(GN_DIRECT_L)"
  std::string global_result, local_result;        // NLopt's result, "" when not run
  bool has_best = false;
  std::vector<double> best;  // unit-cube point of the best score seen
  Score best_score;
};

// The searches a study asks for: per algorithm, `searches` of them (one for an
// algorithm that ignores seed and start), search j seeded seed + j; the first search of
// each algorithm starts from `start`, the others from seeded random points.
std::vector<SearchSpec> plan_searches(const SearchSettings& settings, const std::vector<double>& start);

// Runs the global phase, then the polish from the best point seen. Rethrows what an
// evaluation threw.
SearchOutcome run_search(const SearchSpec& spec, const SearchSettings& settings, int constraint_count,
                         PointSource& source);

}  // namespace hydroride::optimize
