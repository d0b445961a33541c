#include "hydroride/scenario.hpp"

#include <algorithm>

namespace hydroride {

double Manoeuvre::at(double t_s) const {
  if (value_mps2 == 0.0) return 0.0;
  const double t = t_s - start_s;
  const double end = 2.0 * ramp_s + hold_s;
  if (t <= 0.0 || t >= end) return 0.0;
  if (ramp_s > 0.0 && t < ramp_s) return value_mps2 * t / ramp_s;
  if (ramp_s > 0.0 && t > ramp_s + hold_s) return value_mps2 * (end - t) / ramp_s;
  return value_mps2;
}

double scenario_road_length_m(double speed_mps, double duration_s, const Manoeuvre& longitudinal) {
  const double speed_gain = std::max(0.0, longitudinal.value_mps2) *
                            (longitudinal.hold_s + 2.0 * longitudinal.ramp_s);
  return (speed_mps + speed_gain) * duration_s + 20.0;
}

}  // namespace hydroride
