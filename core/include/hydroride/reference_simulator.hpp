// A plain one-candidate simulation loop, written the direct way (through StrutModel's
// methods, one candidate, no blocks, no vectors). It is the oracle of the batched kernel's
// arithmetic in tests: the two agree to round-off (1e-12 relative), not bit for bit, as
// the kernel fuses products with std::fma and the reference loop does not. They share the
// per-lane formulas (core/src/lane_maths.hpp), so the formulas themselves are checked
// against closed forms elsewhere (tests/test_lane_maths.cpp, the quarter-car and vehicle
// tests). Cost: one unvectorised lane-step per step; use simulate() / evaluate() for real
// work. Never throws for a bad candidate: the result is infeasible or diverged with a
// reason, as simulate()'s is.
#pragma once

#include "hydroride/simulate.hpp"

namespace hydroride {

RunResult simulate_reference(const Scenario& scenario, const Candidate& candidate);

}  // namespace hydroride
