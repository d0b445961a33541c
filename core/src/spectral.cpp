// Frequency responses, road spectra to RMS, and the damper's statistical linearisation
// (spectral.hpp).
#include "hydroride/spectral.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hydroride/constants.hpp"
#include "hydroride/iso2631.hpp"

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
  const auto band = road_spectrum_band(road);
  const double f_lo = speed_mps * band[0], f_hi = speed_mps * band[1];
  const double decades = std::log10(f_hi / f_lo);
  const int intervals = std::max(2, static_cast<int>(std::ceil(decades * points_per_decade)));
  const double step = std::log(f_hi / f_lo) / intervals;

  const std::size_t points = truck.points.size();
  double heave = 0, pitch = 0, roll = 0, wk = 0;
  std::array<double, kCorners> travel{}, rate{}, tyre{};
  std::vector<std::array<double, 4>> point_sums(points, {0, 0, 0, 0});
  for (int k = 0; k <= intervals; ++k) {
    // Trapezoid in ln f: integral of S df = integral of S f d(ln f).
    const double f = k == intervals ? f_hi : f_lo * std::exp(step * k);
    const double weight = f * step * (k == 0 || k == intervals ? 0.5 : 1.0);
    const FrequencyResponse r = frequency_response(truck, system, f);
    auto psd = [&](const WheelResponse& h) {
      return weight * road_output_psd(h, road, truck.wheelbase_m, speed_mps, f);
    };
    const double wk2 = wk_magnitude(f) * wk_magnitude(f);
    const double heave_psd = psd(r.heave_acc);
    heave += heave_psd;
    wk += wk2 * heave_psd;
    pitch += psd(r.pitch_acc);
    roll += psd(r.roll_acc);
    for (int i = 0; i < kCorners; ++i) {
      travel[i] += psd(r.travel[i]);
      rate[i] += psd(r.travel_rate[i]);
      tyre[i] += psd(r.tyre_load[i]);
    }
    for (std::size_t p = 0; p < points; ++p) {
      const double vertical = psd(r.point_acc[p][0]);
      point_sums[p][0] += wk2 * vertical;
      point_sums[p][1] += vertical;
      point_sums[p][2] += psd(r.point_acc[p][1]);
      point_sums[p][3] += psd(r.point_acc[p][2]);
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

double statistical_damping_Nspm(const StrutModel& strut, double opening, double sigma_v_mps) {
  if (!(sigma_v_mps > 0.0)) throw std::invalid_argument("statistical_damping_Nspm: sigma must be > 0");
  // E[F v] = integral of F(v) v phi(v) dv by Simpson's rule on each side of v = 0 (where
  // the check valves switch), out to 10 sigma (the rest is below e^-50).
  constexpr int kIntervals = 2000;  // per side, even
  const double h = 10.0 * sigma_v_mps / kIntervals;
  const double norm = 1.0 / (sigma_v_mps * std::sqrt(2.0 * kPi));
  double sum = 0.0;
  for (const double side : {1.0, -1.0}) {
    for (int k = 0; k <= kIntervals; ++k) {
      const double v = side * k * h;
      const double simpson = (k == 0 || k == kIntervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      const double density = norm * std::exp(-0.5 * (v / sigma_v_mps) * (v / sigma_v_mps));
      sum += simpson * strut.damper_force_N(v, opening) * v * density;
    }
  }
  const double expectation = sum * h / 3.0;
  return expectation / (sigma_v_mps * sigma_v_mps);
}

EquivalentLinearSystem equivalent_linear_system(const LinearTruck& truck, const RoadSpectrum& road,
                                                double speed_mps, double tolerance,
                                                int max_iterations) {
  EquivalentLinearSystem e;
  bool any_statistical = false;
  for (int i = 0; i < kCorners; ++i) {
    switch (truck.damper[i]) {
      case DamperLinearisation::linear: e.damper_Nspm[i] = truck.linear_c_Nspm[i]; break;
      case DamperLinearisation::ideal_active: e.damper_Nspm[i] = 0.0; break;
      case DamperLinearisation::statistical:
        any_statistical = true;
        e.damper_Nspm[i] = statistical_damping_Nspm(truck.struts[i], truck.valve_opening[i], 0.1);
        break;
    }
  }
  e.system = assemble_linear_system(truck, e.damper_Nspm);
  e.rms = spectral_rms(truck, e.system, road, speed_mps);
  if (!any_statistical) return e;
  e.converged = false;
  while (e.iterations < max_iterations) {
    ++e.iterations;
    double change = 0.0;
    for (int i = 0; i < kCorners; ++i) {
      if (truck.damper[i] != DamperLinearisation::statistical) continue;
      const double sigma = std::max(e.rms.travel_rate_mps[i], 1e-9);
      const double wanted = statistical_damping_Nspm(truck.struts[i], truck.valve_opening[i], sigma);
      change = std::max(change, std::abs(wanted - e.damper_Nspm[i]) / e.damper_Nspm[i]);
      e.damper_Nspm[i] = std::sqrt(e.damper_Nspm[i] * wanted);
    }
    e.last_change = change;
    e.system = assemble_linear_system(truck, e.damper_Nspm);
    e.rms = spectral_rms(truck, e.system, road, speed_mps);
    if (change <= tolerance) {
      e.converged = true;
      break;
    }
  }
  return e;
}

}  // namespace hydroride
