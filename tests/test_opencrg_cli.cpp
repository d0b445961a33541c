// OpenCRG roads through the program (docs/model.md 4.4): `hydroride road --to-opencrg`
// writes what road.csv holds, a study drives road = "opencrg" (the shipped example too),
// and bad surfaces or keys are one line on stderr with exit code 2.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_fixtures.hpp"
#include "hydroride/studies/opencrg_file.hpp"
#include "hydroride/studies/opencrg_road.hpp"
#include "hydroride/studies/road_csv.hpp"
#include "hydroride/studies/study.hpp"
#include "scratch_dir.hpp"

using namespace hydroride;
using Catch::Contains;

namespace {

const std::filesystem::path kDir = fixtures::scratch_dir("hydroride_test_opencrg_cli");

// A straight surface, u = 0..60 m by 1 m, long sections at v = -3, 0, 3 m: the left side
// 0.01 m higher than the centre, the right side 0.01 m lower, a 0.05 m step at u = 30 m.
std::string surface(const std::string& format_line = "#:LRFI", int rows = 61) {
  std::string text = "$CT\ntest surface\n$\n$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1\nREFERENCE_LINE_END_U = 60\n"
                     "LONG_SECTION_V_RIGHT = -3\nLONG_SECTION_V_INCREMENT = 3\n$\n$KD_Definition\n" +
                     format_line + "\nD:long section 1,m\nD:long section 2,m\nD:long section 3,m\n$\n$$$$\n";
  char row[64];
  for (int i = 0; i < rows; ++i) {
    const double step = i >= 30 ? 0.05 : 0.0;
    std::snprintf(row, sizeof row, "%10.4f%10.4f%10.4f\n", step - 0.01, step, step + 0.01);
    text += row;
  }
  return text;
}

std::string study(const std::string& extra = "") {
  return "[controller.passive]\n[scenario.crg]\nroad = \"opencrg\"\nroad_file = \"road.crg\"\n"
         "speed_kmh = 20\nduration_s = 3.0\n" + extra;
}

// Writes the surface and the study beside it and runs simulate; returns its output.
std::string simulate(const std::string& surface_text, const std::string& study_text, int& code) {
  fixtures::write_text(kDir, "road.crg", surface_text);
  const std::string file = fixtures::write_text(kDir, "study.toml", study_text);
  return fixtures::run_command("simulate " + file + " --out " + (kDir / "out").string(), code);
}

}  // namespace

TEST_CASE("hydroride road --to-opencrg writes the tracks road.csv holds, KDBI bit for bit") {
  // The track width also sets the harmonic road's coherence: the same in both.
  const std::string options =
      " --road-class D --length-m 300 --road-dx-m 0.05 --x-start-m -20 --seed 4 --road-track-m 4.8";
  fixtures::run_expecting("road" + options + " --out " + (kDir / "csv").string(), 0);
  const RoadProfile csv = studies::read_road_csv(kDir / "csv" / "road.csv", 0.05);
  for (const char* format : {"kdbi", "ldfi"}) {
    INFO(format);
    const auto file = kDir / (std::string("road.") + format + ".crg");
    const std::string output = fixtures::run_expecting(
        "road" + options + " --to-opencrg " + file.string() + " --opencrg-format " + format, 0);
    CHECK_THAT(output, Contains("wrote " + file.string()));
    const studies::CrgSurface s = studies::read_opencrg(file);
    CHECK(s.v_m == std::vector<double>{-2.4, 2.4});
    CHECK(s.u_start_m == -20.0);
    REQUIRE(s.n_u == csv.z_left_m.size());
    const auto left = studies::crg_heights_along(s, 2.4), right = studies::crg_heights_along(s, -2.4);
    if (std::string(format) == "kdbi") {
      CHECK(std::memcmp(left.data(), csv.z_left_m.data(), 8 * left.size()) == 0);
      CHECK(std::memcmp(right.data(), csv.z_right_m.data(), 8 * right.size()) == 0);
    } else {
      for (std::size_t i = 0; i < left.size(); i += 97) {
        CHECK(left[i] == Approx(csv.z_left_m[i]).epsilon(5e-14).margin(1e-300));
        CHECK(right[i] == Approx(csv.z_right_m[i]).epsilon(5e-14).margin(1e-300));
      }
    }
  }
}

TEST_CASE("a written road in a scenario is the CSV road less the tracks' mean at the start") {
  const std::string options = " --road-class D --length-m 100 --road-dx-m 0.05 --x-start-m -30 --seed 2";
  fixtures::run_expecting("road" + options + " --out " + (kDir / "same").string(), 0);
  fixtures::run_expecting("road" + options + " --to-opencrg " + (kDir / "same" / "road.crg").string(), 0);
  const std::string keys = "speed_kmh = 20\nduration_s = 3.0\nroad_dx_m = 0.01\n";
  const std::string file = fixtures::write_text(
      kDir / "same", "study.toml",
      "[controller.passive]\n[scenario.csv]\nroad = \"csv\"\nroad_file = \"road.csv\"\n" + keys +
          "[scenario.crg]\nroad = \"opencrg\"\nroad_file = \"road.crg\"\nroad_start_m = 0\n" + keys);
  const studies::Study study = studies::load_study(studies::study_document(file, {}));
  REQUIRE(study.scenarios.size() == 2);
  const auto road = [&study](const std::string& name) -> const RoadProfile& {
    for (const auto& scenario : study.scenarios)
      if (scenario.name == name) return *scenario.road;
    FAIL("no scenario " << name);
    throw;
  };
  const RoadProfile& csv = road("csv");
  const RoadProfile& crg = road("crg");
  REQUIRE(crg.z_left_m.size() == csv.z_left_m.size());
  CHECK(crg.x_start_m == csv.x_start_m);
  const auto at_start = csv.at(0.0);
  const double datum = 0.5 * (at_start.z_left_m + at_start.z_right_m);
  CHECK(std::abs(datum) > 1e-3);  // the shift is there to be seen
  // Past the 10 m blend-in both are the same linear interpolation of the same samples.
  std::size_t compared = 0;
  for (std::size_t k = 0; k < csv.z_left_m.size(); ++k) {
    if (csv.x_start_m + static_cast<double>(k) * csv.dx_m < csv.x_start_m + 10.0) continue;
    CHECK(crg.z_left_m[k] == Approx(csv.z_left_m[k] - datum).margin(1e-12));
    CHECK(crg.z_right_m[k] == Approx(csv.z_right_m[k] - datum).margin(1e-12));
    ++compared;
  }
  CHECK(compared > 1000);
}

TEST_CASE("hydroride road --to-opencrg refuses what it cannot write") {
  int code = -1;
  std::string output = fixtures::run_command("road --length-m 10 --to-opencrg x.crg --out " + kDir.string(), code);
  fixtures::check_one_line_error(output, code, "--out and --to-opencrg");
  output = fixtures::run_command("road --length-m 10 --to-opencrg " + (kDir / "x.crg").string() +
                                     " --opencrg-format krbi", code);
  fixtures::check_one_line_error(output, code, "--opencrg-format = krbi: expected kdbi or ldfi");
  output = fixtures::run_command("road --length-m 10 --opencrg-format ldfi --out " + (kDir / "r").string(), code);
  fixtures::check_one_line_error(output, code, "--opencrg-format applies to --to-opencrg only");
  output = fixtures::run_command("road --length-m 10 --road long_slope --road-track-m 0 --to-opencrg " +
                                     (kDir / "x.crg").string(), code);
  fixtures::check_one_line_error(output, code, "--road-track-m = 0");
  CHECK(!std::filesystem::exists(kDir / "x.crg"));
}

TEST_CASE("a scenario drives an OpenCRG surface, and the shipped example runs") {
  int code = -1;
  std::string output = simulate(surface(), study("road_lateral_offset_m = 0.2\nroad_start_m = 10\n"), code);
  INFO(output);
  CHECK(code == 0);
  CHECK_THAT(output, Contains("OpenCRG surface road.crg (LRFI, v = 0.2 m)"));
  const auto example = std::filesystem::path(HYDRORIDE_SOURCE_DIR) / "studies" / "examples" / "opencrg_road.toml";
  output = fixtures::run_expecting("simulate " + example.string() + " --out " + (kDir / "example").string(), 0);
  CHECK_THAT(output, Contains("OpenCRG surface haul_road.crg"));
  const auto metrics = fixtures::read_json(kDir / "example" / "metrics.json");
  CHECK(metrics.at("haul_road_20kmh").at("passive").at("status") == "ok");
}

TEST_CASE("bad OpenCRG surfaces and keys are one line and exit code 2") {
  struct Case {
    std::string surface, study, expected;
  };
  std::string cut = surface();
  cut.resize(cut.size() - 13);
  const std::vector<Case> cases = {
      {"$ROAD_CRG\n" + surface(), study(), "road.crg:1: not an OpenCRG file"},
      {surface("#:LRFX"), study(), "road.crg:11: unknown data format #:LRFX"},
      {cut, study(), "road.crg:77: 18 characters; this record holds 3 fields"},
      {surface("#:LRFI", 50), study(), "REFERENCE_LINE_END_U = 60, but the data hold 50 cross sections"},
      {surface("#:KRBI"), study(), "bytes of data: not"},
      {surface(), study("road_lateral_offset_m = 0.5\n"),
       "road_lateral_offset_m = 0.5: a wheel track at v = 3.15 m (track 5.3 m) is off the surface"},
      {surface(), study("road_start_m = 70\n"), "road_start_m = 70: must lie on the surface, u = 0 .. 60 m"},
      {surface(), study("road_start_m = 50\n"), "road_file = \"road.crg\": the surface ends at x = 10 m"},
      {surface(), study("bump_height_m = 0.1\n"), "bump_height_m"},
  };
  for (const auto& c : cases) {
    INFO(c.expected);
    int code = -1;
    const std::string output = simulate(c.surface, c.study, code);
    fixtures::check_one_line_error(output, code, c.expected);
  }
}
