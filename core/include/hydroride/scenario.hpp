// A scenario: one drive of the truck (road, speed, manoeuvre, load case, time grid).
// The road is sampled once and shared by every candidate simulated on the scenario.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "hydroride/road.hpp"

namespace hydroride {

// A body acceleration input: ramped in from `start_s` over `ramp_s`, held for `hold_s`,
// ramped out over `ramp_s` (docs/model.md 6). Zero by default.
struct Manoeuvre {
  double value_mps2 = 0.0;
  double start_s = 0.0;
  double hold_s = 0.0;
  double ramp_s = 0.0;
  double at(double t_s) const {  // inline: every stage of every step asks
    if (value_mps2 == 0.0) return 0.0;
    const double t = t_s - start_s;
    const double end = 2.0 * ramp_s + hold_s;
    if (t <= 0.0 || t >= end) return 0.0;
    if (ramp_s > 0.0 && t < ramp_s) return value_mps2 * t / ramp_s;
    if (ramp_s > 0.0 && t > ramp_s + hold_s) return value_mps2 * (end - t) / ramp_s;
    return value_mps2;
  }
};

struct Scenario {
  std::string name;
  std::shared_ptr<const RoadProfile> road;  // front-axle road position x, both tracks
  double speed_mps = 50.0 / 3.6;            // at t = 0
  double duration_s = 40.0;
  double dt_s = 1e-3;
  double warmup_s = 5.0;                    // metrics cover [warmup, duration)
  std::string load_case = "loaded";
  // The payload as a variable (docs/model.md 11): a fraction >= 0 of the rated payload
  // replaces load_case with a body between the truck's "empty" (0) and "loaded" (1)
  // cases; negative: use load_case. The offset moves the payload's CG left (+).
  double payload_fraction = -1.0;
  double payload_offset_m = 0.0;
  Manoeuvre longitudinal;                   // a_x(t): braking < 0
  Manoeuvre lateral;                        // a_y(t): a left turn > 0
  double gas_temperature_K = 0.0;           // <= 0: the precharge temperature
  // Initial displacement from equilibrium (z, theta, phi, then the wheels front_left,
  // front_right, rear_left, rear_right), for free-response checks; zero for drives.
  std::array<double, 7> initial_displacement{};
};

// Road length a scenario needs ahead of x = 0 (m), with a margin.
double scenario_road_length_m(double speed_mps, double duration_s, const Manoeuvre& longitudinal);

}  // namespace hydroride
