// `hydroride simulate` end to end: the files it writes, and one-line errors with a
// non-zero exit for bad study files.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_fixtures.hpp"
#include "scratch_dir.hpp"

namespace {

const std::filesystem::path kDir = fixtures::scratch_dir("hydroride_test_simulate");

const char* kGoodStudy = R"(
[controller.passive]
[controller.skyhook]
c_sky_front_Nspm = 2.0e5
[scenario.short_c]
road_class = "C"
speed_kmh = 40
duration_s = 3.0
warmup_s = 1.0
)";

// Runs `simulate` on a study and returns its output; the exit code goes to `code`.
std::string simulate(const std::string& study_text, int& code, const std::string& extra = "") {
  const std::string study = fixtures::write_text(kDir, "study.toml", study_text);
  return fixtures::run_command("simulate " + study + " --out " + (kDir / "out").string() + " " + extra, code);
}

std::string with(const std::string& replace, const std::string& by) {
  return fixtures::replaced(kGoodStudy, replace, by);
}

}  // namespace

TEST_CASE("simulate writes metrics, the comparison and time series") {
  int code = -1;
  const std::string output = simulate(kGoodStudy, code, "--timeseries --record-every 10");
  INFO(output);
  REQUIRE(code == 0);
  const auto metrics = fixtures::read_json(kDir / "out" / "metrics.json");
  const auto& sky = metrics.at("short_c").at("skyhook");
  CHECK(sky.at("status") == "ok");
  CHECK(sky.at("rms_heave_acc_mps2").get<double>() > 0.0);
  CHECK(metrics.at("short_c").at("passive").at("bumpstop_hits").get<double>() == 0.0);
  CHECK(std::filesystem::exists(kDir / "out" / "comparison.md"));
  std::ifstream csv(kDir / "out" / "comparison.csv");
  std::string header;
  std::getline(csv, header);
  CHECK_THAT(header, Catch::StartsWith("scenario,metric,controller,status,value,improvement_over_passive_pct"));
  std::ifstream series(kDir / "out" / "short_c" / "skyhook.csv");
  std::string columns;
  std::getline(series, columns);
  CHECK_THAT(columns, Catch::StartsWith("time_s,") && Catch::Contains("rear_right_tyre_force_N"));
  int rows = 0;
  for (std::string line; std::getline(series, line);) ++rows;
  CHECK(rows == 300);  // 3 s at 1 ms, every 10th step
}

TEST_CASE("bad study files give one line naming the key and a non-zero exit") {
  struct Case { std::string study, expected; };
  const Case cases[] = {
      {with("warmup_s = 1.0", "warmup_s = 1.0\nspeeed_kmh = 3"), "scenario.short_c.speeed_kmh"},
      {with("duration_s = 3.0", "duration_s = \"long\""), "scenario.short_c.duration_s = \"long\": expected a number"},
      {with("[controller.skyhook]", "[controller.skyhook]\nlaw = \"skyhoook\""), "unknown control law 'skyhoook'"},
      {with("road_class = \"C\"", "road_class = \"Q\""), "road_class = \"Q\": expected an ISO 8608 class"},
      {with("warmup_s = 1.0", "warmup_s = 1.0\ndt_s = 0"), "scenario.short_c.dt_s = 0: must be > 0"},
      {with("warmup_s = 1.0", "warmup_s = 5.0"), "warmup_s = 5: must be shorter than duration_s"},
      {with("[controller.passive]", "[controller.passive]\npassive_opening = 1.5"), "passive_opening = 1.5: must be within [0, 1]"},
      {with("[scenario.short_c]", "[strut.front]\nbore_m = -0.1\n[scenario.short_c]"), "strut.front.bore_m = -0.1"},
      {"[controller.passive]\n[scenario.x]\nduration_s = 1\nload_case = \"half\"\n", "load_case = \"half\""},
      {"this is not toml", "not valid TOML"},
  };
  for (const auto& c : cases) {
    int code = 0;
    const std::string output = simulate(c.study, code);
    INFO(c.study);
    fixtures::check_one_line_error(output, code, c.expected);
    CHECK_THAT(output, Catch::Contains("study.toml"));
  }
}

TEST_CASE("a command-line override replaces a study value") {
  int code = 0;
  const std::string output = simulate(kGoodStudy, code, "--set scenario.short_c.road_class=Z");
  CHECK(code == 2);
  CHECK_THAT(output, Catch::Contains("scenario.short_c.road_class = \"Z\"") && Catch::Contains("--set"));
}

TEST_CASE("a scenario can drive over a measured road profile") {
  std::filesystem::create_directories(kDir);
  {
    std::ofstream csv(kDir / "haul_road.csv");
    csv << "x_m,z_left_m,z_right_m\n";
    for (int k = 0; k <= 400; ++k) {
      const double x = 0.5 * k;
      csv << x << "," << 0.02 * std::sin(0.7 * x) << "," << 0.015 * std::sin(0.5 * x + 1.0) << "\n";
    }
  }
  const std::string road_keys = "road = \"csv\"\nroad_file = \"haul_road.csv\"\n";
  int code = -1;
  std::string output = simulate(with("road_class = \"C\"", road_keys), code);
  INFO(output);
  CHECK(code == 0);
  CHECK_THAT(output, Catch::Contains("measured profile haul_road.csv"));
  // 40 km/h for 30 s needs 333 m of road; the file has 200 m.
  const std::string long_run = "[controller.passive]\n[scenario.long]\n" + road_keys +
                               "speed_kmh = 40\nduration_s = 30.0\n";
  output = simulate(long_run, code);
  CHECK(code == 2);
  CHECK_THAT(output, Catch::Contains("road_file") && Catch::Contains("the run needs it to x ="));
}
