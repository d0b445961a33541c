// The road's side of a spectral RMS integral (spectral.hpp), tabulated once per road and
// speed: the log-spaced frequencies, each one's trapezoid weight times the track PSD
// G_d(n) / u, the tracks' coherence and the rear wheels' delay phasor. Nothing in it
// depends on the truck beyond its wheelbase, so the damper iteration of
// equivalent_linear_system reuses one grid for every pass.
//
// With it, an output whose track responses are H_left, H_right at grid point k adds
//   weight[k] * (|H_left|^2 + |H_right|^2 + 2 coherence[k] Re(H_left conj(H_right)))
// to its mean square (the PSD of spectral.hpp's header, integrated in ln f).
//
// Cost: a few transcendental functions per point (the ISO 8608 PSD, its coherence, one
// sin/cos); a grid is kSpectralPointsPerDecade points per decade of the road's band.
#pragma once

#include <complex>
#include <vector>

#include "hydroride/road.hpp"

namespace hydroride {

struct SpectralGrid {
  std::vector<double> frequency_Hz;
  std::vector<double> weight_m2;   // trapezoid weight in ln f times f G_d(n) / u (m^2 per (m/m)^2)
  std::vector<double> coherence;   // gamma(n) of the two tracks
  std::vector<std::complex<double>> rear_delay;  // e^(-i 2 pi f L / u)
};

// The grid over the road's band [u n_lo, u n_hi] (road_spectrum_band) with
// ceil(decades * points_per_decade) intervals (at least 2). Points where the PSD is zero
// (the band's ends can round outside it) stay, with weight 0, so the grid's points are
// the same whatever the road. Throws std::invalid_argument unless u > 0 and
// points_per_decade >= 1.
SpectralGrid spectral_grid(const RoadSpectrum& road, double speed_mps, double wheelbase_m,
                           int points_per_decade);

}  // namespace hydroride
