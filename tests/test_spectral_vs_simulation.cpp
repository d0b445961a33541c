// The spectral RMS against the simulator's mean over a few road seeds, for the reference
// truck on linear struts (its static gas rates, damping of the orifice dampers' size),
// where the spectral answer is the exact expectation. The 32-seed comparison, with the
// orifice dampers too, is `hydroride modes --compare-seeds 32` (results/modes/).
#include <catch2/catch.hpp>

#include <cmath>

#include "hydroride/spectral.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;

TEST_CASE("linear struts: spectral RMS equals the mean over 8 simulated seeds within 5%") {
  TruckParams truck = fixtures::reference_truck();
  const LinearTruck gas = linear_truck({truck, fixtures::controller(ControlLaw::passive)}, "loaded");
  REQUIRE(gas.feasible);
  truck.strut_front.type = truck.strut_rear.type = StrutType::linear;
  truck.strut_front.spring_stiffness_Npm = gas.spring_rate_Npm[front_left];
  truck.strut_rear.spring_stiffness_Npm = gas.spring_rate_Npm[rear_left];
  truck.strut_front.damping_Nspm = 2.7e5;
  truck.strut_rear.damping_Nspm = 2.9e5;
  const Candidate candidate{truck, fixtures::controller(ControlLaw::passive)};
  const LinearTruck lin = linear_truck(candidate, "loaded");
  const double speed = 50.0 / 3.6;
  RoadSpectrum road;  // the fixture's road: class C, coherence k = 0.5 over 5.3 m
  road.params.track_width_m = truck.road_track_m;
  const auto spectral = spectral_metrics(lin, equivalent_linear_system(lin, road, speed).rms);

  const char* keys[] = {"rms_heave_acc_mps2", "rms_pitch_acc_radps2", "rms_roll_acc_radps2",
                        "iso2631_wk_rms_mps2", "rms_travel_m", "rms_dyn_tyre_load_ratio"};
  double mean_square[6] = {};
  constexpr int kSeeds = 8;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const RunResult r = simulate(fixtures::iso_scenario('C', speed, 40.0, 5.0, seed), candidate);
    REQUIRE(r.status == RunStatus::ok);
    CHECK(r.metric("bumpstop_hits") == 0.0);
    CHECK(r.metric("wheel_lift_fraction") == 0.0);
    for (int k = 0; k < 6; ++k) mean_square[k] += r.metric(keys[k]) * r.metric(keys[k]) / kSeeds;
  }
  for (int k = 0; k < 6; ++k) {
    double value = 0;
    for (const auto& [name, v] : spectral)
      if (name == keys[k]) value = v;
    INFO(keys[k]);
    CHECK(value == Approx(std::sqrt(mean_square[k])).epsilon(0.05));
  }
}
