// The spectral path (spectral.hpp) against closed forms: docs/model.md 10's quarter car on a
// white-velocity road (RMS body acceleration 1.372 m/s^2, travel 12.00 mm, tyre
// deflection 4.431 mm; 1.365, 11.84, 4.424 with the n00 filter) to 0.5%, the quarter
// car's transmissibility, the wheelbase delay, and the damper iteration's fixed point.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>

#include "hydroride/constants.hpp"
#include "hydroride/spectral.hpp"
#include "linear_fixtures.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;
using namespace fixtures;

namespace {

struct QuarterCarRms {
  double body_acc_mps2, travel_m, tyre_deflection_m;
};

QuarterCarRms quarter_car_spectral(const RoadSpectrum& road) {
  const TruckParams truck = quarter_car_truck();
  const LinearTruck lin = linear_truck({truck, controller(ControlLaw::passive)}, "loaded");
  REQUIRE(lin.feasible);
  const EquivalentLinearSystem e = equivalent_linear_system(lin, road, kQcSpeed_mps);
  CHECK(e.iterations == 0);  // linear struts: nothing to iterate
  // The body point over the front-left corner is the quarter car's sprung mass.
  const double tyre_static_N = (kQcSprung_kg + kQcUnsprung_kg) * kGravity_mps2;
  return {e.rms.points.at(0).vertical_mps2, e.rms.travel_m[front_left],
          e.rms.tyre_load_ratio[front_left] * tyre_static_N / kQcTyre_Npm};
}

}  // namespace

TEST_CASE("spectral RMS of the quarter car matches docs/model.md 10's closed forms to 0.5%") {
  RoadSpectrum road;
  road.params.road_class = 'C';
  road.params.coherence_k = 0.0;  // the same profile on both tracks
  SECTION("G_d(n0) (n/n0)^-2, band limits out of reach: white road velocity") {
    road.params.n_min_cycles_per_m = 1e-4;
    road.params.n_max_cycles_per_m = 1e3;
    const QuarterCarRms r = quarter_car_spectral(road);
    CHECK(r.body_acc_mps2 == Approx(1.372).epsilon(0.005));
    CHECK(r.travel_m == Approx(12.00e-3).epsilon(0.005));
    CHECK(r.tyre_deflection_m == Approx(4.431e-3).epsilon(0.005));
    // and to the closed forms' own digits, which the band limits barely touch
    const double q = 2 * kPi * kPi * 0.01 * iso8608_gd_n0_m3('C', RoadLevel::mean) * kQcSpeed_mps;
    const double ms = kQcSprung_kg, mu = kQcUnsprung_kg, ks = kQcSpring_Npm, cs = kQcDamper_Nspm,
                 kt = kQcTyre_Npm, m = ms + mu;
    CHECK(r.body_acc_mps2 == Approx(std::sqrt(q * (kt * cs * cs + ks * ks * m) / (2 * cs * ms * ms))).epsilon(1e-3));
    CHECK(r.travel_m == Approx(std::sqrt(q * m / (2 * cs))).epsilon(1e-3));
  }
  SECTION("the n00 = 0.011 cycles/m filtered noise") {
    road.filtered_noise = true;
    road.dx_m = 1e-3;  // Nyquist 500 cycles/m, 10 kHz at 20 m/s
    road.params.noise_track_correlation = 1.0;
    const QuarterCarRms r = quarter_car_spectral(road);
    CHECK(r.body_acc_mps2 == Approx(1.365).epsilon(0.005));
    CHECK(r.travel_m == Approx(11.84e-3).epsilon(0.005));
    CHECK(r.tyre_deflection_m == Approx(4.424e-3).epsilon(0.005));
  }
}

TEST_CASE("frequency responses: the quarter car's transmissibility and the wheelbase delay") {
  const TruckParams truck = quarter_car_truck();
  const LinearTruck lin = linear_truck({truck, controller(ControlLaw::passive)}, "loaded");
  const LinearSystem s = assemble_linear_system(lin, lin.linear_c_Nspm);
  const double ms = kQcSprung_kg, mu = kQcUnsprung_kg, ks = kQcSpring_Npm, cs = kQcDamper_Nspm,
               kt = kQcTyre_Npm;
  for (const double f : {0.3, 1.2, 4.0, 11.3, 30.0}) {
    INFO("f = " << f << " Hz");
    const double w = 2 * kPi * f;
    const std::complex<double> spring(ks, w * cs);
    const std::complex<double> det = (spring - w * w * ms) * (spring + kt - w * w * mu) - spring * spring;
    const std::complex<double> body = kt * spring / det;       // zs / w
    const std::complex<double> wheel = kt * (spring - w * w * ms) / det;  // zu / w
    // Both front wheels together (the body cannot warp, so one wheel alone is no quarter car).
    const FrequencyResponse r = frequency_response(lin, s, f);
    const std::array<double, kCorners> front = {1, 1, 0, 0};
    const std::complex<double> acc = pattern_response(r.point_acc.at(0)[0], front, 0.0, f);
    CHECK(std::abs(acc - (-w * w * body)) < 1e-9 * std::abs(w * w * body));
    const std::complex<double> travel = pattern_response(r.travel[front_left], front, 0.0, f);
    CHECK(std::abs(travel - (wheel - body)) < 1e-9 * std::abs(wheel - body));
    const std::complex<double> tyre = pattern_response(r.tyre_load[front_left], front, 0.0, f);
    CHECK(std::abs(tyre - kt * (1.0 - wheel)) < 1e-9 * std::abs(kt * (1.0 - wheel)));
    // I_yy = m a b: the rear axle does not feel the front one.
    CHECK(std::abs(pattern_response(r.travel[rear_left], front, 0.0, f)) < 1e-9 * std::abs(wheel - body));
  }
  // In phase on all four wheels, the rear L / u behind: the heave is the mean of the axles'
  // bounce, |H| |cos(w L / 2u)|, which vanishes where the wheelbase is half a wavelength.
  const double delay_s = truck.wheelbase_m / kQcSpeed_mps;
  const double f_null = 1.0 / (2.0 * delay_s);
  for (const double f : {0.7 * f_null, f_null, 1.6 * f_null}) {
    const FrequencyResponse r = frequency_response(lin, s, f);
    const double corner = std::abs(pattern_response(r.point_acc[0][0], {1, 1, 0, 0}, 0.0, f));
    const double heave = std::abs(pattern_response(r.heave_acc, {1, 1, 1, 1}, delay_s, f));
    CHECK(heave == Approx(corner * std::abs(std::cos(kPi * f * delay_s))).margin(1e-9 * corner));
  }
}

TEST_CASE("the orifice dampers' equivalent damping reaches its fixed point") {
  const TruckParams truck = reference_truck();
  for (const char* load : {"loaded", "empty"}) {
    INFO(load);
    const LinearTruck lin = linear_truck({truck, controller(ControlLaw::passive)}, load);
    REQUIRE(lin.feasible);
    RoadSpectrum road;
    road.params.road_class = 'C';
    road.params.track_width_m = truck.road_track_m;
    const double speed = 50.0 / 3.6;
    const EquivalentLinearSystem e = equivalent_linear_system(lin, road, speed);
    REQUIRE(e.converged);
    CHECK(e.iterations > 1);
    CHECK(e.iterations < 40);
    for (int i = 0; i < kCorners; ++i) {
      // Consistent: the velocity the system produces gives back the damping it has.
      const double again = statistical_damping_Nspm(lin.struts[i], lin.valve_opening[i], e.rms.travel_rate_mps[i]);
      CHECK(again == Approx(e.damper_Nspm[i]).epsilon(1e-5));
      CHECK(e.rms.travel_rate_mps[i] > 0.005);
      CHECK(e.rms.travel_rate_mps[i] < 1.0);
    }
  }
}

TEST_CASE("spectral metrics carry the simulator's keys") {
  const TruckParams truck = reference_truck();
  const LinearTruck lin = linear_truck({truck, controller(ControlLaw::skyhook)}, "loaded");
  RoadSpectrum road;
  const EquivalentLinearSystem e = equivalent_linear_system(lin, road, 10.0);
  const auto metrics = spectral_metrics(lin, e.rms);
  for (const char* key : {"rms_heave_acc_mps2", "rms_pitch_acc_radps2", "rms_roll_acc_radps2",
                          "iso2631_wk_rms_mps2", "rms_travel_m", "rms_dyn_tyre_load_ratio"}) {
    bool found = false;
    for (const auto& [name, value] : metrics) {
      if (name != key) continue;
      found = true;
      CHECK(std::isfinite(value));
      CHECK(value > 0.0);
    }
    CHECK(found);
  }
}
