// Road excitation (MODEL.md section 4): spatial profiles of the left and right wheel
// tracks, sampled once per scenario on a uniform grid and shared by every candidate.
//
// x is the distance along the road (m); heights z are up positive (m).
#pragma once

#include <cstdint>
#include <vector>

namespace hydroride {

// Both tracks on a uniform grid x_k = x_start + k dx, linearly interpolated between
// samples and held at the end values outside the grid.
struct RoadProfile {
  double x_start_m = 0.0;
  double dx_m = 0.05;
  std::vector<double> z_left_m;
  std::vector<double> z_right_m;

  struct Sample {
    double z_left_m, z_right_m;          // heights
    double slope_left, slope_right;      // dz/dx (m/m)
  };
  Sample at(double x_m) const;
  double x_end_m() const;
};

enum class RoadLevel { lower, mean, upper };  // ISO 8608 class: half, geometric mean, double

// G_d(n0) of an ISO 8608 class 'A'..'H' (m^3), n0 = 0.1 cycles/m.
double iso8608_gd_n0_m3(char road_class, RoadLevel level);

struct Iso8608Params {
  char road_class = 'C';
  RoadLevel level = RoadLevel::mean;
  double n_min_cycles_per_m = 0.011;
  double n_max_cycles_per_m = 2.83;
  double waviness = 2.0;           // w in G_d(n) = G_d(n0) (n / n0)^-w
  double coherence_k = 0.5;        // gamma(n) = exp(-k d n)
  double track_width_m = 5.3;      // d: spacing of the two wheel tracks
  int harmonics = 0;               // 0: enough that the profile does not repeat
};

// G_d(n) of the parameters (m^3).
double iso8608_psd_m3(const Iso8608Params& p, double n_cycles_per_m);
// Variance of the profile over the band [n_min, n_max] (m^2).
double iso8608_band_variance_m2(const Iso8608Params& p);
// Coherence of left and right at n.
double iso8608_coherence(const Iso8608Params& p, double n_cycles_per_m);

// Harmonic superposition with exact left/right coherence (MODEL.md 4.1).
RoadProfile iso8608_harmonic(const Iso8608Params& p, double x_start_m, double length_m,
                             double dx_m, std::uint64_t seed);
// Filtered white noise, n00 = 0.011 cycles/m, exact discretisation.
RoadProfile iso8608_filtered_noise(const Iso8608Params& p, double x_start_m, double length_m,
                                   double dx_m, std::uint64_t seed);
// Long-slope bump H(x) = h (1 - cos(2 pi (x - x0) / lambda)) / 2 on both tracks.
RoadProfile long_slope(double height_m, double wavelength_m, double bump_start_m,
                       double x_start_m, double length_m, double dx_m);
// A measured profile given at increasing x (any spacing), resampled on the grid.
RoadProfile resample_profile(const std::vector<double>& x_m, const std::vector<double>& z_left_m,
                             const std::vector<double>& z_right_m, double dx_m);
// Tyre enveloping: moving average over the contact length.
void apply_tyre_envelope(RoadProfile& profile, double contact_length_m);
// Ramps the heights in from zero over the first `blend_length_m` (so a run starts at
// equilibrium).
void blend_in(RoadProfile& profile, double blend_length_m);

}  // namespace hydroride
