// The spectral analysis as it runs (the road's tabulated grid, both tracks' responses by
// modal superposition, the struts' velocities alone inside an Anderson-accelerated
// damper iteration) against the path it replaced, kept here as the oracle: spectral.hpp's
// per-frequency frequency_response and road_output_psd summed by the trapezoid rule in
// ln f, inside the damped geometric-mean fixed point run to 1e-10. On the reference truck,
// passive (statistical dampers) and compensated skyhook (ideal active), loaded and empty:
// every metric to 1e-6 relative, the dampers to 1e-6 (measured: 4e-8 at most, the old
// iteration's own tolerance), and on one fixed system every integral to 1e-10.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "hydroride/constants.hpp"
#include "hydroride/iso2631.hpp"
#include "hydroride/spectral.hpp"
#include "hydroride/spectral_grid.hpp"
#include "hydroride/track_response.hpp"
#include "linear_fixtures.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;

namespace {

// The old spectral_rms: every output's PSD at every frequency of the log grid.
SpectralRms oracle_rms(const LinearTruck& truck, const LinearSystem& system, const RoadSpectrum& road,
                       double speed_mps) {
  const auto band = road_spectrum_band(road);
  const double f_lo = speed_mps * band[0], f_hi = speed_mps * band[1];
  const int intervals = std::max(2, static_cast<int>(std::ceil(std::log10(f_hi / f_lo) * kSpectralPointsPerDecade)));
  const double step = std::log(f_hi / f_lo) / intervals;
  double heave = 0, pitch = 0, roll = 0, wk = 0;
  std::array<double, kCorners> travel{}, rate{}, tyre{};
  std::vector<std::array<double, 4>> points(truck.points.size(), {0, 0, 0, 0});
  for (int k = 0; k <= intervals; ++k) {
    const double f = k == intervals ? f_hi : f_lo * std::exp(step * k);
    const double weight = f * step * (k == 0 || k == intervals ? 0.5 : 1.0);
    const FrequencyResponse r = frequency_response(truck, system, f);
    auto psd = [&](const WheelResponse& h) { return weight * road_output_psd(h, road, truck.wheelbase_m, speed_mps, f); };
    const double wk2 = wk_magnitude(f) * wk_magnitude(f);
    heave += psd(r.heave_acc);
    wk += wk2 * psd(r.heave_acc);
    pitch += psd(r.pitch_acc);
    roll += psd(r.roll_acc);
    for (int i = 0; i < kCorners; ++i) {
      travel[i] += psd(r.travel[i]);
      rate[i] += psd(r.travel_rate[i]);
      tyre[i] += psd(r.tyre_load[i]);
    }
    for (std::size_t p = 0; p < points.size(); ++p) {
      points[p][0] += wk2 * psd(r.point_acc[p][0]);
      points[p][1] += psd(r.point_acc[p][0]);
      points[p][2] += psd(r.point_acc[p][1]);
      points[p][3] += psd(r.point_acc[p][2]);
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
  for (const auto& s : points) out.points.push_back({std::sqrt(s[0]), std::sqrt(s[1]), std::sqrt(s[2]), std::sqrt(s[3])});
  return out;
}

// The old fixed point: c to the geometric mean of c and c_eq(sigma_v(c)), here to 1e-10.
struct OracleSystem {
  std::array<double, kCorners> damper_Nspm{};
  SpectralRms rms;
};
OracleSystem oracle_equivalent(const LinearTruck& truck, const RoadSpectrum& road, double speed_mps) {
  OracleSystem o;
  bool any = false;
  for (int i = 0; i < kCorners; ++i) {
    if (truck.damper[i] == DamperLinearisation::linear) o.damper_Nspm[i] = truck.linear_c_Nspm[i];
    if (truck.damper[i] != DamperLinearisation::statistical) continue;
    any = true;
    o.damper_Nspm[i] = statistical_damping_Nspm(truck.struts[i], truck.valve_opening[i], 0.1);
  }
  o.rms = oracle_rms(truck, assemble_linear_system(truck, o.damper_Nspm), road, speed_mps);
  for (int iteration = 0; any && iteration < 200; ++iteration) {
    double change = 0.0;
    for (int i = 0; i < kCorners; ++i) {
      if (truck.damper[i] != DamperLinearisation::statistical) continue;
      const double wanted = statistical_damping_Nspm(truck.struts[i], truck.valve_opening[i], o.rms.travel_rate_mps[i]);
      change = std::max(change, std::abs(wanted - o.damper_Nspm[i]) / o.damper_Nspm[i]);
      o.damper_Nspm[i] = std::sqrt(o.damper_Nspm[i] * wanted);
    }
    o.rms = oracle_rms(truck, assemble_linear_system(truck, o.damper_Nspm), road, speed_mps);
    if (change <= 1e-10) break;
  }
  return o;
}

RoadSpectrum class_c_road() {
  RoadSpectrum road;
  road.params.road_class = 'C';
  road.params.coherence_k = 0.5;
  return road;
}

// The reference truck with a cab, so the body-point metrics are compared too.
Candidate reference_candidate(ControlLaw law) {
  TruckParams truck = fixtures::reference_truck();
  truck.points = {{"cab", 0.5, 1.6, 5.0}};
  ControllerParams controller = fixtures::controller(law);
  controller.passive_opening = 0.5;
  controller.c_sky_front_Nspm = 3.0e5;
  controller.c_sky_rear_Nspm = 6.0e5;
  controller.k_pitch = 1.0;
  controller.k_roll = 1.0;
  return {truck, controller};
}

}  // namespace

TEST_CASE("the fast spectral path gives the per-frequency path's answers on the reference truck") {
  const RoadSpectrum road = class_c_road();
  const double speed = 50.0 / 3.6;
  for (const ControlLaw law : {ControlLaw::passive, ControlLaw::compensated_skyhook}) {
    for (const char* load : {"loaded", "empty"}) {
      INFO(control_law_name(law) << ", " << load);
      const LinearTruck truck = linear_truck(reference_candidate(law), load);
      REQUIRE(truck.feasible);
      const EquivalentLinearSystem fast = equivalent_linear_system(truck, road, speed);
      REQUIRE(fast.converged);
      const OracleSystem slow = oracle_equivalent(truck, road, speed);
      if (law == ControlLaw::passive) CHECK(fast.iterations <= 6);  // the old iteration took 10
      for (int i = 0; i < kCorners; ++i) CHECK(fast.damper_Nspm[i] == Approx(slow.damper_Nspm[i]).epsilon(1e-6));
      const auto a = spectral_metrics(truck, fast.rms), b = spectral_metrics(truck, slow.rms);
      REQUIRE(a.size() == b.size());
      REQUIRE(a.size() == kSpectralMetricKeys.size() + 4);
      for (std::size_t k = 0; k < a.size(); ++k) {
        INFO(a[k].first);
        CHECK(a[k].first == b[k].first);
        // The margin is for the compensated skyhook's roll, which cancels: 1e-17 by the direct
        // solve, 1e-12 by the modal sum (rad/s^2 and m/s^2; the figures that do not cancel
        // are 1e-2 and up).
        INFO(a[k].second << " against " << b[k].second);
        CHECK(a[k].second == Approx(b[k].second).epsilon(1e-6).margin(1e-9));
      }
      for (int i = 0; i < kCorners; ++i) {
        CHECK(fast.rms.travel_rate_mps[i] == Approx(slow.rms.travel_rate_mps[i]).epsilon(1e-6));
        CHECK(fast.rms.tyre_load_ratio[i] == Approx(slow.rms.tyre_load_ratio[i]).epsilon(1e-6));
      }
    }
  }
}

TEST_CASE("on one linear system the tabulated integrals equal the per-frequency quadrature to rounding") {
  const LinearTruck truck = linear_truck(reference_candidate(ControlLaw::passive), "loaded");
  const LinearSystem system = assemble_linear_system(truck, {2.7e5, 2.7e5, 2.9e5, 2.9e5});
  RoadSpectrum noise = class_c_road();
  noise.filtered_noise = true;
  noise.params.noise_track_correlation = 0.3;
  for (const RoadSpectrum& road : {class_c_road(), noise}) {
    const double speed = 50.0 / 3.6;
    const SpectralGrid grid = spectral_grid(road, speed, truck.wheelbase_m, kSpectralPointsPerDecade);
    const SpectralRms fast = spectral_rms(truck, system, grid), slow = oracle_rms(truck, system, road, speed);
    CHECK(fast.heave_acc_mps2 == Approx(slow.heave_acc_mps2).epsilon(1e-10));
    CHECK(fast.pitch_acc_radps2 == Approx(slow.pitch_acc_radps2).epsilon(1e-10));
    CHECK(fast.roll_acc_radps2 == Approx(slow.roll_acc_radps2).epsilon(1e-10));
    CHECK(fast.wk_heave_acc_mps2 == Approx(slow.wk_heave_acc_mps2).epsilon(1e-10));
    CHECK(fast.points.at(0).lateral_mps2 == Approx(slow.points.at(0).lateral_mps2).epsilon(1e-10));
    const auto velocities = strut_velocity_rms(truck, system, grid);
    for (int i = 0; i < kCorners; ++i) {
      CHECK(fast.travel_m[i] == Approx(slow.travel_m[i]).epsilon(1e-10));
      CHECK(fast.tyre_load_ratio[i] == Approx(slow.tyre_load_ratio[i]).epsilon(1e-10));
      // The iteration's own pass (the compressions alone) is spectral_rms's figure.
      CHECK(velocities[i] == Approx(fast.travel_rate_mps[i]).epsilon(1e-12));
    }
  }
}

TEST_CASE("modal superposition answers for the reference truck and agrees with the direct solve") {
  for (const ControlLaw law : {ControlLaw::passive, ControlLaw::skyhook, ControlLaw::compensated_skyhook}) {
    INFO(control_law_name(law));
    const LinearTruck truck = linear_truck(reference_candidate(law), "loaded");
    const LinearSystem system = assemble_linear_system(truck, {2.7e5, 2.7e5, 2.9e5, 2.9e5});
    const TrackResponder responder(system, 0.01, 100.0);
    CHECK(responder.modal());  // the fast form is the one in use, not the fallback
    for (const double f : {0.013, 0.4, 1.1, 2.7, 9.0, 31.0, 95.0}) {
      const std::complex<double> delay = std::polar(1.0, -2.0 * kPi * f * 0.37);
      const TrackResponse a = responder.at(f, delay), b = responder.direct(f, delay);
      const double scale = std::max(b.left.cwiseAbs().maxCoeff(), b.right.cwiseAbs().maxCoeff());
      CHECK((a.left - b.left).cwiseAbs().maxCoeff() <= 1e-9 * scale);
      CHECK((a.right - b.right).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    }
  }
  // Four identical quarter cars: equal modes, whichever form it picks it answers right.
  const LinearTruck quarter = linear_truck({fixtures::quarter_car_truck(), fixtures::controller(ControlLaw::passive)}, "loaded");
  const LinearSystem system = assemble_linear_system(quarter, quarter.linear_c_Nspm);
  const TrackResponder responder(system, 0.1, 50.0);
  for (const double f : {0.3, 1.2, 11.3}) {
    const TrackResponse a = responder.at(f, 1.0), b = responder.direct(f, 1.0);
    CHECK((a.left - b.left).cwiseAbs().maxCoeff() <= 1e-9 * b.left.cwiseAbs().maxCoeff());
  }
}
