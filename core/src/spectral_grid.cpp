// The tabulated road side of the spectral integrals (spectral_grid.hpp). The arithmetic
// per point is spectral_rms's reference quadrature (spectral.cpp, road_output_psd) in
// the same order, so a sum over this grid matches that quadrature to rounding.
#include "hydroride/spectral_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hydroride/constants.hpp"

namespace hydroride {

SpectralGrid spectral_grid(const RoadSpectrum& road, double speed_mps, double wheelbase_m,
                           int points_per_decade) {
  if (!(speed_mps > 0.0)) throw std::invalid_argument("spectral_grid: the speed must be > 0");
  if (points_per_decade < 1) throw std::invalid_argument("spectral_grid: points_per_decade must be >= 1");
  const auto band = road_spectrum_band(road);
  const double f_lo = speed_mps * band[0], f_hi = speed_mps * band[1];
  const double decades = std::log10(f_hi / f_lo);
  const int intervals = std::max(2, static_cast<int>(std::ceil(decades * points_per_decade)));
  const double step = std::log(f_hi / f_lo) / intervals;
  const double delay_s = wheelbase_m / speed_mps;

  SpectralGrid grid;
  const std::size_t size = static_cast<std::size_t>(intervals) + 1;
  grid.frequency_Hz.reserve(size);
  grid.weight_m2.reserve(size);
  grid.coherence.reserve(size);
  grid.rear_delay.reserve(size);
  for (int k = 0; k <= intervals; ++k) {
    // Trapezoid in ln f: integral of S df = integral of S f d(ln f).
    const double f = k == intervals ? f_hi : f_lo * std::exp(step * k);
    const double trapezoid = f * step * (k == 0 || k == intervals ? 0.5 : 1.0);
    const double n = f / speed_mps;
    const double g = road_spectrum_psd_m3(road, n);
    grid.frequency_Hz.push_back(f);
    grid.weight_m2.push_back(g == 0.0 ? 0.0 : trapezoid * (g / speed_mps));
    grid.coherence.push_back(g == 0.0 ? 0.0 : road_spectrum_coherence(road, n));
    grid.rear_delay.push_back(std::polar(1.0, -2.0 * kPi * f * delay_s));
  }
  return grid;
}

}  // namespace hydroride
