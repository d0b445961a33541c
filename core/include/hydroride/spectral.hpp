// Frequency responses of the linear truck (linear_model.hpp), the RMS responses to a
// two-track ISO 8608 road from its spectrum alone (docs/model.md 13: no time simulation, no
// seed), and the statistical linearisation of the orifice damper iterated with them.
//
// Road to wheels: both axles run in the same two tracks; the rear wheels see what the
// front wheels saw L / u earlier. For an output with responses H_FL..H_RR per unit road
// height at each wheel, the tracks' combined responses are H_left = H_FL + H_RL e^(-i w L/u)
// and H_right = H_FR + H_RR e^(-i w L/u), and at f = u n
//   S_y(f) = G_d(n) / u * (|H_left|^2 + |H_right|^2 + 2 gamma(n) Re(H_left conj(H_right))),
// the one-sided PSD, which is docs/model.md 13's double sum written per track.
// RMS^2 = integral of S_y over f, by the trapezoid rule in log f over the road's band.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include "hydroride/linear_model.hpp"
#include "hydroride/road.hpp"
#include "hydroride/spectral_grid.hpp"

namespace hydroride {

// One output's response to a unit road height at each wheel (FL, FR, RL, RR).
using WheelResponse = Eigen::Matrix<std::complex<double>, 1, kCorners>;

// Every output of the analysis at one frequency, per metre of road height at each wheel.
struct FrequencyResponse {
  double frequency_Hz = 0;
  WheelResponse heave_acc, pitch_acc, roll_acc;  // (m/s^2)/m, (rad/s^2)/m
  std::array<WheelResponse, kCorners> travel;       // strut compression d_i, m/m
  std::array<WheelResponse, kCorners> travel_rate;  // d_i', (m/s)/m
  std::array<WheelResponse, kCorners> tyre_load;    // dF_tyre,i, N/m
  // Per body point: vertical, lateral (-h phi''), longitudinal (h theta'') acceleration.
  std::vector<std::array<WheelResponse, 3>> point_acc;
};
// Throws std::invalid_argument unless f > 0.
FrequencyResponse frequency_response(const LinearTruck& truck, const LinearSystem& system,
                                     double frequency_Hz);

// The response to a pattern of wheel inputs: sum_i weight_i H_i e^(-i w tau_i), with the
// rear wheels delayed by `rear_delay_s` (L / u for a road; 0 for a shaker rig).
std::complex<double> pattern_response(const WheelResponse& response,
                                      const std::array<double, kCorners>& weight,
                                      double rear_delay_s, double frequency_Hz);

// One-sided PSD of an output at f on the road at speed u (see the top of the file).
double road_output_psd(const WheelResponse& response, const RoadSpectrum& road,
                       double wheelbase_m, double speed_mps, double frequency_Hz);

struct SpectralRms {
  double heave_acc_mps2 = 0, pitch_acc_radps2 = 0, roll_acc_radps2 = 0;
  double wk_heave_acc_mps2 = 0;  // ISO 2631-1 Wk-weighted (wk_magnitude of iso2631.hpp)
  std::array<double, kCorners> travel_m{}, travel_rate_mps{}, tyre_load_ratio{};
  struct Point {
    double wk_vertical_mps2 = 0, vertical_mps2 = 0, lateral_mps2 = 0, longitudinal_mps2 = 0;
  };
  std::vector<Point> points;
};

// Log-spaced frequency grid for the RMS integrals (points per decade of the road band).
inline constexpr int kSpectralPointsPerDecade = 400;

// RMS responses on the road at speed u > 0 (throws std::invalid_argument otherwise).
// frequency_response and road_output_psd above are the quadrature's definition, one
// frequency at a time; the integrals run on the road's tabulated grid (spectral_grid.hpp)
// with both tracks' responses from track_response.hpp (modal superposition where it
// checks out against the direct solve), which gives the same sums to rounding.
// Cost: about 1 us per grid point on the reference truck (some 1200 points at 50 km/h on
// a harmonic ISO 8608 road) after one eigendecomposition.
SpectralRms spectral_rms(const LinearTruck& truck, const LinearSystem& system,
                         const RoadSpectrum& road, double speed_mps,
                         int points_per_decade = kSpectralPointsPerDecade);
// The same on a grid built for this truck's wheelbase.
SpectralRms spectral_rms(const LinearTruck& truck, const LinearSystem& system, const SpectralGrid& grid);
// Only the struts' stroke velocity RMS (SpectralRms::travel_rate_mps): what each pass of
// the damper iteration needs, at a fraction of spectral_rms's cost.
std::array<double, kCorners> strut_velocity_rms(const LinearTruck& truck, const LinearSystem& system,
                                                const SpectralGrid& grid);

// The spectral RMS under the simulator's metric keys (metrics.hpp): the body
// accelerations, the Wk-weighted heave, the worst strut's travel and the worst wheel's
// dynamic tyre load ratio, then each body point's four metrics.
std::vector<std::pair<std::string, double>> spectral_metrics(const LinearTruck& truck,
                                                             const SpectralRms& rms);

// The body's metrics that have a spectral form, in spectral_metrics' order (each point's
// four follow them); every other metric of metrics.hpp (peaks, stop hits, stroke use,
// energy, frame loads) has none.
inline constexpr std::array<const char*, 6> kSpectralMetricKeys = {
    "rms_heave_acc_mps2", "rms_pitch_acc_radps2", "rms_roll_acc_radps2",
    "iso2631_wk_rms_mps2", "rms_travel_m", "rms_dyn_tyre_load_ratio"};
// The keys spectral_metrics gives for the candidate's truck (its body points included).
std::vector<std::string> spectral_metric_names(const Candidate& candidate);

// Statistical (Gaussian) linearisation of the strut's damper at a fixed valve opening:
// c_eq = E[F(v) v] / E[v^2] for v ~ N(0, sigma^2), by quadrature of the strut's own force
// law (orifices, check valves, relief cap, laminar and friction terms). For the pure
// square law F = k_c v|v| (compression), k_r v|v| (rebound) it is
// sqrt(2/pi) (k_c + k_r) sigma (docs/model.md 13).
double statistical_damping_Nspm(const StrutModel& strut, double opening, double sigma_v_mps);

// The linear system whose statistical dampers agree with the velocities they produce.
struct EquivalentLinearSystem {
  LinearSystem system;
  SpectralRms rms;                               // of `system` on the road
  std::array<double, kCorners> damper_Nspm{};    // c per strut (0 for ideal_active)
  int iterations = 0;                            // 0: nothing to iterate
  double last_change = 0;                        // max relative change of c_eq, last step
  bool converged = true;
};
inline constexpr double kLinearisationTolerance = 1e-6;  // relative, every c_eq
// Fixed point c = c_eq(sigma_v(c)), from c_eq at sigma_v = 0.1 m/s, by Anderson-accelerated
// steps in ln c (the plain step overshoots: c_eq grows as sigma_v, which falls roughly as
// c^-1/2), until no c_eq(sigma_v(c)) differs from its c by more than `tolerance`
// (relative); c then takes one more step, and `rms` is of that system. Each pass computes
// the struts' velocities only (strut_velocity_rms), first on a coarse grid (100 points per
// decade) to a start, then on the full grid, which alone decides convergence; every
// output once, on the full grid, for the last system. The reference truck's orifice
// dampers take 3 coarse passes and 1 full one (the old damped iteration took 10 full
// passes of every output); `iterations` counts both kinds.
EquivalentLinearSystem equivalent_linear_system(const LinearTruck& truck, const RoadSpectrum& road,
                                                double speed_mps,
                                                double tolerance = kLinearisationTolerance,
                                                int max_iterations = 200);

}  // namespace hydroride
