#include "hydroride/scenario.hpp"

#include <algorithm>

namespace hydroride {

double scenario_road_length_m(double speed_mps, double duration_s, const Manoeuvre& longitudinal) {
  const double speed_gain = std::max(0.0, longitudinal.value_mps2) *
                            (longitudinal.hold_s + 2.0 * longitudinal.ramp_s);
  return (speed_mps + speed_gain) * duration_s + 20.0;
}

}  // namespace hydroride
