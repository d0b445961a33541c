// The inputs every lane of a block shares at a step: the drive at the four RK4 stages and
// the road under the corners there. They depend on the scenario and the wheelbase alone.
// (Worked out together at the top of the step, they cost a lone run 8% and a block 5%
// less than spread through it. A table of them shared by a batch's blocks gained no more,
// for memory that grows with the run's length.)
#pragma once

#include <array>
#include <cmath>

#include "simulation_parts.hpp"

namespace hydroride::detail {

// The road under each corner at one stage time (one sample serves a whole block: its
// lanes share their wheelbase, see simulate_batch). A cache line.
struct alignas(64) BlockRoad {
  double height[kCorners], rate[kCorners];
};

struct StepInputs {
  std::array<Drive, 4> drive;
  BlockRoad road[4];
};

inline void road_at_stage(const RoadProfile& road, double wheelbase_m, const Drive& d, BlockRoad& out) {
  const RoadProfile::Sample front = road.at(d.x_m);
  const RoadProfile::Sample rear = road.at(d.x_m - wheelbase_m);
  out.height[front_left] = front.z_left_m;
  out.height[front_right] = front.z_right_m;
  out.height[rear_left] = rear.z_left_m;
  out.height[rear_right] = rear.z_right_m;
  out.rate[front_left] = front.slope_left * d.u_mps;
  out.rate[front_right] = front.slope_right * d.u_mps;
  out.rate[rear_left] = rear.slope_left * d.u_mps;
  out.rate[rear_right] = rear.slope_right * d.u_mps;
}

// The inputs of the step from t, with the drive at road position x and speed u.
inline void step_inputs(const Scenario& scenario, double wheelbase_m, double t, double x, double u,
                        StepInputs& out) {
  out.drive = rk4_drive(scenario, t, scenario.dt_s, x, u);
  const std::array<Drive, 4>& d = out.drive;
  for (int k = 0; k < 4; ++k) {
    // The two mid-step stages sit at the same place unless the speed is changing.
    if (k == 2 && d[2].x_m == d[1].x_m && d[2].u_mps == d[1].u_mps) {
      out.road[2] = out.road[1];
    } else {
      road_at_stage(*scenario.road, wheelbase_m, d[k], out.road[k]);
    }
  }
}

// Steps of a scenario.
inline long step_count(const Scenario& scenario) { return std::lround(scenario.duration_s / scenario.dt_s); }

}  // namespace hydroride::detail
