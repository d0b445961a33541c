// Studies with fidelity = "spectral" end to end: an optimize run on the linear model
// writes its confirmation and speed, gives the same best.json at 1 and 2 threads, and
// continues a log cut mid-row to the uninterrupted run's files; its confirmation gives
// each simulated objective its interval and, with [validation], the validation roads'
// objective, and a seed-only set's spectral figures print once without an interval; a
// spectral Pareto front is simulated at the end, each point's simulated objectives with
// their intervals (centred on them) and, with [validation], its validation roads'
// objectives, the same at 1 and 2 threads; a spectral uncertainty study runs; what has no
// spectral form (a bump scenario, a peak metric, an on-off law, a simulated term in a
// spectral study) is one line naming the file, key and value, and exit code 2, for
// optimize and pareto alike.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scratch_dir.hpp"
#include "sim_fixtures.hpp"
#include "study_parts.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kDir = fixtures::scratch_dir("hydroride_test_spectral_study_cli");

// The passive truck's orifices, screened on class C loaded and empty; the scenarios are
// short because only the confirmation simulates them.
const std::string kStudy =
    std::string(R"(
[study]
controllers = ["passive", "tuned"]
[controller.passive]
[controller.tuned]
law = "passive"
)") +
    fixtures::class_c_road("c_loaded", 50, 3.0, 1.0) +
    fixtures::class_c_road("c_empty", 50, 3.0, 1.0, "load_case = \"empty\"\n") +
    R"([scenario.slope]
road = "long_slope"
speed_kmh = 30
duration_s = 3.0
)" +
    fixtures::design("orifice_front", {"strut.front.orifice_diameter_m"}, "0.0005", "0.006", "log") +
    fixtures::design("orifice_rear", {"strut.rear.orifice_diameter_m"}, "0.0005", "0.006", "log") +
    fixtures::objective({"rms_heave_acc_mps2", "rms_pitch_acc_radps2"}) +
    fixtures::constraint("rms_dyn_tyre_load_ratio", "<=", "1.1") +
    "relative = true\n" +
    fixtures::optimize_head("tuned") +
    R"(fidelity = "spectral"
scenarios = ["c_loaded", "c_empty"]
algorithms = ["GN_DIRECT_L"]
max_evaluations = 40
local = "none"
)";

std::string write_study(const std::string& name, const std::string& text) {
  fs::create_directories(kDir);
  const auto path = kDir / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string with(std::string text, const std::string& replace, const std::string& by) {
  const auto at = text.find(replace);
  REQUIRE(at != std::string::npos);
  return text.replace(at, replace.size(), by);
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The log without its time column: what was computed, not when.
std::string without_times(const fs::path& csv) {
  std::ifstream in(csv);
  std::string out, line;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

std::string optimize(const std::string& study, const fs::path& out, int& code, const std::string& extra = "") {
  return fixtures::run_command("optimize " + study + " --out " + out.string() + " " + extra, code);
}

void require_one_line_error(const std::string& output, int code, const std::string& words) {
  INFO(output);
  CHECK(code == 2);
  CHECK_THAT(output, Catch::StartsWith("hydroride: error: "));
  CHECK(std::count(output.begin(), output.end(), '\n') == 1);
  CHECK_THAT(output, Catch::Contains(words));
}

}  // namespace

TEST_CASE("a spectral design study reports its confirmation and speed, and resumes to the same files") {
  const std::string study = write_study("screen.toml", kStudy);
  const fs::path one = kDir / "one", two = kDir / "two", cut = kDir / "cut";
  for (const auto& dir : {one, two, cut}) fs::remove_all(dir);
  int code = -1;
  std::string output = optimize(study, two, code, "--threads 2");
  INFO(output);
  REQUIRE(code == 0);
  output = optimize(study, one, code, "--threads 1");
  REQUIRE(code == 0);
  CHECK(read_text(one / "best.json") == read_text(two / "best.json"));
  CHECK(without_times(one / "evaluations.csv") == without_times(two / "evaluations.csv"));

  const auto best = nlohmann::json::parse(read_text(two / "best.json"));
  CHECK(best.at("fidelity") == "spectral");
  const auto& confirmation = best.at("time_domain_confirmation");
  REQUIRE(confirmation.at("designs").size() >= 3);
  const auto& first = confirmation["designs"][0];
  CHECK(first.at("spectral_rank") == 1);
  CHECK(first.at("spectral_objective").get<double>() == best.at("objective").get<double>());
  // The simulated objective is the simulator's figure, near the spectral one but not it.
  CHECK(first.at("time_objective").get<double>() != first.at("spectral_objective").get<double>());
  CHECK(first.at("time_objective").get<double>() == Approx(first.at("spectral_objective").get<double>()).epsilon(0.3));
  CHECK(first.at("time_metrics").at("c_loaded").contains("rms_heave_acc_mps2"));
  // Only metrics with a spectral form are columns of a spectral study.
  CHECK_FALSE(best.at("metrics").at("c_loaded").contains("max_stroke_use"));
  const std::string summary = read_text(two / "summary.md");
  CHECK_THAT(summary, Catch::Contains("Fidelity: **spectral**") && Catch::Contains("## Time-domain confirmation") &&
                          Catch::Contains("Rank correlation (Spearman)"));
  CHECK_THAT(summary, Catch::Contains("Speed of this session: ") && Catch::Contains("spectral evaluations at"));

  // A log cut in the middle of a row (a kill) continues to the same files.
  fs::create_directories(cut);
  for (const auto* name : {"evaluations.csv", "run.json"}) fs::copy_file(two / name, cut / name);
  const std::string log = read_text(two / "evaluations.csv");
  std::size_t at = 0;
  for (int line = 0; line < 20; ++line) at = log.find('\n', at) + 1;
  std::ofstream(cut / "evaluations.csv", std::ios::trunc) << log.substr(0, at + 17);
  output = optimize(study, cut, code, "--resume");
  INFO(output);
  REQUIRE(code == 0);
  CHECK(read_text(cut / "best.json") == read_text(two / "best.json"));
  CHECK(without_times(cut / "evaluations.csv") == without_times(two / "evaluations.csv"));
}

TEST_CASE("a spectral study's confirmation gives each simulated objective its interval over the roads, and the "
          "validation roads' objective; its seed-free figures print without intervals") {
  // Three seeds of one road (one spectral answer) and the empty truck, with validation roads.
  const std::string text = with(with(kStudy, "[design.orifice_front]",
                                     "[scenario_set.c_set]\ntemplate = \"c_loaded\"\ngrid = { seed = \"1..3\" }\n"
                                     "[validation]\nseeds = \"201..202\"\n[design.orifice_front]"),
                                "scenarios = [\"c_loaded\", \"c_empty\"]", "scenarios = [\"c_set\", \"c_empty\"]");
  const std::string study = write_study("intervals.toml", text);
  const fs::path out = kDir / "intervals";
  fs::remove_all(out);
  int code = -1;
  const std::string output = optimize(study, out, code, "--threads 2 --set optimize.max_evaluations=12");
  INFO(output);
  REQUIRE(code == 0);
  const auto best = nlohmann::json::parse(read_text(out / "best.json"));
  const auto& confirmation = best.at("time_domain_confirmation");
  CHECK(confirmation.at("validation_reference_status") == "ok");
  REQUIRE(confirmation.at("designs").size() >= 3);
  for (const auto& design : confirmation.at("designs")) {
    INFO(design.dump());
    for (const char* side : {"time", "validation"}) {
      const double objective = design.at(std::string(side) + "_objective").get<double>();
      const auto& interval = design.at(std::string(side) + "_objective_ci95");
      REQUIRE(interval.is_array());
      CHECK(interval[0].get<double>() <= objective);
      CHECK(objective <= interval[1].get<double>());
      CHECK(interval[0].get<double>() < interval[1].get<double>());  // simulated roads differ
      // Student's t about the per-road objectives' mean, which is this objective: centred
      // on it (an interval of another design or side would not be).
      CHECK(0.5 * (interval[0].get<double>() + interval[1].get<double>()) == Approx(objective).epsilon(1e-9));
    }
  }
  const std::string summary = read_text(out / "summary.md");
  CHECK_THAT(summary, Catch::Contains("| validation objective |") && Catch::Contains("95% interval over the roads"));
  // The set's spectral figures: the one value its three seeds share, no interval of noise.
  const auto table = summary.find("### c_set");
  REQUIRE(table != std::string::npos);
  const std::string section = summary.substr(table, summary.find("###", table + 3) - table);
  CHECK_THAT(section, !Catch::Contains("±") && Catch::Contains("| `rms_heave_acc_mps2` |"));
  CHECK_THAT(summary, Catch::Contains("seed-free"));
}

TEST_CASE("what has no spectral form is one line naming the file, key and value, and exit code 2") {
  struct Case {
    std::string command, study, expected;
  };
  const std::string pareto_table = R"([pareto]
controller = "tuned"
fidelity = "spectral"
reference_point = [1.5, 1.5]
methods = ["screen"]
[pareto.screen]
points = 8
[pareto.peer]
enabled = false
)";
  // Every scenario of the study, the slope among them.
  const std::string study = kStudy;
  const std::string pareto = study.substr(0, study.find("[optimize]")) + pareto_table;
  const Case cases[] = {
      {"optimize", with(kStudy, "scenarios = [\"c_loaded\", \"c_empty\"]", "scenarios = [\"c_loaded\", \"slope\"]"),
       "bad.toml: optimize.fidelity = \"spectral\": scenario slope is not a steady drive on an ISO 8608 road"},
      {"optimize", with(kStudy, "metric = \"rms_dyn_tyre_load_ratio\"", "metric = \"max_stroke_use\""),
       "bad.toml: constraint[0].metric = \"max_stroke_use\": has no spectral form"},
      {"optimize", with(kStudy, "[{ metric = \"rms_heave_acc_mps2\" }", "[{ metric = \"peak_heave_acc_mps2\" }"),
       "bad.toml: objective.terms[0].metric = \"peak_heave_acc_mps2\": has no spectral form"},
      {"optimize", with(kStudy, "law = \"passive\"", "law = \"skyhook_onoff\""),
       "bad.toml: optimize.fidelity = \"spectral\": controller tuned (skyhook_onoff)"},
      {"optimize",
       with(kStudy, "[{ metric = \"rms_heave_acc_mps2\" }", "[{ metric = \"rms_heave_acc_mps2\", fidelity = \"time\" }"),
       "bad.toml: objective.terms[0].fidelity = \"time\": the study evaluates every point spectrally"},
      // A spectral term of a simulated study on a scenario with no road spectrum.
      {"optimize",
       with(with(kStudy, "fidelity = \"spectral\"\nscenarios = [\"c_loaded\", \"c_empty\"]", ""),
            "[{ metric = \"rms_heave_acc_mps2\" }", "[{ metric = \"rms_heave_acc_mps2\", fidelity = \"spectral\" }"),
       "bad.toml: objective.terms[0].fidelity = \"spectral\": scenario slope is not a steady drive on an ISO 8608 road"},
      {"optimize", with(kStudy, "fidelity = \"spectral\"", "fidelity = \"linear\""),
       "bad.toml: optimize.fidelity = \"linear\""},
      {"pareto", pareto, "bad.toml: pareto.fidelity = \"spectral\": scenario slope is not a steady drive"},
  };
  for (const auto& c : cases) {
    INFO(c.expected);
    fs::remove_all(kDir / "bad");
    int code = -1;
    const std::string output = fixtures::run_command(
        c.command + " " + write_study("bad.toml", c.study) + " --out " + (kDir / "bad").string(), code);
    require_one_line_error(output, code, c.expected);
    CHECK_FALSE(fs::exists(kDir / "bad" / "evaluations.csv"));
  }
}

TEST_CASE("sensitivity and uncertainty studies take the study's spectral fidelity too") {
  // The compensated skyhook's ideal linear counterpart under uncertain payload, gas
  // temperature and precharge: each sample one linear model, no simulation.
  const std::string study =
    fixtures::study_of_controllers({"passive", "compensated_skyhook"}) +
    fixtures::class_c_road("c_loaded", 50, 3.0, 1.0) +
    fixtures::design("c_sky_front", {"controller.compensated_skyhook.c_sky_front_Nspm"}, "1.0e5", "3.0e6", "log") +
    fixtures::objective({"rms_heave_acc_mps2"}) +
    fixtures::optimize_head("compensated_skyhook") +
    R"(fidelity = "spectral"
algorithms = ["GN_DIRECT_L"]
)" +
    fixtures::uncertain_payload_and_gas_temperature() +
    R"([uncertainty]
samples = 24
metrics = ["rms_heave_acc_mps2", "rms_travel_m"]
)";
  int code = -1;
  fs::remove_all(kDir / "uq");
  std::string output = fixtures::run_command(
      "uncertainty " + write_study("uq.toml", study) + " --out " + (kDir / "uq").string(), code);
  INFO(output);
  REQUIRE(code == 0);
  const auto json = nlohmann::json::parse(read_text(kDir / "uq" / "uncertainty.json"));
  CHECK(json.dump().find("rms_travel_m") != std::string::npos);
  fs::remove_all(kDir / "uq_bad");
  output = fixtures::run_command("uncertainty " +
                                     write_study("uq_bad.toml", with(study, "\"rms_travel_m\"]", "\"max_stroke_use\"]")) +
                                     " --out " + (kDir / "uq_bad").string(),
                                 code);
  require_one_line_error(output, code, "uncertainty.metrics = (an array): 'max_stroke_use' has no spectral form");
}

TEST_CASE("a spectral Pareto study simulates its front at the end") {
  const std::string study = kStudy;
  const std::string text = study.substr(0, study.find("[optimize]")) + R"([pareto]
controller = "tuned"
fidelity = "spectral"
scenarios = ["c_loaded", "c_empty"]
reference_point = [1.5, 1.5]
methods = ["screen", "weighted"]
[pareto.screen]
points = 16
[pareto.weighted]
divisions = 2
evaluations = 10
[pareto.peer]
enabled = false
)";
  const fs::path out = kDir / "front";
  fs::remove_all(out);
  int code = -1;
  const std::string output =
      fixtures::run_command("pareto " + write_study("front.toml", text) + " --out " + out.string(), code);
  INFO(output);
  REQUIRE(code == 0);
  const auto front = nlohmann::json::parse(read_text(out / "front.json"));
  CHECK(front.at("fidelity") == "spectral");
  const auto& confirmation = front.at("time_domain_confirmation");
  REQUIRE(confirmation.at("points").size() == front.at("front_points").get<std::size_t>());
  REQUIRE(confirmation["points"].size() >= 1);
  // Simulated objectives near the spectral ones (within 30%), not equal to them.
  const double spectral = front["points"][0]["objectives"]["ride"].get<double>();
  const double simulated = confirmation["points"][0]["objectives"]["ride"].get<double>();
  CHECK(simulated != spectral);
  CHECK(simulated == Approx(spectral).epsilon(0.3));
  // The default attitude objective is an RMS of two means, not a mean over roads: no interval.
  CHECK(confirmation["points"][0]["objectives_ci95"]["ride"].is_array());
  CHECK(confirmation["points"][0]["objectives_ci95"]["attitude"].is_null());
  const std::string summary = read_text(out / "summary.md");
  CHECK_THAT(summary, Catch::Contains("## Time-domain confirmation") && Catch::Contains("Speed of this session: "));
}

TEST_CASE("a spectral Pareto front's confirmation gives each simulated objective its interval over the roads, and "
          "the validation roads' objectives, the same at 1 and 2 threads") {
  // Three seeds of one road and the empty truck, two "sum" objectives, validation roads.
  const std::string study = kStudy;
  const std::string text = with(study.substr(0, study.find("[optimize]")), "[design.orifice_front]",
                                "[scenario_set.c_set]\ntemplate = \"c_loaded\"\ngrid = { seed = \"1..3\" }\n"
                                "[validation]\nseeds = \"201..202\"\n[design.orifice_front]") +
                           R"([pareto]
controller = "tuned"
fidelity = "spectral"
scenarios = ["c_set", "c_empty"]
reference_point = [1.5, 1.5]
methods = ["screen", "weighted"]
[[pareto.objective]]
name = "heave"
terms = [{ metric = "rms_heave_acc_mps2" }]
[[pareto.objective]]
name = "pitch"
terms = [{ metric = "rms_pitch_acc_radps2" }]
[pareto.screen]
points = 12
[pareto.weighted]
divisions = 2
evaluations = 8
[pareto.peer]
enabled = false
)";
  const std::string file = write_study("front_intervals.toml", text);
  const fs::path one = kDir / "front_one", two = kDir / "front_two";
  int code = -1;
  for (const auto& [dir, threads] : {std::pair{one, 1}, std::pair{two, 2}}) {
    fs::remove_all(dir);
    const std::string output = fixtures::run_command(
        "pareto " + file + " --out " + dir.string() + " --threads " + std::to_string(threads), code);
    INFO(output);
    REQUIRE(code == 0);
  }
  CHECK(read_text(one / "front.json") == read_text(two / "front.json"));
  // summary.md up to its speed line, the one figure of the machine.
  const auto before_speed = [](const std::string& text) { return text.substr(0, text.find("Speed of this session")); };
  CHECK(before_speed(read_text(one / "summary.md")) == before_speed(read_text(two / "summary.md")));

  const auto front = nlohmann::json::parse(read_text(two / "front.json"));
  const auto& points = front.at("time_domain_confirmation").at("points");
  REQUIRE(points.size() == front.at("front_points").get<std::size_t>());
  REQUIRE(points.size() >= 1);
  for (const auto& point : points) {
    INFO(point.dump());
    for (const char* side : {"", "validation_"}) {
      for (const char* objective : {"heave", "pitch"}) {
        const double value = point.at(std::string(side) + "objectives").at(objective).get<double>();
        const auto& interval = point.at(std::string(side) + "objectives_ci95").at(objective);
        REQUIRE(interval.is_array());
        CHECK(interval[0].get<double>() <= value);
        CHECK(value <= interval[1].get<double>());
        CHECK(interval[0].get<double>() < interval[1].get<double>());  // simulated roads differ
        // Student's t about the per-road objectives' mean, which is this objective: centred
        // on it (bracketing alone lets another objective's wide interval pass).
        CHECK((interval[0].get<double>() + interval[1].get<double>()) / 2.0 == Approx(value).epsilon(1e-9));
      }
    }
  }
  // The validation column is the Validation section's run of the same points.
  for (std::size_t p = 0; p < points.size(); ++p)
    CHECK(points[p].at("validation_objectives") == front.at("points")[p].at("validation").at("objectives"));
  const std::string summary = read_text(two / "summary.md");
  const std::string section = summary.substr(summary.find("## Time-domain confirmation"));
  CHECK_THAT(section, Catch::Contains("| validation objectives |") && Catch::Contains("95% interval over the roads"));
}
