// Frame loads and fatigue metrics (docs/model.md 12): the twist load on symmetric and twisted
// roads against the strut and tyre stiffnesses, the metrics against an offline rainflow
// count of the run's own time series, and the S-N settings' validation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "hydroride/constants.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/rainflow.hpp"
#include "hydroride/reference_simulator.hpp"
#include "hydroride/simulate.hpp"
#include "hydroride/strut.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;

namespace {

int column(const TimeSeries& series, const std::string& name) {
  for (std::size_t k = 0; k < series.columns.size(); ++k) {
    if (series.columns[k] == name) return static_cast<int>(k);
  }
  FAIL("no column " << name);
  return -1;
}

// A truck the same at all four corners: both axles the reference front axle with the
// front strut, the weight shared equally, so a pure twist input moves no body mode.
TruckParams four_alike_truck() {
  TruckParams truck = fixtures::reference_truck();
  truck.rear = truck.front;
  // Damped tyres and a laminar leak in the struts settle the wheels and the body quickly
  // (the square-law orifices alone hardly damp a small motion); the static state does not
  // depend on either.
  truck.front.tyre_damping_Nspm = truck.rear.tyre_damping_Nspm = 2.0e5;
  truck.strut_front.laminar_damping_Nspm = 3.0e5;
  truck.strut_rear = truck.strut_front;
  LoadCase load = truck.load_case("loaded");
  load.sprung_mass_kg = 2.0 * 329000.0 * 0.33;  // each strut carries the loaded front's load
  load.front_axle_share = 0.5;
  truck.load_cases = {load};
  return truck;
}

// The truck standing still on a road twisted by +-h: +h under front left and rear right,
// -h under front right and rear left.
Scenario twisted_stand(double h_m, double wheelbase_m, double duration_s, double warmup_s) {
  Scenario s = fixtures::flat_scenario(duration_s);
  auto road = std::make_shared<RoadProfile>();
  road->x_start_m = -2.0 * wheelbase_m;
  road->dx_m = 0.25 * wheelbase_m;  // points at -2L, -1.75L, ..., L; the rear axle at -L
  for (int k = 0; k <= 12; ++k) {  // flat around the rear axle (k = 4) and the front (k = 8)
    const double z = k < 6 ? -h_m : k == 6 ? 0.0 : h_m;
    road->z_left_m.push_back(z);
    road->z_right_m.push_back(-z);
  }
  s.road = road;
  s.speed_mps = 0.0;
  s.warmup_s = warmup_s;
  return s;
}

}  // namespace

TEST_CASE("the twist load is zero to rounding on identical tracks under a symmetric truck") {
  const Candidate candidate{fixtures::reference_truck(), fixtures::controller(ControlLaw::compensated_skyhook)};
  const Scenario same = fixtures::iso_scenario('D', 40 / 3.6, 6.0, 1.0, 3, true);
  const Scenario apart = fixtures::iso_scenario('D', 40 / 3.6, 6.0, 1.0, 3, false);
  const RunResult on_same = simulate(same, candidate), on_apart = simulate(apart, candidate);
  REQUIRE(on_same.status == RunStatus::ok);
  REQUIRE(on_apart.status == RunStatus::ok);
  CHECK(on_same.metric("road_twist_peak_m") == 0.0);
  CHECK(on_same.metric("twist_peak_N") <= 1e-6);
  CHECK(on_same.metric("twist_moment_peak_Nm") <= 1e-6);
  CHECK(on_same.metric("twist_del_N") <= 1e-6);
  // The strut forces do swing (heave and pitch), and two tracks apart do twist the frame.
  CHECK(on_same.metric("strut_FL_force_del_N") > 1.0e4);
  CHECK(on_apart.metric("twist_rms_N") > 1.0e4);
  CHECK(on_apart.metric("road_twist_rms_m") > 1.0e-3);
}

TEST_CASE("under a pure static twist input the twist is the only corner-force combination, 4 k h") {
  const TruckParams truck = four_alike_truck();
  const double h = 0.005;
  const Scenario scenario = twisted_stand(h, truck.wheelbase_m, 8.0, 7.0);
  const Candidate candidate{truck, fixtures::controller(ControlLaw::passive)};
  TimeSeries series;
  const RunResult result = simulate(scenario, candidate, &series);
  REQUIRE(result.status == RunStatus::ok);
  double dev[4];
  const char* corners[4] = {"front_left", "front_right", "rear_left", "rear_right"};
  for (int i = 0; i < 4; ++i) {
    const int col = column(series, std::string(corners[i]) + "_strut_force_N");
    dev[i] = series.rows.back()[col] - series.rows.front()[col];  // row 0: the static state
  }
  const double heave = (dev[0] + dev[1]) + (dev[2] + dev[3]);
  const double pitch = (dev[0] + dev[1]) - (dev[2] + dev[3]);
  const double roll = (dev[0] + dev[2]) - (dev[1] + dev[3]);
  const double twist = (dev[0] + dev[3]) - (dev[1] + dev[2]);
  // Each corner is its strut in series with its tyre; the body stays put, so each strut
  // force moves by k_c h, k_c = k_s k_t / (k_s + k_t), and W = 4 k_c h.
  const StrutModel strut(truck.strut_front, static_strut_load_N(truck.load_cases[0], Axle::front),
                         truck.strut_front.precharge_temperature_K);
  const double k_s = strut.spring_rate_Npm(strut.static_stroke_m()), k_t = truck.front.tyre_stiffness_Npm;
  const double k_c = k_s * k_t / (k_s + k_t);
  INFO("heave " << heave << " pitch " << pitch << " roll " << roll << " twist " << twist << " 4 k_c h "
                << 4 * k_c * h);
  CHECK(twist == Approx(4.0 * k_c * h).epsilon(2e-3));
  CHECK(std::abs(heave) < 1e-4 * twist);
  CHECK(std::abs(pitch) < 1e-4 * twist);
  CHECK(std::abs(roll) < 1e-4 * twist);
  // The time series' own twist column, and the metrics over the settled window.
  CHECK(series.rows.back()[column(series, "twist_load_N")] == Approx(twist).epsilon(1e-9));
  CHECK(series.rows.back()[column(series, "road_twist_m")] == 4.0 * h);
  CHECK(result.metric("twist_rms_N") == Approx(4.0 * k_c * h).epsilon(2e-3));
  CHECK(result.metric("twist_moment_rms_Nm") ==
        Approx(truck.front.strut_spacing_m * 4.0 * k_c * h / 4.0).epsilon(2e-3));
  CHECK(result.metric("road_twist_rms_m") == Approx(4.0 * h).epsilon(1e-12));
  CHECK(result.metric("twist_damage_per_1000km") == 0.0);  // a standing truck covers no road
}

TEST_CASE("the fatigue metrics are the offline rainflow count of the run's own twist and forces") {
  TruckParams truck = fixtures::reference_truck();
  truck.fatigue.channels[kTwistChannel].wohler_exponent = 5.0;  // the long-life slope on twist
  truck.fatigue.channels[kTwistChannel].reference_range_N = 4.0e5;
  const Candidate candidate{truck, fixtures::controller(ControlLaw::skyhook)};
  const double speed = 30 / 3.6, duration = 6.0, warmup = 2.0;
  const Scenario scenario = fixtures::iso_scenario('D', speed, duration, warmup, 11);
  TimeSeries series;
  const RunResult result = simulate(scenario, candidate, &series);
  REQUIRE(result.status == RunStatus::ok);
  const int time = column(series, "time_s");
  auto window_signal = [&](const std::string& name) {
    std::vector<double> out;
    const int col = column(series, name);
    for (const auto& row : series.rows) {
      if (row[time] >= warmup - 1e-12) out.push_back(row[col]);
    }
    return out;
  };
  const double window_s = duration - warmup, hours = window_s / 3600.0;
  const double reference_cycles = 3600.0 * hours;  // the default rate, 3600 an hour
  struct Check {
    std::string column, key;
    double m, s_ref;
  };
  for (const Check& c : {Check{"twist_load_N", "twist", 5.0, 4.0e5},
                         Check{"front_left_strut_force_N", "strut_FL_force", 3.0, 1.0e6},
                         Check{"rear_right_strut_force_N", "strut_RR_force", 3.0, 1.0e6}}) {
    INFO(c.key);
    const auto cycles = rainflow::count_cycles(window_signal(c.column));
    const double sum = rainflow::damage_sum(cycles, c.m);
    CHECK(result.metric(c.key + "_del_N") == Approx(std::pow(sum / reference_cycles, 1.0 / c.m)).epsilon(1e-12));
    const double damage = sum / std::pow(c.s_ref, c.m) / 2.0e6;
    CHECK(result.metric(c.key + "_damage_per_hour") == Approx(damage / hours).epsilon(1e-12));
    CHECK(result.metric(c.key + "_damage_per_1000km") ==
          Approx(damage / (speed * window_s) * 1.0e6).epsilon(1e-9));
  }
  // The twist's RMS from the same column.
  double sum2 = 0.0;
  const auto twist = window_signal("twist_load_N");
  for (const double w : twist) sum2 += w * w;
  CHECK(result.metric("twist_rms_N") == Approx(std::sqrt(sum2 / twist.size())).epsilon(1e-12));
}

TEST_CASE("frame metrics come after every other key and leave them bit for bit unchanged") {
  TruckParams on = fixtures::reference_truck(), off = on;
  off.fatigue.enabled = false;
  const Scenario scenario = fixtures::iso_scenario('C', 50 / 3.6, 4.0, 1.0, 2);
  for (const ControlLaw law : {ControlLaw::passive, ControlLaw::compensated_skyhook}) {
    const RunResult with = simulate(scenario, {on, fixtures::controller(law)});
    const RunResult without = simulate(scenario, {off, fixtures::controller(law)});
    REQUIRE(with.metrics.size() == without.metrics.size() + kFrameMetricKeys.size());
    for (std::size_t k = 0; k < without.metrics.size(); ++k) {
      CHECK(with.metrics[k].first == without.metrics[k].first);
      CHECK(with.metrics[k].second == without.metrics[k].second);
    }
    for (std::size_t k = 0; k < kFrameMetricKeys.size(); ++k)
      CHECK(with.metrics[without.metrics.size() + k].first == kFrameMetricKeys[k]);
    // The reference loop agrees (test_batch_kernel compares every key at 1e-12).
    const RunResult reference = simulate_reference(scenario, {on, fixtures::controller(law)});
    CHECK(reference.metric("twist_del_N") == Approx(with.metric("twist_del_N")).epsilon(1e-12));
  }
}

TEST_CASE("bad S-N settings are one-line errors naming the key") {
  const auto error_of = fixtures::reference_study_error;
  CHECK_THAT(error_of("truck.fatigue.wohler_exponent=0"),
             Catch::Contains("truck.fatigue.wohler_exponent = 0") && Catch::Contains("must be > 0"));
  CHECK_THAT(error_of("truck.fatigue.twist.wohler_exponent=-3"),
             Catch::Contains("truck.fatigue.twist.wohler_exponent = -3") && Catch::Contains("must be > 0"));
  CHECK_THAT(error_of("truck.fatigue.reference_cycles=0"), Catch::Contains("truck.fatigue.reference_cycles = 0"));
  CHECK_THAT(error_of("truck.fatigue.strut_FL_force.reference_range_N=-1"),
             Catch::Contains("truck.fatigue.strut_FL_force.reference_range_N = -1"));
  CHECK_THAT(error_of("truck.fatigue.del_reference_cycles_per_hour=0"),
             Catch::Contains("truck.fatigue.del_reference_cycles_per_hour = 0"));
  CHECK_THAT(error_of("truck.fatigue.strut_XX_force.wohler_exponent=3"),
             Catch::Contains("truck.fatigue.strut_XX_force") && Catch::Contains("unknown force channel"));
  for (const char* set : {"truck.fatigue.wohler_exponent=0", "truck.fatigue.strut_XX_force.wohler_exponent=3"})
    CHECK(error_of(set).find('\n') == std::string::npos);
  // A good one is taken, per channel over the table's default.
  const auto study = studies::load_study("", {"truck.fatigue.wohler_exponent=4", "truck.fatigue.twist.wohler_exponent=5"});
  CHECK(study.truck.fatigue.channels[0].wohler_exponent == 4.0);
  CHECK(study.truck.fatigue.channels[kTwistChannel].wohler_exponent == 5.0);
}

TEST_CASE("the command line exits 2 on a bad exponent, with one line naming the key") {
  int code = -1;
  const std::string output = fixtures::run_command(
      "simulate " + std::string(HYDRORIDE_SOURCE_DIR) + "/studies/paper.toml --out /dev/null/x --set truck.fatigue.wohler_exponent=-1",
      code);
  CHECK(code == 2);
  CHECK_THAT(output, Catch::Contains("truck.fatigue.wohler_exponent = -1"));
  CHECK(std::count(output.begin(), output.end(), '\n') == 1);
}
