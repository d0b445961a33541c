// The hydro-pneumatic strut (docs/model.md section 3): a van der Waals nitrogen spring, an
// orifice damper with check valves and a proportional solenoid valve, and bump stops.
// A "linear" strut (spring k, damper c) exists for checking against closed forms.
//
// Signs: stroke s in [0, s_max], s = 0 fully extended; compression velocity v > 0 when
// the strut shortens; every force is the force the strut puts on the body, up positive.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "hydroride/constants.hpp"
#include "hydroride/strut_law.hpp"

namespace hydroride {

enum class StrutType { hydropneumatic, linear };
enum class GasProcess { isothermal, polytropic };

// van der Waals constants of the nitrogen charge.
struct VanDerWaalsConstants {
  double a_Pa_m6_per_mol2 = 0.084;  // the paper's value
  double b_m3_per_mol = 3.05e-5;
  static VanDerWaalsConstants paper() { return {0.084, 3.05e-5}; }
  static VanDerWaalsConstants handbook() { return {0.137, 3.87e-5}; }
  static VanDerWaalsConstants ideal() { return {0.0, 0.0}; }
};

// Everything a strut file says about one strut. Validated where it is read.
struct StrutParams {
  StrutType type = StrutType::hydropneumatic;
  double bore_m = 0.28;   // gas piston diameter: A1 = pi bore^2 / 4
  double rod_m = 0.22;    // annulus A2 = pi (bore^2 - rod^2) / 4 carries the damper flow
  double stroke_m = 0.30; // free stroke s_max
  double oil_density_kgpm3 = 870.0;

  // Gas spring.
  double precharge_Pa = 3.6e6;  // absolute, at full extension
  double gas_volume_m3 = 0.022; // at full extension
  double precharge_temperature_K = 293.15;
  VanDerWaalsConstants gas_constants = VanDerWaalsConstants::paper();
  GasProcess gas_process = GasProcess::isothermal;
  double polytropic_exponent = 1.4;

  // Orifice damper.
  int orifice_count = 2;
  double orifice_diameter_m = 0.004;
  double orifice_discharge_coeff = 0.75;
  int check_valve_count = 2;
  double check_ball_radius_m = 0.006;
  double check_port_diameter_m = 0.008;
  double check_lift_m = 0.002;
  double check_discharge_coeff = 0.6;
  double valve_diameter_m = 0.010;
  double valve_discharge_coeff = 0.75;
  double valve_min_opening = 0.05;
  double valve_time_constant_s = 0.015;
  double relief_pressure_Pa = 25.0e6;
  double flow_exponent = 2.0;
  double laminar_damping_Nspm = 0.0;
  double friction_force_N = 0.0;
  double friction_velocity_mps = 0.01;
  double hold_velocity_mps = 1e-4;  // below this |v| the valve command holds

  // Bump stops beyond both ends of the free stroke.
  double bumpstop_stiffness_Npm = 5.0e7;
  double bumpstop_damping_Nspm = 5.0e4;

  // Linear strut (type = linear): F = F_static + k (s - s_static) + c v, with the static
  // stroke at mid-stroke (s_static = s_max / 2) whatever the load, so both load cases
  // have the same travel each way. It has no valve: the damper is c v at any opening,
  // and opening_for_force returns `hold`. The bump stops act as for the gas strut.
  double spring_stiffness_Npm = 0.0;
  double damping_Nspm = 0.0;
};

// Areas derived from the geometry (m^2).
double gas_piston_area_m2(const StrutParams& p);
double annulus_area_m2(const StrutParams& p);
// Flow area of one ball check valve, corrected docs/model.md 3.2 form:
// R = sqrt(r^2 + 2 delta sqrt(r^2 - D^2/4) + delta^2), S_c = pi D (R^2 - r^2) / (2 R).
double check_valve_area_m2(double ball_radius_m, double port_diameter_m, double lift_m);

// Amount of gas (mol) that solves the van der Waals equation at (P, V, T): Newton from
// the ideal-gas guess, checked to 1e-12 relative.
double vdw_moles(const VanDerWaalsConstants& c, double pressure_Pa, double volume_m3,
                 double temperature_K);
// Pressure of n mol in V at T (van der Waals).
double vdw_pressure_Pa(const VanDerWaalsConstants& c, double moles, double volume_m3,
                       double temperature_K);

// The coefficients a prepared strut computes its forces from (see strut_law.hpp), for
// code that keeps many struts side by side (the batched simulator).
struct StrutCoefficients {
  StrutType type;
  double static_load_N, static_stroke_m, stroke_max_m;
  double piston_area_m2, volume0_m3, co_volume_m3, min_free_volume_m3, attraction_Pa_m6;
  double gas_constant_K, gas_exponent;  // P = K / (V - nb)^gamma - a n^2 / V^2
  double annulus_area_m2, half_rho_A2, fixed_area_m2, check_area_m2, valve_full_area_m2;
  double min_opening, flow_exponent, relief_force_N, laminar_Nspm, friction_N,
      friction_velocity_mps, hold_velocity_mps, valve_time_constant_s;
  double stop_stiffness_Npm, stop_damping_Nspm, linear_k_Npm, linear_c_Nspm;
};

// One strut prepared for one static load and gas temperature: every coefficient the
// simulator's inner loop needs, derived once. Methods are inline and branch-light so a
// loop over candidates vectorises.
class StrutModel {
 public:
  // Static load is the strut's share of the sprung weight (N); the static stroke is
  // found isothermally at operating_temperature_K (docs/model.md 3.1). If it lies outside
  // (0, s_max), or the gas locks, `feasible()` is false and `reason()` says why.
  StrutModel(const StrutParams& params, double static_load_N, double operating_temperature_K);

  bool feasible() const { return feasible_; }
  const std::string& reason() const { return reason_; }
  double static_stroke_m() const { return static_stroke_m_; }
  double static_load_N() const { return static_load_N_; }
  double stroke_max_m() const { return stroke_max_m_; }
  double annulus_area_m2() const { return annulus_area_m2_; }
  double valve_time_constant_s() const { return valve_time_constant_s_; }
  double min_opening() const { return x_min_; }
  double hold_velocity_mps() const { return hold_velocity_mps_; }
  StrutCoefficients coefficients() const {
    return {type_, static_load_N_, static_stroke_m_, stroke_max_m_, piston_area_m2_, volume0_m3_,
            co_volume_m3_, min_free_volume_m3_, attraction_Pa_m6_, gas_constant_K_, gas_exponent_,
            annulus_area_m2_, half_rho_A2_, fixed_area_m2_, check_area_m2_, valve_full_area_m2_,
            x_min_, flow_exponent_, relief_force_N_, laminar_Nspm_, friction_N_,
            friction_velocity_mps_, hold_velocity_mps_, valve_time_constant_s_,
            stop_stiffness_Npm_, stop_damping_Nspm_, linear_k_Npm_, linear_c_Nspm_};
  }
  StrutType type() const { return type_; }
  // Gas amount n (mol), co-volume n b (m^3) and piston area A1 (m^2); zero for a linear strut.
  double gas_moles() const { return moles_; }
  double co_volume_m3() const { return co_volume_m3_; }
  double piston_area_m2() const { return piston_area_m2_; }
  // Effective flow area C(v, x_e) of docs/model.md 3.2 (m^2): fixed orifices, the check valves
  // when v > 0, and the proportional valve at opening x_e (clamped to [x_min, 1]).
  double flow_area_m2(double velocity_mps, double opening) const;

  // Spring force (gas, or linear spring) at stroke s (N, absolute, not a deviation).
  double spring_force_N(double stroke_m) const;
  // d(spring force)/ds at s (N/m), for the linearised analysis and the strut curves.
  double spring_rate_Npm(double stroke_m) const;
  // Bump-stop force at s with compression velocity v (zero inside the free stroke).
  double stop_force_N(double stroke_m, double velocity_mps) const;
  // Damper force at compression velocity v and valve opening x_e in [x_min, 1] (an
  // opening outside is clamped to it): orifices capped by the relief, plus the laminar
  // and seal-friction terms.
  double damper_force_N(double velocity_mps, double opening) const;
  // Inverse valve map: the opening that gives `wanted_force_N` at v (docs/model.md 3.2),
  // clamped to [x_min, 1]; fully open when the force is not dissipative; `hold` when
  // |v| < hold_velocity.
  double opening_for_force(double wanted_force_N, double velocity_mps, double hold) const;
  // True when the gas volume at s is at or below its co-volume n b (the strut locked).
  bool gas_locked(double stroke_m) const;
  // Gas volume (m^3) and absolute pressure (Pa) at stroke s.
  double gas_volume_m3(double stroke_m) const;
  double gas_pressure_Pa(double stroke_m) const;

 private:
  // Filled by the constructor; named in the implementation.
  StrutType type_;
  bool feasible_ = true;
  std::string reason_;
  double static_load_N_ = 0, static_stroke_m_ = 0, stroke_max_m_ = 0;
  double piston_area_m2_ = 0, annulus_area_m2_ = 0, volume0_m3_ = 0;
  double moles_ = 0, co_volume_m3_ = 0, attraction_Pa_m6_ = 0;  // n, n b, a n^2
  double gas_constant_K_ = 0, gas_exponent_ = 1;  // P = K / (V - nb)^gamma - a n^2 / V^2
  double fixed_area_m2_ = 0, check_area_m2_ = 0, valve_full_area_m2_ = 0;  // K S terms
  double x_min_ = 0.05, flow_exponent_ = 2, oil_density_ = 870, relief_force_N_ = 0;
  double laminar_Nspm_ = 0, friction_N_ = 0, friction_velocity_mps_ = 0.01;
  double hold_velocity_mps_ = 1e-4, valve_time_constant_s_ = 0.015;
  double stop_stiffness_Npm_ = 0, stop_damping_Nspm_ = 0;
  double linear_k_Npm_ = 0, linear_c_Nspm_ = 0;
  double half_rho_A2_ = 0;          // rho A2 / 2: F = sign(v) (rho A2 / 2) (A2 |v| / C)^n_e
  double min_free_volume_m3_ = 0;   // keeps V - n b positive past the lock (finite forces)

  double seal_friction_N(double velocity_mps) const;
};

// ---- Inline members: called per step per candidate by the simulator's inner loop, so
// they are branch-light, allocate nothing and never throw.

inline double StrutModel::spring_force_N(double stroke_m) const {
  if (type_ == StrutType::linear)
    return static_load_N_ + linear_k_Npm_ * (stroke_m - static_stroke_m_);
  return (gas_pressure_Pa(stroke_m) - kAtmosphere_Pa) * piston_area_m2_;
}

inline double StrutModel::gas_volume_m3(double stroke_m) const {
  return strut_law::gas_volume_m3(volume0_m3_, piston_area_m2_, stroke_m);
}

inline bool StrutModel::gas_locked(double stroke_m) const {
  return type_ == StrutType::hydropneumatic && strut_law::gas_locked(gas_volume_m3(stroke_m), co_volume_m3_);
}

inline double StrutModel::gas_pressure_Pa(double stroke_m) const {
  if (type_ == StrutType::linear) return 0.0;
  const double volume = gas_volume_m3(stroke_m);
  return gas_exponent_ == 1.0
             ? strut_law::gas_pressure_Pa<true>(volume, co_volume_m3_, min_free_volume_m3_,
                                                attraction_Pa_m6_, gas_constant_K_, gas_exponent_)
             : strut_law::gas_pressure_Pa<false>(volume, co_volume_m3_, min_free_volume_m3_,
                                                 attraction_Pa_m6_, gas_constant_K_, gas_exponent_);
}

inline double StrutModel::spring_rate_Npm(double stroke_m) const {
  if (type_ == StrutType::linear) return linear_k_Npm_;
  // dF/ds = -A1^2 dP/dV with P = K (V - nb)^-gamma - a n^2 / V^2.
  const double volume = std::max(gas_volume_m3(stroke_m), co_volume_m3_ + min_free_volume_m3_);
  const double free_volume = volume - co_volume_m3_;
  const double dP_dV = -gas_exponent_ * gas_constant_K_ * std::pow(free_volume, -gas_exponent_ - 1.0) +
                       2.0 * attraction_Pa_m6_ / (volume * volume * volume);
  return -piston_area_m2_ * piston_area_m2_ * dP_dV;
}

inline double StrutModel::stop_force_N(double stroke_m, double velocity_mps) const {
  return strut_law::stop_force_N(stroke_m, velocity_mps, stroke_max_m_, stop_stiffness_Npm_,
                                 stop_damping_Nspm_);
}

inline double StrutModel::seal_friction_N(double velocity_mps) const {
  return friction_N_ != 0.0 ? strut_law::seal_friction_N(velocity_mps, friction_N_, friction_velocity_mps_)
                            : 0.0;
}

inline double StrutModel::flow_area_m2(double velocity_mps, double opening) const {
  return strut_law::flow_area_m2(velocity_mps, opening, x_min_, fixed_area_m2_, check_area_m2_,
                                 valve_full_area_m2_);
}

inline double StrutModel::damper_force_N(double velocity_mps, double opening) const {
  if (type_ == StrutType::linear) return linear_c_Nspm_ * velocity_mps;
  const double area = flow_area_m2(velocity_mps, opening);
  // The relief valves cap the pressure drop, so the orifice force, not the seal friction
  // or the laminar leak, is what saturates at A2 dP_relief.
  const double orifice =
      flow_exponent_ == 2.0
          ? strut_law::orifice_force_N<true>(velocity_mps, area, annulus_area_m2_, half_rho_A2_,
                                             flow_exponent_, relief_force_N_)
          : strut_law::orifice_force_N<false>(velocity_mps, area, annulus_area_m2_, half_rho_A2_,
                                              flow_exponent_, relief_force_N_);
  return orifice + laminar_Nspm_ * velocity_mps + seal_friction_N(velocity_mps);
}

inline double StrutModel::opening_for_force(double wanted_force_N, double velocity_mps,
                                            double hold) const {
  // A linear damper has no valve: whatever it is told, the command stays where it is.
  if (type_ == StrutType::linear) return hold;
  const double other = laminar_Nspm_ * velocity_mps + seal_friction_N(velocity_mps);
  return flow_exponent_ == 2.0
             ? strut_law::valve_opening<true>(wanted_force_N, velocity_mps, hold, hold_velocity_mps_,
                                              other, half_rho_A2_, annulus_area_m2_, flow_exponent_,
                                              fixed_area_m2_, check_area_m2_, 1.0 / valve_full_area_m2_, x_min_)
             : strut_law::valve_opening<false>(wanted_force_N, velocity_mps, hold, hold_velocity_mps_,
                                               other, half_rho_A2_, annulus_area_m2_, flow_exponent_,
                                               fixed_area_m2_, check_area_m2_, 1.0 / valve_full_area_m2_, x_min_);
}

}  // namespace hydroride
