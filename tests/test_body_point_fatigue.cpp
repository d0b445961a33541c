// The body points' vertical-acceleration DEL (docs/model.md 12, `<point>_vertical_acc_del_mps2`):
// a sinusoidal body motion of whole periods against its closed form, the batched kernel
// against the reference loop, the keys' place in the metrics table, and the setting's
// validation ([truck.fatigue.body_points] wohler_exponent).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "../core/src/lane_metrics.hpp"
#include "hydroride/constants.hpp"
#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/reference_simulator.hpp"
#include "hydroride/simulate.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;

namespace {

// The reference truck with a cab ahead of the front axle and a tray point at the rear.
TruckParams truck_with_points() {
  TruckParams truck = fixtures::reference_truck();
  truck.points = {{"cab", -1.0, 1.5, 5.0}, {"tray", 6.5, -1.0, 4.0}};
  return truck;
}

// A lane of `truck` fed the body accelerations heave = A cos(2 pi k / P), pitch =
// B cos(2 pi k / P) (roll 0) for `periods` whole periods of P samples, peak to peak, at
// dt = 1 / P s (1 s a period), all in the window; its result's metrics.
RunResult sinusoidal_lane(const TruckParams& truck, double A, double B, int periods) {
  constexpr int P = 200;
  const double dt = 1.0 / P;
  Scenario scenario = fixtures::flat_scenario(periods + 1.0, dt);
  detail::Lane lane = detail::prepare_lane(scenario, {truck, fixtures::controller(ControlLaw::passive)});
  REQUIRE(lane.running);
  const WkFilter wk(dt);
  for (int k = 0; k <= periods * P; ++k) {
    const double c = std::cos(2.0 * kPi * k / P);
    detail::accumulate_points(lane, {A * c, B * c, 0.0}, wk, true);
  }
  lane.acc.samples = periods * P;  // the window: `periods` seconds
  lane.acc.max_use = lane.acc.min_use = 0.5;  // no corner sample was fed: keep the stroke use finite
  detail::finish_metrics(lane, dt);
  INFO(lane.result.reason);
  REQUIRE(lane.result.status == RunStatus::ok);
  return lane.result;
}

}  // namespace

TEST_CASE("a sinusoidal body motion of whole periods has the DEL of its range") {
  TruckParams truck = truck_with_points();
  const LoadCase& load = truck.load_case("loaded");
  // The points' distances ahead of the CG: x = a - x_behind_front_axle (a: CG to front axle).
  const double a = cg_to_front_axle_m(truck, load);
  const double x_cab = a - truck.points[0].x_behind_front_axle_m, x_tray = a - truck.points[1].x_behind_front_axle_m;
  const double A = 1.2, B = 0.15;  // m/s^2, rad/s^2
  const int periods = 40;
  SECTION("m = 3, N_ref = the cycle count (3600 an hour over 40 s): the DEL is the range") {
    // The vertical acceleration at a point is heave - x pitch: a cosine of amplitude
    // |A - x B|, 40 cycles of range 2 |A - x B|; N_ref = 3600 * 40 s / 1 h = 40.
    const RunResult r = sinusoidal_lane(truck, A, B, periods);
    CHECK(r.metric("cab_vertical_acc_del_mps2") == Approx(2.0 * std::abs(A - x_cab * B)).epsilon(1e-9));
    CHECK(r.metric("tray_vertical_acc_del_mps2") == Approx(2.0 * std::abs(A - x_tray * B)).epsilon(1e-9));
  }
  SECTION("m = 5 and twice the reference rate: the range times (1/2)^(1/5)") {
    truck.fatigue.body_point_wohler_exponent = 5.0;
    truck.fatigue.del_reference_cycles_per_hour = 7200.0;
    const RunResult r = sinusoidal_lane(truck, A, B, periods);
    CHECK(r.metric("cab_vertical_acc_del_mps2") ==
          Approx(2.0 * std::abs(A - x_cab * B) * std::pow(0.5, 0.2)).epsilon(1e-9));
  }
}

TEST_CASE("the body points' DEL of the batched kernel agrees with the reference loop") {
  const TruckParams truck = truck_with_points();
  const Scenario scenario = fixtures::iso_scenario('D', 30 / 3.6, 6.0, 2.0, 7);
  std::vector<Candidate> candidates;
  for (int k = 0; k < 16; ++k) {  // a full block of 16 different skyhook gains
    Candidate c{truck, fixtures::controller(ControlLaw::skyhook)};
    c.controller.c_sky_front_Nspm = 1.0e5 + 2.0e4 * k;
    candidates.push_back(c);
  }
  const std::vector<RunResult> batch = simulate_batch(scenario, candidates, 2);
  for (const int k : {0, 5, 15}) {
    INFO("candidate " << k);
    REQUIRE(batch[k].status == RunStatus::ok);
    const RunResult reference = simulate_reference(scenario, candidates[k]);
    const RunResult lone = simulate(scenario, candidates[k]);
    for (const char* key : {"cab_vertical_acc_del_mps2", "tray_vertical_acc_del_mps2"}) {
      INFO(key);
      CHECK(batch[k].metric(key) > 0.0);
      CHECK(batch[k].metric(key) == Approx(reference.metric(key)).epsilon(1e-10));
      CHECK(batch[k].metric(key) == lone.metric(key));  // a candidate's numbers do not depend on its block
    }
  }
}

TEST_CASE("a block with more body points than its push queue holds a step of counts them at once, the same") {
  // 30 points a lane, 480 in a block of 16: past half the queue, so their pushes are done
  // at once (BlockMetricSums::point_queue) while the frame channels' still wait.
  TruckParams truck = fixtures::reference_truck();
  for (int p = 0; p < 30; ++p) {
    std::string name = "p";
    name += std::to_string(p);
    truck.points.push_back({name, -1.0 + 0.25 * p, 1.5 - 0.1 * p, 4.0});
  }
  const Scenario scenario = fixtures::iso_scenario('D', 30 / 3.6, 4.0, 1.0, 7);
  std::vector<Candidate> candidates;
  for (int k = 0; k < 16; ++k) {
    Candidate c{truck, fixtures::controller(ControlLaw::skyhook)};
    c.controller.c_sky_front_Nspm = 1.0e5 + 2.0e4 * k;
    candidates.push_back(c);
  }
  const std::vector<RunResult> batch = simulate_batch(scenario, candidates, 2);
  for (const int k : {0, 15}) {
    INFO("candidate " << k);
    REQUIRE(batch[k].status == RunStatus::ok);
    const RunResult lone = simulate(scenario, candidates[k]);
    for (const char* key : {"p0_vertical_acc_del_mps2", "p29_vertical_acc_del_mps2", "twist_del_N"}) {
      INFO(key);
      CHECK(batch[k].metric(key) > 0.0);
      CHECK(batch[k].metric(key) == lone.metric(key));
    }
  }
}

TEST_CASE("the body points' DEL keys follow the frame keys, only with the frame loads on") {
  TruckParams truck = truck_with_points();
  const std::vector<std::string> names = metric_names_of({truck, fixtures::controller(ControlLaw::passive)});
  REQUIRE(names.size() >= 2);
  CHECK(names[names.size() - 2] == "cab_vertical_acc_del_mps2");
  CHECK(names.back() == "tray_vertical_acc_del_mps2");
  CHECK(names[names.size() - 3] == kFrameMetricKeys.back());
  const Scenario scenario = fixtures::iso_scenario('C', 40 / 3.6, 3.0, 1.0, 3);
  const RunResult with = simulate(scenario, {truck, fixtures::controller(ControlLaw::passive)});
  CHECK(with.metrics.size() == names.size());
  for (std::size_t k = 0; k < names.size(); ++k) CHECK(with.metrics[k].first == names[k]);
  truck.fatigue.enabled = false;
  const RunResult without = simulate(scenario, {truck, fixtures::controller(ControlLaw::passive)});
  CHECK_THROWS(without.metric("cab_vertical_acc_del_mps2"));
  // The other keys bit for bit the same.
  for (const auto& [key, value] : without.metrics) CHECK(with.metric(key) == value);
}

TEST_CASE("the body points' Wöhler exponent: the table's by default, its own, bad ones named") {
  const auto error_of = fixtures::reference_study_error;
  CHECK(studies::load_study("", {"truck.fatigue.wohler_exponent=4"}).truck.fatigue.body_point_wohler_exponent == 4.0);
  const auto own = studies::load_study("", {"truck.fatigue.body_points.wohler_exponent=5"}).truck.fatigue;
  CHECK(own.body_point_wohler_exponent == 5.0);
  CHECK(own.channels[kTwistChannel].wohler_exponent == 3.0);
  CHECK_THAT(error_of("truck.fatigue.body_points.wohler_exponent=0"),
             Catch::Contains("truck.fatigue.body_points.wohler_exponent = 0") && Catch::Contains("must be > 0"));
  CHECK_THAT(error_of("truck.fatigue.body_points.reference_cycles=2e6"),
             Catch::Contains("truck.fatigue.body_points.reference_cycles") && Catch::Contains("DEL only"));
  CHECK(error_of("truck.fatigue.body_points.wohler_exponent=-1").find('\n') == std::string::npos);
}
