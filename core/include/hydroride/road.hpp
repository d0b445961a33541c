// Road excitation (docs/model.md section 4): spatial profiles of the left and right wheel
// tracks, sampled once per scenario on a uniform grid and shared by every candidate.
//
// x is the distance along the road (m); heights z are up positive (m).
//
// Determinism: a seed gives the same profile bit for bit wherever the same libm is used.
// Random numbers come from std::mt19937_64's bits (a sequence the standard fixes), never
// from the <random> distributions, whose algorithms are implementation-defined.
//
// The generators check their arguments and throw std::invalid_argument on a violated
// precondition; user input is validated where it enters (command line, study file).
#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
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

// Called at every integration stage for each axle: inline, no allocation. Inside a grid
// interval the slope is that interval's; outside the grid (and on an empty profile) the
// height is held, so the slope is zero.
inline RoadProfile::Sample RoadProfile::at(double x_m) const {
  const std::size_t n = z_left_m.size();
  assert(z_right_m.size() == n && dx_m > 0.0);
  if (n == 0) return {0.0, 0.0, 0.0, 0.0};
  const double inv_dx = 1.0 / dx_m;  // one division instead of three
  const double u = (x_m - x_start_m) * inv_dx;
  // `!(u > 0)` also catches a NaN position, which must not become an index.
  if (!(u > 0.0)) return {z_left_m.front(), z_right_m.front(), 0.0, 0.0};
  if (u >= static_cast<double>(n - 1)) return {z_left_m.back(), z_right_m.back(), 0.0, 0.0};
  const auto i = static_cast<std::size_t>(u);
  const double f = u - static_cast<double>(i);
  const double dz_left = z_left_m[i + 1] - z_left_m[i];
  const double dz_right = z_right_m[i + 1] - z_right_m[i];
  return {z_left_m[i] + f * dz_left, z_right_m[i] + f * dz_right, dz_left * inv_dx,
          dz_right * inv_dx};
}

inline double RoadProfile::x_end_m() const {
  return z_left_m.empty() ? x_start_m
                          : x_start_m + static_cast<double>(z_left_m.size() - 1) * dx_m;
}

// Samples of a grid that starts at x_start and reaches at least x_start + length:
// ceil(length / dx) + 1 (a length within 1e-9 dx of a whole number of steps is not
// rounded up). Throws std::invalid_argument unless length >= 0 and dx > 0 are finite.
std::size_t road_sample_count(double length_m, double dx_m);

// A grid of road_sample_count(length, dx) zero heights on both tracks from x_start, for a
// generator to fill. Throws std::invalid_argument for a non-finite x_start or a bad grid.
RoadProfile zero_road_grid(double x_start_m, double length_m, double dx_m);

enum class RoadLevel { lower, mean, upper };  // ISO 8608 class: half, geometric mean, double
const char* road_level_name(RoadLevel level);  // "lower", "mean", "upper"
std::optional<RoadLevel> road_level_named(std::string_view name);  // nothing for another name

inline constexpr double kIso8608N0_cycles_per_m = 0.1;       // reference spatial frequency n0
inline constexpr double kFilteredNoiseN00_cycles_per_m = 0.011;  // n00 of docs/model.md 4.1

// True for the ISO 8608 classes 'A'..'H' (upper case).
bool is_iso8608_class(char road_class);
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
  // Filtered noise only: correlation rho of the two tracks, z_R = rho z_L + sqrt(1 -
  // rho^2) z_ind with z_ind an independent track of the same spectrum. The coherence is
  // then rho at every n (the OU model cannot carry gamma(n)); 0: independent tracks.
  double noise_track_correlation = 0.0;
};

// G_d(n) of the parameters (m^3), for any n > 0 (the band limits only apply to generation).
double iso8608_psd_m3(const Iso8608Params& p, double n_cycles_per_m);
// Variance of the profile over the band [n_min, n_max] (m^2).
double iso8608_band_variance_m2(const Iso8608Params& p);
// Coherence of left and right at n.
double iso8608_coherence(const Iso8608Params& p, double n_cycles_per_m);

// The harmonics of a harmonic-superposition profile: bin centres n_k = n_min + (k + 1/2)
// dn of a uniform grid over the band, A_k = sqrt(2 G_d(n_k) dn), and the phases phi_k
// (left) and psi_k (the right track's part independent of the left).
//   z_L(x) = sum_k A_k cos(2 pi n_k x + phi_k)
//   z_R(x) = sum_k A_k [gamma_k cos(2 pi n_k x + phi_k)
//                       + sqrt(1 - gamma_k^2) cos(2 pi n_k x + psi_k)]
// With p.harmonics = 0, dn = 1 / (M dx) for the FFT size M >= road_sample_count(length,
// dx) and M dx >= 1 / n_min, so dn <= 1 / length and the profile does not repeat over its
// length; otherwise dn = (n_max - n_min) / p.harmonics. The grid follows length and dx:
// the same seed with another length or dx is another road.
struct Iso8608Harmonics {
  double dn_cycles_per_m = 0.0;
  std::size_t fft_size = 0;  // M when the grid suits the FFT synthesis, else 0
  std::vector<double> n_cycles_per_m;
  std::vector<double> amplitude_m;
  std::vector<double> coherence;
  std::vector<double> phase_left_rad;
  std::vector<double> phase_right_rad;
};
Iso8608Harmonics iso8608_harmonics(const Iso8608Params& p, double length_m, double dx_m,
                                   std::uint64_t seed);

// Harmonic superposition with exact left/right coherence (docs/model.md 4.1), from
// iso8608_harmonics(p, length, dx, seed). Needs n_max < 1 / (2 dx) (no aliasing).
RoadProfile iso8608_harmonic(const Iso8608Params& p, double x_start_m, double length_m,
                             double dx_m, std::uint64_t seed);
// What the spectral analysis needs to know of an ISO 8608 road: its parameters, how
// it was generated (the harmonic profile carries the class PSD over the band [n_min,
// n_max] with coherence gamma(n); the filtered noise the spectrum
// G_d(n0) n0^2 / (n^2 + n00^2) at every n, up to the sampling's Nyquist 1 / (2 dx), with
// the constant track correlation), and the tyre envelope applied to it (0: none).
struct RoadSpectrum {
  Iso8608Params params;
  bool filtered_noise = false;
  double dx_m = 0.02;
  double tyre_envelope_m = 0.0;
};
// One-sided PSD of either track at n (m^3), zero outside the generated band; the tyre
// envelope enters as the power response of its moving average, sinc^2(n l).
double road_spectrum_psd_m3(const RoadSpectrum& road, double n_cycles_per_m);
// Coherence of the two tracks at n (real: the construction has no phase shift).
double road_spectrum_coherence(const RoadSpectrum& road, double n_cycles_per_m);
// The band [lo, hi] (cycles/m) outside which the PSD is zero (filtered noise: down to
// n00 / 1000, where it has long been flat, up to 1 / (2 dx)).
std::array<double, 2> road_spectrum_band(const RoadSpectrum& road);

// Filtered white noise, n00 = 0.011 cycles/m, exact discretisation.
// dz/dx = -2 pi n00 z + 2 pi n0 sqrt(G_d(n0)) w(x), w of one-sided PSD 1, sampled exactly
// as an Ornstein-Uhlenbeck process started from its stationary law, so the variance is
// filtered_noise_variance_m2(p) at any dx. Needs p.waviness = 2; ignores the band and
// the coherence (see noise_track_correlation).
RoadProfile iso8608_filtered_noise(const Iso8608Params& p, double x_start_m, double length_m,
                                   double dx_m, std::uint64_t seed);
// Stationary variance of the filtered noise, pi n0^2 G_d(n0) / (2 n00) (m^2).
double filtered_noise_variance_m2(const Iso8608Params& p);
// Long-slope bump H(x) = h (1 - cos(2 pi (x - x0) / lambda)) / 2 on both tracks.
RoadProfile long_slope(double height_m, double wavelength_m, double bump_start_m,
                       double x_start_m, double length_m, double dx_m);
// A measured profile given at increasing x (any spacing), resampled on the grid.
// The grid starts at x.front() and covers x.back(); no anti-alias filter is applied
// (apply_tyre_envelope smooths what a tyre cannot feel).
RoadProfile resample_profile(const std::vector<double>& x_m, const std::vector<double>& z_left_m,
                             const std::vector<double>& z_right_m, double dx_m);
// Tyre enveloping: moving average over the contact length.
// A centred trapezoid-rule average over 2h samples, h = round(contact / (2 dx)), with the
// end values held beyond the grid; 0 leaves the profile as it is.
void apply_tyre_envelope(RoadProfile& profile, double contact_length_m);
// Ramps the heights in from zero over the first `blend_length_m` (so a run starts at
// equilibrium).
// The weight is the half cosine (1 - cos(pi (x - x_start) / blend)) / 2: zero height and
// slope at x_start, full profile from x_start + blend on. 0 leaves the profile as it is.
void blend_in(RoadProfile& profile, double blend_length_m);

}  // namespace hydroride
