// The conventions every command keeps (docs/commands.md), through real processes of the
// binary: exit codes (0 done, 2 bad input or usage with one line on stderr, never one of
// CLI11's own), --version, the deprecated spellings that still work and warn once, --out
// as a directory, simulate's summary and --quiet, and one DEL: rainflow's equals
// simulate's twist_del_N on the same run.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "cli_fixtures.hpp"
#include "scratch_dir.hpp"

namespace {

const std::filesystem::path kDir = fixtures::scratch_dir("hydroride_test_cli_conventions");
const std::string kSource = HYDRORIDE_SOURCE_DIR;
const std::string kPaper = kSource + "/studies/paper.toml";
const std::string kBench = kSource + "/studies/bench/front_bench.csv";

struct Run {
  int code = -1;
  std::string out, err;
};

// `hydroride <arguments>` with stdout and stderr apart, run from the scratch directory
// (so a default runs/ lands there).
Run run(const std::string& arguments) {
  std::filesystem::create_directories(kDir);
  const std::string out = (kDir / "stdout.txt").string(), err = (kDir / "stderr.txt").string();
  const std::string command = "cd \"" + kDir.string() + "\" && \"" + HYDRORIDE_BINARY + "\" " + arguments + " >\"" +
                              out + "\" 2>\"" + err + "\"";
  const int status = std::system(command.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = fixtures::read_text(out);
  r.err = fixtures::read_text(err);
  return r;
}

// Exit code 2 and exactly one line on stderr, "hydroride: error: ..." naming `expected`.
void check_refused(const std::string& arguments, const std::string& expected) {
  const Run r = run(arguments);
  INFO("hydroride " << arguments << "\nstdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.code == 2);
  CHECK(fixtures::line_count(r.err) == 1);
  CHECK_THAT(r.err, Catch::StartsWith("hydroride: error: ") && Catch::Contains(expected));
}

std::string history_csv() {
  return fixtures::write_text(kDir, "history.csv", "time_s,load_kN\n0,-2\n0.1,1\n0.2,-3\n0.3,5\n0.4,-1\n");
}

// The number after `label` in `text`.
double number_after(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  INFO(text);
  REQUIRE(at != std::string::npos);
  return std::stod(text.substr(at + label.size()));
}

}  // namespace

TEST_CASE("every command: an unknown option, a missing file and a bad value exit 2 with one line") {
  const std::string csv = history_csv();
  struct Case {
    std::string arguments, expected;
  };
  const std::vector<Case> cases = {
      // unknown options
      {"strut --axle front --curve force-stroke --bogus", "--bogus"},
      {"road --bogus", "--bogus"},
      {"simulate " + kPaper + " --bogus", "--bogus"},
      {"optimize " + kPaper + " --bogus", "--bogus"},
      {"pareto " + kPaper + " --bogus", "--bogus"},
      {"fit " + kBench + " --axle front --bogus", "--bogus"},
      {"bench-data --axle front --bogus", "--bogus"},
      {"modes " + kPaper + " --bogus", "--bogus"},
      {"bench --bogus", "--bogus"},
      {"rainflow " + csv + " --bogus", "--bogus"},
      {"sensitivity " + kPaper + " --bogus", "--bogus"},
      {"uncertainty " + kPaper + " --bogus", "--bogus"},
      {"params --bogus", "--bogus"},
      {"--bogus", "--bogus"},
      {"simulat " + kPaper, "simulat: no such command"},
      // missing files (road, bench and params read none)
      {"strut --truck nope.toml --axle front --curve force-stroke", "nope.toml: no such file"},
      {"simulate nope.toml", "nope.toml: no such file"},
      {"optimize nope.toml", "nope.toml: no such file"},
      {"pareto nope.toml", "nope.toml: no such file"},
      {"fit nope.csv --axle front", "nope.csv: no such file"},
      {"bench-data --truck nope.toml --axle front", "nope.toml: no such file"},
      {"modes nope.toml", "nope.toml: no such file"},
      {"rainflow nope.csv", "nope.csv: no such file"},
      {"rainflow " + csv + " --study nope.toml", "nope.toml: no such file"},
      {"sensitivity nope.toml", "nope.toml: no such file"},
      {"uncertainty nope.toml", "nope.toml: no such file"},
      {"simulate " + kPaper + " --design nope.json", "nope.json: no such file"},
      // bad values (params takes none)
      {"strut --axle middle --curve force-stroke", "--axle"},
      {"road --road-class Z", "--road-class"},
      {"road --road-dx-m abc", "--road-dx-m"},
      {"simulate " + kPaper + " --record-every 0", "--record-every"},
      {"simulate " + kPaper + " --scenario no_such_scenario", "no_such_scenario"},
      {"simulate " + kPaper + " --set truck.fatigue.wohler_exponent=-1", "wohler_exponent"},
      {"optimize " + kPaper + " --threads abc", "--threads"},
      {"pareto " + kPaper + " --threads -1", "--threads"},
      {"fit " + kBench + " --axle middle", "--axle"},
      {"bench-data --axle front --outliers 1.5", "--outliers"},
      {"modes " + kPaper + " --points 1", "--points"},
      {"bench --candidates 0", "--candidates"},
      {"rainflow " + csv + " --column load_kN --wohler-exponent -3", "--wohler-exponent"},
      {"sensitivity " + kPaper + " --threads abc", "--threads"},
      {"uncertainty " + kPaper + " --threads abc", "--threads"},
  };
  for (const Case& c : cases) check_refused(c.arguments, c.expected);
}

TEST_CASE("hydroride --version and -V print the version and commit and exit 0, and no command prints the help") {
  for (const char* flag : {"--version", "-V"}) {
    const Run r = run(flag);
    INFO(r.out << r.err);
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK(std::regex_match(r.out, std::regex("hydroride [0-9]+\\.[0-9]+\\.[0-9]+ \\([^ )]+\\)\n")));
  }
  const Run bare = run("");
  CHECK(bare.code == 0);
  CHECK_THAT(bare.out, Catch::Contains("simulate") && Catch::Contains("rainflow"));
}

TEST_CASE("the old spellings still work, give the same file and warn once each") {
  const Run now = run("road --road-class B --length-m 100 --road-dx-m 0.05 --seed 3 --out new");
  const Run old = run("road --class B --length-m 100 --dx-m 0.05 --dx-m 0.05 --seed 3 --out old");
  INFO(now.err << old.err);
  REQUIRE(now.code == 0);
  REQUIRE(old.code == 0);
  CHECK(now.err.empty());
  CHECK(fixtures::read_text(kDir / "old" / "road.csv") == fixtures::read_text(kDir / "new" / "road.csv"));
  // --dx-m given twice still warns once.
  CHECK(old.err ==
        "hydroride: warning: --class is deprecated, use --road-class\n"
        "hydroride: warning: --dx-m is deprecated, use --road-dx-m\n");

  const Run slope = run("road --road long_slope --bump-height-m 0.2 --bump-length-m 5 --bump-start-m 10 "
                        "--length-m 40 --out slope_new");
  const Run slope_old = run("road --profile long-slope --height-m 0.2 --wavelength-m 5 --start-m 10 "
                            "--length-m 40 --out slope_old");
  REQUIRE(slope.code == 0);
  REQUIRE(slope_old.code == 0);
  CHECK(fixtures::read_text(kDir / "slope_old" / "road.csv") == fixtures::read_text(kDir / "slope_new" / "road.csv"));
  CHECK(fixtures::line_count(slope_old.err) == 5);  // four options and the value long-slope
  CHECK_THAT(slope_old.err, Catch::Contains("--road long-slope is deprecated, use --road long_slope"));

  const std::string csv = history_csv();
  const Run rainflow = run("rainflow " + csv + " --column load_kN --exponent 3 --reference-cycles 1 --out rf");
  INFO(rainflow.out);
  REQUIRE(rainflow.code == 0);
  CHECK(fixtures::line_count(rainflow.err) == 2);
  CHECK_THAT(rainflow.out, Catch::Contains("DEL (m = 3, N_ref = 1 cycles): "));

  const Run bench = run("bench-data --strut " + kSource + "/studies/reference_truck.toml --axle front --out bd");
  REQUIRE(bench.code == 0);
  CHECK(bench.err == "hydroride: warning: --strut is deprecated, use --truck\n");
}

TEST_CASE("the output is a directory (--out), and left out it is runs/<command>/<name>") {
  REQUIRE(run("road --length-m 50").code == 0);
  CHECK(std::filesystem::exists(kDir / "runs" / "road" / "road" / "road.csv"));
  REQUIRE(run("strut --axle front --curve force-stroke").code == 0);
  CHECK(std::filesystem::exists(kDir / "runs" / "strut" / "strut" / "strut_front_force_stroke.csv"));
  REQUIRE(run("bench-data --axle rear").code == 0);
  CHECK(std::filesystem::exists(kDir / "runs" / "bench-data" / "bench-data" / "bench.csv"));
  REQUIRE(run("rainflow " + history_csv() + " --column load_kN").code == 0);
  CHECK(std::filesystem::exists(kDir / "runs" / "rainflow" / "history" / "load_kN_cycles.csv"));
}

TEST_CASE("simulate prints a short summary (nothing with --quiet), and rainflow's DEL is simulate's twist_del_N") {
  // One road of the paper's set, 15 s with a 5 s warm-up, recorded at every step.
  const std::string args = "simulate " + kPaper + " --scenario class_c_50kmh/seed=1 --scenario long_slope_30kmh "
                           "--set scenario.class_c_50kmh.duration_s=15 --set scenario.long_slope_30kmh.duration_s=4 "
                           "--timeseries";
  const Run loud = run(args + " --out sim");
  INFO(loud.out << loud.err);
  REQUIRE(loud.code == 0);
  // Two groups of a header line, a column line and three controllers, and the "Wrote" line.
  CHECK(fixtures::line_count(loud.out) == 2 * 5 + 1);
  CHECK_THAT(loud.out, Catch::Contains("rms_heave_acc_mps2") && Catch::Contains("rms_roll_acc_radps2") &&
                           Catch::Contains("improvement over passive"));
  const Run quiet = run(args + " --out sim_quiet --quiet");
  REQUIRE(quiet.code == 0);
  CHECK(quiet.out.empty());
  const auto run_json = fixtures::read_json(kDir / "sim" / "run.json");
  const std::string version = run("--version").out;
  CHECK(version == "hydroride " + run_json.at("version").get<std::string>() + " (" +
                       run_json.at("commit").get<std::string>() + ")\n");
  CHECK(run_json.at("scenarios").size() == 2);

  const auto metrics = fixtures::read_json(kDir / "sim" / "metrics.json");
  for (const char* controller : {"passive", "compensated_skyhook"}) {
    INFO(controller);
    const double simulated = metrics.at("class_c_50kmh/seed=1").at(controller).at("twist_del_N").get<double>();
    REQUIRE(simulated > 1e4);
    const Run counted = run("rainflow sim/class_c_roads/" + std::string(controller) + ".csv --study " + kPaper +
                            " --from-s 5 --out rf_" + controller);
    INFO(counted.out << counted.err);
    REQUIRE(counted.code == 0);
    // m = 3 and N_ref = 3600 cycles per hour over the 10 s window.
    CHECK(number_after(counted.out, "DEL (m = ") == 3.0);
    CHECK(number_after(counted.out, "N_ref = ") == Approx(10.0).epsilon(1e-12));
    const double del = number_after(counted.out, " cycles): ");
    CHECK(del == Approx(simulated).epsilon(1e-5));
    CHECK_THAT(counted.out, Catch::Contains(" N\nWrote "));
  }
}

TEST_CASE("fit says on stderr which valve opening it assumes for a file without the column") {
  // The bench file without its valve_opening column (every sample was taken at 0.5).
  REQUIRE(run("bench-data --axle front --openings 0.5 --points 41 --out one").code == 0);
  std::ifstream in(kDir / "one" / "bench.csv");
  std::string text;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto first = line.find(','), second = line.find(',', first + 1);
    text += line.substr(0, first) + line.substr(second) + "\n";
  }
  const std::string csv = fixtures::write_text(kDir, "no_opening.csv", text);
  const Run r = run("fit " + csv + " --axle front --single-start --max-iterations 20 --out fit");
  INFO(r.out << r.err);
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("no_opening.csv has no valve_opening column") &&
                        Catch::Contains("the opening 0.5 (the default"));
  const Run given = run("fit " + csv + " --axle front --opening 0.4 --single-start --max-iterations 20 --out fit2");
  CHECK_THAT(given.err, Catch::Contains("the opening 0.4 (--opening)"));
}
