// A plain one-candidate simulation loop, written the direct way (through StrutModel's
// methods, one candidate, no blocks). It is the oracle of the batched kernel in tests:
// the two agree to round-off. Use simulate() / evaluate() for real work.
#pragma once

#include "hydroride/simulate.hpp"

namespace hydroride {

RunResult simulate_reference(const Scenario& scenario, const Candidate& candidate);

}  // namespace hydroride
