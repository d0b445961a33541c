// The control laws (docs/model.md 5) for one lane: each law reduced once to per-corner gains
// (ControlGains), and the valve commands of one control sample through StrutModel (struts
// of any kind). The reference loop and the batched kernel's general-strut blocks call
// control(); the kernel's blocks of common struts run the same formulas (lane_maths.hpp)
// in their own pass over the lanes (BlockKernel::control_pass). Neither function throws
// or allocates; control() costs one inverse valve map (a division and a root) per corner.
// control_gains() solves the clipped LQ law's Riccati equation (lq_gain.hpp) and may
// allocate; it does not throw.
#pragma once

#include <array>

#include "lane.hpp"
#include "step_inputs.hpp"

namespace hydroride::detail {

// The candidate's law as gains, from a configuration whose struts, geometry and damping
// coefficients are set (prepare_lane()).
ControlGains control_gains(const LaneConfig& c);

// A valve command per strut from the state at the control sample; `x_cmd` holds the last
// commands (what a valve holds near v = 0) and receives the new ones. `body_acc` is the
// body's (z'', theta'', phi'') at the sample, the state's derivative there (the RK4 step's
// first stage, with the valve states the last commands left), which ADD and SH-ADD read;
// `road` the heights and rates under the tyres at the sample, which clipped LQ reads.
void control(const LaneConfig& c, const LaneState& s, const CornerForces& f, const Drive& drive,
             const std::array<double, 3>& body_acc, const CornerRoad& road,
             std::array<double, kCorners>& x_cmd);

}  // namespace hydroride::detail
