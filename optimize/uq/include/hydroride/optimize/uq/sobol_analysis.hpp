// First-order and total Sobol indices of a model's outputs over independent inputs, with
// bootstrap confidence intervals and a convergence verdict, computed by OpenTURNS:
// SobolIndicesExperiment draws the pick-freeze design (N base points: N (d + 2) model
// runs for d inputs), the model answers the whole design in one batch call, and the
// Saltelli, Jansen or Martinez estimator (SaltelliSensitivityAlgorithm, ...) gives the
// indices and their bootstrap percentile intervals, one output at a time.
//
// Deterministic: OpenTURNS' generator is seeded with `seed` before the design is drawn
// and with seed + 1 + j before output j's bootstrap, so a result depends only on the
// inputs, the seed and the model's numbers (never on threads: OpenTURNS draws serially).
//
// Convergence: an index is resolved when its interval is at most half as wide as the
// index (known to within about +-25% of itself) or at most 0.05 wide (known to within
// +-0.025 of the variance, enough to rank it); the sample was large enough when every
// index is resolved.
// Cost: the model's N (d + 2) runs, plus bootstrap x N (d + 2) cheap arithmetic.
// Throws std::invalid_argument for N < kMinSobolSamples or a bootstrap < 2 (the study
// reader checks the user's values first, naming the keys) and when the model answers a
// non-finite value.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <openturns/OT.hxx>

#include "hydroride/enum_names.hpp"

namespace hydroride::optimize::uq {

enum class SobolEstimator { saltelli, jansen, martinez };
inline constexpr EnumNames<SobolEstimator, 3> kSobolEstimatorNames{{"saltelli", "jansen", "martinez"}};
const char* sobol_estimator_name(SobolEstimator estimator);  // "saltelli", ...

struct SobolSettings {
  int base_samples = 1000;  // N
  SobolEstimator estimator = SobolEstimator::saltelli;
  int bootstrap = 200;
  double confidence = 0.95;
  bool latin_hypercube = false;  // the two base samples by LHS instead of Monte Carlo
  std::uint64_t seed = 1;
};
inline constexpr int kMinSobolSamples = 16;

struct IndexEstimate {
  double value = 0, low = 0, high = 0;
  bool resolved = false;
};

struct SobolOutput {
  std::string name;
  std::vector<IndexEstimate> first, total;  // per input
  double variance = 0;                      // of the output over the design
  bool constant = false;                    // variance 0: no index is defined (all set 0)
  bool converged = false;                   // every index resolved
};

struct SobolResult {
  std::vector<std::string> inputs;
  std::vector<SobolOutput> outputs;
  int evaluations = 0;  // N (d + 2)
};

// Whether an interval resolves its index (see the header's convergence rule).
bool index_resolved(const IndexEstimate& estimate);

// The pick-freeze design of `distribution` for N base samples, drawn from the seed.
OT::Sample sobol_design(const OT::Distribution& distribution, const SobolSettings& settings);
// Indices of every output of `outputs` (the model's answers to sobol_design's rows).
SobolResult sobol_indices(const OT::Sample& design, const OT::Sample& outputs, const SobolSettings& settings);
// Both steps, the model called once on the whole design.
SobolResult sobol_analysis(const OT::Distribution& distribution, const OT::Function& model,
                           const SobolSettings& settings);

}  // namespace hydroride::optimize::uq
