// `hydroride fit` and the sign conventions of bench tables: a damper curve generated here
// in both conventions (v > 0 and F > 0 in compression, as hydroride; or in rebound, as
// many dynamometers). Read with the right convention the rebound-positive table fits
// exactly as its mirror image does; read as compression-positive it fits badly and the
// warning asks whether it is rebound-positive. Several files, each at its own opening,
// fit as the one file holding them all.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scratch_dir.hpp"
#include "cli_fixtures.hpp"

using Catch::Contains;

namespace {

namespace fs = std::filesystem;
const fs::path kDir = fixtures::scratch_dir("hydroride_test_fit_convention_cli");

struct Row {
  double velocity_mps, opening, force_N;
};

// The bench curve of the reference front strut with its check valves moved, so that the
// damper is markedly harder one way than the other, and some noise.
const std::vector<Row>& curve() {
  static const std::vector<Row> rows = [] {
    fs::create_directories(kDir);
    const std::string file = (kDir / "generated" / "bench.csv").string();
    fixtures::run_expecting("bench-data --axle front --set strut.front.check_discharge_coeff=0.5 --noise-N 300 "
                            "--seed 4 --out " + (kDir / "generated").string(),
                            0);
    std::vector<Row> read;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#' || line[0] == 'v') continue;
      Row row{};
      REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%lf", &row.velocity_mps, &row.opening, &row.force_N) == 3);
      read.push_back(row);
    }
    REQUIRE(read.size() == 205);
    return read;
  }();
  return rows;
}

// The curve as a table in `sign` (+1 compression-positive, -1 rebound-positive), with
// `head` lines first, only the rows whose opening passes `keep`, and the opening column
// only when `with_opening`.
std::string write_table(const std::string& name, double sign, const std::string& head = "",
                        bool (*keep)(double) = nullptr, bool with_opening = true) {
  const std::vector<Row>& rows = curve();  // makes kDir too
  const fs::path path = kDir / name;
  std::ofstream out(path);
  out << head << (with_opening ? "velocity_m_per_s,valve_opening,force_N\n" : "velocity_m_per_s,force_N\n");
  char text[128];
  for (const Row& row : rows) {
    if (keep && !keep(row.opening)) continue;
    if (with_opening)
      std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g\n", sign * row.velocity_mps, row.opening, sign * row.force_N);
    else
      std::snprintf(text, sizeof text, "%.17g,%.17g\n", sign * row.velocity_mps, sign * row.force_N);
    out << text;
  }
  return path.string();
}

struct Fit {
  int code = -1;
  std::string output;
  nlohmann::json json;
};

Fit fit(const std::string& arguments, const std::string& out) {
  Fit result;
  fs::remove_all(kDir / out);
  result.output =
      fixtures::run_command("fit " + arguments + " --axle front --out " + (kDir / out).string(), result.code);
  if (result.code == 0) result.json = fixtures::read_json(kDir / out / "fit.json");
  return result;
}

void check_same_coefficients(const nlohmann::json& a, const nlohmann::json& b) {
  for (const auto& [key, entry] : a.at("coefficients").items()) {
    INFO(key);
    CHECK(entry.at("value").get<double>() == b.at("coefficients").at(key).at("value").get<double>());
  }
  CHECK(a.at("r2").get<double>() == b.at("r2").get<double>());
}

const char* kQuestion = "is the table rebound-positive?";

}  // namespace

TEST_CASE("a rebound-positive table fitted with --convention rebound-positive equals the fit of its mirror") {
  const Fit ours = fit(write_table("compression.csv", 1.0), "ours");
  INFO(ours.output);
  REQUIRE(ours.code == 0);
  CHECK(ours.json.at("r2").get<double>() > 0.999);
  CHECK(ours.json.at("convention") == "compression-positive");
  CHECK_FALSE(ours.json.at("mirrored").at("fits_better").get<bool>());
  CHECK(ours.json.at("mirrored").at("r2").get<double>() < ours.json.at("r2").get<double>());
  CHECK(ours.output.find(kQuestion) == std::string::npos);

  const std::string rebound = write_table("rebound.csv", -1.0);
  const Fit told = fit(rebound + " --convention rebound-positive", "told");
  INFO(told.output);
  REQUIRE(told.code == 0);
  CHECK(told.json.at("convention") == "rebound-positive");
  check_same_coefficients(told.json, ours.json);

  // The same when the file says it, in a comment line.
  const Fit stated = fit(write_table("rebound_stated.csv", -1.0, "# convention = rebound-positive\n"), "stated");
  INFO(stated.output);
  REQUIRE(stated.code == 0);
  check_same_coefficients(stated.json, ours.json);
}

TEST_CASE("a rebound-positive table read as compression-positive fits badly, and the warning asks") {
  const Fit ours = fit(write_table("compression.csv", 1.0), "ours_again");
  REQUIRE(ours.code == 0);
  const Fit wrong = fit(write_table("rebound.csv", -1.0), "wrong");
  INFO(wrong.output);
  REQUIRE(wrong.code == 0);
  const double r2 = wrong.json.at("r2").get<double>(), mirrored = wrong.json.at("mirrored").at("r2").get<double>();
  CHECK(r2 < 0.99);
  CHECK(mirrored == ours.json.at("r2").get<double>());  // the mirror is our table
  CHECK(wrong.json.at("mirrored").at("fits_better").get<bool>());
  CHECK_THAT(wrong.output, Contains("hydroride: warning: the data fit R^2") && Contains(kQuestion) &&
                               Contains("--convention rebound-positive"));
  const auto& warnings = wrong.json.at("warnings");
  CHECK(std::any_of(warnings.begin(), warnings.end(),
                    [](const nlohmann::json& w) { return w.get<std::string>().find(kQuestion) != std::string::npos; }));
}

TEST_CASE("several bench files, each at its own opening, fit as the one file holding them all") {
  const auto low = [](double x) { return x == 0.25; };
  const auto high = [](double x) { return x == 0.75; };
  const auto both = [](double x) { return x == 0.25 || x == 0.75; };
  const std::string a = write_table("a.csv", 1.0, "", low, false);
  const std::string b = write_table("b.csv", 1.0, "", high, false);
  const Fit together = fit(a + " " + b + " --opening 0.25,0.75 --temperature-K 300,330", "together");
  INFO(together.output);
  REQUIRE(together.code == 0);
  const Fit one = fit(write_table("ab.csv", 1.0, "", both, true), "one");
  REQUIRE(one.code == 0);
  check_same_coefficients(together.json, one.json);
  const auto& files = together.json.at("bench_files");
  REQUIRE(files.size() == 2);
  CHECK(files[0].at("opening").get<double>() == 0.25);
  CHECK(files[1].at("opening").get<double>() == 0.75);
  CHECK(files[1].at("temperature_K").get<double>() == 330.0);
  CHECK(files[0].at("samples") == 41);

  // One opening for both files is not the same data: the fit must differ.
  const Fit shared = fit(a + " " + b + " --opening 0.25", "shared");
  REQUIRE(shared.code == 0);
  CHECK(shared.json.at("r2").get<double>() < one.json.at("r2").get<double>());
}

TEST_CASE("bad conventions and per-file options are one line and exit code 2") {
  const std::string rebound = write_table("rebound_stated.csv", -1.0, "# convention = rebound-positive\n");
  const std::string plain = write_table("compression.csv", 1.0);
  struct Case {
    std::string arguments, expected;
  };
  const Case cases[] = {
      {plain + " --convention rebound", "--convention = \"rebound\": expected compression-positive"},
      {rebound + " --convention compression-positive",
       "row 1: the file says convention = rebound-positive, --convention says compression-positive"},
      {plain + " " + rebound, "convention rebound-positive, but " + plain + " is compression-positive"},
      {plain + " " + plain + " --opening 0.1,0.2,0.3", "--opening: 3 values for 2 bench files"},
      {plain + " --temperature-K -3", "--temperature-K -3: must be > 0 K"},
      {write_table("bad_stated.csv", 1.0, "# convention = upside-down\n"),
       "row 1: convention = \"upside-down\": expected compression-positive"},
  };
  for (const auto& c : cases) {
    INFO(c.arguments);
    const Fit bad = fit(c.arguments, "bad");
    INFO(bad.output);
    CHECK(bad.code == 2);
    CHECK(std::count(bad.output.begin(), bad.output.end(), '\n') == 1);
    CHECK_THAT(bad.output, Catch::StartsWith("hydroride: error: ") && Contains(c.expected));
  }
}
