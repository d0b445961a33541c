// The truck's parameter tables (parameter_tables.hpp): [truck], [truck.front] and
// [truck.rear], [truck.load_case.<name>]. Body points and the fatigue settings have a
// shape of their own (named points, per-channel curves) and are read by the loader.
#include "hydroride/parameter_tables.hpp"

namespace hydroride {

namespace {

constexpr bool kRequired = true, kOptional = false;

using Ax = AxleParams;
constexpr Param<Ax> kAxle[] = {
    real_param("unsprung_mass_kg", &Ax::unsprung_mass_kg, "kg", positive(), kRequired, "unsprung mass of one corner"),
    real_param("tyre_stiffness_Npm", &Ax::tyre_stiffness_Npm, "N/m", positive(), kRequired, "tyre stiffness k_t of one corner"),
    real_param("tyre_damping_Nspm", &Ax::tyre_damping_Nspm, "N s/m", non_negative(), kOptional, "tyre damping c_t of one corner"),
    real_param("strut_spacing_m", &Ax::strut_spacing_m, "m", positive(), kRequired, "lateral distance between the axle's two struts"),
};
static_assert(member_count<AxleParams>() == sizeof kAxle / sizeof kAxle[0],
              "an AxleParams member is missing from its parameter table (core/src/truck_parameters.cpp)");

using Lc = LoadCase;
constexpr Param<Lc> kLoadCase[] = {
    real_param("sprung_mass_kg", &Lc::sprung_mass_kg, "kg", positive(), kRequired, "sprung (body) mass m_s"),
    real_param("front_axle_share", &Lc::front_axle_share, "-", {0.0, 1.0, true, true}, kRequired,
               "share of the sprung weight on the front axle: b / L"),
    real_param("pitch_inertia_kgm2", &Lc::pitch_inertia_kgm2, "kg m^2", positive(), kRequired, "body pitch inertia I_yy about the CG"),
    real_param("roll_inertia_kgm2", &Lc::roll_inertia_kgm2, "kg m^2", positive(), kRequired, "body roll inertia I_xx about the CG"),
    real_param("cg_height_m", &Lc::cg_height_m, "m", positive(), kRequired, "CG height h_g above the ground"),
};
// The name is the load case's table key, not a parameter.
static_assert(member_count<LoadCase>() == sizeof kLoadCase / sizeof kLoadCase[0] + 1,
              "a LoadCase member is missing from its parameter table (core/src/truck_parameters.cpp)");

using Tr = TruckParams;
constexpr Param<Tr> kTruck[] = {
    real_param("wheelbase_m", &Tr::wheelbase_m, "m", positive(), kRequired, "wheelbase L = a + b"),
    real_param("pitch_centre_height_m", &Tr::pitch_centre_height_m, "m", non_negative(), kOptional,
               "pitch centre height: manoeuvre and gravity moments act about it"),
    real_param("roll_centre_height_m", &Tr::roll_centre_height_m, "m", non_negative(), kOptional,
               "roll centre height: manoeuvre and gravity moments act about it"),
    real_param("road_track_m", &Tr::road_track_m, "m", positive(), kRequired, "lateral spacing of the two wheel tracks"),
};
// The rest are tables of their own: front, rear, strut_front, strut_rear, load_cases,
// points, fatigue.
static_assert(member_count<TruckParams>() == sizeof kTruck / sizeof kTruck[0] + 7,
              "a TruckParams member is missing from its parameter table (core/src/truck_parameters.cpp)");

}  // namespace

std::span<const Param<AxleParams>> axle_parameters() { return kAxle; }
std::span<const Param<LoadCase>> load_case_parameters() { return kLoadCase; }
std::span<const Param<TruckParams>> truck_parameters() { return kTruck; }

}  // namespace hydroride
