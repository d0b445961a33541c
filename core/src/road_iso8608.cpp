// ISO 8608 random roads by harmonic superposition (docs/model.md 4.1): the class spectrum, the
// harmonic grid and phases, and the synthesis of both tracks.
//
// The default grid (p.harmonics = 0) puts dn at 1 / (M dx) for an FFT size M, so the
// sum over thousands of harmonics at tens of thousands of samples is one inverse FFT per
// track instead of a cosine per harmonic and sample. An explicit harmonic count gets a
// grid the FFT cannot use; those sums advance each harmonic by a complex rotation per
// sample, re-anchored exactly every few hundred samples so rounding cannot build up.
#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/FFT>

#include "hydroride/constants.hpp"
#include "hydroride/road.hpp"
#include "road_random.hpp"

namespace hydroride {

namespace {

using Complex = std::complex<double>;

// Samples between exact re-anchorings of the rotating harmonics.
constexpr std::size_t kAnchorInterval = 256;

[[noreturn]] void invalid(const std::string& what) { throw std::invalid_argument(what); }

void check_params(const Iso8608Params& p, double dx_m) {
  if (!is_iso8608_class(p.road_class)) {
    invalid(std::string("ISO 8608 road_class '") + p.road_class + "': must be one of A..H");
  }
  if (!(std::isfinite(p.n_min_cycles_per_m) && p.n_min_cycles_per_m > 0.0 &&
        std::isfinite(p.n_max_cycles_per_m) && p.n_max_cycles_per_m > p.n_min_cycles_per_m)) {
    invalid("ISO 8608 band [" + std::to_string(p.n_min_cycles_per_m) + ", " +
            std::to_string(p.n_max_cycles_per_m) + "] cycles/m: needs 0 < n_min < n_max");
  }
  if (!(p.n_max_cycles_per_m * 2.0 * dx_m < 1.0)) {
    invalid("ISO 8608 n_max = " + std::to_string(p.n_max_cycles_per_m) + " cycles/m at dx = " +
            std::to_string(dx_m) + " m: must be below the Nyquist frequency 1 / (2 dx)");
  }
  if (!std::isfinite(p.waviness)) invalid("ISO 8608 waviness must be finite");
  if (!(std::isfinite(p.coherence_k) && p.coherence_k >= 0.0)) {
    invalid("ISO 8608 coherence_k = " + std::to_string(p.coherence_k) + ": must be >= 0");
  }
  if (!(std::isfinite(p.track_width_m) && p.track_width_m >= 0.0)) {
    invalid("ISO 8608 track_width_m = " + std::to_string(p.track_width_m) + ": must be >= 0");
  }
  if (p.harmonics < 0)
    invalid("ISO 8608 harmonics = " + std::to_string(p.harmonics) + ": must be >= 0");
}

// 2 pi times the fractional part of `cycles`: keeps the argument of cos/sin small, so a
// phase at x = 10 km is as accurate as one at x = 0.
double turns_to_rad(double cycles) { return 2.0 * kPi * (cycles - std::nearbyint(cycles)); }

Complex unit_phasor(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

// The smallest 2^a 3^b 5^c >= n: sizes the FFT handles with its fast radices.
std::size_t smooth_fft_size(std::size_t n) {
  for (std::size_t m = std::max<std::size_t>(n, 1);; ++m) {
    std::size_t r = m;
    for (std::size_t f : {2, 3, 5}) {
      while (r % f == 0) r /= f;
    }
    if (r == 1) return m;
  }
}

// Complex amplitudes of both tracks, so z(x) = Re(sum_k c_k exp(i 2 pi n_k x)).
struct TrackPhasors {
  std::vector<Complex> left, right;
};

TrackPhasors track_phasors(const Iso8608Harmonics& h) {
  TrackPhasors c;
  const std::size_t n = h.n_cycles_per_m.size();
  c.left.resize(n);
  c.right.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double gamma = h.coherence[k];
    const Complex left = h.amplitude_m[k] * unit_phasor(h.phase_left_rad[k]);
    const Complex own = h.amplitude_m[k] * unit_phasor(h.phase_right_rad[k]);
    c.left[k] = left;
    c.right[k] = gamma * left + std::sqrt(std::max(0.0, 1.0 - gamma * gamma)) * own;
  }
  return c;
}

// Grid n_k = n_lo + k dn with dn dx = 1 / M: then
//   exp(i 2 pi n_k x_j) = exp(i 2 pi n_k x_0) exp(i 2 pi n_lo j dx) exp(i 2 pi k j / M),
// and the sum over k is an inverse DFT of size M times a per-sample modulation.
void synthesise_fft(const Iso8608Harmonics& h, const TrackPhasors& c, RoadProfile& profile) {
  const std::size_t m = h.fft_size;
  const std::size_t samples = profile.z_left_m.size();
  assert(m >= samples && m >= c.left.size());
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::Unscaled);
  const double x0_m = profile.x_start_m;
  auto one_track = [&](const std::vector<Complex>& phasors, std::vector<double>& z_m) {
    std::vector<Complex> spectrum(m, Complex(0.0, 0.0));
    for (std::size_t k = 0; k < phasors.size(); ++k) {
      spectrum[k] = phasors[k] * unit_phasor(turns_to_rad(h.n_cycles_per_m[k] * x0_m));
    }
    std::vector<Complex> sums;
    fft.inv(sums, spectrum);
    const double n_lo = h.n_cycles_per_m.front();
    for (std::size_t j = 0; j < samples; ++j) {
      const Complex shift =
          unit_phasor(turns_to_rad(n_lo * (static_cast<double>(j) * profile.dx_m)));
      z_m[j] = shift.real() * sums[j].real() - shift.imag() * sums[j].imag();
    }
  };
  one_track(c.left, profile.z_left_m);
  one_track(c.right, profile.z_right_m);
}

// Any grid: each harmonic turns by exp(i 2 pi n_k dx) per sample, and is set exactly at
// the start of every block of kAnchorInterval samples. Harmonics go kLanes at a time:
// their rotations are independent, so the processor overlaps them, and their sum at a
// sample is taken in a fixed order (the result does not depend on vectorisation).
void synthesise_rotating(const Iso8608Harmonics& h, const TrackPhasors& c, RoadProfile& profile) {
  constexpr std::size_t kLanes = 8;
  const std::size_t samples = profile.z_left_m.size();
  const std::size_t count = c.left.size();
  for (std::size_t k0 = 0; k0 < count; k0 += kLanes) {
    // Unused lanes of the last group have zero amplitude.
    double step_re[kLanes], step_im[kLanes], left_re[kLanes] = {}, left_im[kLanes] = {};
    double right_re[kLanes] = {}, right_im[kLanes] = {}, e_re[kLanes], e_im[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) {
      const std::size_t k = std::min(k0 + l, count - 1);
      const Complex step = unit_phasor(turns_to_rad(h.n_cycles_per_m[k] * profile.dx_m));
      step_re[l] = step.real();
      step_im[l] = step.imag();
      if (k0 + l < count) {
        left_re[l] = c.left[k].real();
        left_im[l] = c.left[k].imag();
        right_re[l] = c.right[k].real();
        right_im[l] = c.right[k].imag();
      }
    }
    for (std::size_t j0 = 0; j0 < samples; j0 += kAnchorInterval) {
      const double x_m = profile.x_start_m + static_cast<double>(j0) * profile.dx_m;
      for (std::size_t l = 0; l < kLanes; ++l) {
        const Complex e =
            unit_phasor(turns_to_rad(h.n_cycles_per_m[std::min(k0 + l, count - 1)] * x_m));
        e_re[l] = e.real();
        e_im[l] = e.imag();
      }
      const std::size_t j1 = std::min(samples, j0 + kAnchorInterval);
      for (std::size_t j = j0; j < j1; ++j) {
        double left = 0.0, right = 0.0;
        for (std::size_t l = 0; l < kLanes; ++l) {
          left += left_re[l] * e_re[l] - left_im[l] * e_im[l];
          right += right_re[l] * e_re[l] - right_im[l] * e_im[l];
        }
        profile.z_left_m[j] += left;
        profile.z_right_m[j] += right;
        for (std::size_t l = 0; l < kLanes; ++l) {
          const double re = e_re[l] * step_re[l] - e_im[l] * step_im[l];
          e_im[l] = e_re[l] * step_im[l] + e_im[l] * step_re[l];
          e_re[l] = re;
        }
      }
    }
  }
}

}  // namespace

bool is_iso8608_class(char road_class) { return road_class >= 'A' && road_class <= 'H'; }

double iso8608_gd_n0_m3(char road_class, RoadLevel level) {
  if (!is_iso8608_class(road_class)) {
    invalid(std::string("ISO 8608 road_class '") + road_class + "': must be one of A..H");
  }
  // Class k = 1 (A) .. 8 (H): geometric mean 4^(k+1) * 1e-6 m^3.
  const int k = road_class - 'A' + 1;
  const double mean_m3 = std::ldexp(1.0, 2 * (k + 1)) * 1e-6;
  switch (level) {
    case RoadLevel::lower: return 0.5 * mean_m3;
    case RoadLevel::mean: return mean_m3;
    case RoadLevel::upper: return 2.0 * mean_m3;
  }
  return mean_m3;
}

double iso8608_psd_m3(const Iso8608Params& p, double n_cycles_per_m) {
  return iso8608_gd_n0_m3(p.road_class, p.level) *
         std::pow(n_cycles_per_m / kIso8608N0_cycles_per_m, -p.waviness);
}

double iso8608_band_variance_m2(const Iso8608Params& p) {
  const double g0 = iso8608_gd_n0_m3(p.road_class, p.level);
  const double n0 = kIso8608N0_cycles_per_m;
  const double lo = p.n_min_cycles_per_m, hi = p.n_max_cycles_per_m;
  const double w = p.waviness;
  // Integral of g0 (n / n0)^-w over [lo, hi]; w = 1 is the logarithmic case.
  if (std::abs(w - 1.0) < 1e-12) return g0 * n0 * std::log(hi / lo);
  return g0 * std::pow(n0, w) * (std::pow(hi, 1.0 - w) - std::pow(lo, 1.0 - w)) / (1.0 - w);
}

double iso8608_coherence(const Iso8608Params& p, double n_cycles_per_m) {
  return std::exp(-p.coherence_k * p.track_width_m * n_cycles_per_m);
}

Iso8608Harmonics iso8608_harmonics(const Iso8608Params& p, double length_m, double dx_m,
                                   std::uint64_t seed) {
  const std::size_t samples = road_sample_count(length_m, dx_m);
  check_params(p, dx_m);
  const double band = p.n_max_cycles_per_m - p.n_min_cycles_per_m;
  Iso8608Harmonics h;
  std::size_t count = 0;
  if (p.harmonics == 0) {
    // Also dn <= n_min, so even a road shorter than the band's longest wavelength gets
    // harmonics across the whole band (capped, so a tiny n_min cannot ask for gigabytes).
    const double resolve_n_min =
        std::min(std::ceil(1.0 / (p.n_min_cycles_per_m * dx_m)), 4194304.0);
    h.fft_size = smooth_fft_size(std::max(samples, static_cast<std::size_t>(resolve_n_min)));
    h.dn_cycles_per_m = 1.0 / (static_cast<double>(h.fft_size) * dx_m);
    // The top bin edge lands within dn / 2 of n_max; n_max < 1 / (2 dx) keeps count < M.
    count =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(band / h.dn_cycles_per_m)));
  } else {
    count = static_cast<std::size_t>(p.harmonics);
    h.dn_cycles_per_m = band / static_cast<double>(count);
  }
  road_detail::RoadRandom random(seed);
  h.n_cycles_per_m.resize(count);
  h.amplitude_m.resize(count);
  h.coherence.resize(count);
  h.phase_left_rad.resize(count);
  h.phase_right_rad.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double n = p.n_min_cycles_per_m + (static_cast<double>(k) + 0.5) * h.dn_cycles_per_m;
    h.n_cycles_per_m[k] = n;
    h.amplitude_m[k] = std::sqrt(2.0 * iso8608_psd_m3(p, n) * h.dn_cycles_per_m);
    h.coherence[k] = iso8608_coherence(p, n);
    // Interleaved, so harmonic k's phases do not depend on how many harmonics follow.
    h.phase_left_rad[k] = 2.0 * kPi * random.uniform();
    h.phase_right_rad[k] = 2.0 * kPi * random.uniform();
  }
  return h;
}

RoadProfile iso8608_harmonic(const Iso8608Params& p, double x_start_m, double length_m, double dx_m,
                             std::uint64_t seed) {
  RoadProfile profile = zero_road_grid(x_start_m, length_m, dx_m);
  const Iso8608Harmonics h = iso8608_harmonics(p, length_m, dx_m, seed);
  const TrackPhasors c = track_phasors(h);
  if (h.fft_size > 0) {
    synthesise_fft(h, c, profile);
  } else {
    synthesise_rotating(h, c, profile);
  }
  return profile;
}

}  // namespace hydroride
