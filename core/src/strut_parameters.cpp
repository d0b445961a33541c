// The strut's parameter table (parameter_tables.hpp) and its validation. The order is
// the order `hydroride fit` writes a strut: the shared geometry, the gas strut's keys,
// the linear strut's, then the keys both share.
//
// Bounds, where the file reader and the model used to disagree, are settled here:
//  - precharge_Pa > P_atm: pressures are absolute and F_gas = (P - P_atm) A1 (docs/model.md
//    3.1), so a charge at or below the atmosphere cannot push the strut out;
//  - discharge coefficients in (0, 2]: docs/model.md 3.2 keeps the paper's 1.75 selectable;
//  - flow_exponent in [1, 3], polytropic_exponent in [1, 2] (isothermal to well past the
//    adiabatic 1.4 of nitrogen), a linear strut's spring_stiffness_Npm > 0;
//  - the check-valve and orifice geometry is checked whatever the count (a file that
//    states a value states a meaningful one); check_lift_m > 0 only when valves exist.
#include <cstdio>

#include "hydroride/constants.hpp"
#include "hydroride/parameter_tables.hpp"

namespace hydroride {

namespace {

using S = StrutParams;
using P = Param<StrutParams>;
constexpr unsigned G = kGasStrut, L = kLinearStrut, A = kAnyKind;

constexpr std::string_view kTypeNames[] = {"hydropneumatic", "linear"};  // StrutType order
constexpr std::string_view kProcessNames[] = {"isothermal", "polytropic"};  // GasProcess order
constexpr std::string_view kGasSetNames[] = {"paper", "handbook", "ideal"};

constexpr P real(std::string_view key, double S::*member, std::string_view unit, ParamBounds bounds, unsigned kinds,
                 unsigned required_for, std::string_view meaning) {
  P p;
  p.key = key;
  p.real = member;
  p.unit = unit;
  p.bounds = bounds;
  p.kinds = kinds;
  p.required_for = required_for;
  p.meaning = meaning;
  return p;
}

constexpr P count(std::string_view key, int S::*member, std::string_view meaning) {
  P p;
  p.key = key;
  p.type = ParamType::count;
  p.count = member;
  p.unit = "-";
  p.bounds = closed(0, 64);
  p.kinds = G;
  p.required_for = G;
  p.meaning = meaning;
  return p;
}

// Required (by a gas strut's file) when `count_key` is > 0.
constexpr P needed_if(P p, std::string_view count_key) {
  p.required_if = count_key;
  return p;
}

constexpr P vdw(std::string_view key, double& (*member)(S&), std::string_view unit, std::string_view meaning) {
  P p = real(key, nullptr, unit, non_negative(), G, 0, meaning);
  p.nested = member;
  return p;
}

constexpr P precharge() {
  P p = real("precharge_Pa", &S::precharge_Pa, "Pa", {kAtmosphere_Pa, kUnbounded, true, false}, G, G,
             "absolute gas pressure at full extension, at precharge_temperature_K");
  p.bound_text = "must exceed the atmosphere (101325 Pa): pressures are absolute";
  return p;
}

constexpr P gas_set() {
  P p;
  p.key = "gas_constants";
  p.type = ParamType::preset;
  p.choices = kGasSetNames;
  p.set_choice = [](S& s, int k) {
    s.gas_constants = k == 1 ? VanDerWaalsConstants::handbook()
                      : k == 2 ? VanDerWaalsConstants::ideal()
                               : VanDerWaalsConstants::paper();
  };
  p.unit = "-";
  p.kinds = G;
  p.meaning = "named van der Waals a, b (paper 0.084, 3.05e-5; handbook 0.137, 3.87e-5; ideal 0, 0)";
  return p;
}

constexpr P kStrut[] = {
    choice_param<S, &S::type>("type", kTypeNames, A,
                              "hydropneumatic (gas spring and orifice damper) or linear (k, c: closed-form checks)"),
    real("bore_m", &S::bore_m, "m", positive(), A, G, "gas piston diameter: A1 = pi bore^2 / 4"),
    real("rod_m", &S::rod_m, "m", positive(), A, G, "rod diameter: the annulus A2 = pi (bore^2 - rod^2) / 4 carries the damper flow"),
    real("stroke_m", &S::stroke_m, "m", positive(), A, A, "free stroke s_max between the bump stops"),
    real("oil_density_kgpm3", &S::oil_density_kgpm3, "kg/m^3", positive(), G, 0, "oil density rho"),
    precharge(),
    real("gas_volume_m3", &S::gas_volume_m3, "m^3", positive(), G, G, "gas volume V0 at full extension"),
    real("precharge_temperature_K", &S::precharge_temperature_K, "K", positive(), G, G, "gas temperature T0 of the precharge"),
    gas_set(),
    vdw("vdw_a_Pa_m6_per_mol2", [](S& s) -> double& { return s.gas_constants.a_Pa_m6_per_mol2; }, "Pa m^6/mol^2",
        "van der Waals attraction a (overrides gas_constants)"),
    vdw("vdw_b_m3_per_mol", [](S& s) -> double& { return s.gas_constants.b_m3_per_mol; }, "m^3/mol",
        "van der Waals co-volume b (overrides gas_constants)"),
    choice_param<S, &S::gas_process>("gas_process", kProcessNames, G,
                                     "gas law about the static state: isothermal, or polytropic with polytropic_exponent"),
    real("polytropic_exponent", &S::polytropic_exponent, "-", closed(1.0, 2.0), G, 0, "gamma of the polytropic process"),
    count("orifice_count", &S::orifice_count, "number N_d of fixed damping orifices"),
    needed_if(real("orifice_diameter_m", &S::orifice_diameter_m, "m", positive(), G, 0, "orifice diameter d_d"), "orifice_count"),
    real("orifice_discharge_coeff", &S::orifice_discharge_coeff, "-", open_closed(0.0, 2.0), G, 0, "orifice discharge coefficient K_d"),
    count("check_valve_count", &S::check_valve_count, "number N_c of ball check valves (open in compression)"),
    needed_if(real("check_ball_radius_m", &S::check_ball_radius_m, "m", positive(), G, 0, "check ball radius r"), "check_valve_count"),
    needed_if(real("check_port_diameter_m", &S::check_port_diameter_m, "m", positive(), G, 0, "check port diameter D (< 2 r)"), "check_valve_count"),
    needed_if(real("check_lift_m", &S::check_lift_m, "m", non_negative(), G, 0, "check ball lift delta (> 0 when there are valves)"), "check_valve_count"),
    real("check_discharge_coeff", &S::check_discharge_coeff, "-", open_closed(0.0, 2.0), G, 0, "check-valve discharge coefficient K_c"),
    real("valve_diameter_m", &S::valve_diameter_m, "m", positive(), G, G, "proportional valve diameter D_e (fully open)"),
    real("valve_discharge_coeff", &S::valve_discharge_coeff, "-", open_closed(0.0, 2.0), G, 0, "valve discharge coefficient K_e (the paper's 1.75 is selectable)"),
    real("valve_min_opening", &S::valve_min_opening, "-", open_closed(0.0, 1.0), G, 0, "smallest relative valve opening x_min"),
    real("relief_pressure_Pa", &S::relief_pressure_Pa, "Pa", positive(), G, 0, "relief valves cap |dP| here: |F_damp| <= A2 dP_relief"),
    real("flow_exponent", &S::flow_exponent, "-", closed(1.0, 3.0), G, 0, "orifice flow exponent n_e (2: turbulent)"),
    real("laminar_damping_Nspm", &S::laminar_damping_Nspm, "N s/m", non_negative(), G, 0, "laminar damping c_lin v (bench fits)"),
    real("friction_force_N", &S::friction_force_N, "N", non_negative(), G, 0, "seal friction F_fric tanh(v / v_fric)"),
    real("friction_velocity_mps", &S::friction_velocity_mps, "m/s", positive(), G, 0, "seal friction velocity scale v_fric"),
    real("spring_stiffness_Npm", &S::spring_stiffness_Npm, "N/m", positive(), L, L, "linear spring k about mid-stroke"),
    real("damping_Nspm", &S::damping_Nspm, "N s/m", non_negative(), L, L, "linear damper c"),
    real("valve_time_constant_s", &S::valve_time_constant_s, "s", positive(), A, 0, "valve lag tau: x_e' = (x_cmd - x_e) / tau"),
    real("hold_velocity_mps", &S::hold_velocity_mps, "m/s", non_negative(), A, 0, "below this |v| the valve command holds"),
    real("bumpstop_stiffness_Npm", &S::bumpstop_stiffness_Npm, "N/m", non_negative(), A, 0, "bump-stop stiffness beyond the free stroke"),
    real("bumpstop_damping_Nspm", &S::bumpstop_damping_Nspm, "N s/m", non_negative(), A, 0, "bump-stop damping beyond the free stroke"),
};

// Every member in the table: the preset gas_constants is no member, and the van der Waals
// a and b share the member gas_constants.
static_assert(member_count<StrutParams>() == sizeof kStrut / sizeof kStrut[0] - 2,
              "a StrutParams member is missing from its parameter table (core/src/strut_parameters.cpp)");

std::string number_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

}  // namespace

std::span<const Param<StrutParams>> strut_parameters() { return kStrut; }

ParamProblem strut_parameter_problem(const StrutParams& p) {
  const unsigned kind = strut_kind(p);
  if (const P* bad = first_out_of_bounds<S>(kStrut, p, kind)) return {std::string(bad->key), bad->expectation()};
  if (!(p.rod_m < p.bore_m))
    return {"rod_m", "must be smaller than bore_m = " + number_text(p.bore_m) + " (the annulus carries the damper flow)"};
  if (kind == kGasStrut && !(p.check_port_diameter_m < 2.0 * p.check_ball_radius_m))
    return {"check_port_diameter_m", "must be smaller than the ball diameter 2 check_ball_radius_m = " +
                                         number_text(2.0 * p.check_ball_radius_m) + " (the ball must sit in the port)"};
  if (kind == kGasStrut && p.check_valve_count > 0 && !(p.check_lift_m > 0.0))
    return {"check_lift_m", "must be > 0 when check_valve_count > 0 (a ball that never lifts passes no flow)"};
  return {};
}

}  // namespace hydroride
