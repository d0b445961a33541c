// Fixed-step RK4 at the default step: halving dt changes the reported RMS metrics by
// less than 0.5% (docs/model.md 6), for the passive and the semi-active laws.
#include <catch2/catch.hpp>

#include <cmath>

#include "hydroride/simulate.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;

TEST_CASE("halving the time step changes the RMS metrics by less than 0.5%") {
  const TruckParams truck = fixtures::reference_truck();
  Scenario coarse = fixtures::iso_scenario('C', 50 / 3.6, 12.0, 2.0, 5);
  Scenario fine = coarse;
  fine.dt_s = coarse.dt_s / 2;
  for (const ControlLaw law : {ControlLaw::passive, ControlLaw::skyhook,
                               ControlLaw::compensated_skyhook}) {
    const Candidate candidate{truck, fixtures::controller(law)};
    const RunResult a = simulate(coarse, candidate), b = simulate(fine, candidate);
    REQUIRE(a.status == RunStatus::ok);
    REQUIRE(b.status == RunStatus::ok);
    for (const char* key : {"rms_heave_acc_mps2", "rms_pitch_acc_radps2", "rms_roll_acc_radps2",
                            "iso2631_wk_rms_mps2", "rms_travel_m", "rms_dyn_tyre_load_ratio"}) {
      INFO(control_law_name(law) << " " << key << ": " << a.metric(key) << " vs " << b.metric(key));
      CHECK(std::abs(a.metric(key) / b.metric(key) - 1.0) < 0.005);
    }
  }
}
