// The batched kernel: every candidate's metrics are bitwise identical whatever batch it is
// in, its position, and the thread count, and equal to the plain one-candidate reference
// loop within 1e-12 relative; odd candidates (other strut kinds, infeasible, diverging)
// do not disturb their neighbours.
#include <catch2/catch.hpp>

#include <cmath>

#include "hydroride/evaluate.hpp"
#include "hydroride/reference_simulator.hpp"
#include "hydroride/simulate.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;

namespace {

std::vector<Candidate> spread(const TruckParams& truck, int count) {
  std::vector<Candidate> batch;
  for (int k = 0; k < count; ++k) {
    ControllerParams p = fixtures::controller(fixtures::kAllLaws[k % std::size(fixtures::kAllLaws)]);
    p.c_sky_front_Nspm = 1.0e5 + 2.0e4 * k;
    p.c_sky_rear_Nspm = 3.0e5 + 1.0e4 * k;
    p.k_pitch = 0.4 + 0.05 * k;
    batch.push_back({truck, p});
  }
  return batch;
}

void require_identical(const RunResult& a, const RunResult& b) {
  REQUIRE(a.status == b.status);
  REQUIRE(a.metrics.size() == b.metrics.size());
  for (std::size_t m = 0; m < a.metrics.size(); ++m) {
    INFO(a.metrics[m].first);
    REQUIRE(a.metrics[m].second == b.metrics[m].second);  // bit for bit
  }
}

}  // namespace

TEST_CASE("a candidate's metrics do not depend on its batch, position or thread count") {
  const TruckParams truck = fixtures::reference_truck();
  const Scenario scenario = fixtures::iso_scenario('C', 50 / 3.6, 3.0, 0.5, 4);
  const auto batch = spread(truck, 2 * kBlockSize + 3);  // full blocks and a partial one
  const auto one_thread = simulate_batch(scenario, batch, 1);
  const auto two_threads = simulate_batch(scenario, batch, 2);
  std::vector<Candidate> shuffled;
  for (std::size_t k = 0; k < batch.size(); ++k) shuffled.push_back(batch[(k * 7) % batch.size()]);
  const auto moved = simulate_batch(scenario, shuffled, 2);
  for (std::size_t k = 0; k < batch.size(); ++k) {
    INFO("candidate " << k);
    const RunResult alone = simulate(scenario, batch[k]);
    REQUIRE(alone.status == RunStatus::ok);
    require_identical(one_thread[k], alone);
    require_identical(two_threads[k], alone);
  }
  for (std::size_t k = 0; k < batch.size(); ++k) require_identical(moved[k], one_thread[(k * 7) % batch.size()]);
}

TEST_CASE("candidates of different wheelbases in one batch each get their lone run's numbers") {
  // A block shares one road sample, so simulate_batch groups lanes by wheelbase; three
  // wheelbases interleaved, enough of one to fill a block, all land in the right block.
  const TruckParams truck = fixtures::reference_truck();
  const Scenario scenario = fixtures::iso_scenario('C', 50 / 3.6, 2.0, 0.5, 5);
  auto batch = spread(truck, kBlockSize + 9);
  const double wheelbases[3] = {truck.wheelbase_m, truck.wheelbase_m - 0.4, truck.wheelbase_m + 0.3};
  for (std::size_t k = 0; k < batch.size(); ++k) batch[k].truck.wheelbase_m = wheelbases[k % 3 == 2 ? 1 + (k / 3) % 2 : 0];
  const auto results = simulate_batch(scenario, batch, 2);
  bool rear_road_differs = false;
  for (std::size_t k = 0; k < batch.size(); ++k) {
    INFO("candidate " << k << ", wheelbase " << batch[k].truck.wheelbase_m);
    const RunResult alone = simulate(scenario, batch[k]);
    REQUIRE(alone.status == RunStatus::ok);
    require_identical(results[k], alone);
    if (batch[k].truck.wheelbase_m != truck.wheelbase_m) {
      Candidate same = batch[k];
      same.truck.wheelbase_m = truck.wheelbase_m;
      rear_road_differs = rear_road_differs || simulate(scenario, same).metrics != alone.metrics;
    }
  }
  CHECK(rear_road_differs);  // the wheelbase reaches the rear wheels' road
}

TEST_CASE("under braking and cornering, blocks reading the shared step inputs match lone runs") {
  // A batch of several blocks reads the drive and road from one table per scenario; a
  // lone run works them out as it goes. With the speed changing, the two mid-step
  // stages sit at different places, so every stage's road sample is exercised.
  const TruckParams truck = fixtures::reference_truck();
  Scenario scenario = fixtures::iso_scenario('C', 50 / 3.6, 2.5, 0.5, 11);
  scenario.longitudinal = {-2.5, 0.6, 0.8, 0.3};
  scenario.lateral = {1.5, 0.4, 1.0, 0.2};
  const auto batch = spread(truck, 2 * kBlockSize + 1);
  const auto results = simulate_batch(scenario, batch, 2);
  Scenario straight = scenario;
  straight.longitudinal = {};
  straight.lateral = {};
  CHECK(simulate(straight, batch[0]).metrics != simulate(scenario, batch[0]).metrics);  // the manoeuvres act
  for (std::size_t k = 0; k < batch.size(); ++k) {
    INFO("candidate " << k);
    const RunResult alone = simulate(scenario, batch[k]);
    REQUIRE(alone.status == RunStatus::ok);
    require_identical(results[k], alone);
  }
}

TEST_CASE("the kernel agrees with the plain reference loop within 1e-12 relative") {
  TruckParams truck = fixtures::reference_truck();
  truck.points = {{"cab", -1.0, 2.0, 6.0}};
  const Scenario scenario = fixtures::iso_scenario('D', 50 / 3.6, 4.0, 1.0, 9);
  TruckParams general = truck;  // a strut kind the vectorised path does not cover
  general.strut_rear.gas_process = GasProcess::polytropic;
  general.strut_front.friction_force_N = 2000.0;
  for (const TruckParams* t : {&truck, &general}) {
    for (const ControlLaw law : fixtures::kAllLaws) {
      INFO(control_law_name(law) << (t == &general ? " (general struts)" : ""));
      const Candidate candidate{*t, fixtures::controller(law)};
      const RunResult kernel = simulate(scenario, candidate);
      const RunResult reference = simulate_reference(scenario, candidate);
      REQUIRE(kernel.status == RunStatus::ok);
      REQUIRE(reference.status == RunStatus::ok);
      REQUIRE(kernel.metrics.size() == reference.metrics.size());
      for (std::size_t m = 0; m < kernel.metrics.size(); ++m) {
        const double a = kernel.metrics[m].second, b = reference.metrics[m].second;
        INFO(kernel.metrics[m].first << ": " << a << " vs " << b);
        CHECK(std::abs(a - b) <= 1e-12 * std::max(std::abs(b), 1e-300));
      }
    }
  }
}

TEST_CASE("odd candidates in a batch do not disturb their neighbours") {
  const TruckParams truck = fixtures::reference_truck();
  TruckParams infeasible = truck;
  infeasible.strut_front.precharge_Pa = 9.0e6;  // tops out: static stroke below zero
  TruckParams general = truck;
  general.strut_front.flow_exponent = 1.8;
  Scenario scenario = fixtures::iso_scenario('C', 50 / 3.6, 2.0, 0.0, 2);
  const auto law = fixtures::controller(ControlLaw::compensated_skyhook);
  std::vector<Candidate> batch = {{truck, law}, {infeasible, law}, {general, law}, {truck, law}};
  const auto results = simulate_batch(scenario, batch, 2);
  CHECK(results[1].status == RunStatus::infeasible);
  CHECK_THAT(results[1].reason, Catch::Contains("strut front"));
  require_identical(results[2], simulate(scenario, batch[2]));
  const RunResult alone = simulate(scenario, batch[0]);
  require_identical(results[0], alone);
  require_identical(results[3], alone);
}

TEST_CASE("a lane whose strut locks in a full block ends diverged as it does alone") {
  // Rear wheels thrown into their struts: the reference struts take it, the soft-charged
  // ones (static stroke near the lock) drive their gas to the co-volume.
  const TruckParams truck = fixtures::reference_truck();
  TruckParams soft = truck;
  soft.strut_rear.precharge_Pa = 0.62 * truck.strut_rear.precharge_Pa;
  Scenario scenario = fixtures::flat_scenario(1.0);
  scenario.initial_displacement[3 + rear_left] = 0.06;
  scenario.initial_displacement[3 + rear_right] = 0.06;
  const auto law = fixtures::controller(ControlLaw::compensated_skyhook);
  std::vector<Candidate> batch(kBlockSize, Candidate{truck, law});
  batch[5].truck = soft;
  const auto results = simulate_batch(scenario, batch, 1);
  const RunResult soft_alone = simulate(scenario, batch[5]);
  REQUIRE(soft_alone.status == RunStatus::diverged);
  CHECK_THAT(soft_alone.reason, Catch::Contains("co-volume"));
  CHECK(results[5].status == RunStatus::diverged);
  CHECK(results[5].reason == soft_alone.reason);
  const RunResult alone = simulate(scenario, batch[0]);
  REQUIRE(alone.status == RunStatus::ok);
  for (int k = 0; k < kBlockSize; ++k) {
    if (k != 5) require_identical(results[k], alone);
  }
}

TEST_CASE("a lane riding its bump stops in a full block matches its lone run") {
  // A block leaves the stops out of its stages while every stroke is inside [0, s_max]
  // and runs a stage again with them when one is not (BlockKernel::run_stage()); a lone
  // run always has them. On a rough road one soft-charged rear strut hits its stops again
  // and again, its fifteen neighbours never do: every lane must still equal its lone run.
  const TruckParams truck = fixtures::reference_truck();
  TruckParams soft = truck;
  soft.strut_rear.precharge_Pa = 0.65 * truck.strut_rear.precharge_Pa;
  const Scenario scenario = fixtures::iso_scenario('E', 40 / 3.6, 4.0, 0.5, 11);
  auto batch = spread(truck, kBlockSize);
  batch[9].truck = soft;
  const auto results = simulate_batch(scenario, batch, 1);
  auto hits = [](const RunResult& r) {
    for (const auto& [key, value] : r.metrics) {
      if (key == "bumpstop_hits") return value;
    }
    return -1.0;
  };
  for (int k = 0; k < kBlockSize; ++k) {
    INFO("candidate " << k << ", stop hits " << hits(results[k]));
    const RunResult alone = simulate(scenario, batch[k]);
    REQUIRE(alone.status == RunStatus::ok);
    require_identical(results[k], alone);
    if (k == 9) {
      CHECK(hits(alone) >= 3);  // in and out of the stops, more than once
    } else {
      CHECK(hits(alone) == 0);
    }
  }
  // The same in a short block (3 lanes run at width 4).
  const std::vector<Candidate> few = {batch[8], batch[9], batch[10]};
  const auto short_block = simulate_batch(scenario, few, 1);
  for (int k = 0; k < 3; ++k) require_identical(short_block[k], results[8 + k]);
}

TEST_CASE("evaluate fills a candidate x scenario table with a status per cell") {
  const TruckParams truck = fixtures::reference_truck();
  TruckParams weak = truck;
  weak.strut_rear.precharge_Pa = 1.0e6;  // cannot carry the loaded rear axle
  Scenario loaded = fixtures::iso_scenario('C', 50 / 3.6, 2.0, 0.5, 3);
  Scenario empty = loaded;
  empty.load_case = "empty";
  const auto law = fixtures::controller(ControlLaw::skyhook);
  const MetricsTable table = evaluate({loaded, empty}, {{truck, law}, {weak, law}}, {2});
  REQUIRE(table.candidates() == 2);
  REQUIRE(table.scenarios() == 2);
  const int heave = table.metric_index("rms_heave_acc_mps2");
  REQUIRE(heave >= 0);
  CHECK(table.status(0, 0) == RunStatus::ok);
  CHECK(table.status(1, 0) == RunStatus::infeasible);
  CHECK(table.status(1, 1) == RunStatus::ok);  // the empty truck still sits in the stroke
  CHECK(std::isnan(table.value(1, 0, heave)));
  CHECK(table.value(0, 0, heave) == simulate(loaded, {truck, law}).metric("rms_heave_acc_mps2"));
  CHECK(table.metric_index("no_such_metric") == -1);
}
