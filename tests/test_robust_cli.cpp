// Statistically honest studies end to end: `simulate` over a set reports means with
// intervals, `--design` gives only the designed controller the design (the passive
// column stays bit for bit), and `optimize` reports its best design on held-out
// validation roads, with the overfitting warning when it falls short there.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scratch_dir.hpp"
#include "cli_fixtures.hpp"
#include "study_parts.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kDir = fixtures::scratch_dir("hydroride_test_robust_cli");

const std::string kStudy =
    fixtures::study_of_controllers({"passive", "compensated_skyhook"}, "scenarios = [\"roads\"]\n") +
    fixtures::class_c_road("short_c", 50, 3.0, 1.0) +
    R"([scenario_set.roads]
template = "short_c"
grid = { seed = "1..4" }
)";

using fixtures::read_json;

}  // namespace

TEST_CASE("simulate over a set reports each road, and the set's mean with its interval") {
  const std::string study = fixtures::write_text(kDir, "set.toml", kStudy);
  const std::string output = fixtures::run_expecting("simulate " + study + " --out " + (kDir / "set").string(), 0);
  const auto metrics = read_json(kDir / "set" / "metrics.json");
  CHECK(metrics.size() == 4);
  CHECK(metrics.contains("short_c/seed=3"));
  std::ifstream csv(kDir / "set" / "comparison.csv");
  std::string header, row;
  std::getline(csv, header);
  CHECK_THAT(header, Catch::Contains("scenarios,value_ci95_low,value_ci95_high,improvement_ci95_low_pct"));
  bool found = false;
  while (std::getline(csv, row)) {
    if (row.rfind("roads,rms_heave_acc_mps2,compensated_skyhook,ok,", 0) != 0) continue;
    found = true;
    // The mean is the mean of the four roads' values.
    double sum = 0.0;
    for (int seed = 1; seed <= 4; ++seed)
      sum += metrics.at("short_c/seed=" + std::to_string(seed)).at("compensated_skyhook").at("rms_heave_acc_mps2").get<double>();
    std::stringstream fields(row);
    std::vector<std::string> cells;
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    REQUIRE(cells.size() == 12);
    CHECK(std::stod(cells[4]) == Approx(sum / 4.0).epsilon(1e-9));
    CHECK(cells[7] == "4");
    CHECK(std::stod(cells[8]) < std::stod(cells[4]));
    CHECK(std::stod(cells[9]) > std::stod(cells[4]));
  }
  CHECK(found);
  // The full table in comparison.md, the terminal's summary with the paired intervals.
  CHECK_THAT(fixtures::read_text(kDir / "set" / "comparison.md"), Catch::Contains("### roads") && Catch::Contains(" ± "));
  CHECK_THAT(output, Catch::Contains("roads (4 roads, their mean; improvement over passive with its 95% interval)") &&
                         Catch::Contains("% ["));
}

TEST_CASE("simulate --design gives the designed controller the design and leaves passive bit for bit") {
  const std::string study = fixtures::write_text(kDir, "design.toml", kStudy);
  fixtures::write_text(kDir, "best.json", R"({"design": {"controller.compensated_skyhook.k_roll": 0.5,
                                     "strut.front.precharge_Pa": 3.2e6,
                                     "strut.rear.orifice_diameter_m": 0.004},
                          "controller": "compensated_skyhook"})");
  fixtures::run_expecting("simulate " + study + " --out " + (kDir / "plain").string(), 0);
  fixtures::run_expecting(
      "simulate " + study + " --out " + (kDir / "designed").string() + " --design " + (kDir / "best.json").string(), 0);
  const auto plain = read_json(kDir / "plain" / "metrics.json");
  const auto designed = read_json(kDir / "designed" / "metrics.json");
  for (const auto& [scenario, controllers] : plain.items()) {
    // The dump of a double is its shortest round-trip text: equal text, equal bits.
    CHECK(controllers.at("passive").dump() == designed.at(scenario).at("passive").dump());
    CHECK(controllers.at("compensated_skyhook").dump() != designed.at(scenario).at("compensated_skyhook").dump());
    // The design changes hardware: its struts with the valve at the passive opening.
    const auto& failsafe = designed.at(scenario).at("compensated_skyhook_failsafe");
    CHECK(failsafe.at("status") == "ok");
    CHECK(failsafe.dump() != controllers.at("passive").dump());
  }
  // Gains alone change no hardware: no failsafe column.
  fixtures::write_text(kDir, "gains.json",
                       R"({"design": {"controller.compensated_skyhook.k_roll": 0.5}, "controller": "compensated_skyhook"})");
  fixtures::run_expecting(
      "simulate " + study + " --out " + (kDir / "gains").string() + " --design " + (kDir / "gains.json").string(), 0);
  CHECK_FALSE(read_json(kDir / "gains" / "metrics.json").at("short_c/seed=1").contains("compensated_skyhook_failsafe"));
  fixtures::write_text(kDir, "nameless.json", R"({"design": {"strut.front.precharge_Pa": 3.2e6}})");
  int code = -1;
  const std::string output = fixtures::run_command(
      "simulate " + study + " --out " + (kDir / "x").string() + " --design " + (kDir / "nameless.json").string(), code);
  CHECK(code == 2);
  CHECK_THAT(output, Catch::Contains("nameless.json") && Catch::Contains("\"controller\""));
}

TEST_CASE("bad sets and aggregates are one line naming the key, exit 2") {
  const std::string base = kStudy;
  const std::string tail = "\n" +
    fixtures::design("k_roll", {"controller.compensated_skyhook.k_roll"}, "0.0", "2.0") +
    fixtures::optimize_head("compensated_skyhook") +
    R"(algorithms = ["GN_DIRECT_L"]
max_evaluations = 4
local = "none"
)";
  struct Case { std::string text, command, expected; };
  const Case cases[] = {
      {base + "[scenario_set.empty]\ntemplate = \"short_c\"\n", "simulate", "scenario_set.empty]: an empty set"},
      {base + "[scenario_set.none]\ntemplate = \"short_c\"\ngrid = { seed = \"4..1\" }\n", "simulate",
       "scenario_set.none.grid.seed = \"4..1\": a range with no members"},
      {base + tail + "[objective]\nterms = [{ metric = \"rms_roll_acc_radps2\", aggregate = \"quantile\", q = 1.5 }]\n",
       "optimize", "q = 1.5: a quantile level must lie in (0, 1)"},
      {base + tail + "[objective]\nterms = [{ metric = \"rms_roll_acc_radps2\" }]\n[[constraint]]\n"
                     "metric = \"wheel_lift_fraction\"\naggregate = \"probability\"\nvalue = 0.1\n",
       "optimize", "needs an event"},
      {base + tail + "[objective]\nterms = [{ metric = \"rms_roll_acc_radps2\" }]\n[[constraint]]\n"
                     "metric = \"bumpstop_hits\"\naggregate = \"probability\"\nvalue = 1.5\n",
       "optimize", "a probability bound must lie in [0, 1]"},
      {base + tail + "[objective]\nterms = [{ metric = \"rms_roll_acc_radps2\", scenarios = [\"nope\"] }]\n",
       "optimize", "'nope' is not among the evaluated scenarios or sets"},
  };
  for (const auto& c : cases) {
    INFO(c.text);
    fixtures::check_bad_study(kDir, c.command, c.text, c.expected);
  }
}

TEST_CASE("a design tuned on one road is validated on others, with a warning where it falls short") {
  // Tuned on one short road, the search fits that road's realization; on 12 others its
  // improvement is smaller, and the summary says so.
  const std::string study = fixtures::write_text(kDir, "overfit.toml",
    fixtures::study_of_controllers({"passive", "compensated_skyhook"}, "scenarios = [\"one_road\"]\n") +
    R"([scenario.one_road]
road_class = "D"
speed_kmh = 50
duration_s = 2.5
warmup_s = 0.5
seed = 5
[validation]
seeds = "201..212"
)" +
    fixtures::design("c_sky_front", {"controller.compensated_skyhook.c_sky_front_Nspm"}, "3.0e4", "1.0e7", "log") +
    fixtures::design("c_sky_rear", {"controller.compensated_skyhook.c_sky_rear_Nspm"}, "3.0e4", "1.0e7", "log") +
    fixtures::design("k_roll", {"controller.compensated_skyhook.k_roll"}, "0.0", "3.0") +
    fixtures::design("orifice_rear", {"strut.rear.orifice_diameter_m"}, "0.0005", "0.006", "log") +
    fixtures::objective({"peak_roll_acc_radps2"}) +
    fixtures::optimize_head("compensated_skyhook") +
    R"(algorithms = ["GN_CRS2_LM"]
searches = 2
max_evaluations = 150
local = "none"
)");
  fixtures::run_expecting("optimize " + study + " --out " + (kDir / "overfit").string(), 0);
  const auto best = read_json(kDir / "overfit" / "best.json");
  REQUIRE(best.contains("validation"));
  const auto& validation = best.at("validation");
  CHECK(validation.at("metrics").size() == 12);
  const auto& train = best.at("training").at("one_road").at("peak_roll_acc_radps2").at("improvement_pct");
  const auto& held = validation.at("statistics").at("one_road").at("peak_roll_acc_radps2").at("improvement_pct");
  const double trained = train.at("mean").get<double>();
  const double high = held.at("ci95")[1].get<double>();
  const std::string summary = fixtures::read_text(kDir / "overfit" / "summary.md");
  CHECK_THAT(summary, Catch::Contains("## Validation (roads the searches never saw)") &&
                          Catch::Contains("### Training against validation"));
  // The warning is there exactly when the training improvement lies above the
  // validation interval, and this study is built so that it does.
  CHECK(trained > high);
  CHECK(validation.at("warnings").size() == 1);
  CHECK_THAT(summary, Catch::Contains("**Warning:** peak_roll_acc_radps2 on one_road") &&
                          Catch::Contains("(overfitting)"));
}
