// The strut model's set-up (docs/model.md section 3): areas from the geometry, the gas amount
// of the precharge, the bracketed static-stroke solve with its feasibility verdict, and
// the coefficients the inline force functions of strut.hpp use.
#include "hydroride/strut.hpp"

#include "hydroride/parameter_tables.hpp"

#include <cstdarg>
#include <cstdio>
#include <exception>

namespace hydroride {

namespace {

std::string printf_string(const char* format, ...) __attribute__((format(printf, 1, 2)));

std::string printf_string(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

// The first parameter that makes the model meaningless (NaN areas, division by zero), or
// "" when there is none: the table's bounds and rules (parameter_tables.hpp), the ones
// the file loader applies with the file's name. They guard values that reach the model
// another way (an optimiser's candidate, a test).
std::string parameter_problem(const StrutParams& p, double operating_temperature_K) {
  if (const ParamProblem problem = strut_parameter_problem(p)) {
    const Param<StrutParams>* param = find_param(strut_parameters(), problem.key);
    return problem.key + " = " + value_text(*param, p) + ": " + problem.expectation;
  }
  if (p.type == StrutType::hydropneumatic && !(operating_temperature_K > 0.0))
    return "the operating temperature must be > 0 K";
  return "";
}

}  // namespace

double gas_piston_area_m2(const StrutParams& p) { return kPi * p.bore_m * p.bore_m / 4.0; }

double annulus_area_m2(const StrutParams& p) {
  return kPi * (p.bore_m * p.bore_m - p.rod_m * p.rod_m) / 4.0;
}

double check_valve_area_m2(double ball_radius_m, double port_diameter_m, double lift_m) {
  const double r = ball_radius_m;
  const double seat_height = std::sqrt(r * r - port_diameter_m * port_diameter_m / 4.0);
  const double R = std::sqrt(r * r + 2.0 * lift_m * seat_height + lift_m * lift_m);
  return kPi * port_diameter_m * (R * R - r * r) / (2.0 * R);
}

StrutModel::StrutModel(const StrutParams& p, double static_load_N, double operating_temperature_K)
    : type_(p.type) {
  static_load_N_ = static_load_N;
  stroke_max_m_ = p.stroke_m;
  if (const std::string problem = parameter_problem(p, operating_temperature_K); !problem.empty()) {
    feasible_ = false;
    reason_ = "invalid strut parameters: " + problem;
    return;
  }

  // Damper, valve and stops: the same for both types and every load.
  annulus_area_m2_ = hydroride::annulus_area_m2(p);
  oil_density_ = p.oil_density_kgpm3;
  half_rho_A2_ = 0.5 * oil_density_ * annulus_area_m2_;
  fixed_area_m2_ = p.orifice_count * p.orifice_discharge_coeff * kPi * p.orifice_diameter_m *
                   p.orifice_diameter_m / 4.0;
  check_area_m2_ = p.check_valve_count == 0
                       ? 0.0
                       : p.check_valve_count * p.check_discharge_coeff *
                             check_valve_area_m2(p.check_ball_radius_m, p.check_port_diameter_m,
                                                 p.check_lift_m);
  valve_full_area_m2_ = p.valve_discharge_coeff * kPi * p.valve_diameter_m * p.valve_diameter_m / 4.0;
  x_min_ = p.valve_min_opening;
  flow_exponent_ = p.flow_exponent;
  relief_force_N_ = annulus_area_m2_ * p.relief_pressure_Pa;
  laminar_Nspm_ = p.laminar_damping_Nspm;
  friction_N_ = p.friction_force_N;
  friction_velocity_mps_ = p.friction_velocity_mps;
  hold_velocity_mps_ = p.hold_velocity_mps;
  valve_time_constant_s_ = p.valve_time_constant_s;
  stop_stiffness_Npm_ = p.bumpstop_stiffness_Npm;
  stop_damping_Nspm_ = p.bumpstop_damping_Nspm;

  if (type_ == StrutType::linear) {
    linear_k_Npm_ = p.spring_stiffness_Npm;
    linear_c_Nspm_ = p.damping_Nspm;
    static_stroke_m_ = 0.5 * stroke_max_m_;
    return;
  }

  // Gas: n from the precharge at T0; the operating law is isothermal at T_op until the
  // static state is known.
  piston_area_m2_ = gas_piston_area_m2(p);
  volume0_m3_ = p.gas_volume_m3;
  const auto& gas = p.gas_constants;
  try {
    moles_ = vdw_moles(gas, p.precharge_Pa, p.gas_volume_m3, p.precharge_temperature_K);
  } catch (const std::exception& error) {
    feasible_ = false;
    reason_ = std::string("invalid strut parameters: ") + error.what();
    return;
  }
  co_volume_m3_ = moles_ * gas.b_m3_per_mol;
  attraction_Pa_m6_ = gas.a_Pa_m6_per_mol2 * moles_ * moles_;
  gas_constant_K_ = moles_ * kGasConstant_J_per_molK * operating_temperature_K;
  gas_exponent_ = 1.0;
  min_free_volume_m3_ = 1e-12 * volume0_m3_;

  if (!(static_load_N > 0.0)) {
    feasible_ = false;
    reason_ = printf_string("static load %.6g N must be > 0 (the strut carries the body)", static_load_N);
    return;
  }

  // Static stroke: F_gas(s) = F_static. F_gas rises monotonically from -P_atm A1 (s -> -inf)
  // to +inf at the lock stroke, where V = n b; bisect inside that bracket, so no iterate
  // ever reaches V <= n b. Only midpoints are evaluated, never the lock itself.
  const double lock_stroke_m = (volume0_m3_ - co_volume_m3_) / piston_area_m2_;
  const auto excess_N = [&](double s) { return spring_force_N(s) - static_load_N; };
  double hi = lock_stroke_m;
  double lo = std::min(0.0, 0.5 * lock_stroke_m);
  for (int k = 0; k < 64 && excess_N(lo) >= 0.0; ++k) lo = -stroke_max_m_ * std::ldexp(1.0, k);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // the bracket is down to adjacent doubles
    (excess_N(mid) < 0.0 ? lo : hi) = mid;
  }
  static_stroke_m_ = 0.5 * (lo + hi);

  if (p.gas_process == GasProcess::polytropic) {
    // (P + a n^2/V^2)(V - n b)^gamma = K through the static state.
    const double volume = gas_volume_m3(static_stroke_m_);
    const double pressure = gas_pressure_Pa(static_stroke_m_);
    gas_exponent_ = p.polytropic_exponent;
    gas_constant_K_ = (pressure + attraction_Pa_m6_ / (volume * volume)) *
                      std::pow(volume - co_volume_m3_, gas_exponent_);
  }

  const double load_kN = static_load_N / 1000.0;
  if (!(static_stroke_m_ < stroke_max_m_)) {
    feasible_ = false;
    reason_ = printf_string(
        "static stroke %.3f m exceeds the free stroke %.3f m: the precharge (%.3g MPa in %.3g L)"
        " cannot carry the static load of %.1f kN",
        static_stroke_m_, stroke_max_m_, p.precharge_Pa / 1e6, p.gas_volume_m3 * 1e3, load_kN);
  } else if (!(static_stroke_m_ > 0.0)) {
    feasible_ = false;
    reason_ = printf_string(
        "static stroke %.3f m is below 0: the precharge (%.3g MPa in %.3g L) tops the strut out"
        " (fully extended) under the static load of %.1f kN",
        static_stroke_m_, p.precharge_Pa / 1e6, p.gas_volume_m3 * 1e3, load_kN);
  } else if (!(lock_stroke_m > stroke_max_m_)) {
    feasible_ = false;
    reason_ = printf_string(
        "the gas reaches its co-volume n b = %.3g L at stroke %.3f m, inside the free stroke"
        " %.3f m: the strut would lock before its bump stop",
        co_volume_m3_ * 1e3, lock_stroke_m, stroke_max_m_);
  }
}

}  // namespace hydroride
