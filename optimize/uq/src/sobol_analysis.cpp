// Sobol indices through OpenTURNS' pick-freeze design and estimators, one output at a
// time so that each output gets its own bootstrap intervals.
#include "hydroride/optimize/uq/sobol_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydroride::optimize::uq {

const char* sobol_estimator_name(SobolEstimator estimator) { return kSobolEstimatorNames.name(estimator); }

bool index_resolved(const IndexEstimate& estimate) {
  const double width = estimate.high - estimate.low;
  return width <= std::max(0.5 * std::abs(estimate.value), 0.05);
}

namespace {

void check_settings(const SobolSettings& settings) {
  if (settings.base_samples < kMinSobolSamples)
    throw std::invalid_argument("Sobol indices need at least " + std::to_string(kMinSobolSamples) +
                                " base samples, not " + std::to_string(settings.base_samples));
  if (settings.bootstrap < 2) throw std::invalid_argument("the Sobol bootstrap needs at least 2 resamples");
  if (!(settings.confidence > 0.0 && settings.confidence < 1.0))
    throw std::invalid_argument("the Sobol confidence level must lie in (0, 1)");
}

OT::SobolIndicesAlgorithm estimator_of(SobolEstimator estimator, const OT::Sample& design,
                                       const OT::Sample& output, int base) {
  switch (estimator) {
    case SobolEstimator::saltelli: return OT::SaltelliSensitivityAlgorithm(design, output, base);
    case SobolEstimator::jansen: return OT::JansenSensitivityAlgorithm(design, output, base);
    case SobolEstimator::martinez: return OT::MartinezSensitivityAlgorithm(design, output, base);
  }
  throw std::logic_error("unknown Sobol estimator");
}

std::vector<IndexEstimate> estimates(const OT::Point& value, const OT::Interval& interval) {
  std::vector<IndexEstimate> result(value.getDimension());
  const OT::Point low = interval.getLowerBound(), high = interval.getUpperBound();
  for (OT::UnsignedInteger i = 0; i < value.getDimension(); ++i) {
    result[i] = {value[i], low[i], high[i], false};
    result[i].resolved = index_resolved(result[i]);
  }
  return result;
}

}  // namespace

OT::Sample sobol_design(const OT::Distribution& distribution, const SobolSettings& settings) {
  check_settings(settings);
  OT::RandomGenerator::SetSeed(settings.seed);
  const OT::UnsignedInteger n = settings.base_samples;
  const OT::WeightedExperiment base = settings.latin_hypercube
                                         ? OT::WeightedExperiment(OT::LHSExperiment(distribution, n))
                                         : OT::WeightedExperiment(OT::MonteCarloExperiment(distribution, n));
  return OT::SobolIndicesExperiment(base, false).generate();
}

SobolResult sobol_indices(const OT::Sample& design, const OT::Sample& outputs, const SobolSettings& settings) {
  check_settings(settings);
  const OT::UnsignedInteger d = design.getDimension();
  const OT::UnsignedInteger n = settings.base_samples;
  if (design.getSize() != n * (d + 2) || outputs.getSize() != design.getSize())
    throw std::invalid_argument("the Sobol design and its outputs do not have N (d + 2) rows");
  for (OT::UnsignedInteger i = 0; i < outputs.getSize(); ++i) {
    for (OT::UnsignedInteger j = 0; j < outputs.getDimension(); ++j) {
      if (!std::isfinite(outputs(i, j)))
        throw std::invalid_argument("the model answered a non-finite value at design row " + std::to_string(i));
    }
  }
  SobolResult result;
  for (OT::UnsignedInteger i = 0; i < d; ++i) result.inputs.push_back(design.getDescription()[i]);
  result.evaluations = static_cast<int>(design.getSize());
  for (OT::UnsignedInteger j = 0; j < outputs.getDimension(); ++j) {
    const OT::Sample output = outputs.getMarginal(j);
    OT::SobolIndicesAlgorithm algorithm = estimator_of(settings.estimator, design, output, settings.base_samples);
    algorithm.setBootstrapSize(settings.bootstrap);
    algorithm.setConfidenceLevel(settings.confidence);
    SobolOutput out;
    out.name = outputs.getDescription()[j];
    out.variance = output.computeVariance()[0];
    if (!(out.variance > 0.0)) {  // nothing varies: every share of nothing is 0, and known
      out.constant = out.converged = true;
      out.first = out.total = std::vector<IndexEstimate>(d, IndexEstimate{0.0, 0.0, 0.0, true});
      result.outputs.push_back(std::move(out));
      continue;
    }
    // The bootstrap draws from the global generator: seeded per output, so an output's
    // intervals do not depend on which outputs came before it.
    OT::RandomGenerator::SetSeed(settings.seed + 1 + j);
    out.first = estimates(algorithm.getFirstOrderIndices(), algorithm.getFirstOrderIndicesInterval());
    out.total = estimates(algorithm.getTotalOrderIndices(), algorithm.getTotalOrderIndicesInterval());
    out.converged = true;
    for (std::size_t i = 0; i < d; ++i) out.converged = out.converged && out.first[i].resolved && out.total[i].resolved;
    result.outputs.push_back(std::move(out));
  }
  return result;
}

SobolResult sobol_analysis(const OT::Distribution& distribution, const OT::Function& model,
                           const SobolSettings& settings) {
  const OT::Sample design = sobol_design(distribution, settings);
  return sobol_indices(design, model(design), settings);
}

}  // namespace hydroride::optimize::uq
