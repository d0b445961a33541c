// Monte Carlo and LHS samples of the uncertain inputs.
#include "hydroride/optimize/uq/propagation.hpp"

#include <stdexcept>

namespace hydroride::optimize::uq {

OT::Sample propagation_sample(const OT::Distribution& distribution, int samples, bool latin_hypercube,
                              std::uint64_t seed) {
  if (samples < 2) throw std::invalid_argument("a propagation sample needs at least 2 points");
  OT::RandomGenerator::SetSeed(seed);
  OT::Sample sample = latin_hypercube ? OT::LHSExperiment(distribution, samples).generate()
                                      : OT::MonteCarloExperiment(distribution, samples).generate();
  sample.setDescription(distribution.getDescription());
  return sample;
}

}  // namespace hydroride::optimize::uq
