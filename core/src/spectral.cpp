// Frequency responses and road spectra to RMS (spectral.hpp): the per-frequency
// reference (frequency_response, road_output_psd) and the tabulated integrals over a
// SpectralGrid with the track responses of track_response.hpp, which the analysis runs.
// The damper's statistical linearisation is in equivalent_linear.cpp.
#include "hydroride/spectral.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hydroride/constants.hpp"
#include "hydroride/iso2631.hpp"
#include "hydroride/track_response.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride {

namespace {

using Complex = std::complex<double>;
using ComplexMatrix7 = Eigen::Matrix<Complex, kLinearDof, kLinearDof>;
using ComplexRoad = Eigen::Matrix<Complex, kLinearDof, kCorners>;

}  // namespace

FrequencyResponse frequency_response(const LinearTruck& truck, const LinearSystem& system,
                                     double frequency_Hz) {
  if (!(frequency_Hz > 0.0)) throw std::invalid_argument("frequency_response: f must be > 0");
  const double w = 2.0 * kPi * frequency_Hz;
  const Complex iw(0.0, w);
  // (K + i w C - w^2 M) Q = (K_r + i w C_r) W: Q per unit height at each wheel.
  const ComplexMatrix7 dynamic = system.stiffness.cast<Complex>() + iw * system.damping.cast<Complex>() -
                                 (w * w) * system.mass.cast<Complex>();
  const ComplexRoad input = system.road_stiffness.cast<Complex>() + iw * system.road_damping.cast<Complex>();
  const ComplexRoad q = dynamic.partialPivLu().solve(input);
  const Complex to_acc = -w * w;
  FrequencyResponse r;
  r.frequency_Hz = frequency_Hz;
  r.heave_acc = to_acc * q.row(0);
  r.pitch_acc = to_acc * q.row(1);
  r.roll_acc = to_acc * q.row(2);
  for (int i = 0; i < kCorners; ++i) {
    // A named vector, not `auto`: the cast would refer to the gradient's temporary.
    const Eigen::Matrix<Complex, kLinearDof, 1> g = strut_deflection_gradient(truck, i).cast<Complex>();
    r.travel[i] = g.transpose() * q;
    r.travel_rate[i] = iw * r.travel[i];
    WheelResponse tyre_deflection = -q.row(3 + i);  // w_i - zu_i
    tyre_deflection[i] += 1.0;
    r.tyre_load[i] = (truck.tyre_k_Npm[i] + iw * truck.tyre_c_Nspm[i]) * tyre_deflection;
  }
  for (const auto& p : truck.points) {
    const WheelResponse vertical = r.heave_acc - p.x_m * r.pitch_acc + p.y_m * r.roll_acc;
    r.point_acc.push_back({vertical, -p.h_m * r.roll_acc, p.h_m * r.pitch_acc});
  }
  return r;
}

std::complex<double> pattern_response(const WheelResponse& response,
                                      const std::array<double, kCorners>& weight,
                                      double rear_delay_s, double frequency_Hz) {
  const Complex delay = std::polar(1.0, -2.0 * kPi * frequency_Hz * rear_delay_s);
  Complex sum = 0.0;
  for (int i = 0; i < kCorners; ++i)
    sum += weight[i] * response[i] * (corner_axle(i) == Axle::rear ? delay : Complex(1.0));
  return sum;
}

double road_output_psd(const WheelResponse& response, const RoadSpectrum& road, double wheelbase_m,
                       double speed_mps, double frequency_Hz) {
  const double n = frequency_Hz / speed_mps;
  const double g = road_spectrum_psd_m3(road, n);
  if (g == 0.0) return 0.0;
  const double gamma = road_spectrum_coherence(road, n);
  const double delay_s = wheelbase_m / speed_mps;
  const Complex left = pattern_response(response, {1, 0, 1, 0}, delay_s, frequency_Hz);
  const Complex right = pattern_response(response, {0, 1, 0, 1}, delay_s, frequency_Hz);
  return g / speed_mps *
         (std::norm(left) + std::norm(right) + 2.0 * gamma * std::real(left * std::conj(right)));
}

SpectralRms spectral_rms(const LinearTruck& truck, const LinearSystem& system, const RoadSpectrum& road,
                         double speed_mps, int points_per_decade) {
  if (!(speed_mps > 0.0)) throw std::invalid_argument("spectral_rms: the speed must be > 0");
  if (points_per_decade < 1) throw std::invalid_argument("spectral_rms: points_per_decade must be >= 1");
  return spectral_rms(truck, system, spectral_grid(road, speed_mps, truck.wheelbase_m, points_per_decade));
}

namespace {

// What one grid point adds to an output's mean square, from its two track responses.
double track_power(double weight, double coherence, Complex left, Complex right) {
  return weight * (std::norm(left) + std::norm(right) + 2.0 * coherence * std::real(left * std::conj(right)));
}

// Strut i's compression d_i = zu_i - z + x_i theta - y_i phi (strut_deflection_gradient).
Complex strut_travel(const LinearTruck& truck, const TrackVector& q, int i) {
  return q[3 + i] - q[0] + truck.x_m[i] * q[1] - truck.y_m[i] * q[2];
}

TrackResponder responder(const LinearSystem& system, const SpectralGrid& grid) {
  return TrackResponder(system, grid.frequency_Hz.front(), grid.frequency_Hz.back());
}

}  // namespace

SpectralRms spectral_rms(const LinearTruck& truck, const LinearSystem& system, const SpectralGrid& grid) {
  const TrackResponder tracks = responder(system, grid);
  const std::size_t points = truck.points.size();
  double heave = 0, pitch = 0, roll = 0, wk = 0;
  std::array<double, kCorners> travel{}, rate{}, tyre{};
  std::vector<std::array<double, 4>> point_sums(points, {0, 0, 0, 0});
  for (std::size_t k = 0; k < grid.frequency_Hz.size(); ++k) {
    const double weight = grid.weight_m2[k];
    if (weight == 0.0) continue;
    const double f = grid.frequency_Hz[k], gamma = grid.coherence[k];
    const Complex delay = grid.rear_delay[k];
    const TrackResponse r = tracks.at(f, delay);
    const double w = 2.0 * kPi * f;
    const Complex iw(0.0, w);
    auto power = [&](Complex left, Complex right) { return track_power(weight, gamma, left, right); };
    const Complex heave_l = -w * w * r.left[0], heave_r = -w * w * r.right[0];
    const Complex pitch_l = -w * w * r.left[1], pitch_r = -w * w * r.right[1];
    const Complex roll_l = -w * w * r.left[2], roll_r = -w * w * r.right[2];
    const double wk2 = wk_magnitude(f) * wk_magnitude(f);
    const double heave_power = power(heave_l, heave_r);
    heave += heave_power;
    wk += wk2 * heave_power;
    pitch += power(pitch_l, pitch_r);
    roll += power(roll_l, roll_r);
    for (int i = 0; i < kCorners; ++i) {
      const Complex d_l = strut_travel(truck, r.left, i), d_r = strut_travel(truck, r.right, i);
      travel[i] += power(d_l, d_r);
      rate[i] += power(iw * d_l, iw * d_r);
      // Tyre deflection w_i - zu_i: the road under wheel i is the track's own input.
      const bool left_wheel = i == front_left || i == rear_left;
      const Complex road = corner_axle(i) == Axle::rear ? delay : Complex(1.0);
      const Complex tyre_l = (left_wheel ? road : Complex(0.0)) - r.left[3 + i];
      const Complex tyre_r = (left_wheel ? Complex(0.0) : road) - r.right[3 + i];
      const Complex tyre_law = truck.tyre_k_Npm[i] + iw * truck.tyre_c_Nspm[i];
      tyre[i] += power(tyre_law * tyre_l, tyre_law * tyre_r);
    }
    for (std::size_t p = 0; p < points; ++p) {
      const auto& at = truck.points[p];
      const double vertical = power(heave_l - at.x_m * pitch_l + at.y_m * roll_l,
                                    heave_r - at.x_m * pitch_r + at.y_m * roll_r);
      point_sums[p][0] += wk2 * vertical;
      point_sums[p][1] += vertical;
      point_sums[p][2] += power(-at.h_m * roll_l, -at.h_m * roll_r);
      point_sums[p][3] += power(at.h_m * pitch_l, at.h_m * pitch_r);
    }
  }
  SpectralRms out;
  out.heave_acc_mps2 = std::sqrt(heave);
  out.pitch_acc_radps2 = std::sqrt(pitch);
  out.roll_acc_radps2 = std::sqrt(roll);
  out.wk_heave_acc_mps2 = std::sqrt(wk);
  for (int i = 0; i < kCorners; ++i) {
    out.travel_m[i] = std::sqrt(travel[i]);
    out.travel_rate_mps[i] = std::sqrt(rate[i]);
    out.tyre_load_ratio[i] = std::sqrt(tyre[i]) / truck.tyre_static_N[i];
  }
  for (const auto& s : point_sums)
    out.points.push_back({std::sqrt(s[0]), std::sqrt(s[1]), std::sqrt(s[2]), std::sqrt(s[3])});
  return out;
}

std::array<double, kCorners> strut_velocity_rms(const LinearTruck& truck, const LinearSystem& system,
                                                const SpectralGrid& grid) {
  // The strut compressions alone: a third fewer products per frequency than all of q.
  OutputRows compressions(kCorners, kLinearDof);
  for (int i = 0; i < kCorners; ++i) compressions.row(i) = strut_deflection_gradient(truck, i).transpose();
  const TrackResponder tracks(system, grid.frequency_Hz.front(), grid.frequency_Hz.back(), compressions);
  std::array<double, kCorners> rate{};
  for (std::size_t k = 0; k < grid.frequency_Hz.size(); ++k) {
    const double weight = grid.weight_m2[k];
    if (weight == 0.0) continue;
    const double f = grid.frequency_Hz[k];
    const TrackResponse r = tracks.at(f, grid.rear_delay[k]);
    const Complex iw(0.0, 2.0 * kPi * f);
    for (int i = 0; i < kCorners; ++i) rate[i] += track_power(weight, grid.coherence[k], iw * r.left[i], iw * r.right[i]);
  }
  for (double& r : rate) r = std::sqrt(r);
  return rate;
}

std::vector<std::pair<std::string, double>> spectral_metrics(const LinearTruck& truck,
                                                             const SpectralRms& rms) {
  const double values[kSpectralMetricKeys.size()] = {
      rms.heave_acc_mps2,
      rms.pitch_acc_radps2,
      rms.roll_acc_radps2,
      rms.wk_heave_acc_mps2,
      *std::max_element(rms.travel_m.begin(), rms.travel_m.end()),
      *std::max_element(rms.tyre_load_ratio.begin(), rms.tyre_load_ratio.end()),
  };
  std::vector<std::pair<std::string, double>> m;
  for (std::size_t k = 0; k < kSpectralMetricKeys.size(); ++k) m.emplace_back(kSpectralMetricKeys[k], values[k]);
  for (std::size_t p = 0; p < truck.points.size(); ++p) {
    const auto& v = rms.points[p];
    const double values[4] = {v.wk_vertical_mps2, v.vertical_mps2, v.lateral_mps2, v.longitudinal_mps2};
    for (std::size_t k = 0; k < kPointMetricSuffixes.size(); ++k)
      m.emplace_back(truck.points[p].name + "_" + kPointMetricSuffixes[k], values[k]);
  }
  return m;
}

std::vector<std::string> spectral_metric_names(const Candidate& candidate) {
  std::vector<std::string> names(kSpectralMetricKeys.begin(), kSpectralMetricKeys.end());
  for (const auto& point : candidate.truck.points) {
    for (const char* suffix : kPointMetricSuffixes) names.push_back(point.name + "_" + suffix);
  }
  return names;
}

}  // namespace hydroride
