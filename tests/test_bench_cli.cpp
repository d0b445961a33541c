// `hydroride bench` end to end on a small batch: bench.json carries every figure the
// benchmark promises, and they agree with one another. (How fast is measured by the
// benchmark itself, never asserted here.)
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "sim_fixtures.hpp"
#include "scratch_dir.hpp"

namespace {

// Runs `bench <options> --out <a scratch dir>` and reads the JSON file it writes.
nlohmann::json run_bench(const std::string& options, const std::string& scratch, const std::string& file) {
  const auto dir = fixtures::scratch_dir(scratch);
  std::filesystem::remove_all(dir);
  int code = -1;
  const std::string output = fixtures::run_command("bench " + options + " --out " + dir.string(), code);
  INFO(output);
  REQUIRE(code == 0);
  std::ifstream in(dir / file);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("bench writes bench.json with its figures, consistent with each other") {
  const auto bench = run_bench("--candidates 8 --repeats 1 --threads 2", "hydroride_test_bench", "bench.json");
  CHECK(bench.at("candidates") == 8);
  CHECK(bench.at("threads") == 2);
  CHECK(bench.at("block_size").get<int>() >= 1);
  for (const char* key : {"evals_per_s_1_thread", "evals_per_s_all_threads", "lone_candidate_ms",
                          "road_generation_ms", "cpu_ms_per_eval_1_thread", "cpu_ms_per_eval_all_threads"}) {
    INFO(key);
    CHECK(bench.at(key).get<double>() > 0.0);
  }
  const double one = bench.at("evals_per_s_1_thread"), all = bench.at("evals_per_s_all_threads");
  CHECK(bench.at("parallel_efficiency").get<double>() == Approx(all / (2 * one)).epsilon(1e-12));
  // One thread's wall time is at least its CPU time's share of the work (less than 1% of
  // clock granularity aside): evaluations/s cannot exceed 1000 / CPU ms per evaluation.
  CHECK(one <= 1.01 * 1000.0 / bench.at("cpu_ms_per_eval_1_thread").get<double>());
  REQUIRE(bench.at("cost_against_duration").size() == 3);
  REQUIRE(bench.at("cost_against_candidates").size() == 3);
  for (const auto& row : bench.at("cost_against_duration")) {
    CHECK(row.at("wall_s").get<double>() > 0.0);
    CHECK(row.at("peak_rss_MB").get<double>() > 0.0);
  }
  CHECK(bench.at("machine").at("cores").get<int>() >= 1);
  CHECK(!bench.at("machine").at("cpu_model").get<std::string>().empty());
}

TEST_CASE("bench --frame-cost writes each case's cost, its share of the throughput and the fastest turns'") {
  const auto bench = run_bench("--frame-cost --candidates 4 --repeats 3 --threads 2", "hydroride_test_bench_frame",
                               "bench_frame_metrics.json");
  REQUIRE(bench.at("runs").size() == 3);  // 1 thread, 2 threads, 1 thread with a cab point
  for (const auto& [name, run] : bench.at("runs").items()) {
    INFO(name);
    REQUIRE(run.at("cost_pct_cpu_per_turn").size() == 3);
    // A time cost of c% takes c / (1 + c/100)% of the throughput, and the transform is
    // monotone, so the medians of three turns correspond.
    const double cost = run.at("cost_pct_cpu_median");
    CHECK(run.at("throughput_loss_pct_cpu_median").get<double>() ==
          Approx(100.0 * (1.0 - 1.0 / (1.0 + cost / 100.0))).margin(1e-9));
    CHECK(std::isfinite(run.at("cost_pct_cpu_fastest").get<double>()));
    const double with_ms = run.at("cpu_ms_per_eval_with"), without_ms = run.at("cpu_ms_per_eval_without");
    CHECK(with_ms > 0.0);
    CHECK(without_ms > 0.0);
  }
}
