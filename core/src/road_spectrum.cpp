// The spectrum of an ISO 8608 road as the spectral analysis sees it (docs/model.md 4.1, 13):
// the class PSD of the generator that sampled the profile, its band and the coherence
// of the two tracks.
#include <cmath>

#include "hydroride/constants.hpp"
#include "hydroride/road.hpp"

namespace hydroride {

namespace {

// Power response of a centred moving average over l: sinc^2(n l).
double envelope_power(double contact_length_m, double n_cycles_per_m) {
  const double arg = kPi * n_cycles_per_m * contact_length_m;
  if (arg < 1e-8) return 1.0;
  const double sinc = std::sin(arg) / arg;
  return sinc * sinc;
}

}  // namespace

std::array<double, 2> road_spectrum_band(const RoadSpectrum& road) {
  if (road.filtered_noise) return {kFilteredNoiseN00_cycles_per_m / 1000.0, 0.5 / road.dx_m};
  return {road.params.n_min_cycles_per_m, road.params.n_max_cycles_per_m};
}

double road_spectrum_psd_m3(const RoadSpectrum& road, double n_cycles_per_m) {
  const auto band = road_spectrum_band(road);
  if (n_cycles_per_m < band[0] || n_cycles_per_m > band[1]) return 0.0;
  double psd;
  if (road.filtered_noise) {
    // The filter dz/dx = -2 pi n00 z + 2 pi n0 sqrt(G_d(n0)) w of road_filtered_noise.cpp.
    const double n0 = kIso8608N0_cycles_per_m, n00 = kFilteredNoiseN00_cycles_per_m;
    psd = iso8608_gd_n0_m3(road.params.road_class, road.params.level) * n0 * n0 /
          (n_cycles_per_m * n_cycles_per_m + n00 * n00);
  } else {
    psd = iso8608_psd_m3(road.params, n_cycles_per_m);
  }
  return road.tyre_envelope_m > 0.0 ? psd * envelope_power(road.tyre_envelope_m, n_cycles_per_m) : psd;
}

double road_spectrum_coherence(const RoadSpectrum& road, double n_cycles_per_m) {
  if (road.filtered_noise) return road.params.noise_track_correlation;
  return iso8608_coherence(road.params, n_cycles_per_m);
}

}  // namespace hydroride
