// The sample an uncertainty study propagates: N points of the inputs' joint law by
// Monte Carlo or Latin hypercube (OpenTURNS' MonteCarloExperiment / LHSExperiment),
// drawn from OpenTURNS' generator seeded with `seed`, so the same seed gives the same
// points (and two designs run on one sample see common random numbers).
// Cost: N draws. Throws std::invalid_argument for N < 2.
#pragma once

#include <cstdint>

#include <openturns/OT.hxx>

namespace hydroride::optimize::uq {

OT::Sample propagation_sample(const OT::Distribution& distribution, int samples, bool latin_hypercube,
                              std::uint64_t seed);

}  // namespace hydroride::optimize::uq
