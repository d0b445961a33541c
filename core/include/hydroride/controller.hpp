// Semi-active control laws (docs/model.md section 5). Each sets a valve command per strut
// once per control step; every law acts only through the valve opening (and its lag),
// so a controller can never make a damper push.
#pragma once

#include <string>
#include <string_view>

namespace hydroride {

enum class ControlLaw {
  passive,              // fixed opening
  skyhook,              // F* = -c_sky zs', continuous, through the inverse valve map
  skyhook_onoff,        // hardest when -zs' v > 0, else softest
  groundhook,           // F* = c_gnd zu'
  hybrid,               // alpha skyhook + (1 - alpha) groundhook
  modal_skyhook,        // heave, pitch and roll skyhook forces distributed to the struts
  compensated_skyhook,  // skyhook plus the paper's torque compensation (eqs. 19-22)
};

// The laws' names in files, in the enum's order.
inline constexpr std::string_view kControlLawNames[] = {
    "passive", "skyhook", "skyhook_onoff", "groundhook", "hybrid", "modal_skyhook", "compensated_skyhook"};

const char* control_law_name(ControlLaw law);
// Parses a law name; false when unknown.
bool parse_control_law(const std::string& name, ControlLaw& law);

struct ControllerParams {
  std::string name = "passive";  // how results are labelled
  ControlLaw law = ControlLaw::passive;
  double passive_opening = 0.5;
  double c_sky_front_Nspm = 3.0e5;
  double c_sky_rear_Nspm = 6.0e5;
  double c_gnd_front_Nspm = 1.0e5;
  double c_gnd_rear_Nspm = 2.0e5;
  double hybrid_alpha = 0.5;
  // Modal skyhook gains; a negative value means "derive from the corner c_sky"
  // (c_z = sum c_sky, c_theta = sum c_sky x_i^2, c_phi = sum c_sky y_i^2).
  double c_heave_Nspm = -1.0;
  double c_pitch_Nmspr = -1.0;
  double c_roll_Nmspr = -1.0;
  // Torque compensation gains (1: the paper's exact balance).
  double k_pitch = 1.0;
  double k_roll = 1.0;
};

}  // namespace hydroride
