// The orifice damper of docs/model.md 3.2 written for automatic differentiation: the force
// as a function of the seven bench-fit coefficients (K_d, K_c, K_e, n_e, c_lin, F_fric,
// dP_relief) with the geometry held fixed. StrutModel::damper_force_N is the model; this
// is the same formula templated on the scalar so Ceres can differentiate it, and a test
// holds the two equal to 1e-12 relative so they cannot drift apart.
//
// Signs as in strut.hpp: compression velocity v > 0 when the strut shortens, force on
// the body, up positive, so a damper force has the sign of v.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string_view>

#include "hydroride/strut.hpp"

namespace hydroride::optimize {

// The coefficients a bench fit can estimate, in the order of every array below. Their
// keys are the strut-file keys, so a fit reads and writes strut files directly.
enum DamperCoefficient : std::size_t {
  kOrificeDischarge = 0,  // K_d, orifice_discharge_coeff
  kCheckDischarge,        // K_c, check_discharge_coeff
  kValveDischarge,        // K_e, valve_discharge_coeff
  kFlowExponent,          // n_e, flow_exponent
  kLaminarDamping,        // c_lin, laminar_damping_Nspm
  kFrictionForce,         // F_fric, friction_force_N
  kReliefPressure,        // dP_relief, relief_pressure_Pa
  kDamperCoefficientCount
};
inline constexpr std::size_t kCoefficients = kDamperCoefficientCount;

template <typename T>
using DamperCoefficients = std::array<T, kCoefficients>;

// What the fit knows about a coefficient: its key, the physical range it is bounded to
// and the size it is measured in inside the solver (values / scale are O(1), so the
// Jacobian's columns, and the covariance's conditioning, do not span ten decades).
struct CoefficientInfo {
  std::string_view key;
  std::string_view symbol;  // docs/model.md's name, for messages
  double lower;
  double upper;
  double solver_scale;
  double StrutParams::*member;  // where the strut keeps it
};

const CoefficientInfo& coefficient_info(std::size_t index);
// The index of a strut-file key, or nothing when it is not a fit coefficient.
std::optional<std::size_t> coefficient_index(std::string_view key);

// The coefficients a strut file carries, and a copy of the strut with others put in.
DamperCoefficients<double> coefficients_of(const StrutParams& strut);
StrutParams with_coefficients(StrutParams strut, const DamperCoefficients<double>& coefficients);

// Everything of the damper that the fit holds fixed, derived from the strut file once.
struct DamperGeometry {
  double annulus_area_m2 = 0;        // A2: Q = A2 v
  double half_rho_A2_kgpm = 0;       // rho A2 / 2
  double orifice_area_m2 = 0;        // N_d S_d (without K_d)
  double check_area_m2 = 0;          // N_c S_c (without K_c), open in compression only
  double valve_full_area_m2 = 0;     // S_e at x_e = 1 (without K_e)
  double min_opening = 0.05;         // x_min: openings below it are clamped, as in StrutModel
  double friction_velocity_mps = 0.01;

  static DamperGeometry of(const StrutParams& strut);
};

// F_damp(v, x_e) = sign(v) min(A2 (rho/2) (A2 |v| / C)^n_e, A2 dP_relief) + c_lin v
//                  + F_fric tanh(v / v_fric),
// C = K_d N_d S_d + [v > 0] K_c N_c S_c + K_e S_e x_e (docs/model.md 3.2). T is double or a
// ceres::Jet; velocity and opening are data, never differentiated.
template <typename T>
T damper_force_N(const DamperGeometry& g, const DamperCoefficients<T>& c, double velocity_mps,
                 double opening) {
  using std::pow;  // ceres::pow for Jets is found by argument-dependent lookup
  const double x = std::clamp(opening, g.min_opening, 1.0);
  const bool compression = velocity_mps > 0.0;
  const T area = c[kOrificeDischarge] * g.orifice_area_m2 +
                 (compression ? c[kCheckDischarge] * g.check_area_m2 : T(0.0)) +
                 c[kValveDischarge] * (g.valve_full_area_m2 * x);
  T capped(0.0);
  if (velocity_mps != 0.0) {
    // pow(0, n) has no derivative in n: v = 0 contributes no orifice force at all.
    const T orifice = g.half_rho_A2_kgpm * pow(g.annulus_area_m2 * std::abs(velocity_mps) / area,
                                               c[kFlowExponent]);
    const T relief = g.annulus_area_m2 * c[kReliefPressure];
    // The relief caps the orifice force only (strut.hpp), so laminar and friction add on top.
    capped = (orifice < relief ? orifice : relief) * (compression ? 1.0 : -1.0);
  }
  return capped + c[kLaminarDamping] * velocity_mps +
         c[kFrictionForce] * std::tanh(velocity_mps / g.friction_velocity_mps);
}

}  // namespace hydroride::optimize
