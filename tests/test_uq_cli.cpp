// `hydroride sensitivity` and `hydroride uncertainty` end to end on a small study: the
// same numbers at 1 and 2 threads and in other batch sizes, a run cut short (a torn last
// row, as a kill leaves it) resumed to the uninterrupted run's files, a design compared
// with itself on common random numbers differs by exactly 0, and bad studies are one line
// naming the key, exit code 2.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "scratch_dir.hpp"
#include "cli_fixtures.hpp"
#include "study_parts.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kDir = fixtures::scratch_dir("hydroride_test_uq_cli");

const std::string kStudy =
    fixtures::study_of_controllers({"passive", "compensated_skyhook"}) +
    fixtures::class_c_road("short_c", 50, 3.0, 1.0) +
    fixtures::design("c_sky_front", {"controller.compensated_skyhook.c_sky_front_Nspm"}, "1.0e5", "3.0e6", "log") +
    fixtures::design("k_pitch", {"controller.compensated_skyhook.k_pitch"}, "0.0", "2.0") +
    fixtures::objective({"rms_heave_acc_mps2"}) +
    fixtures::optimize_head("compensated_skyhook") +
    R"(algorithms = ["GN_DIRECT_L"]
[uncertain.precharge_tolerance]
keys = ["strut.front.precharge_Pa", "strut.rear.precharge_Pa"]
factor = true
distribution = "normal"
mean = 1.0
std = 0.01
)" +
    fixtures::uncertain_payload_and_gas_temperature() +
    R"([sensitivity]
metrics = ["rms_heave_acc_mps2", "rms_pitch_acc_radps2"]
sobol_samples = 24
bootstrap = 20
morris_trajectories = 4
batch = 50
[uncertainty]
samples = 40
metrics = ["rms_heave_acc_mps2", "max_stroke_use"]
events = [{ metric = "max_stroke_use", event = "> 0.5" }]
batch = 16
)";

std::string with(const std::string& replace, const std::string& by) { return fixtures::replaced(kStudy, replace, by); }

using fixtures::read_json;
using fixtures::read_text;

// A bad study: exit code 2 and one line on stderr that names `key`.
void require_one_line_error(const std::string& command, const std::string& study_text, const std::string& key) {
  fixtures::check_bad_study(kDir, command, study_text, key);
}

}  // namespace

TEST_CASE("sensitivity: the same indices at 1 and 2 threads, any batch, and after a resume", "[uq][cli]") {
  const std::string study = fixtures::write_text(kDir, "study.toml", kStudy);
  const fs::path one = kDir / "one", two = kDir / "two", cut = kDir / "cut";
  fixtures::run_expecting("sensitivity " + study + " --out " + one.string() + " --threads 1", 0);
  fixtures::run_expecting(
      "sensitivity " + study + " --out " + two.string() + " --threads 2 --set sensitivity.batch=7", 0);
  const std::string json = read_text(one / "sensitivity.json");
  CHECK(json == read_text(two / "sensitivity.json"));
  CHECK(read_text(one / "sobol_indices.csv") == read_text(two / "sobol_indices.csv"));
  const auto parsed = nlohmann::json::parse(json);
  CHECK(parsed["sobol"]["evaluations"] == 24 * (5 + 2));
  CHECK(parsed["morris"]["evaluations"] == 4 * (5 + 1));
  for (const char* input : {"c_sky_front", "k_pitch", "precharge_tolerance", "payload", "gas_temperature"})
    CHECK(parsed["sobol"]["outputs"]["rms_heave_acc_mps2"]["indices"].contains(input));

  // A kill leaves some rows and a torn last one: --resume runs only the rest.
  fs::create_directories(cut);
  const std::string log = read_text(one / "evaluations.csv");
  std::size_t at = 0;
  for (int line = 0; line < 60; ++line) at = log.find('\n', at) + 1;
  std::ofstream(cut / "evaluations.csv") << log.substr(0, at + 40);
  fs::copy_file(one / "study.fingerprint", cut / "study.fingerprint");
  const std::string output =
      fixtures::run_expecting("sensitivity " + study + " --out " + cut.string() + " --resume", 0);
  CHECK(output.find("(59 replayed)") != std::string::npos);
  CHECK(read_text(cut / "sensitivity.json") == json);
  CHECK(read_text(cut / "evaluations.csv").size() > 0);

  // Without --resume an existing run is refused; a resume with another study too.
  int code = -1;
  std::string refused = fixtures::run_command("sensitivity " + study + " --out " + one.string(), code);
  CHECK(code == 2);
  CHECK(refused.find("--resume") != std::string::npos);
  const std::string other = fixtures::write_text(kDir, "other.toml", with("sobol_samples = 24", "sobol_samples = 25"));
  refused = fixtures::run_command("sensitivity " + other + " --out " + one.string() + " --resume", code);
  CHECK(code == 2);
  CHECK(refused.find("not of this study") != std::string::npos);
}

TEST_CASE("uncertainty: a design against itself on common random numbers differs by exactly 0", "[uq][cli]") {
  const std::string study = fixtures::write_text(kDir, "study.toml", kStudy);
  const fs::path out = kDir / "self";
  fixtures::run_expecting("uncertainty " + study + " --out " + out.string() + " --baseline study --threads 2", 0);
  const auto parsed = read_json(out / "uncertainty.json");
  REQUIRE(parsed["designs"].size() == 2);
  for (const char* metric : {"rms_heave_acc_mps2", "max_stroke_use"}) {
    const auto& d = parsed["comparison"]["outputs"][metric];
    CHECK(d["mean"] == 0.0);
    CHECK(d["low"] == 0.0);
    CHECK(d["high"] == 0.0);
    const auto& s = parsed["designs"][0]["outputs"][metric];
    CHECK(s["mean"]["low"] < s["mean"]["value"]);  // the inputs do spread the metric
    CHECK(s["std"]["value"] > 0.0);
  }
  const auto& event = parsed["designs"][0]["events"]["max_stroke_use.worst > 0.5"];
  CHECK(event["low"] <= event["probability"]);
  CHECK(event["probability"] <= event["high"]);
  CHECK(fs::exists(out / "samples.csv"));
}

TEST_CASE("sensitivity: bad studies are one line naming the key, exit code 2", "[uq][cli]") {
  require_one_line_error("sensitivity", with("keys = [\"strut.front.precharge_Pa\", \"strut.rear.precharge_Pa\"]",
                                             "key = \"strut.front.precharge_psi\""),
                         "uncertain.precharge_tolerance.key");
  require_one_line_error("sensitivity", with("std = 0.01", "std = -0.01"), "uncertain.precharge_tolerance.std");
  require_one_line_error("sensitivity", with("upper = 1.05", "upper = 0.5"), "uncertain.payload.upper");
  require_one_line_error("sensitivity", with("distribution = \"normal\"", "distribution = \"gaussian\""),
                         "uncertain.precharge_tolerance.distribution");
  require_one_line_error("sensitivity", with("sobol_samples = 24", "sobol_samples = 4"), "sensitivity.sobol_samples");
  require_one_line_error("sensitivity", with("bootstrap = 20", "bootstrap = 3"), "sensitivity.bootstrap");
  require_one_line_error("sensitivity", with("[\"rms_heave_acc_mps2\", \"rms_pitch_acc_radps2\"]", "[\"rms_heave\"]"),
                         "sensitivity.metrics");
  require_one_line_error("sensitivity", with("[sensitivity]", "[sensitivity_typo]"), "sensitivity");
}

TEST_CASE("uncertainty: bad studies are one line naming the key, exit code 2", "[uq][cli]") {
  require_one_line_error("uncertainty", with("samples = 40", "samples = 5"), "uncertainty.samples");
  require_one_line_error("uncertainty", with("event = \"> 0.5\"", "event = \"about 0.5\""), "uncertainty.events[0].event");
  require_one_line_error("uncertainty", with("metric = \"max_stroke_use\", event", "metric = \"stroke\", event"),
                         "uncertainty.events[0].metric");
  require_one_line_error("uncertainty", with("distribution = \"uniform\"\nlower = 0.8", "distribution = \"uniform\"\nlower = -0.8"),
                         "uncertain.payload.distribution");
}
