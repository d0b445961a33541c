// The strut's force laws (docs/model.md 3) as plain functions of their coefficients, so the
// one-strut model (StrutModel) and the simulator's batched kernel, which keeps the same
// coefficients lane by lane, compute each force from one written formula.
//
// Template flags select a branch at compile time where the batched kernel needs a loop
// free of library calls (pow, tanh) to vectorise; the runtime callers pick the flag from
// the coefficient, so both paths take the same branch. Where the kernel fuses products
// (std::fma) and StrutModel does not, a function says so: those two agree to round-off.
// Everything here is inline, allocation-free and never throws; a volume past the gas's
// lock gives a huge finite force, and the caller's lock test (gas_locked()) ends the run.
#pragma once

#include <algorithm>
#include <cmath>

namespace hydroride::strut_law {

// ---- Gas spring (docs/model.md 3.1): the van der Waals law (P + a n^2/V^2)(V - n b)^gamma = K,
// with gamma = 1 and K = n R T isothermal. Written here once, in its three uses: the
// amount of gas of a precharge (vdw_residual), the pressure at a volume (gas_pressure_Pa,
// isothermal_gas_law), the lock test (gas_locked).

// The gas law as an equation in the amount n at pressure P, volume V, R T (isothermal):
// (P + a n^2/V^2)(V - n b) - n R T, zero at the precharge's n, and its slope in n (for
// Newton: StrutModel's set-up, vdw_moles()).
struct VdwResidual {
  double P, V, RT, a, b;
  double value(double n) const { return (P + a * n * n / (V * V)) * (V - n * b) - n * RT; }
  double slope(double n) const {
    return 2.0 * a * n / (V * V) * (V - n * b) - (P + a * n * n / (V * V)) * b - RT;
  }
};

// Gas volume at stroke s: V = V0 - A1 s. Plain in StrutModel and in every lock test; the
// batched kernel's force takes it fused.
template <bool kFused = false>
inline double gas_volume_m3(double volume0_m3, double piston_area_m2, double stroke_m) {
  if constexpr (kFused) {
    return std::fma(-piston_area_m2, stroke_m, volume0_m3);
  } else {
    return volume0_m3 - piston_area_m2 * stroke_m;
  }
}
// The strut has locked when its gas is at or below the co-volume n b (docs/model.md 6: the run
// ends diverged).
inline bool gas_locked(double volume_m3, double co_volume_m3) { return volume_m3 <= co_volume_m3; }

// The isothermal pressure K / (V - n b) - a n^2 / V^2 as one fraction, numerator /
// denominator = (K V^2 - a n^2 (V - n b)) / ((V - n b) V^2), so a caller pays one division
// (the batched kernel shares it with the orifice force, gas_and_orifice()). The volume is
// held at `lock_volume_m3` = n b + V_min at least: past the lock the pressure is huge but
// finite. K and a n^2 may come premultiplied by a common factor (the kernel's A1: then the
// fraction is a force). kFused fuses K V^2 into the numerator's difference (the kernel).
struct GasLawFraction {
  double numerator, denominator;
};
template <bool kFused>
inline GasLawFraction isothermal_gas_law(double volume_m3, double lock_volume_m3, double co_volume_m3,
                                         double process_constant, double attraction) {
  const double volume = std::max(volume_m3, lock_volume_m3);
  const double free_volume = volume - co_volume_m3;
  const double volume2 = volume * volume;
  const double numerator = kFused ? std::fma(process_constant, volume2, -(attraction * free_volume))
                                  : process_constant * volume2 - attraction * free_volume;
  return {numerator, free_volume * volume2};
}

// Absolute gas pressure of the process law P = K / (V - n b)^gamma - a n^2 / V^2, the
// volume held `min_free_m3` above n b at least.
template <bool kIsothermal>
inline double gas_pressure_Pa(double volume_m3, double co_volume_m3, double min_free_m3,
                              double attraction_Pa_m6, double process_constant,
                              [[maybe_unused]] double exponent) {
  if constexpr (kIsothermal) {
    const GasLawFraction p = isothermal_gas_law<false>(volume_m3, co_volume_m3 + min_free_m3, co_volume_m3,
                                                       process_constant, attraction_Pa_m6);
    return p.numerator / p.denominator;
  } else {
    const double volume = std::max(volume_m3, co_volume_m3 + min_free_m3);
    const double free_volume = volume - co_volume_m3;
    return process_constant * std::pow(free_volume, -exponent) - attraction_Pa_m6 / (volume * volume);
  }
}

// ---- Damper and stops (docs/model.md 3.2, 3.3).

// The elastomer stops cannot pull: beyond s_max the force only pushes the strut out
// (>= 0), below 0 it only pulls it in (<= 0), even when a fast rebound would make
// k x + c v change sign.
inline double stop_force_N(double stroke_m, double velocity_mps, double stroke_max_m,
                           double stiffness_Npm, double damping_Nspm) {
  const double over = stroke_m - stroke_max_m;
  const double bump = over > 0.0 ? std::max(0.0, stiffness_Npm * over + damping_Nspm * velocity_mps) : 0.0;
  const double rebound =
      stroke_m < 0.0 ? std::min(0.0, stiffness_Npm * stroke_m + damping_Nspm * velocity_mps) : 0.0;
  return bump + rebound;
}

// Effective flow area C(v, x_e): fixed orifices, the check valves in compression (v > 0),
// and the proportional valve at its opening, clamped to [x_min, 1] (all K S products).
inline double flow_area_m2(double velocity_mps, double opening, double min_opening,
                           double fixed_area_m2, double check_area_m2, double valve_full_area_m2) {
  const double x = std::min(std::max(opening, min_opening), 1.0);  // std::clamp's values
  return fixed_area_m2 + (velocity_mps > 0.0 ? check_area_m2 : 0.0) + valve_full_area_m2 * x;
}

// flow_area_m2() as the batched kernel takes it: the fixed and check areas summed once
// (compression_area_m2 = fixed + check) and the valve's product fused. Equal to
// flow_area_m2() to round-off.
inline double flow_area_fused_m2(double velocity_mps, double opening, double min_opening, double fixed_area_m2,
                                 double compression_area_m2, double valve_full_area_m2) {
  const double x = std::min(std::max(opening, min_opening), 1.0);  // std::clamp's values
  return std::fma(valve_full_area_m2, x, velocity_mps > 0.0 ? compression_area_m2 : fixed_area_m2);
}

// Orifice force sign(v) (rho A2 / 2) (A2 |v| / C)^n_e, its magnitude capped at the relief
// force A2 dP_relief.
template <bool kSquareLaw>
inline double orifice_force_N(double velocity_mps, double flow_area, double annulus_area_m2,
                              double half_rho_A2, double flow_exponent, double relief_force_N) {
  const double q = annulus_area_m2 * std::abs(velocity_mps) / flow_area;
  double force;
  if constexpr (kSquareLaw) {
    force = half_rho_A2 * (q * q);
  } else {
    force = half_rho_A2 * std::pow(q, flow_exponent);
  }
  return std::copysign(std::min(force, relief_force_N), velocity_mps);
}

// Seal friction F tanh(v / v_f).
inline double seal_friction_N(double velocity_mps, double friction_N, double friction_velocity_mps) {
  return friction_N * std::tanh(velocity_mps / friction_velocity_mps);
}

// Inverse valve map (docs/model.md 3.2): the opening that gives the wanted damper force at
// compression velocity v. `other_force_N` is the laminar and friction force at v, which the
// orifice does not make. Near v = 0 the command holds (that rule comes first); a force that
// is not dissipative opens the valve fully; otherwise the opening is clamped to [x_min, 1].
// Written as selects, not branches, so a loop over candidates vectorises; the valve's full
// area comes as its inverse, so the map costs one division and one root.
template <bool kSquareLaw>
inline double valve_opening(double wanted_force_N, double velocity_mps, double hold,
                            double hold_velocity_mps, double other_force_N, double half_rho_A2,
                            double annulus_area_m2, double flow_exponent, double fixed_area_m2,
                            double check_area_m2, double inv_valve_full_area, double min_opening) {
  const double orifice = wanted_force_N - other_force_N;
  const double ratio = half_rho_A2 / std::abs(orifice);
  double root;
  if constexpr (kSquareLaw) {
    root = std::sqrt(ratio);
  } else {
    root = std::pow(ratio, 1.0 / flow_exponent);
  }
  const double wanted_area = annulus_area_m2 * std::abs(velocity_mps) * root;
  const double fixed_area = fixed_area_m2 + (velocity_mps > 0.0 ? check_area_m2 : 0.0);
  // std::clamp's values, as a max and a min (two vector operations, not four).
  const double opening = std::min(std::max((wanted_area - fixed_area) * inv_valve_full_area, min_opening), 1.0);
  const double dissipative = orifice * velocity_mps > 0.0 ? opening : 1.0;
  return std::abs(velocity_mps) < hold_velocity_mps ? hold : dissipative;
}

// Skyhook on/off: hardest when the skyhook force -zs' would be dissipative (-zs' v > 0),
// softest otherwise; near v = 0 the command holds.
inline double onoff_opening(double body_velocity_mps, double velocity_mps, double hold,
                            double hold_velocity_mps, double min_opening) {
  const double wanted = -body_velocity_mps * velocity_mps > 0.0 ? min_opening : 1.0;
  return std::abs(velocity_mps) < hold_velocity_mps ? hold : wanted;
}

// ---- The batched kernel's fused form of the common strut (isothermal gas, square-law
// orifices): the gas force less an offset (the atmosphere's push and the static force),
// (P - P_atm) A1 - F_static, from the gas law's fraction (isothermal_gas_law), and the
// orifice force, with one division for both (divisions bound the kernel's speed). The
// coefficients come premultiplied (lock volume n b + V_min, K A1, a n^2 A1,
// (rho A2 / 2) A2^2) and the products are fused (std::fma, correctly rounded, so every
// vector width gives the same bits). Equal to gas_pressure_Pa<true> A1 - offset and
// orifice_force_N<true> to round-off, not bit for bit.
struct GasAndOrifice {
  double gas_N, orifice_N;
};
inline GasAndOrifice gas_and_orifice(double volume_m3, double lock_volume_m3, double co_volume_m3,
                                     double gas_constant_A1, double attraction_A1,
                                     double offset_N, double velocity_mps, double flow_area,
                                     double orifice_coefficient, double relief_force_N) {
  const GasLawFraction gas_A1 =
      isothermal_gas_law<true>(volume_m3, lock_volume_m3, co_volume_m3, gas_constant_A1, attraction_A1);
  const double area2 = flow_area * flow_area;
  const double inv = 1.0 / (gas_A1.denominator * area2);
  const double gas = std::fma(gas_A1.numerator, area2 * inv, -offset_N);
  const double force = orifice_coefficient * (velocity_mps * velocity_mps) * (gas_A1.denominator * inv);
  return {gas, std::copysign(std::min(force, relief_force_N), velocity_mps)};
}

// stop_force_N() with its product fused, in few vector operations: the penetration e is
// s - s_max beyond s_max, s below 0 and 0 in between; the stop's force k e + c v counts
// only when it has the penetration's sign (a stop pushes out, never pulls in).
inline double stop_force_fused_N(double stroke_m, double velocity_mps, double stroke_max_m,
                                 double stiffness_Npm, double damping_Nspm) {
  const double penetration = stroke_m - std::min(std::max(stroke_m, 0.0), stroke_max_m);
  const double force = std::fma(stiffness_Npm, penetration, damping_Nspm * velocity_mps);
  return force * penetration > 0.0 ? force : 0.0;
}

}  // namespace hydroride::strut_law
