// The 7-DOF truck: equilibrium, symmetry, the semi-active constraint, infeasible and
// diverging designs, and batch results equal to lone runs bit for bit.
#include <catch2/catch.hpp>

#include <cmath>

#include "hydroride/simulate.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;

namespace {
std::size_t column(const TimeSeries& series, const std::string& name) {
  for (std::size_t k = 0; k < series.columns.size(); ++k) {
    if (series.columns[k] == name) return k;
  }
  FAIL("no column " << name);
  return 0;
}
}  // namespace

TEST_CASE("on a flat road the truck stays at static equilibrium under every controller") {
  const TruckParams truck = fixtures::reference_truck();
  for (const char* load : {"loaded", "empty"}) {
    Scenario scenario = fixtures::flat_scenario(5.0);
    scenario.load_case = load;
    for (const ControlLaw law : fixtures::kAllLaws) {
      INFO(control_law_name(law) << ", " << load);
      const RunResult result = simulate(scenario, {truck, fixtures::controller(law)});
      REQUIRE(result.status == RunStatus::ok);
      CHECK(result.metric("peak_heave_acc_mps2") < 1e-9);
      CHECK(result.metric("peak_pitch_acc_radps2") < 1e-9);
      CHECK(result.metric("peak_roll_acc_radps2") < 1e-9);
      CHECK(result.metric("bumpstop_hits") == 0.0);
      CHECK(result.metric("rms_travel_m") < 1e-12);
    }
  }
}

TEST_CASE("a road identical on both tracks gives exactly zero roll") {
  const TruckParams truck = fixtures::reference_truck();
  const Scenario scenario = fixtures::iso_scenario('D', 50 / 3.6, 8.0, 1.0, 3, true);
  for (const ControlLaw law : fixtures::kAllLaws) {
    INFO(control_law_name(law));
    const RunResult result = simulate(scenario, {truck, fixtures::controller(law)});
    REQUIRE(result.status == RunStatus::ok);
    CHECK(result.metric("rms_heave_acc_mps2") > 0.05);  // the road does excite the truck
    CHECK(result.metric("peak_roll_acc_radps2") == 0.0);
  }
}

TEST_CASE("no controller ever makes a damper push (F_damper v >= 0 at every step)") {
  const TruckParams truck = fixtures::reference_truck();
  const Scenario scenario = fixtures::iso_scenario('C', 50 / 3.6, 15.0, 0.0, 1);
  for (const ControlLaw law : fixtures::kAllLaws) {
    INFO(control_law_name(law));
    TimeSeries series;
    const RunResult result = simulate(scenario, {truck, fixtures::controller(law)}, &series);
    REQUIRE(result.status == RunStatus::ok);
    REQUIRE(series.rows.size() == 15000);
    long active = 0;
    for (int i = 0; i < kCorners; ++i) {
      const std::string corner = corner_name(i);
      const auto force = column(series, corner + "_damper_force_N");
      const auto velocity = column(series, corner + "_stroke_vel_mps");
      const auto opening = column(series, corner + "_valve_opening");
      for (const auto& row : series.rows) {
        REQUIRE(row[force] * row[velocity] >= 0.0);
        REQUIRE(row[opening] >= truck.strut_front.valve_min_opening - 1e-12);
        REQUIRE(row[opening] <= 1.0 + 1e-12);
        if (std::abs(row[force]) > 1000.0) ++active;
      }
    }
    CHECK(active > 1000);  // the dampers did work: the check is not vacuous
  }
}

TEST_CASE("a precharge that cannot carry the load is infeasible and does not disturb its batch") {
  const TruckParams truck = fixtures::reference_truck();
  TruckParams weak = truck;
  weak.strut_rear.precharge_Pa = 1.0e6;  // loaded rear strut would need far more than its stroke
  const Scenario scenario = fixtures::iso_scenario('C', 50 / 3.6, 3.0, 0.0, 1);
  const auto law = fixtures::controller(ControlLaw::skyhook);
  const std::vector<Candidate> batch = {{truck, law}, {weak, law}, {truck, law}};
  const auto results = simulate_batch(scenario, batch, 2);
  REQUIRE(results[1].status == RunStatus::infeasible);
  CHECK_THAT(results[1].reason, Catch::Contains("strut rear") && Catch::Contains("loaded"));
  CHECK(results[1].metrics.empty());
  const RunResult alone = simulate(scenario, batch[0]);
  for (int k : {0, 2}) {
    REQUIRE(results[k].status == RunStatus::ok);
    CHECK(results[k].metrics == alone.metrics);
  }
}

TEST_CASE("a locked strut is reported as diverged, not a crash or a NaN") {
  const TruckParams truck = fixtures::reference_truck();
  // Rear wheels thrown 0.25 m into their struts: past the stroke where the gas reaches
  // its co-volume (0.32 m for the loaded rear strut, static at 0.25 m).
  Scenario scenario = fixtures::flat_scenario(3.0);
  scenario.initial_displacement[3 + rear_left] = 0.25;
  scenario.initial_displacement[3 + rear_right] = 0.25;
  const RunResult result = simulate(scenario, {truck, fixtures::controller(ControlLaw::passive)});
  REQUIRE(result.status == RunStatus::diverged);
  CHECK_THAT(result.reason, Catch::Contains("rear") && Catch::Contains("t = "));
}

TEST_CASE("batch results equal lone runs bit for bit at any thread count and position") {
  const TruckParams truck = fixtures::reference_truck();
  const Scenario scenario = fixtures::iso_scenario('C', 50 / 3.6, 4.0, 1.0, 7);
  std::vector<Candidate> batch;
  for (int k = 0; k < 11; ++k) {  // more than one block, the last one partial
    ControllerParams p = fixtures::controller(fixtures::kAllLaws[k % std::size(fixtures::kAllLaws)]);
    p.c_sky_front_Nspm = 1.0e5 + 4.0e4 * k;
    p.k_pitch = 0.5 + 0.1 * k;
    batch.push_back({truck, p});
  }
  const auto one_thread = simulate_batch(scenario, batch, 1);
  const auto two_threads = simulate_batch(scenario, batch, 2);
  std::vector<Candidate> reversed(batch.rbegin(), batch.rend());
  const auto backwards = simulate_batch(scenario, reversed, 2);
  for (std::size_t k = 0; k < batch.size(); ++k) {
    INFO("candidate " << k);
    const RunResult alone = simulate(scenario, batch[k]);
    REQUIRE(alone.status == RunStatus::ok);
    CHECK(one_thread[k].metrics == alone.metrics);
    CHECK(two_threads[k].metrics == alone.metrics);
    CHECK(backwards[batch.size() - 1 - k].metrics == alone.metrics);
  }
}
