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
  add,                  // acceleration-driven damper: hardest when -zs'' v > 0, else softest
  sh_add,               // mixed skyhook-ADD: skyhook's rule where zs''^2 <= alpha^2 zs'^2, else ADD's
  clipped_lq,           // LQ state feedback on the linear model, clipped by the inverse valve map
};

// The laws' names in files, in the enum's order.
inline constexpr std::string_view kControlLawNames[] = {
    "passive",       "skyhook",           "skyhook_onoff", "groundhook", "hybrid",
    "modal_skyhook", "compensated_skyhook", "add",          "sh_add",     "clipped_lq"};

const char* control_law_name(ControlLaw law);
// Parses a law name; false when unknown.
bool parse_control_law(const std::string& name, ControlLaw& law);
// False for the laws that switch the valve between its ends (skyhook_onoff, add, sh_add):
// the modes and the spectral evaluation refuse them. (clipped_lq's linear form is its
// unclipped state feedback, docs/model.md 13.)
bool has_linear_form(ControlLaw law);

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
  // Mixed skyhook-ADD: the crossing frequency of the two laws (docs/model.md 5.2).
  double sh_add_alpha_radps = 6.0;
  // Clipped-optimal LQ (docs/model.md 5.3): each output's scale, the value that costs as
  // much as the force scale does (Bryson's rule: weight = 1 / scale^2).
  double lq_heave_acc_mps2 = 1.0;
  double lq_pitch_acc_radps2 = 0.2;
  double lq_roll_acc_radps2 = 0.2;
  double lq_travel_m = 0.05;
  double lq_tyre_load_N = 5.0e4;
  double lq_force_N = 1.0e5;
};

}  // namespace hydroride
