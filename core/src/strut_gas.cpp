// The precharge's gas (docs/model.md 3.1): the amount a precharge holds, solved from the van
// der Waals law (strut_law::VdwResidual), and the pressure of an amount in a volume
// (strut_law::gas_pressure_Pa, isothermal).
#include <cmath>
#include <stdexcept>

#include "hydroride/constants.hpp"
#include "hydroride/strut.hpp"
#include "hydroride/strut_law.hpp"

namespace hydroride {

double vdw_pressure_Pa(const VanDerWaalsConstants& c, double moles, double volume_m3,
                       double temperature_K) {
  const double process_constant = moles * kGasConstant_J_per_molK * temperature_K;  // n R T
  return strut_law::gas_pressure_Pa<true>(volume_m3, moles * c.b_m3_per_mol, 0.0,
                                          c.a_Pa_m6_per_mol2 * moles * moles, process_constant, 1.0);
}

double vdw_moles(const VanDerWaalsConstants& c, double pressure_Pa, double volume_m3,
                 double temperature_K) {
  if (!(pressure_Pa > 0.0 && volume_m3 > 0.0 && temperature_K > 0.0 && c.a_Pa_m6_per_mol2 >= 0.0 &&
        c.b_m3_per_mol >= 0.0))
    throw std::invalid_argument("vdw_moles: pressure, volume and temperature must be > 0, a and b >= 0");
  const strut_law::VdwResidual f{pressure_Pa, volume_m3, kGasConstant_J_per_molK * temperature_K,
                                      c.a_Pa_m6_per_mol2, c.b_m3_per_mol};
  const double ideal = pressure_Pa * volume_m3 / f.RT;

  // The residual is P V > 0 at n = 0 and negative at n = V / b (or, with b = 0, somewhere
  // past the ideal-gas amount): a bracket, so Newton can fall back on bisection.
  double lo = 0.0;
  double hi = 0.0;
  if (c.b_m3_per_mol > 0.0) {
    hi = volume_m3 / c.b_m3_per_mol;
  } else {
    hi = ideal;
    for (int k = 0; k < 64 && f.value(hi) >= 0.0; ++k) hi *= 2.0;
    if (f.value(hi) >= 0.0)
      throw std::domain_error("vdw_moles: no van der Waals root (attraction a too large for b = 0)");
  }

  double n = std::min(ideal, 0.5 * (lo + hi));
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double r = f.value(n);
    if (r == 0.0) break;
    (r > 0.0 ? lo : hi) = n;
    const double slope = f.slope(n);
    double next = slope != 0.0 ? n - r / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::abs(next - n) <= 1e-15 * n;
    n = next;
    if (converged || lo == hi) break;
  }
  const double relative = std::abs(f.value(n)) / (n * f.RT);
  if (!(relative <= 1e-12))
    throw std::runtime_error("vdw_moles: the van der Waals solve did not converge");
  return n;
}

}  // namespace hydroride
