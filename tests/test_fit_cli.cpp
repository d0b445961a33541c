// `hydroride bench-data` and `hydroride fit` end to end: the files a fit writes, the fitted
// strut accepted by `strut` and `simulate` and reproducing the bench curve, warnings for
// coefficients the data cannot separate, and one-line errors with exit code 2.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixtures.hpp"
#include "scratch_dir.hpp"

using Catch::Contains;

namespace {

const std::filesystem::path kDir = fixtures::scratch_dir("hydroride_test_fit_cli");

// The bench's damper: the reference front strut with every fit coefficient moved.
const std::string kTruth =
    " --set strut.front.orifice_discharge_coeff=0.68 --set strut.front.check_discharge_coeff=0.55"
    " --set strut.front.valve_discharge_coeff=0.82 --set strut.front.flow_exponent=1.85"
    " --set strut.front.laminar_damping_Nspm=3e4 --set strut.front.friction_force_N=2500"
    " --set strut.front.relief_pressure_Pa=22e6";

struct Run {
  int code = -1;
  std::string output;  // stdout and stderr
};

Run run_hydroride(const std::string& arguments) {
  Run run;
  run.output = fixtures::run_command(arguments, run.code);
  return run;
}

using fixtures::read_json;

std::vector<std::vector<double>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

// The bench file of the tests, and its fit (made once).
const std::filesystem::path& fitted_dir() {
  static const std::filesystem::path dir = [] {
    const std::string bench = (kDir / "bench.csv").string();
    std::filesystem::create_directories(kDir);
    // bench-data writes DIR/bench.csv.
    const Run made = run_hydroride("bench-data --axle front" + kTruth +
                               " --noise-N 500 --outliers 0.05 --seed 1 --out " + kDir.string());
    INFO(made.output);
    REQUIRE(made.code == 0);
    const Run fit = run_hydroride("fit " + bench + " --axle front --model full --loss huber:2000 --out " +
                              (kDir / "fit").string());
    INFO(fit.output);
    REQUIRE(fit.code == 0);
    return kDir / "fit";
  }();
  return dir;
}

}  // namespace

TEST_CASE("fit writes fit.json with every coefficient's value, standard error and interval") {
  const auto fit = read_json(fitted_dir() / "fit.json");
  const std::pair<const char*, double> truth[] = {
      {"orifice_discharge_coeff", 0.68}, {"check_discharge_coeff", 0.55}, {"valve_discharge_coeff", 0.82},
      {"flow_exponent", 1.85},           {"laminar_damping_Nspm", 3e4},   {"friction_force_N", 2500.0},
      {"relief_pressure_Pa", 22e6}};
  for (const auto& [key, value] : truth) {
    const auto& c = fit.at("coefficients").at(key);
    INFO(key << ": " << c.dump());
    const double estimate = c.at("value").get<double>(), se = c.at("std_error").get<double>();
    CHECK(std::abs(estimate - value) < 3.0 * se);
    CHECK(c.at("ci95").at(0).get<double>() < estimate);
    CHECK(c.at("ci95").at(1).get<double>() > estimate);
  }
  CHECK(fit.at("samples_used") == 205);
  CHECK(fit.at("samples_rejected") == 0);
  CHECK(fit.at("termination") == "CONVERGENCE");
  CHECK(fit.at("r2").get<double>() > 0.9);
  CHECK(fit.at("rmse_inliers_N").get<double>() == Approx(500.0).epsilon(0.2));
  CHECK(fit.at("max_residual_N").get<double>() > 50e3);  // the outliers are still in the data
  CHECK(fit.at("warnings").empty());
  CHECK(std::filesystem::exists(fitted_dir() / "fitted_strut.toml"));
  CHECK(read_csv(fitted_dir() / "fit_samples.csv").size() == 205);
  CHECK(read_csv(fitted_dir() / "fit_curve.csv").size() == 401);
}

TEST_CASE("the fitted strut file, run through `strut`, reproduces the bench curve") {
  const std::string clean = (kDir / "clean" / "bench.csv").string();
  REQUIRE(run_hydroride("bench-data --axle front" + kTruth + " --out " + (kDir / "clean").string()).code == 0);
  const std::string curve = (kDir / "fitted_curve" / "strut_front_force_velocity.csv").string();
  const Run run = run_hydroride("strut --truck " + (fitted_dir() / "fitted_strut.toml").string() +
                            " --axle front --curve force-velocity --openings 0.05,0.25,0.5,0.75,1"
                            " --velocity-max 1 --points 41 --out " + (kDir / "fitted_curve").string());
  INFO(run.output);
  REQUIRE(run.code == 0);
  const auto bench = read_csv(clean);  // rows: v, x_e, F; five openings of 41 velocities
  const auto fitted = read_csv(curve);  // rows: v, F at each of the five openings
  REQUIRE(bench.size() == 205);
  REQUIRE(fitted.size() == 41);
  double worst_N = 0.0, largest_N = 0.0;
  for (std::size_t i = 0; i < bench.size(); ++i) {
    const auto& row = fitted[i % 41];
    REQUIRE(row[0] == Approx(bench[i][0]).margin(1e-12));
    worst_N = std::max(worst_N, std::abs(row[1 + i / 41] - bench[i][2]));
    largest_N = std::max(largest_N, std::abs(bench[i][2]));
  }
  INFO("worst deviation " << worst_N << " N of " << largest_N << " N");
  CHECK(worst_N < 0.01 * largest_N);
}

TEST_CASE("a study that includes the fitted strut file simulates") {
  const std::string study = fixtures::write_text(
      kDir, "study.toml",
      "include = [\"" + (fitted_dir() / "fitted_strut.toml").string() +
          "\"]\n[controller.passive]\n[scenario.short]\nroad_class = \"C\"\nspeed_kmh = 30\n"
          "duration_s = 2.0\nwarmup_s = 0.5\n");
  const Run run = run_hydroride("simulate " + study + " --out " + (kDir / "simulate").string());
  INFO(run.output);
  REQUIRE(run.code == 0);
  const auto metrics = read_json(kDir / "simulate" / "metrics.json");
  CHECK(metrics.at("short").at("passive").at("status") == "ok");
  // And `fit` takes it as its strut file too.
  const Run again = run_hydroride("fit " + (kDir / "bench.csv").string() + " --truck " +
                              (fitted_dir() / "fitted_strut.toml").string() + " --axle front --out " +
                              (kDir / "again").string());
  INFO(again.output);
  CHECK(again.code == 0);
}

TEST_CASE("fit names the coefficients a single valve opening cannot separate") {
  const std::string bench = (kDir / "one_opening" / "bench.csv").string();
  REQUIRE(run_hydroride("bench-data --axle front --openings 0.5 --noise-N 500 --out " +
                        (kDir / "one_opening").string())
              .code == 0);
  const Run run = run_hydroride("fit " + bench + " --axle front --out " + (kDir / "one").string());
  INFO(run.output);
  CHECK(run.code == 0);
  CHECK_THAT(run.output, Contains("hydroride: warning: the data cannot tell apart orifice_discharge_coeff and "
                                  "valve_discharge_coeff"));
  const auto fit = read_json(kDir / "one" / "fit.json");
  CHECK(fit.at("coefficients").at("orifice_discharge_coeff").at("std_error").is_null());
  CHECK(fit.at("warnings").size() == 1);
}

TEST_CASE("fit counts the rows --skip-bad-rows leaves out, and converts bench units") {
  std::string text = "velocity_mm_per_s,force_kN,valve_opening\n";
  const std::string bench = (fitted_dir().parent_path() / "bench.csv").string();
  const auto rows = read_csv(bench);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    char line[128];
    std::snprintf(line, sizeof line, "%.12g,%.12g,%.12g\n", rows[i][0] * 1e3, rows[i][2] / 1e3, rows[i][1]);
    text += line;
    if (i == 7) text += "12,abc,0.5\n";
    if (i == 9) text += "nan,3,0.5\n";
  }
  const std::string file = fixtures::write_text(kDir, "units.csv", text);
  const Run strict = run_hydroride("fit " + file + " --axle front --out " + (kDir / "units").string());
  CHECK(strict.code == 2);
  CHECK_THAT(strict.output, Contains("row 10, column force_kN: \"abc\" is not a number"));
  const Run run = run_hydroride("fit " + file + " --axle front --model full --skip-bad-rows --loss cauchy:2000 --out " +
                            (kDir / "units").string());
  INFO(run.output);
  REQUIRE(run.code == 0);
  const auto fit = read_json(kDir / "units" / "fit.json");
  CHECK(fit.at("samples_rejected") == 2);
  CHECK(fit.at("samples_used") == 205);
  CHECK(fit.at("coefficients").at("orifice_discharge_coeff").at("value").get<double>() == Approx(0.68).epsilon(0.03));
}

TEST_CASE("bad bench input: one line naming the row or column, exit code 2") {
  const auto check_error = [](const std::string& name, const std::string& text, const std::string& expected) {
    const std::string file = fixtures::write_text(kDir, name, text);
    const Run run = run_hydroride("fit " + file + " --axle front --out " + (kDir / "bad").string());
    INFO(run.output);
    CHECK(run.code == 2);
    CHECK_THAT(run.output, Contains("hydroride: error: " + file) && Contains(expected));
    CHECK(std::count(run.output.begin(), run.output.end(), '\n') == 1);
  };
  check_error("empty.csv", "", "empty file");
  check_error("no_force.csv", "velocity_m_per_s,valve_opening\n0.1,0.5\n",
              "row 1 (header): missing column force_N or force_kN");
  check_error("text.csv", "velocity_m_per_s,force_N\n0.1,100\n0.2,fast\n",
              "row 3, column force_N: \"fast\" is not a number");
  check_error("nan.csv", "velocity_m_per_s,force_N\n0.1,100\n0.2,NaN\n",
              "row 3, column force_N: \"NaN\" is not a finite number");
  check_error("still.csv", "velocity_m_per_s,force_N\n0,100\n0,120\n0,90\n",
              "column velocity_m_per_s: every velocity is zero");
  check_error("few.csv", "velocity_m_per_s,force_N,valve_opening\n0.1,100,0.5\n-0.1,-90,1\n",
              "need at least 4");
  check_error("opening.csv", "velocity_m_per_s,force_N,valve_opening\n0.1,100,50\n",
              "row 2, column valve_opening: 50 must be within [0, 1]");

  const std::string good = (fitted_dir().parent_path() / "bench.csv").string();
  const Run loss = run_hydroride("fit " + good + " --axle front --loss huber --out " + (kDir / "bad").string());
  CHECK(loss.code == 2);
  CHECK_THAT(loss.output, Contains("--loss huber: needs a scale in N"));
  const Run fix = run_hydroride("fit " + good + " --axle front --fix orifice_coeff --out " + (kDir / "bad").string());
  CHECK(fix.code == 2);
  CHECK_THAT(fix.output, Contains("--fix orifice_coeff: not a fit coefficient"));
  const Run outliers = run_hydroride("bench-data --axle front --outliers 1.5 --out " + (kDir / "x").string());
  CHECK(outliers.code == 2);
  CHECK_THAT(outliers.output, Contains("--outliers 1.5: must be within [0, 1)"));
}
