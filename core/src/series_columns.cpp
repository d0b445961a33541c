// The columns of a recorded run (TimeSeries), in the order the kernel's record() fills a
// row: time and road position, the body, each corner, the frame's twist.
#include <string>
#include <vector>

#include "hydroride/vehicle.hpp"
#include "kernels.hpp"

namespace hydroride::detail {

std::vector<std::string> series_columns() {
  std::vector<std::string> columns = {
      "time_s", "road_position_m", "heave_m", "pitch_rad", "roll_rad",
      "heave_vel_mps", "pitch_vel_radps", "roll_vel_radps", "heave_acc_mps2",
      "pitch_acc_radps2", "roll_acc_radps2", "heave_acc_wk_mps2"};
  for (int i = 0; i < kCorners; ++i) {
    const std::string n = corner_name(i);
    for (const char* suffix : {"_wheel_m", "_stroke_m", "_stroke_vel_mps", "_strut_force_N",
                               "_damper_force_N", "_valve_opening", "_valve_command",
                               "_tyre_force_N", "_road_m"})
      columns.push_back(n + suffix);
  }
  // The frame's twist (frame_loads.hpp), after the corners.
  for (const char* name : {"twist_load_N", "twist_moment_Nm", "road_twist_m"}) columns.push_back(name);
  return columns;
}

}  // namespace hydroride::detail
