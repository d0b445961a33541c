// The codec of what crosses between MPI ranks, and the local cell executor: a decoded
// candidate or scenario simulates to the original's metrics bit for bit, a re-encoded one
// gives the same bytes (so no field is dropped), and the executor's grid is the core's.
#include <catch2/catch.hpp>

#include <cstring>
#include <limits>
#include <stdexcept>

#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/cluster/codec.hpp"
#include "hydroride/spectral_run.hpp"
#include "sim_fixtures.hpp"

namespace {

using namespace hydroride;
using cluster::ByteReader;
using cluster::ByteWriter;

// A candidate with every kind of field away from its default: a body point, a third load
// case, a polytropic strut, the compensated law with odd gains.
Candidate unusual_candidate() {
  Candidate c{fixtures::reference_truck(), fixtures::controller(ControlLaw::compensated_skyhook)};
  c.truck.points.push_back({"cab", -1.25, 1.5, 5.75});
  LoadCase half = c.truck.load_cases.front();
  half.name = "half";
  half.sprung_mass_kg *= 0.7;
  c.truck.load_cases.push_back(half);
  c.truck.strut_rear.gas_process = GasProcess::polytropic;
  c.truck.strut_rear.polytropic_exponent = 1.3;
  c.truck.strut_front.friction_force_N = 1234.5;
  c.controller.k_pitch = 0.625;
  c.controller.c_sky_rear_Nspm = 4.1e5 + 1.0 / 3.0;
  return c;
}

Scenario unusual_scenario() {
  Scenario s = fixtures::iso_scenario('D', 11.0, 2.5, 0.5, 7);
  s.longitudinal = {-1.5, 0.75, 0.5, 0.25};
  s.lateral = {0.8, 1.0, 0.25, 0.125};
  s.gas_temperature_K = 301.5;
  s.payload_fraction = 0.875;
  s.payload_offset_m = 0.3;
  s.initial_displacement[2] = 0.01;
  return s;
}

template <typename T>
std::vector<char> bytes_of(const T& value) {
  ByteWriter out;
  cluster::encode(out, value);
  return out.take();
}

// Same status, reason and metric names, and every value the same bits.
void require_identical(const RunResult& a, const RunResult& b) {
  REQUIRE(a.status == b.status);
  REQUIRE(a.reason == b.reason);
  REQUIRE(a.metrics.size() == b.metrics.size());
  for (std::size_t m = 0; m < a.metrics.size(); ++m) {
    INFO(a.metrics[m].first);
    REQUIRE(a.metrics[m].first == b.metrics[m].first);
    REQUIRE(std::memcmp(&a.metrics[m].second, &b.metrics[m].second, sizeof(double)) == 0);
  }
}

}  // namespace

TEST_CASE("a decoded candidate and scenario simulate to the original's metrics bit for bit") {
  const Candidate candidate = unusual_candidate();
  const Scenario scenario = unusual_scenario();
  const auto candidate_bytes = bytes_of(candidate);
  const auto scenario_bytes = bytes_of(scenario);
  ByteReader candidate_in(candidate_bytes), scenario_in(scenario_bytes);
  const Candidate candidate_back = cluster::decode_candidate(candidate_in);
  const Scenario scenario_back = cluster::decode_scenario(scenario_in);
  CHECK(candidate_in.done());
  CHECK(scenario_in.done());
  CHECK(bytes_of(candidate_back) == candidate_bytes);
  CHECK(bytes_of(scenario_back) == scenario_bytes);
  REQUIRE(scenario_back.road != scenario.road);  // a copy, not the same profile

  const RunResult original = simulate(scenario, candidate);
  REQUIRE(original.status == RunStatus::ok);
  require_identical(simulate(scenario_back, candidate_back), original);
}

TEST_CASE("run results round-trip with their status, reason and NaNs") {
  RunResult result;
  result.status = RunStatus::diverged;
  result.reason = "non-finite state at t = 1.25 s";
  result.metrics = {{"rms_heave_acc_mps2", std::numeric_limits<double>::quiet_NaN()},
                    {"bumpstop_hits", 3.0},
                    {"cab_rms_vertical_acc_mps2", -0.0}};
  const auto bytes = bytes_of(result);
  ByteReader in(bytes);
  require_identical(cluster::decode_run_result(in), result);
  CHECK(in.done());
}

TEST_CASE("a truncated message or a corrupt enum is an error, not a wrong value") {
  const auto bytes = bytes_of(unusual_candidate());
  for (const std::size_t cut : {std::size_t{0}, std::size_t{5}, bytes.size() / 2, bytes.size() - 1}) {
    ByteReader in(bytes.data(), cut);
    CHECK_THROWS_AS(cluster::decode_candidate(in), std::runtime_error);
  }
  ByteWriter out;
  out.i32(7);  // no RunStatus has this value
  ByteReader in(out.bytes());
  CHECK_THROWS_AS(cluster::decode_run_result(in), std::runtime_error);
}

TEST_CASE("the local cell executor gives the core's results, whatever the thread count") {
  const std::vector<Scenario> scenarios = {fixtures::iso_scenario('C', 13.9, 1.5, 0.5, 1),
                                           fixtures::iso_scenario('E', 8.0, 1.5, 0.5, 2)};
  std::vector<Candidate> candidates;
  for (int k = 0; k < 19; ++k) {
    Candidate c{fixtures::reference_truck(), fixtures::controller(k % 2 ? ControlLaw::skyhook : ControlLaw::passive)};
    c.controller.passive_opening = 0.1 + 0.04 * k;
    c.controller.c_sky_front_Nspm = 1.0e5 + 2.0e4 * k;
    candidates.push_back(c);
  }
  candidates[4].truck.strut_front.precharge_Pa = 1.0e5;  // cannot stand: infeasible
  cluster::LocalExecutor executor;
  for (const int threads : {1, 2, 3}) {
    INFO("threads " << threads);
    const cluster::RunGrid grid = executor.run(scenarios, candidates, threads);
    REQUIRE(grid.size() == scenarios.size());
    for (std::size_t s = 0; s < scenarios.size(); ++s) {
      const auto expected = simulate_batch(scenarios[s], candidates, 1);
      REQUIRE(grid[s].size() == candidates.size());
      for (std::size_t c = 0; c < candidates.size(); ++c) require_identical(grid[s][c], expected[c]);
    }
  }
  CHECK(executor.run(scenarios, {}, 2)[1].empty());
}

TEST_CASE("cells cover every candidate on every scenario once, in order") {
  for (const int n : {1, 5, 16, 17, 40}) {
    const auto cells = cluster::plan_cells(3, n, cluster::block_cell_size(3, n, 8));
    std::vector<int> covered(3 * n, 0);
    for (const auto& cell : cells) {
      REQUIRE(cell.count >= 1);
      REQUIRE(cell.count <= kBlockSize);
      for (int m = 0; m < cell.count; ++m) ++covered[cell.scenario * n + cell.first + m];
    }
    for (const int times : covered) CHECK(times == 1);
  }
}

TEST_CASE("a road spectrum round-trips, and spectral cells are spectral_run's whatever the thread count") {
  RoadSpectrum road;
  road.params.road_class = 'D';
  road.params.level = RoadLevel::upper;
  road.params.coherence_k = 0.375;
  road.params.harmonics = 3;
  road.params.noise_track_correlation = 0.25;
  road.filtered_noise = true;
  road.dx_m = 0.03125;
  road.tyre_envelope_m = 0.2;
  ByteWriter out;
  cluster::encode(out, road);
  ByteReader in(out.bytes());
  const RoadSpectrum back = cluster::decode_road_spectrum(in);
  CHECK(in.done());
  ByteWriter again;
  cluster::encode(again, back);
  CHECK(again.bytes() == out.bytes());
  CHECK(back.params.road_class == 'D');
  CHECK(back.params.level == RoadLevel::upper);
  CHECK(back.filtered_noise);

  // Two scenarios alike but for their seed: only the spectrum given sets the road.
  const std::vector<Scenario> scenarios = {fixtures::iso_scenario('C', 13.9, 1.5, 0.5, 1),
                                           fixtures::iso_scenario('C', 13.9, 1.5, 0.5, 2)};
  RoadSpectrum plain;
  RoadSpectrum rough = plain;
  rough.params.road_class = 'D';
  const std::vector<RoadSpectrum> spectra = {plain, rough};
  std::vector<Candidate> candidates;
  for (int k = 0; k < 5; ++k) {
    Candidate c{fixtures::reference_truck(), fixtures::controller(k % 2 ? ControlLaw::skyhook : ControlLaw::passive)};
    c.controller.passive_opening = 0.2 + 0.1 * k;
    candidates.push_back(c);
  }
  candidates[3].truck.strut_front.precharge_Pa = 1.0e5;  // cannot stand: infeasible
  cluster::LocalExecutor executor;
  for (const int threads : {1, 2}) {
    INFO("threads " << threads);
    const cluster::RunGrid grid = executor.run_spectral(scenarios, spectra, candidates, threads);
    REQUIRE(grid.size() == scenarios.size());
    for (std::size_t s = 0; s < scenarios.size(); ++s) {
      for (std::size_t c = 0; c < candidates.size(); ++c)
        require_identical(grid[s][c], spectral_run(scenarios[s], spectra[s], candidates[c]));
    }
    CHECK(grid[0][3].status == RunStatus::infeasible);
    CHECK(grid[0][0].status == RunStatus::ok);
  }
  // Class D has 4 times class C's PSD: about twice the heave, so each cell had its own
  // spectrum.
  const auto heave = [](const RunResult& r) { return r.metric("rms_heave_acc_mps2"); };
  const cluster::RunGrid grid = executor.run_spectral(scenarios, spectra, candidates, 2);
  CHECK(heave(grid[1][0]) > 1.5 * heave(grid[0][0]));
  CHECK_THROWS_AS(executor.run_spectral(scenarios, {plain}, candidates, 1), std::invalid_argument);
}
