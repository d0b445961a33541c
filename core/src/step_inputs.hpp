// The inputs every lane shares at a step (docs/model.md 6): the drive (front-axle road
// position, speed, manoeuvre accelerations) at the four RK4 stages and the road under the
// corners there. They depend on the scenario and the wheelbase alone, so one sample serves
// a whole block (its lanes share their wheelbase, see simulate_batch), and the reference
// loop reads the very same numbers. Inline, allocation-free; never throws.
// (Worked out together at the top of the step, they cost a lone run 8% and a block 5%
// less than spread through it. A table of them shared by a batch's blocks gained no more,
// for memory that grows with the run's length.)
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "hydroride/road.hpp"
#include "hydroride/scenario.hpp"
#include "hydroride/vehicle.hpp"

#include "kernel_isa.hpp"

namespace hydroride::detail {

// The types are shared by every kernel path and the baseline code (control() takes a
// Drive); the functions are each path's own (kernel_isa.hpp).
// The shared drive: front-axle road position, speed, manoeuvre accelerations.
struct Drive {
  double x_m, u_mps, ax_mps2, ay_mps2;
};

// The road under each corner at one stage time: height and vertical rate. A cache line.
struct alignas(64) CornerRoad {
  double height[kCorners], rate[kCorners];
};

struct StepInputs {
  std::array<Drive, 4> drive;
  CornerRoad road[4];
};

inline namespace HYDRORIDE_KERNEL_ISA {


// Braking to a stop holds the truck still: once stopped, a braking demand no longer
// decelerates the body (no speed change, no dive moment).
inline Drive drive_at(const Scenario& scenario, double t, double x, double u) {
  double ax = scenario.longitudinal.at(t);
  if (u <= 0.0 && ax < 0.0) ax = 0.0;
  return {x, u, ax, scenario.lateral.at(t)};
}
inline double speed_rate(const Drive& d) { return d.ax_mps2; }
// The shared drive through one RK4 step: positions and speeds at the four stages.
inline std::array<Drive, 4> rk4_drive(const Scenario& scenario, double t, double dt, double x, double u) {
  const Drive d1 = drive_at(scenario, t, x, u);
  const Drive d2 = drive_at(scenario, t + dt / 2, x + dt / 2 * d1.u_mps, u + dt / 2 * speed_rate(d1));
  const Drive d3 = drive_at(scenario, t + dt / 2, x + dt / 2 * d2.u_mps, u + dt / 2 * speed_rate(d2));
  const Drive d4 = drive_at(scenario, t + dt, x + dt * d3.u_mps, u + dt * speed_rate(d3));
  return {d1, d2, d3, d4};
}
// Advances the drive (x, u) over one step from its stage values.
inline void advance_drive(const std::array<Drive, 4>& d, double dt, double& x, double& u) {
  x += dt / 6 * (d[0].u_mps + 2 * d[1].u_mps + 2 * d[2].u_mps + d[3].u_mps);
  u += dt / 6 * (speed_rate(d[0]) + 2 * speed_rate(d[1]) + 2 * speed_rate(d[2]) + speed_rate(d[3]));
  u = std::max(0.0, u);
}

// The road at a stage: the front axle at d.x_m, the rear one a wheelbase behind; the rate
// is the slope times the speed.
inline void road_at_stage(const RoadProfile& road, double wheelbase_m, const Drive& d, CornerRoad& out) {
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

}  // namespace HYDRORIDE_KERNEL_ISA
}  // namespace hydroride::detail
