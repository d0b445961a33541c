// The fit coefficients' table (keys, physical bounds, solver scales) and the geometry of
// the damper taken from a strut file (see damper_fit_force.hpp).
#include "hydroride/optimize/fit/damper_fit_force.hpp"

#include <cassert>

#include "hydroride/constants.hpp"

namespace hydroride::optimize {

namespace {

// Bounds: discharge coefficients up to 2 and exponents within [1, 3], as the strut loader
// accepts them (the paper's K_e = 1.75 must stay reachable); the laminar, friction and
// relief ranges span every strut of a 100-400 t truck with a decade to spare.
constexpr std::array<CoefficientInfo, kCoefficients> kInfo{{
    {"orifice_discharge_coeff", "K_d", 0.01, 2.0, 1.0, &StrutParams::orifice_discharge_coeff},
    {"check_discharge_coeff", "K_c", 0.01, 2.0, 1.0, &StrutParams::check_discharge_coeff},
    {"valve_discharge_coeff", "K_e", 0.01, 2.0, 1.0, &StrutParams::valve_discharge_coeff},
    {"flow_exponent", "n_e", 1.0, 3.0, 1.0, &StrutParams::flow_exponent},
    {"laminar_damping_Nspm", "c_lin", 0.0, 1.0e7, 1.0e4, &StrutParams::laminar_damping_Nspm},
    {"friction_force_N", "F_fric", 0.0, 1.0e5, 1.0e3, &StrutParams::friction_force_N},
    {"relief_pressure_Pa", "dP_relief", 1.0e6, 1.0e8, 1.0e7, &StrutParams::relief_pressure_Pa},
}};

}  // namespace

const CoefficientInfo& coefficient_info(std::size_t index) {
  assert(index < kCoefficients);
  return kInfo[index];
}

std::optional<std::size_t> coefficient_index(std::string_view key) {
  for (std::size_t k = 0; k < kCoefficients; ++k) {
    if (kInfo[k].key == key) return k;
  }
  return std::nullopt;
}

DamperCoefficients<double> coefficients_of(const StrutParams& strut) {
  DamperCoefficients<double> c{};
  for (std::size_t k = 0; k < kCoefficients; ++k) c[k] = strut.*kInfo[k].member;
  return c;
}

StrutParams with_coefficients(StrutParams strut, const DamperCoefficients<double>& c) {
  for (std::size_t k = 0; k < kCoefficients; ++k) strut.*kInfo[k].member = c[k];
  return strut;
}

DamperGeometry DamperGeometry::of(const StrutParams& p) {
  DamperGeometry g;
  // The areas come from the core's functions, so the geometry has one definition.
  g.annulus_area_m2 = hydroride::annulus_area_m2(p);
  g.half_rho_A2_kgpm = 0.5 * p.oil_density_kgpm3 * g.annulus_area_m2;
  g.orifice_area_m2 = p.orifice_count * kPi * p.orifice_diameter_m * p.orifice_diameter_m / 4.0;
  g.check_area_m2 =
      p.check_valve_count == 0
          ? 0.0
          : p.check_valve_count * check_valve_area_m2(p.check_ball_radius_m, p.check_port_diameter_m,
                                                      p.check_lift_m);
  g.valve_full_area_m2 = kPi * p.valve_diameter_m * p.valve_diameter_m / 4.0;
  g.min_opening = p.valve_min_opening;
  g.friction_velocity_mps = p.friction_velocity_mps;
  return g;
}

}  // namespace hydroride::optimize
