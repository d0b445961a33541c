// Road model (docs/model.md section 4): ISO 8608 classes and spectra, the harmonic and the
// filtered-noise generators checked statistically against their closed forms, the
// long slope, the grid operations, road CSV files, `hydroride road` and the plot script.
//
// Statistical checks use long profiles over several seeds, sized so that the estimate's
// own scatter is a small part of the tolerance, and the tolerances fail a wrong factor
// of 2 or sqrt(2).
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "hydroride/constants.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/road.hpp"
#include "hydroride/studies/road_csv.hpp"
#include "cli_fixtures.hpp"

using namespace hydroride;
using Catch::Contains;

namespace {

// A folder of its own for one test case (ctest runs the cases as parallel processes).
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("hydroride_test_road_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::filesystem::path operator/(const std::string& file) const { return path_ / file; }

 private:
  std::filesystem::path path_;
};

using fixtures::read_text;

// Runs a shell command; returns its exit code (-1 if it did not exit normally).
int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double mean_square(const std::vector<double>& z) {
  double sum = 0.0;
  for (const double v : z) sum += v * v;
  return sum / static_cast<double>(z.size());
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ab += a[i] * b[i];
    aa += a[i] * a[i];
    bb += b[i] * b[i];
  }
  return ab / std::sqrt(aa * bb);
}

// Welch's averaged periodogram of both tracks: Hann window, 50 % overlap, segment mean
// removed; one-sided spectra (m^3) and the real part of the cross-spectrum.
struct Spectra {
  std::vector<double> n_cycles_per_m, left_m3, right_m3, cross_m3;
  int segments = 0;
};

void accumulate_welch(const RoadProfile& road, std::size_t segment, Spectra& s) {
  const std::size_t bins = segment / 2 + 1;
  if (s.left_m3.empty()) {
    s.left_m3.assign(bins, 0.0);
    s.right_m3.assign(bins, 0.0);
    s.cross_m3.assign(bins, 0.0);
    for (std::size_t k = 0; k < bins; ++k) {
      s.n_cycles_per_m.push_back(static_cast<double>(k) /
                                 (static_cast<double>(segment) * road.dx_m));
    }
  }
  std::vector<double> window(segment);
  double window_power = 0.0;
  for (std::size_t j = 0; j < segment; ++j) {
    window[j] =
        0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(j) / static_cast<double>(segment)));
    window_power += window[j] * window[j];
  }
  Eigen::FFT<double> fft;
  std::vector<double> piece(segment);
  std::vector<std::complex<double>> left, right;
  auto transform = [&](const std::vector<double>& z, std::size_t first,
                       std::vector<std::complex<double>>& out) {
    double mean = 0.0;
    for (std::size_t j = 0; j < segment; ++j) mean += z[first + j];
    mean /= static_cast<double>(segment);
    for (std::size_t j = 0; j < segment; ++j) piece[j] = window[j] * (z[first + j] - mean);
    fft.fwd(out, piece);
  };
  const double scale = 2.0 * road.dx_m / window_power;
  for (std::size_t first = 0; first + segment <= road.z_left_m.size(); first += segment / 2) {
    transform(road.z_left_m, first, left);
    transform(road.z_right_m, first, right);
    for (std::size_t k = 0; k < bins; ++k) {
      s.left_m3[k] += scale * std::norm(left[k]);
      s.right_m3[k] += scale * std::norm(right[k]);
      s.cross_m3[k] += scale * (left[k] * std::conj(right[k])).real();
    }
    ++s.segments;
  }
}

void finish_welch(Spectra& s) {
  for (std::size_t k = 0; k < s.left_m3.size(); ++k) {
    s.left_m3[k] /= s.segments;
    s.right_m3[k] /= s.segments;
    s.cross_m3[k] /= s.segments;
  }
}

// Least-squares slope and intercept of log10(psd) against log10(n) over [lo, hi].
struct LogFit {
  double slope, intercept;
};
LogFit fit_log_log(const Spectra& s, const std::vector<double>& psd, double lo, double hi) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int count = 0;
  for (std::size_t k = 0; k < psd.size(); ++k) {
    const double n = s.n_cycles_per_m[k];
    if (n < lo || n > hi) continue;
    const double x = std::log10(n), y = std::log10(psd[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++count;
  }
  const double slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
  return {slope, (sy - slope * sx) / count};
}

// Class C profiles shared by the spectral tests: 4 seeds x 20 km at dx = 0.1 m.
const std::vector<RoadProfile>& class_c_profiles() {
  static const std::vector<RoadProfile> profiles = [] {
    std::vector<RoadProfile> out;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      out.push_back(iso8608_harmonic(Iso8608Params{}, 0.0, 20000.0, 0.1, seed));
    }
    return out;
  }();
  return profiles;
}

const Spectra& class_c_spectra() {
  static const Spectra spectra = [] {
    Spectra s;
    for (const auto& road : class_c_profiles()) accumulate_welch(road, 2048, s);
    finish_welch(s);
    return s;
  }();
  return spectra;
}

}  // namespace

TEST_CASE("ISO 8608 classes: geometric mean 4^(k+1) 1e-6 m^3, lower half, upper double") {
  CHECK(iso8608_gd_n0_m3('A', RoadLevel::mean) == Approx(16e-6).epsilon(1e-12));
  CHECK(iso8608_gd_n0_m3('B', RoadLevel::mean) == Approx(64e-6).epsilon(1e-12));
  CHECK(iso8608_gd_n0_m3('C', RoadLevel::mean) == Approx(256e-6).epsilon(1e-12));
  CHECK(iso8608_gd_n0_m3('H', RoadLevel::mean) == Approx(262144e-6).epsilon(1e-12));
  CHECK(iso8608_gd_n0_m3('A', RoadLevel::lower) == Approx(8e-6).epsilon(1e-12));
  CHECK(iso8608_gd_n0_m3('C', RoadLevel::upper) == Approx(512e-6).epsilon(1e-12));
  CHECK(iso8608_gd_n0_m3('H', RoadLevel::upper) == Approx(524288e-6).epsilon(1e-12));
  CHECK(is_iso8608_class('D'));
  CHECK_FALSE(is_iso8608_class('Z'));
  CHECK_FALSE(is_iso8608_class('c'));
  CHECK_THROWS_AS(iso8608_gd_n0_m3('Z', RoadLevel::mean), std::invalid_argument);
}

TEST_CASE("ISO 8608 spectrum, band variance and coherence follow their formulas") {
  Iso8608Params p;
  CHECK(iso8608_psd_m3(p, 0.1) == Approx(256e-6));
  CHECK(iso8608_psd_m3(p, 0.2) == Approx(64e-6));  // w = 2: a quarter per octave
  // Class C over [0.011, 2.83]: G n0^2 (1/n_min - 1/n_max), about 15.2 mm RMS.
  CHECK(iso8608_band_variance_m2(p) == Approx(256e-6 * 0.01 * (1.0 / 0.011 - 1.0 / 2.83)));
  CHECK(std::sqrt(iso8608_band_variance_m2(p)) == Approx(0.01522).epsilon(1e-3));
  CHECK(iso8608_coherence(p, 0.1) == Approx(std::exp(-0.5 * 5.3 * 0.1)));
  CHECK(iso8608_coherence(p, 0.0) == Approx(1.0));

  // The closed form against a numerical integral, also off w = 2 and at the log case w = 1.
  for (const double w : {1.0, 2.0, 2.5}) {
    p.waviness = w;
    const int steps = 20000;
    const double a = std::log(p.n_min_cycles_per_m), b = std::log(p.n_max_cycles_per_m);
    double integral = 0.0;
    for (int i = 0; i <= steps; ++i) {
      const double n = std::exp(a + (b - a) * i / steps);
      const double weight = (i == 0 || i == steps) ? 0.5 : 1.0;
      integral += weight * iso8608_psd_m3(p, n) * n * (b - a) / steps;  // dn = n d(ln n)
    }
    CHECK(iso8608_band_variance_m2(p) == Approx(integral).epsilon(1e-6));
  }
}

TEST_CASE("harmonic grid: bin centres over the band, dn <= 1/length, A_k = sqrt(2 G dn)") {
  const Iso8608Params p;
  const double length_m = 715.9;
  const auto h = iso8608_harmonics(p, length_m, 0.02, 7);
  REQUIRE(h.n_cycles_per_m.size() > 2000);
  CHECK(h.fft_size >= road_sample_count(length_m, 0.02));
  CHECK(h.dn_cycles_per_m <= 1.0 / length_m);
  CHECK(h.n_cycles_per_m.front() == Approx(p.n_min_cycles_per_m + 0.5 * h.dn_cycles_per_m));
  CHECK(h.n_cycles_per_m.back() + 0.5 * h.dn_cycles_per_m ==
        Approx(p.n_max_cycles_per_m).margin(0.5 * h.dn_cycles_per_m));
  double variance_m2 = 0.0;
  for (std::size_t k = 0; k < h.n_cycles_per_m.size(); ++k) {
    const double n = h.n_cycles_per_m[k];
    CHECK(h.amplitude_m[k] == Approx(std::sqrt(2.0 * iso8608_psd_m3(p, n) * h.dn_cycles_per_m)));
    CHECK(h.coherence[k] == Approx(iso8608_coherence(p, n)));
    variance_m2 += 0.5 * h.amplitude_m[k] * h.amplitude_m[k];
  }
  CHECK(variance_m2 == Approx(iso8608_band_variance_m2(p)).epsilon(0.01));

  // A road shorter than the longest wavelength still gets harmonics over the whole band.
  const auto short_road = iso8608_harmonics(p, 20.0, 0.05, 7);
  CHECK(short_road.dn_cycles_per_m <= p.n_min_cycles_per_m);
  CHECK(short_road.n_cycles_per_m.back() ==
        Approx(p.n_max_cycles_per_m).margin(p.n_min_cycles_per_m));

  Iso8608Params fixed = p;
  fixed.harmonics = 300;
  const auto g = iso8608_harmonics(fixed, length_m, 0.02, 7);
  CHECK(g.n_cycles_per_m.size() == 300);
  CHECK(g.fft_size == 0);
  CHECK(g.dn_cycles_per_m == Approx((p.n_max_cycles_per_m - p.n_min_cycles_per_m) / 300));
}

TEST_CASE("the fast harmonic synthesis equals the direct sum of cosines") {
  const double x_start_m = -15.9, dx_m = 0.02;
  for (const int harmonics : {0, 300}) {
    Iso8608Params p;
    p.harmonics = harmonics;
    const double length_m = 715.9;
    const auto h = iso8608_harmonics(p, length_m, dx_m, 11);
    const RoadProfile road = iso8608_harmonic(p, x_start_m, length_m, dx_m, 11);
    REQUIRE(road.z_left_m.size() == road_sample_count(length_m, dx_m));
    for (const std::size_t j : {std::size_t{0}, std::size_t{1}, std::size_t{255}, std::size_t{256},
                                std::size_t{12345}, road.z_left_m.size() - 1}) {
      const double x = x_start_m + static_cast<double>(j) * dx_m;
      double left = 0.0, right = 0.0;
      for (std::size_t k = 0; k < h.n_cycles_per_m.size(); ++k) {
        const double theta = 2.0 * kPi * h.n_cycles_per_m[k] * x;
        const double g = h.coherence[k];
        left += h.amplitude_m[k] * std::cos(theta + h.phase_left_rad[k]);
        right +=
            h.amplitude_m[k] * (g * std::cos(theta + h.phase_left_rad[k]) +
                                std::sqrt(1.0 - g * g) * std::cos(theta + h.phase_right_rad[k]));
      }
      CHECK(road.z_left_m[j] == Approx(left).epsilon(0).margin(1e-9));
      CHECK(road.z_right_m[j] == Approx(right).epsilon(0).margin(1e-9));
    }
  }
}

TEST_CASE("harmonic profile variance equals the band integral of the class PSD") {
  const double expected_m2 = iso8608_band_variance_m2(Iso8608Params{});
  double left = 0.0, right = 0.0;
  for (const auto& road : class_c_profiles()) {
    left += mean_square(road.z_left_m) / 4.0;
    right += mean_square(road.z_right_m) / 4.0;
  }
  CHECK(left == Approx(expected_m2).epsilon(0.05));
  CHECK(right == Approx(expected_m2).epsilon(0.05));
}

TEST_CASE("harmonic profile PSD has slope -2 and the class level") {
  const Spectra& s = class_c_spectra();
  for (const auto* psd : {&s.left_m3, &s.right_m3}) {
    const LogFit fit = fit_log_log(s, *psd, 0.03, 2.0);
    CHECK(fit.slope == Approx(-2.0).margin(0.1));
    // The fitted line at n0 against G_d(n0): within 10 %.
    const double at_n0 = std::pow(10.0, fit.intercept + fit.slope * std::log10(0.1));
    CHECK(at_n0 == Approx(256e-6).epsilon(0.10));
  }
}

TEST_CASE("left/right coherence of the harmonic profile matches exp(-k d n)") {
  const Spectra& s = class_c_spectra();
  const Iso8608Params p;
  // Groups of 8 bins: estimated Re(S_LR) / sqrt(S_LL S_RR) against the spectrum-weighted
  // model coherence of the group.
  int groups = 0;
  for (std::size_t first = 0; first + 8 <= s.n_cycles_per_m.size(); first += 8) {
    if (s.n_cycles_per_m[first] < 0.03 || s.n_cycles_per_m[first + 7] > 2.5) continue;
    double cross = 0, left = 0, right = 0, model = 0, weight = 0;
    for (std::size_t k = first; k < first + 8; ++k) {
      const double n = s.n_cycles_per_m[k];
      cross += s.cross_m3[k];
      left += s.left_m3[k];
      right += s.right_m3[k];
      model += iso8608_coherence(p, n) * iso8608_psd_m3(p, n);
      weight += iso8608_psd_m3(p, n);
    }
    INFO("n = " << s.n_cycles_per_m[first] << " cycles/m");
    CHECK(cross / std::sqrt(left * right) == Approx(model / weight).margin(0.1));
    ++groups;
  }
  CHECK(groups > 50);
}

TEST_CASE("same seed gives the same profile, another seed another profile") {
  const Iso8608Params p;
  const auto a = iso8608_harmonic(p, -15.9, 700.0, 0.02, 42);
  const auto b = iso8608_harmonic(p, -15.9, 700.0, 0.02, 42);
  const auto c = iso8608_harmonic(p, -15.9, 700.0, 0.02, 43);
  CHECK(a.z_left_m == b.z_left_m);
  CHECK(a.z_right_m == b.z_right_m);
  CHECK(a.z_left_m != c.z_left_m);
  CHECK(a.z_right_m != c.z_right_m);

  const auto f = iso8608_filtered_noise(p, 0.0, 700.0, 0.02, 42);
  const auto g = iso8608_filtered_noise(p, 0.0, 700.0, 0.02, 42);
  const auto h = iso8608_filtered_noise(p, 0.0, 700.0, 0.02, 43);
  CHECK(f.z_left_m == g.z_left_m);
  CHECK(f.z_right_m == g.z_right_m);
  CHECK(f.z_left_m != h.z_left_m);

  // Pinned values: a change of generator, grid or random stream shows up here (the
  // margin only allows for last-bit differences between maths libraries).
  CHECK(a.z_left_m[1000] == Approx(0.035087096673106721).epsilon(0).margin(1e-12));
  CHECK(a.z_right_m[1000] == Approx(0.030726826954136342).epsilon(0).margin(1e-12));
  CHECK(f.z_left_m[1000] == Approx(-0.017738337901142071).epsilon(0).margin(1e-12));
  CHECK(f.z_right_m[1000] == Approx(0.0001317992875454165).epsilon(0).margin(1e-12));
}

TEST_CASE("filtered noise has the stationary variance pi n0^2 G_d(n0) / (2 n00) at any dx") {
  const Iso8608Params p;
  CHECK(std::sqrt(filtered_noise_variance_m2(p)) == Approx(0.01912).epsilon(1e-3));
  for (const double dx_m : {0.25, 2.0}) {
    INFO("dx = " << dx_m << " m");
    double left = 0.0, right = 0.0, lag = 0.0, cross = 0.0;
    const int seeds = 8;
    for (int seed = 1; seed <= seeds; ++seed) {
      const auto road =
          iso8608_filtered_noise(p, 0.0, 50000.0, dx_m, static_cast<std::uint64_t>(seed));
      left += mean_square(road.z_left_m) / seeds;
      right += mean_square(road.z_right_m) / seeds;
      cross += correlation(road.z_left_m, road.z_right_m) / seeds;
      const std::vector<double> head(road.z_left_m.begin(), road.z_left_m.end() - 1);
      const std::vector<double> tail(road.z_left_m.begin() + 1, road.z_left_m.end());
      lag += correlation(head, tail) / seeds;
    }
    CHECK(left == Approx(filtered_noise_variance_m2(p)).epsilon(0.05));
    CHECK(right == Approx(filtered_noise_variance_m2(p)).epsilon(0.05));
    CHECK(cross == Approx(0.0).margin(0.05));  // independent tracks by default
    CHECK(lag == Approx(std::exp(-2.0 * kPi * 0.011 * dx_m)).margin(0.01));
  }
}

TEST_CASE("filtered noise tracks can be correlated") {
  Iso8608Params p;
  p.noise_track_correlation = 0.8;
  const auto road = iso8608_filtered_noise(p, 0.0, 100000.0, 0.5, 3);
  CHECK(correlation(road.z_left_m, road.z_right_m) == Approx(0.8).margin(0.05));
  CHECK(mean_square(road.z_right_m) == Approx(filtered_noise_variance_m2(p)).epsilon(0.1));
  p.noise_track_correlation = 1.5;
  CHECK_THROWS_AS(iso8608_filtered_noise(p, 0.0, 100.0, 0.5, 3), std::invalid_argument);
}

TEST_CASE("long slope: peak h at x0 + lambda/2, zero outside the bump, same on both tracks") {
  const auto road = long_slope(0.12, 4.0, 20.0, 0.0, 60.0, 0.05);
  CHECK(road.x_end_m() == Approx(60.0));
  CHECK(road.at(22.0).z_left_m == Approx(0.12).epsilon(1e-12));
  CHECK(road.at(22.0).z_right_m == Approx(0.12).epsilon(1e-12));
  CHECK(*std::max_element(road.z_left_m.begin(), road.z_left_m.end()) == Approx(0.12));
  CHECK(road.at(21.0).z_left_m == Approx(0.06).epsilon(1e-9));  // quarter way: half height
  CHECK(road.at(21.0).slope_left == Approx(0.12 * kPi / 4.0).epsilon(0.01));  // a 5 cm secant
  for (const double x : {0.0, 10.0, 19.99, 24.01, 40.0, 59.0}) {
    CHECK(road.at(x).z_left_m == 0.0);
    CHECK(road.at(x).z_right_m == 0.0);
  }
  CHECK(road.z_left_m == road.z_right_m);
}

TEST_CASE("RoadProfile::at interpolates linearly and holds the end values") {
  RoadProfile road;
  road.x_start_m = -2.0;
  road.dx_m = 0.5;
  road.z_left_m = {0.0, 1.0, 3.0};
  road.z_right_m = {2.0, 2.0, -2.0};
  CHECK(road.x_end_m() == Approx(-1.0));
  auto s = road.at(-1.75);
  CHECK(s.z_left_m == Approx(0.5));
  CHECK(s.z_right_m == Approx(2.0));
  CHECK(s.slope_left == Approx(2.0));
  CHECK(s.slope_right == Approx(0.0));
  s = road.at(-1.25);
  CHECK(s.z_left_m == Approx(2.0));
  CHECK(s.z_right_m == Approx(0.0));
  CHECK(s.slope_left == Approx(4.0));
  CHECK(s.slope_right == Approx(-8.0));
  s = road.at(-10.0);
  CHECK((s.z_left_m == 0.0 && s.z_right_m == 2.0 && s.slope_left == 0.0));
  s = road.at(5.0);
  CHECK((s.z_left_m == 3.0 && s.z_right_m == -2.0 && s.slope_right == 0.0));
  s = road.at(std::nan(""));
  CHECK(std::isfinite(s.z_left_m));
}

TEST_CASE("grid size covers the length; generators reject bad arguments") {
  CHECK(road_sample_count(1000.0, 0.05) == 20001);
  CHECK(road_sample_count(1000.01, 0.05) == 20002);
  CHECK(road_sample_count(0.0, 0.05) == 1);
  CHECK_THROWS_AS(road_sample_count(10.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(road_sample_count(-1.0, 0.1), std::invalid_argument);
  Iso8608Params p;
  CHECK_THROWS_AS(iso8608_harmonic(p, 0.0, 100.0, 0.2, 1), std::invalid_argument);  // aliasing
  p.road_class = 'Z';
  CHECK_THROWS_AS(iso8608_harmonic(p, 0.0, 100.0, 0.05, 1), std::invalid_argument);
}

TEST_CASE("blend_in ramps from zero by a half cosine and leaves the rest") {
  RoadProfile road;
  road.dx_m = 0.5;
  road.x_start_m = -20.0;
  road.z_left_m.assign(41, 1.0);
  road.z_right_m.assign(41, -1.0);
  blend_in(road, 10.0);
  CHECK(road.z_left_m[0] == 0.0);
  CHECK(road.z_right_m[0] == 0.0);
  CHECK(road.z_left_m[10] == Approx(0.5));  // x - x_start = 5 m: half way
  CHECK(road.z_left_m[20] == 1.0);
  CHECK(road.z_right_m[40] == -1.0);
  CHECK(std::is_sorted(road.z_left_m.begin(), road.z_left_m.end()));
  CHECK(road.z_left_m[1] < 0.01);  // zero slope at the start
}

TEST_CASE("tyre envelope averages over the contact length") {
  // A moving average of length L passes a wave of wavelength lambda by sinc(pi L / lambda).
  const double dx_m = 0.01;
  for (const double wavelength_m : {2.0, 5.0}) {
    RoadProfile road;
    road.dx_m = dx_m;
    for (int k = 0; k < 4000; ++k) {
      road.z_left_m.push_back(std::sin(2.0 * kPi * k * dx_m / wavelength_m));
      road.z_right_m.push_back(1.0);
    }
    apply_tyre_envelope(road, 1.0);
    const double u = kPi * 1.0 / wavelength_m;
    const double mid =
        *std::max_element(road.z_left_m.begin() + 1000, road.z_left_m.begin() + 3000);
    CHECK(mid == Approx(std::sin(u) / u).epsilon(0.01));
    CHECK(road.z_right_m[0] == Approx(1.0));
    CHECK(road.z_right_m[2000] == Approx(1.0));
  }
  RoadProfile road = long_slope(0.12, 4.0, 20.0, 0.0, 60.0, 0.05);
  const RoadProfile before = road;
  apply_tyre_envelope(road, 0.0);
  CHECK(road.z_left_m == before.z_left_m);
}

TEST_CASE("resample_profile interpolates irregular samples onto the grid") {
  const std::vector<double> x{1.0, 1.3, 2.0, 4.0};
  std::vector<double> left, right;
  for (const double v : x) {
    left.push_back(0.5 * v);  // linear data is reproduced exactly
    right.push_back(-v);
  }
  const auto road = resample_profile(x, left, right, 0.25);
  CHECK(road.x_start_m == 1.0);
  CHECK(road.z_left_m.size() == 13);
  for (std::size_t k = 0; k < road.z_left_m.size(); ++k) {
    const double xk = 1.0 + 0.25 * static_cast<double>(k);
    CHECK(road.z_left_m[k] == Approx(0.5 * xk));
    CHECK(road.z_right_m[k] == Approx(-xk));
  }
  CHECK_THROWS_AS(resample_profile({0.0, 1.0, 1.0}, {0, 0, 0}, {0, 0, 0}, 0.1),
                  std::invalid_argument);
}

TEST_CASE("road CSV: round trip, and x that does not increase names its row") {
  ScratchDir dir("csv");
  const auto road = iso8608_harmonic(Iso8608Params{}, -15.9, 50.0, 0.05, 5);
  studies::write_road_csv(dir / "road.csv", road);
  const auto back = studies::read_road_csv(dir / "road.csv", 0.05);
  REQUIRE(back.z_left_m.size() == road.z_left_m.size());
  CHECK(back.x_start_m == road.x_start_m);
  for (std::size_t k = 0; k < road.z_left_m.size(); ++k) {
    CHECK(back.z_left_m[k] == Approx(road.z_left_m[k]).epsilon(0).margin(1e-12));
    CHECK(back.z_right_m[k] == Approx(road.z_right_m[k]).epsilon(0).margin(1e-12));
  }

  std::ofstream(dir / "bad.csv")
      << "# measured\nx_m,z_left_m,z_right_m\n0,0,0\n1,0.01,0\n1,0.02,0\n";
  REQUIRE_THROWS_WITH(studies::read_road_csv(dir / "bad.csv", 0.1),
                      Contains("bad.csv: row 5, column x_m") && Contains("strictly increasing") &&
                          Contains("row 4"));
  std::ofstream(dir / "nocol.csv") << "x_m,z_left_m\n0,0\n1,0\n";
  REQUIRE_THROWS_WITH(studies::read_road_csv(dir / "nocol.csv", 0.1),
                      Contains("missing column z_right_m"));
  std::ofstream(dir / "one.csv") << "x_m,z_left_m,z_right_m\n0,0,0\n";
  REQUIRE_THROWS_WITH(studies::read_road_csv(dir / "one.csv", 0.1), Contains("at least 2"));
  REQUIRE_THROWS_WITH(studies::read_road_csv(dir / "road.csv", 0.0), Contains("dx_m"));
}

TEST_CASE("hydroride road writes the profile and rejects bad options with one line") {
  ScratchDir dir("cli");
  const std::string bin = std::string("\"") + HYDRORIDE_BINARY + "\" road";
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  const std::string redirect = " > \"" + out + "\" 2> \"" + err + "\"";
  const std::string road_dir = (dir / "r").string(), csv = (dir / "r" / "road.csv").string();

  REQUIRE(run(bin + " --road-class B --length-m 200 --road-dx-m 0.05 --seed 3 --out \"" + road_dir + "\"" +
              redirect) == 0);
  const std::string summary = read_text(out);
  CHECK_THAT(summary, Contains("class B") && Contains("6.4e-05") && Contains("expected RMS"));
  const auto road = studies::read_road_csv(csv, 0.05);
  CHECK(road.z_left_m.size() == 4001);
  const auto direct = iso8608_harmonic(Iso8608Params{'B'}, 0.0, 200.0, 0.05, 3);
  CHECK(road.z_left_m[1234] == Approx(direct.z_left_m[1234]).epsilon(0).margin(1e-12));

  struct Bad {
    std::string args, expected;
  };
  for (const Bad& bad :
       {Bad{"--road-class Z", "--road-class"}, Bad{"--road-dx-m 0", "--road-dx-m"},
        Bad{"--road-dx-m -0.1", "--road-dx-m"}, Bad{"--length-m 0", "--length-m"},
        Bad{"--road-level middle", "--road-level"}, Bad{"--road-dx-m 0.5", "1 / (2 n_max)"},
        Bad{"--road long_slope --seed 2", "--seed"}, Bad{"--road flat", "--road"}}) {
    INFO(bad.args);
    CHECK(run(bin + " " + bad.args + " --out \"" + road_dir + "\"" + redirect) == 2);
    const std::string message = read_text(err);
    CHECK_THAT(message, Contains("error") && Contains(bad.expected));
    CHECK(std::count(message.begin(), message.end(), '\n') == 1);
  }
}

TEST_CASE("plot_csv.py draws road and strut CSVs") {
  // python3 with matplotlib: the one on PATH, else the system's (scripts/setup.sh
  // installs python3-matplotlib there).
  std::string python;
  for (const char* candidate : {"python3", "/usr/bin/python3"}) {
    if (run(std::string(candidate) + " -c \"import matplotlib, numpy\" > /dev/null 2>&1") == 0) {
      python = candidate;
      break;
    }
  }
  if (python.empty()) {
    WARN("python3 with matplotlib and numpy not found: plot_csv.py not tested");
    return;
  }
  ScratchDir dir("plot");
  const std::string script = std::string(HYDRORIDE_SOURCE_DIR) + "/scripts/plot_csv.py";
  const auto road = iso8608_harmonic(Iso8608Params{}, 0.0, 500.0, 0.05, 1);
  studies::write_road_csv(dir / "road.csv", road);
  std::ofstream(dir / "strut.csv") << "velocity_m_per_s,force_N_opening_0.05,force_N_opening_1\n"
                                      "-1,-2e5,-1e4\n0,0,0\n1,3e5,2e4\n";
  const auto png = [&](const std::string& name) { return (dir / name).string(); };
  const std::string quiet = " > /dev/null 2> \"" + png("err.txt") + "\"";
  const std::string base = python + " \"" + script + "\" ";
  CHECK(run(base + "\"" + png("road.csv") + "\" --out \"" + png("road.png") + "\" --title road" +
            quiet) == 0);
  CHECK(run(base + "\"" + png("road.csv") + "\" --psd --out \"" + png("psd.png") + "\"" + quiet) ==
        0);
  CHECK(run(base + "\"" + png("strut.csv") + "\" --columns force_N_opening_1 --out \"" +
            png("strut.png") + "\"" + quiet) == 0);
  INFO(read_text(png("err.txt")));
  for (const char* name : {"road.png", "psd.png", "strut.png"}) {
    const std::string bytes = read_text(png(name));
    CHECK(bytes.substr(0, 4) == "\x89PNG");
  }
  CHECK(run(base + "\"" + png("strut.csv") + "\" --columns nope --out \"" + png("x.png") + "\"" +
            quiet) != 0);
}
