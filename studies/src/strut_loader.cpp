// Reads one strut table ([strut.front] or [strut.rear]) into StrutParams, checking every
// value where it enters: each bad value throws an InputError naming the file, the key,
// the value and what was expected. The caller's finish() rejects keys read by no one.
#include <cstdio>
#include <exception>
#include <string>

#include "hydroride/constants.hpp"
#include "hydroride/studies/truck_loader.hpp"

namespace hydroride::studies {

namespace {

std::string number_text(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

// A number within (lo, hi], with a default when the key is absent.
double open_closed_or(TableReader& table, std::string_view key, double lo, double hi, double fallback) {
  const double value = table.number_or(key, fallback);
  if (!(value > lo && value <= hi))
    table.fail(key, "must be within (" + number_text(lo) + ", " + number_text(hi) + "]");
  return value;
}

// A count of identical holes or valves; required.
int count(TableReader& table, std::string_view key) {
  if (!table.has(key)) table.fail(key, "missing (an integer count is required)");
  return static_cast<int>(table.integer_or(key, 0, 0, 64));
}

// The geometry of a feature that exists only when its count is > 0: required then,
// optional (its default kept) otherwise.
double positive_if(TableReader& table, std::string_view key, bool needed, double fallback) {
  return needed ? table.positive(key) : table.positive_or(key, fallback);
}

void read_common(TableReader& table, StrutParams& p) {
  p.stroke_m = table.positive("stroke_m");
  p.valve_time_constant_s = table.positive_or("valve_time_constant_s", p.valve_time_constant_s);
  p.hold_velocity_mps = table.non_negative_or("hold_velocity_mps", p.hold_velocity_mps);
  p.bumpstop_stiffness_Npm = table.non_negative_or("bumpstop_stiffness_Npm", p.bumpstop_stiffness_Npm);
  p.bumpstop_damping_Nspm = table.non_negative_or("bumpstop_damping_Nspm", p.bumpstop_damping_Nspm);
}

void read_geometry(TableReader& table, StrutParams& p, bool required) {
  p.bore_m = required ? table.positive("bore_m") : table.positive_or("bore_m", p.bore_m);
  p.rod_m = required ? table.positive("rod_m") : table.positive_or("rod_m", p.rod_m);
  if (!(p.rod_m < p.bore_m))
    table.fail("rod_m", "must be smaller than bore_m = " + number_text(p.bore_m) +
                            " (the annulus carries the damper flow)");
}

void read_gas(TableReader& table, StrutParams& p) {
  p.precharge_Pa = table.positive("precharge_Pa");
  if (!(p.precharge_Pa > kAtmosphere_Pa))
    table.fail("precharge_Pa", "must exceed the atmosphere (" + number_text(kAtmosphere_Pa) +
                                   " Pa): pressures are absolute");
  p.gas_volume_m3 = table.positive("gas_volume_m3");
  p.precharge_temperature_K = table.positive("precharge_temperature_K");

  const std::string constants = table.choice_or("gas_constants", {"paper", "handbook", "ideal"}, "paper");
  p.gas_constants = constants == "handbook" ? VanDerWaalsConstants::handbook()
                    : constants == "ideal"  ? VanDerWaalsConstants::ideal()
                                            : VanDerWaalsConstants::paper();
  // Explicit constants override the named set.
  p.gas_constants.a_Pa_m6_per_mol2 =
      table.non_negative_or("vdw_a_Pa_m6_per_mol2", p.gas_constants.a_Pa_m6_per_mol2);
  p.gas_constants.b_m3_per_mol = table.non_negative_or("vdw_b_m3_per_mol", p.gas_constants.b_m3_per_mol);

  const std::string process = table.choice_or("gas_process", {"isothermal", "polytropic"}, "isothermal");
  p.gas_process = process == "polytropic" ? GasProcess::polytropic : GasProcess::isothermal;
  p.polytropic_exponent = table.in_range_or("polytropic_exponent", 1.0, 2.0, p.polytropic_exponent);

  double moles = 0.0;
  try {
    moles = vdw_moles(p.gas_constants, p.precharge_Pa, p.gas_volume_m3, p.precharge_temperature_K);
  } catch (const std::exception&) {
    table.fail("vdw_a_Pa_m6_per_mol2", "no van der Waals gas amount solves the precharge state with a = " +
                                           number_text(p.gas_constants.a_Pa_m6_per_mol2) + " and b = " +
                                           number_text(p.gas_constants.b_m3_per_mol));
  }
  // The charge must not reach its co-volume before the bump stop, whatever the load.
  const double covolume_m3 = moles * p.gas_constants.b_m3_per_mol;
  const double compressed_m3 = p.gas_volume_m3 - gas_piston_area_m2(p) * p.stroke_m;
  if (!(compressed_m3 > covolume_m3))
    table.fail("gas_volume_m3", "too small: at full compression the gas volume " +
                                    number_text(compressed_m3 * 1e3) + " L is not above its co-volume n b = " +
                                    number_text(covolume_m3 * 1e3) + " L (the strut would lock)");
}

void read_damper(TableReader& table, StrutParams& p) {
  p.oil_density_kgpm3 = table.positive_or("oil_density_kgpm3", p.oil_density_kgpm3);

  p.orifice_count = count(table, "orifice_count");
  const bool orifices = p.orifice_count > 0;
  p.orifice_diameter_m = positive_if(table, "orifice_diameter_m", orifices, p.orifice_diameter_m);
  p.orifice_discharge_coeff = open_closed_or(table, "orifice_discharge_coeff", 0.0, 2.0, p.orifice_discharge_coeff);

  p.check_valve_count = count(table, "check_valve_count");
  const bool checks = p.check_valve_count > 0;
  p.check_ball_radius_m = positive_if(table, "check_ball_radius_m", checks, p.check_ball_radius_m);
  p.check_port_diameter_m = positive_if(table, "check_port_diameter_m", checks, p.check_port_diameter_m);
  if (!(p.check_port_diameter_m < 2.0 * p.check_ball_radius_m))
    table.fail("check_port_diameter_m", "must be smaller than the ball diameter 2 check_ball_radius_m = " +
                                            number_text(2.0 * p.check_ball_radius_m) +
                                            " (the ball must sit in the port)");
  p.check_lift_m = checks ? table.positive("check_lift_m") : table.non_negative_or("check_lift_m", p.check_lift_m);
  p.check_discharge_coeff = open_closed_or(table, "check_discharge_coeff", 0.0, 2.0, p.check_discharge_coeff);

  p.valve_diameter_m = table.positive("valve_diameter_m");
  // The paper's 1.75 exceeds any physical coefficient but must stay selectable.
  p.valve_discharge_coeff = open_closed_or(table, "valve_discharge_coeff", 0.0, 2.0, p.valve_discharge_coeff);
  p.valve_min_opening = open_closed_or(table, "valve_min_opening", 0.0, 1.0, p.valve_min_opening);
  p.relief_pressure_Pa = table.positive_or("relief_pressure_Pa", p.relief_pressure_Pa);
  p.flow_exponent = table.in_range_or("flow_exponent", 1.0, 3.0, p.flow_exponent);
  p.laminar_damping_Nspm = table.non_negative_or("laminar_damping_Nspm", p.laminar_damping_Nspm);
  p.friction_force_N = table.non_negative_or("friction_force_N", p.friction_force_N);
  p.friction_velocity_mps = table.positive_or("friction_velocity_mps", p.friction_velocity_mps);
}

// Keys only a gas strut has; a linear strut that names one is a mistake worth saying.
constexpr std::string_view kGasOnlyKeys[] = {
    "oil_density_kgpm3", "precharge_Pa", "gas_volume_m3", "precharge_temperature_K",
    "gas_constants", "gas_process", "polytropic_exponent", "vdw_a_Pa_m6_per_mol2",
    "vdw_b_m3_per_mol", "orifice_count", "orifice_diameter_m", "orifice_discharge_coeff",
    "check_valve_count", "check_ball_radius_m", "check_port_diameter_m", "check_lift_m",
    "check_discharge_coeff", "valve_diameter_m", "valve_discharge_coeff", "valve_min_opening",
    "relief_pressure_Pa", "flow_exponent", "laminar_damping_Nspm", "friction_force_N",
    "friction_velocity_mps"};

}  // namespace

StrutParams read_strut_params(TableReader& table) {
  StrutParams p;
  const std::string type = table.choice_or("type", {"hydropneumatic", "linear"}, "hydropneumatic");
  p.type = type == "linear" ? StrutType::linear : StrutType::hydropneumatic;
  read_common(table, p);
  if (p.type == StrutType::linear) {
    // Bore and rod only size the annulus a linear strut reports; they may be left out.
    read_geometry(table, p, false);
    p.spring_stiffness_Npm = table.positive("spring_stiffness_Npm");
    const double damping = table.number("damping_Nspm");
    if (!(damping >= 0.0)) table.fail("damping_Nspm", "must be >= 0");
    p.damping_Nspm = damping;
    for (const auto key : kGasOnlyKeys) {
      if (table.has(key)) table.fail(key, "applies only to type = \"hydropneumatic\", not to a linear strut");
    }
    return p;
  }
  read_geometry(table, p, true);
  read_gas(table, p);
  read_damper(table, p);
  return p;
}

}  // namespace hydroride::studies
