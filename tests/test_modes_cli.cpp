// `hydroride modes` end to end: the files it writes, and one-line errors with exit code 2
// for a design with no static state, an empty or non-positive frequency range and a
// scenario whose road has no spectrum; --design applied to its own controller, as in
// simulate.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scratch_dir.hpp"
#include "sim_fixtures.hpp"

namespace {

const std::filesystem::path kDir = fixtures::scratch_dir("hydroride_test_modes");

const char* kStudy = R"(
[truck.point.cab]
x_behind_front_axle_m = 0.5
height_m = 5.0
[controller.passive]
[controller.skyhook]
[scenario.rough]
road_class = "D"
speed_kmh = 40
duration_s = 3.0
[scenario.slope]
road = "long_slope"
speed_kmh = 30
duration_s = 3.0
)";

std::string modes(int& code, const std::string& extra = "") {
  std::filesystem::create_directories(kDir);
  std::ofstream(kDir / "study.toml") << kStudy;
  return fixtures::run_command("modes " + (kDir / "study.toml").string() + " --out " + (kDir / "out").string() +
                                   " " + extra,
                               code);
}

void require_one_line_error(const std::string& output, int code, const std::string& words) {
  INFO(output);
  CHECK(code == 2);
  CHECK(output.find("hydroride: error: ") == 0);
  CHECK(output.find('\n') == output.size() - 1);
  CHECK_THAT(output, Catch::Contains(words));
}

}  // namespace

TEST_CASE("modes writes the modal table, the responses and the spectral RMS") {
  int code = -1;
  const std::string output = modes(code, "--points 20");
  INFO(output);
  REQUIRE(code == 0);
  CHECK_THAT(output, Catch::Contains("Scenario slope skipped"));
  std::ifstream in(kDir / "out" / "modes.json");
  const auto json = nlohmann::json::parse(in);
  REQUIRE(json.at("operating_points").size() == 2);  // rough x (passive, skyhook)
  const auto& passive = json["operating_points"][0];
  CHECK(passive.at("struts").at("front_left").at("damper") == "statistical");
  CHECK(passive.at("iterations").get<int>() > 1);
  CHECK(passive.at("modes").size() == 7);
  CHECK(json["operating_points"][1].at("struts").at("rear_left").at("damper") == "ideal_active");
  std::ifstream spectral_in(kDir / "out" / "spectral.json");
  const auto spectral = nlohmann::json::parse(spectral_in);
  CHECK(spectral.at("rough").at("passive").at("rms_heave_acc_mps2").get<double>() > 0.0);
  CHECK(spectral.at("rough").at("passive").at("cab_iso2631_wk_rms_mps2").get<double>() > 0.0);
  std::ifstream csv(kDir / "out" / "frequency_response.csv");
  std::string header;
  std::getline(csv, header);
  CHECK_THAT(header, Catch::StartsWith("scenario,controller,input,frequency_Hz,heave_acc_mps2_per_m"));
  CHECK_THAT(header, Catch::Contains("cab_vertical_acc_mps2_per_m") &&
                         Catch::Contains("rear_right_dyn_tyre_load_N_per_m"));
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  CHECK(rows == 2 * 3 * 20);  // operating points x input patterns x frequencies
}

TEST_CASE("modes rejects bad input in one line with exit code 2") {
  int code = -1;
  std::string output = modes(code, "--set strut.front.precharge_Pa=1.0e6");
  require_one_line_error(output, code, "infeasible design");
  CHECK_THAT(output, Catch::Contains("strut front, load case loaded") && Catch::Contains("static stroke"));
  output = modes(code, "--f-min-Hz 0");
  require_one_line_error(output, code, "--f-min-Hz");
  output = modes(code, "--f-min-Hz 10 --f-max-Hz 5");
  require_one_line_error(output, code, "frequency range is empty");
  output = modes(code, "--scenario slope");
  require_one_line_error(output, code, "not road = \"iso8608\"");
}

TEST_CASE("modes --design applies the design to its own controller only, as simulate does") {
  int code = -1;
  const std::string plain = modes(code);
  INFO(plain);
  REQUIRE(code == 0);
  std::ifstream plain_in(kDir / "out" / "modes.json");
  const auto before = nlohmann::json::parse(plain_in);
  // A softer front gas charge for the skyhook design: hardware, so a failsafe column too.
  std::ofstream(kDir / "best.json") << R"({"design": {"strut.front.precharge_Pa": 3.0e6}, "controller": "skyhook"})";
  const std::string designed = modes(code, "--design " + (kDir / "best.json").string());
  INFO(designed);
  REQUIRE(code == 0);
  std::ifstream designed_in(kDir / "out" / "modes.json");
  const auto after = nlohmann::json::parse(designed_in);
  REQUIRE(after.at("operating_points").size() == 3);
  const auto rate = [](const nlohmann::json& op) {
    return op.at("struts").at("front_left").at("spring_rate_Npm").get<double>();
  };
  const auto& passive = after["operating_points"][0];
  const auto& skyhook = after["operating_points"][1];
  const auto& failsafe = after["operating_points"][2];
  CHECK(passive.at("controller") == "passive");
  CHECK(skyhook.at("controller") == "skyhook");
  CHECK(failsafe.at("controller") == "skyhook_failsafe");
  CHECK(failsafe.at("law") == "passive");
  // The passive truck keeps the study's struts; the design and its failsafe carry the new one.
  CHECK(rate(passive) == rate(before["operating_points"][0]));
  CHECK(rate(skyhook) != rate(before["operating_points"][1]));
  CHECK(rate(failsafe) == rate(skyhook));
  std::ofstream(kDir / "nameless.json") << R"({"design": {"strut.front.precharge_Pa": 3.0e6}})";
  const std::string nameless = modes(code, "--design " + (kDir / "nameless.json").string());
  require_one_line_error(nameless, code, "expected a \"controller\"");
}
