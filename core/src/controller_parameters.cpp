// The controller's parameter table (parameter_tables.hpp): [controller.<name>].
#include "hydroride/parameter_tables.hpp"

namespace hydroride {

namespace {

using C = ControllerParams;
constexpr bool kOptional = false;

// A gain past these is no damper's (the reference truck's are 3e5 N s/m, a strut's
// orifice at its stiffest some 1e6): 1e8 N s/m, and for the modal gains their sums over
// the corners with the lever arms squared (1e10 N m s/rad). A larger one (1e307) only
// breaks the linear model's eigensolver and overflows the kernel's forces.
constexpr ParamBounds kGain = closed(0.0, 1e8);
constexpr ParamBounds kModalGain = closed(0.0, 1e10);
// The LQ cost's scales (weight 1 / scale^2): positive (a zero scale is an infinite
// weight), and at most 1e9 in their SI units (a weight of 1e-18, nothing beside the others).
constexpr ParamBounds kScale = open_closed(0.0, 1e9);

// A modal gain whose default -1 means "derive it from the corner c_sky" (controller.hpp).
constexpr Param<C> modal(std::string_view key, double C::*member, std::string_view unit, std::string_view meaning) {
  Param<C> p = real_param(key, member, unit, kModalGain, kOptional, meaning);
  p.sentinel_default = true;
  return p;
}

constexpr Param<C> kController[] = {
    choice_param<C, &C::law>("law", kControlLawNames, kAnyKind, "control law (default: the controller's name)"),
    real_param("passive_opening", &C::passive_opening, "-", closed(0.0, 1.0), kOptional,
               "valve opening of the passive law, and every law's start"),
    real_param("c_sky_front_Nspm", &C::c_sky_front_Nspm, "N s/m", kGain, kOptional, "skyhook gain, front struts"),
    real_param("c_sky_rear_Nspm", &C::c_sky_rear_Nspm, "N s/m", kGain, kOptional, "skyhook gain, rear struts"),
    real_param("c_gnd_front_Nspm", &C::c_gnd_front_Nspm, "N s/m", kGain, kOptional, "groundhook gain, front struts"),
    real_param("c_gnd_rear_Nspm", &C::c_gnd_rear_Nspm, "N s/m", kGain, kOptional, "groundhook gain, rear struts"),
    real_param("hybrid_alpha", &C::hybrid_alpha, "-", closed(0.0, 1.0), kOptional, "hybrid: alpha skyhook + (1 - alpha) groundhook"),
    modal("c_heave_Nspm", &C::c_heave_Nspm, "N s/m", "modal skyhook heave gain (default: sum of c_sky)"),
    modal("c_pitch_Nmspr", &C::c_pitch_Nmspr, "N m s/rad", "modal skyhook pitch gain (default: sum of c_sky x_i^2)"),
    modal("c_roll_Nmspr", &C::c_roll_Nmspr, "N m s/rad", "modal skyhook roll gain (default: sum of c_sky y_i^2)"),
    real_param("k_pitch", &C::k_pitch, "-", closed(0.0, 10.0), kOptional, "pitch torque compensation gain (1: the paper's balance)"),
    real_param("k_roll", &C::k_roll, "-", closed(0.0, 10.0), kOptional, "roll torque compensation gain (1: the paper's balance)"),
    real_param("sh_add_alpha_radps", &C::sh_add_alpha_radps, "rad/s", closed(0.0, 1e3), kOptional,
               "sh_add: crossing frequency, skyhook's rule where |zs''| <= alpha |zs'|"),
    real_param("lq_heave_acc_mps2", &C::lq_heave_acc_mps2, "m/s^2", kScale, kOptional,
               "clipped_lq: heave acceleration that costs as much as lq_force_N"),
    real_param("lq_pitch_acc_radps2", &C::lq_pitch_acc_radps2, "rad/s^2", kScale, kOptional,
               "clipped_lq: pitch acceleration that costs as much as lq_force_N"),
    real_param("lq_roll_acc_radps2", &C::lq_roll_acc_radps2, "rad/s^2", kScale, kOptional,
               "clipped_lq: roll acceleration that costs as much as lq_force_N"),
    real_param("lq_travel_m", &C::lq_travel_m, "m", kScale, kOptional,
               "clipped_lq: strut travel from static that costs as much as lq_force_N"),
    real_param("lq_tyre_load_N", &C::lq_tyre_load_N, "N", kScale, kOptional,
               "clipped_lq: tyre load change that costs as much as lq_force_N"),
    real_param("lq_force_N", &C::lq_force_N, "N", kScale, kOptional, "clipped_lq: the force scale of the cost"),
};
// The name is the controller's table key, not a parameter.
static_assert(member_count<ControllerParams>() == sizeof kController / sizeof kController[0] + 1,
              "a ControllerParams member is missing from its parameter table (core/src/controller_parameters.cpp)");

}  // namespace

std::span<const Param<ControllerParams>> controller_parameters() { return kController; }

}  // namespace hydroride
