// The cases of issue 29 (a hostile-input campaign), each as the real `hydroride` process
// given the input from the issue: every one ends in exit 0 with its files, or exit 2 with
// one line naming the input, never a signal, exit 1/3, a "Wrote" with no file, or a run
// that grows without bound (each case here ends in seconds).
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_fixtures.hpp"
#include "scratch_dir.hpp"
#include "sim_fixtures.hpp"
#include "study_parts.hpp"

namespace fs = std::filesystem;
using Catch::Contains;
using fixtures::check_one_line_error;
using fixtures::write_text;

namespace {

const fs::path kDir = fixtures::scratch_dir("hydroride_hostile");

struct Outcome {
  int code = -1;
  std::string output;  // stdout and stderr
};

// A shell command line (so a case can set ulimit first); `$H` stands for the binary.
Outcome shell(const std::string& line) {
  const std::string command = "H=" + std::string(HYDRORIDE_BINARY) + "; " + line + " 2>&1";
  Outcome o;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) o.output += buffer;
  const int status = pclose(pipe);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return o;
}

Outcome run_hydroride(const std::string& arguments) { return shell("$H " + arguments); }

void check_refused(const Outcome& o, const std::string& expected) { check_one_line_error(o.output, o.code, expected); }

// A study of one short class C road and the passive controller: milliseconds a run.
std::string tiny_study(const std::string& extra = "") {
  return fixtures::study_of_controllers({"passive"}) + fixtures::class_c_road("road", 36, 0.3, 0.1) + extra;
}

std::string repeated(const std::string& part, int times, const std::string& separator) {
  std::string out;
  for (int k = 0; k < times; ++k) out += (k ? separator : "") + part;
  return out;
}

}  // namespace

TEST_CASE("case 1: a key of 50 000 dotted parts is refused before the parser recurses") {
  const std::string key = repeated("k", 50000, ".");
  const std::string dotted = write_text(kDir, "dotted.toml", tiny_study() + key + " = 1\n");
  check_refused(run_hydroride("simulate " + dotted + " --out " + (kDir / "o1").string()),
                dotted + ":10: a key of more than 64 dotted parts");
  const std::string header = write_text(kDir, "header.toml", tiny_study() + "[" + key + "]\n");
  check_refused(run_hydroride("simulate " + header + " --out " + (kDir / "o1").string()),
                "a key of more than 64 dotted parts");
  const std::string nested = write_text(kDir, "nested.toml", tiny_study() + "x = " + std::string(50000, '[') + "\n");
  check_refused(run_hydroride("simulate " + nested + " --out " + (kDir / "o1").string()), "nested more than 32 deep");
  // A key at the limit is a key like any other: here an unknown one, named.
  const std::string limit = write_text(kDir, "limit.toml", tiny_study() + "[" + repeated("k", 64, ".") + "]\n");
  check_refused(run_hydroride("simulate " + limit + " --out " + (kDir / "o1").string()), "unknown key");
  check_refused(run_hydroride("simulate " + limit + " --set " + repeated("k", 65, ".") + "=1 --out " +
                          (kDir / "o1").string()),
                "--set k.k.k");
}

TEST_CASE("case 1: a thread count past the machine is one line, exit 2, in every command") {
  const std::string study = write_text(kDir, "threads.toml", tiny_study());
  for (const char* threads : {"100000", "1000"}) {
    check_refused(run_hydroride("simulate " + study + " --threads " + threads + " --out " + (kDir / "t").string()),
                  std::string("--threads = ") + threads + ": must be 0 (all cores) or 1..");
    check_refused(run_hydroride("bench --candidates 2 --threads " + std::string(threads) + " --out " +
                            (kDir / "tb").string()),
                  "--threads = ");
  }
  const std::string tiny = (fs::path(HYDRORIDE_SOURCE_DIR) / "tests/mpi/tiny_study.toml").string();
  for (const char* command : {"optimize", "pareto"})
    check_refused(run_hydroride(std::string(command) + " " + tiny + " --threads 100000 --out " + (kDir / command).string()),
                  "--threads = 100000");
  CHECK_FALSE(fs::exists(kDir / "t"));  // refused before the run directory was made
}

TEST_CASE("case 2: rainflow and modes on a full disk say so and leave no half file") {
  std::string csv = "time_s,twist_load_N\n";
  for (int k = 0; k < 20000; ++k) csv += std::to_string(k * 1e-3) + "," + std::to_string(k % 2 ? k : -k) + "\n";
  const std::string input = write_text(kDir, "signal.csv", csv);
  const std::string dir = (kDir / "cycles").string();
  const std::string out = (kDir / "cycles" / "twist_load_N_cycles.csv").string();
  const Outcome good = run_hydroride("rainflow " + input + " --out " + dir);
  REQUIRE(good.code == 0);
  const std::string before = fixtures::read_text(out);
  REQUIRE(before.size() > 65536);
  // ulimit -f 64: as a full disk to a writer past 64 KiB (the issue's tmpfs).
  const Outcome full = shell("(ulimit -f 64; exec $H rainflow " + input + " --out " + dir + ")");
  check_refused(full, out + ": cannot write the file (File too large)");
  CHECK_THAT(full.output, !Contains("Wrote"));
  CHECK(fixtures::read_text(out) == before);  // the good earlier file is whole

  const std::string modes_study = (fs::path(HYDRORIDE_SOURCE_DIR) / "studies/modes.toml").string();
  const Outcome modes = shell("(ulimit -f 16; exec $H modes " + modes_study + " --out " + (kDir / "modes").string() + ")");
  check_refused(modes, "cannot write the file (File too large)");
  CHECK_THAT(modes.output, !Contains("Wrote"));
  for (const char* name : {"modes.json", "modes.md", "spectral.json", "frequency_response.csv"}) {
    const fs::path file = kDir / "modes" / name;
    CHECK((!fs::exists(file) || fs::file_size(file) > 0));
  }
}

TEST_CASE("case 2: rainflow computes before it opens its output") {
  const fs::path dir = kDir / "untouched";
  fs::create_directories(dir);
  const std::string out = write_text(dir, "twist_load_N_cycles.csv", "old\n");
  const std::string empty = write_text(kDir, "header_only.csv", "time_s,twist_load_N\n0,1\n");
  check_refused(run_hydroride("rainflow " + empty + " --from-s 5 --out " + dir.string()),
                "no row at or after --from-s");
  CHECK(fixtures::read_text(out) == "old\n");
}

TEST_CASE("case 3: an aggregate over a sampled set with a validation set of another kind is refused at load") {
  const std::string study = fixtures::study_of_controllers({"passive", "skyhook"},
                                                            "scenarios = [\"payloads\", \"second\"]\n") +
                            fixtures::class_c_road("base", 36, 0.3, 0.1) + fixtures::class_c_road("other", 36, 0.3, 0.1) +
                            R"(
[scenario_set.payloads]
template = "base"
[scenario_set.payloads.sample]
count = 2
payload_fraction = { distribution = "uniform", lower = 0.8, upper = 1.0 }

[scenario_set.held_out]
template = "other"
[scenario_set.held_out.sample]
count = 2
sample_seed = 9
payload_fraction = { distribution = "uniform", lower = 0.8, upper = 1.0 }

[scenario.second]
road = "long_slope"
speed_kmh = 20
duration_s = 0.3

[validation]
scenarios = ["held_out"]

[design.c]
key = "controller.skyhook.c_sky_front_Nspm"
lower = 1e5
upper = 3e5

[objective]
terms = [{ metric = "rms_heave_acc_mps2", scenarios = ["second"] }]

[[constraint]]
metric = "max_stroke_use"
op = "<="
value = 0.98
scenarios = ["payloads"]
aggregate = "mean"

[optimize]
controller = "skyhook"
algorithms = ["GN_DIRECT_L"]
max_evaluations = 4
local_evaluations = 0
)";
  const std::string file = write_text(kDir, "aggregate.toml", study);
  const Outcome o = run_hydroride("optimize " + file + " --out " + (kDir / "agg").string());
  check_refused(o, "[validation]: constraint");
  CHECK_THAT(o.output, Contains("has no validation scenario of its kind"));
  CHECK_FALSE(fs::exists(kDir / "agg" / "evaluations.csv"));  // refused before the search
}

TEST_CASE("case 4: counts typed small that would grow without bound are refused first") {
  const auto names_listed = [](int times) {
    return write_text(kDir, "names.toml",
                      "[study]\nscenarios = [" + repeated("\"road\"", times, ",") + "]\n" +
                          fixtures::class_c_road("road", 36, 0.3, 0.1));
  };
  // 2 000 000 names in 14 MB of text: refused by the text's scan, before the parser.
  const std::string names = names_listed(2000000);
  check_refused(run_hydroride("simulate " + names + " --out " + (kDir / "n").string()),
                names + ":2: an array of more than 100000 items");
  // 20 000: refused at the list's length, before a set is expanded or a road made.
  const std::string fewer = names_listed(20000);
  check_refused(run_hydroride("simulate " + fewer + " --out " + (kDir / "n").string()),
                fewer + ": study.scenarios: 2e+04 scenarios, past the budget of 1e+04 scenarios (raise it with --budget 2)");
  const std::string paper = (fs::path(HYDRORIDE_SOURCE_DIR) / "studies/paper.toml").string();
  check_refused(run_hydroride("simulate " + paper + " --set 'scenario_set.class_c_roads.grid.seed=\"1..20000\"' --out " +
                          (kDir / "p").string()),
                "past the budget of 1e+04 scenarios");
  // 9 000 roads pass the count; their bytes, estimated from the first, do not.
  check_refused(run_hydroride("simulate " + paper + " --set 'scenario_set.class_c_roads.grid.seed=\"1..9000\"' --out " +
                              (kDir / "p").string()),
                "(at 'class_c_roads', 9000 members like its first): 4.26e+09 bytes of roads, past the budget of "
                "2.15e+09 bytes of roads (raise it with --budget 2)");
  const std::string signal = write_text(kDir, "bins.csv", "twist_load_N\n1\n3\n2\n");
  check_refused(run_hydroride("rainflow " + signal + " --range-bins 100000 --mean-bins 100000 --out " +
                          (kDir / "bins_out.csv").string()),
                "--range-bins x --mean-bins (100000 x 100000 cells of 32 bytes): 3.2e+11 bytes, past the budget");
  const std::string zero = write_text(kDir, "zero.toml", "include = [\"/dev/zero\"]\n" + tiny_study());
  check_refused(run_hydroride("simulate " + zero + " --out " + (kDir / "z").string()),
                "/dev/zero: is not a regular file");
  // Each file includes the next twice, 30 deep: 2^30 reads before, 31 files now.
  for (int k = 0; k < 30; ++k)
    write_text(kDir / "fan", "f" + std::to_string(k) + ".toml",
               "include = [\"f" + std::to_string(k + 1) + ".toml\", \"f" + std::to_string(k + 1) + ".toml\"]\n");
  write_text(kDir / "fan", "f30.toml", tiny_study());
  const Outcome fan = run_hydroride("simulate " + (kDir / "fan" / "f0.toml").string() + " --out " + (kDir / "fo").string());
  INFO(fan.output);
  CHECK(fan.code == 0);
  CHECK(fs::file_size(kDir / "fo" / "metrics.json") > 0);
}

TEST_CASE("case 4: a study driver checks its whole run before its first evaluation") {
  // Each count is legal on its own (the readers bound them far higher); the run it makes
  // is not, and the driver refuses before it writes its record.
  const auto shipped = [](const std::string& name) {
    return (fs::path(HYDRORIDE_SOURCE_DIR) / "studies" / (name + ".toml")).string();
  };
  struct Case {
    std::string command, study, set, expected;
  };
  const Case cases[] = {
      {"optimize", "full_design", "optimize.max_evaluations=10000000",
       ": optimize, the whole run (1.4e+08 evaluations, estimated from the step counts): 7.04e+06 core-seconds, "
       "past the budget of 8.64e+04 core-seconds (raise it with --budget 82)"},
      {"pareto", "pareto_ride_attitude", "pareto.local.evaluations=1000000",
       ": pareto, the whole run (1.46e+08 evaluations"},
      {"sensitivity", "sensitivity_full_design", "sensitivity.sobol_samples=100000000",
       ": sensitivity, the whole run (1.5e+09 evaluations"},
      {"uncertainty", "uncertainty_full_design", "uncertainty.samples=100000000",
       ": uncertainty, the whole run (1e+08 evaluations"},
  };
  for (const Case& c : cases) {
    const fs::path out = kDir / ("whole_" + c.command);
    fs::remove_all(out);
    const Outcome refused = run_hydroride(c.command + " " + shipped(c.study) + " --set " + c.set + " --out " + out.string());
    check_refused(refused, shipped(c.study) + c.expected);
    CHECK_FALSE(fs::exists(out / "evaluations.csv"));
  }
}

// Not in the AddressSanitizer build: its shadow memory alone reserves terabytes of address
// space, so no binary of that build starts under ulimit -v.
#if !defined(__SANITIZE_ADDRESS__)
TEST_CASE("case 4 under ulimit -v 1 GB: each refusal comes before any large allocation") {
  // Each run below would need 4 GB to 300 GB if it allocated on its counts first; with
  // 1 GB of address space, a bad_alloc or a signal would show that it had.
  const auto bounded = [](const std::string& arguments) { return shell("(ulimit -v 1000000; exec $H " + arguments + ")"); };
  const std::string studies_dir = (fs::path(HYDRORIDE_SOURCE_DIR) / "studies").string();
  check_refused(bounded("sensitivity " + studies_dir + "/sensitivity_full_design.toml --set "
                        "sensitivity.sobol_samples=100000000 --out " + (kDir / "v_sens").string()),
                "sensitivity, the whole run (1.5e+09 evaluations");
  check_refused(bounded("simulate " + studies_dir + "/paper.toml --set 'scenario_set.class_c_roads.grid.seed=\"1..9000\"' "
                        "--out " + (kDir / "v_paper").string()),
                "4.26e+09 bytes of roads, past the budget");
  const std::string signal = write_text(kDir, "v_bins.csv", "twist_load_N\n1\n3\n2\n");
  check_refused(bounded("rainflow " + signal + " --range-bins 100000 --mean-bins 100000 --out " + (kDir / "v_bins").string()),
                "3.2e+11 bytes, past the budget");
}
#endif

TEST_CASE("case 5: a study's name cannot choose where results go") {
  // Where the names would lead from kDir's results/optimize/: beside kDir, and into it.
  const std::string escape = "escape_" + kDir.filename().string();
  const std::string absolute = (kDir / "absolute").string();
  for (const std::string name : {"../../../" + escape, absolute, std::string("a/b"), std::string(".."),
                                 std::string("nul\\u0000name")}) {
    const std::string file = write_text(kDir, "named.toml", tiny_study() + "");
    std::string text = fixtures::replaced(fixtures::read_text(file), "[study]\n",
                                          "[study]\nname = \"" + name + "\"\n");
    write_text(kDir, "named.toml", text);
    const Outcome o = shell("cd " + kDir.string() + " && $H optimize " + file);
    INFO(name);
    check_refused(o, "study.name = ");
    CHECK_THAT(o.output, Contains("must be a plain name"));
  }
  CHECK_FALSE(fs::exists(kDir.parent_path() / escape));
  CHECK_FALSE(fs::exists(absolute));
}

TEST_CASE("case 6: bad input that gave internal errors is exit 2") {
  const std::string modes = (fs::path(HYDRORIDE_SOURCE_DIR) / "studies/modes.toml").string();
  const std::string file = write_text(kDir, "regular_file", "x\n");
  check_refused(run_hydroride("modes " + modes + " --out " + file), "--out " + file + ": is a file, expected a directory");
  check_refused(run_hydroride("modes " + modes + " --set controller.skyhook.c_sky_front_Nspm=1e307 --out " +
                          (kDir / "m6").string()),
                "controller.skyhook.c_sky_front_Nspm = 1e+307: must be within [0, 100000000]");
}

TEST_CASE("case 7: set weights give shares independent of their scale") {
  const auto run_weights = [](const std::string& weights) {
    const std::string study = fixtures::study_of_controllers({"passive"}, "scenarios = [\"duty\"]\n") +
                              fixtures::class_c_road("a", 36, 0.3, 0.1) + fixtures::class_c_road("b", 36, 0.3, 0.1, "seed = 9\n") +
                              "[scenario_set.duty]\ntemplate = [\"a\", \"b\"]\nweights = { template = " + weights + " }\n";
    const std::string file = write_text(kDir, "weights.toml", study);
    const fs::path out = kDir / "w";
    fs::remove_all(out);
    const Outcome o = run_hydroride("simulate " + file + " --out " + out.string());
    INFO(o.output);
    REQUIRE(o.code == 0);
    return fixtures::read_text(out / "comparison.csv");
  };
  const std::string even = run_weights("[1.0, 1.0]");
  CHECK(run_weights("[1e308, 1e308]") == even);
  const std::string split = run_weights("[0.6, 0.4]");
  CHECK(split != even);
  CHECK(run_weights("[6e153, 4e153]") == split);
  CHECK(run_weights("[6e-170, 4e-170]") == split);
}

TEST_CASE("case 7: numbers that make no sense are refused, not reported") {
  std::string bench = "velocity_m_per_s,force_N,valve_opening\n";
  for (int k = 1; k <= 12; ++k) {
    const double v = (k % 2 ? 1 : -1) * 0.1 * k;
    bench += std::to_string(v) + "," + std::to_string(v * 4e4) + ",0.5\n";
  }
  bench += "0.3,1e308,0.5\n";
  const std::string fit_csv = write_text(kDir, "huge_force.csv", bench);
  check_refused(run_hydroride("fit " + fit_csv + " --axle front --out " + (kDir / "fit").string()),
                "the fit's residuals are not finite");
  const std::string signal = write_text(kDir, "from.csv", "time_s,twist_load_N\n0,1\n1,3\n2,2\n");
  for (const char* from : {"inf", "nan"})
    check_refused(run_hydroride("rainflow " + signal + " --from-s " + from + " --out " + (kDir / "from_out.csv").string()),
                  "--from-s = ");
  const std::string huge = write_text(kDir, "huge.csv", "time_s,twist_load_N\n0,0\n1,1e308\n2,0\n");
  check_refused(run_hydroride("rainflow " + huge + " --out " + (kDir / "huge_out.csv").string()), "the DEL at m = 3 is not finite");
  const std::string cab = write_text(kDir, "cab.toml", tiny_study("[truck.point.cab]\nx_behind_front_axle_m = 1e308\n"));
  check_refused(run_hydroride("simulate " + cab + " --out " + (kDir / "cab").string()),
                "truck.point.cab.x_behind_front_axle_m = 1e+308: must be within [-50, 50]");
}

TEST_CASE("case 8: the smaller ones") {
  // The missing file's exit code is the CLI's (the `conventions` branch makes it 2).
  const Outcome missing = run_hydroride("simulate " + (kDir / "no_such.toml").string());
  check_refused(missing, "no_such.toml");
  const std::string nope = write_text(kDir, "nope.toml",
                                      fixtures::study_of_controllers({"passive"}, "scenarios = [\"nope\"]\n") +
                                          fixtures::class_c_road("road", 36, 0.3, 0.1));
  check_refused(run_hydroride("simulate " + nope + " --out " + (kDir / "n8").string()),
                nope + ": study.scenarios: 'nope' has no [scenario.nope]");
  const std::string empty = write_text(kDir, "empty_list.toml",
                                       fixtures::study_of_controllers({"passive"}, "scenarios = []\n") +
                                           fixtures::class_c_road("road", 36, 0.3, 0.1));
  check_refused(run_hydroride("simulate " + empty + " --out " + (kDir / "n8").string()),
                "study.scenarios = (an array): an empty list: name at least one scenario or set");
  const std::string description = write_text(kDir, "description.toml",
                                             fixtures::study_of_controllers({"passive"}, "description = 42\n") +
                                                 fixtures::class_c_road("road", 36, 0.3, 0.1));
  check_refused(run_hydroride("simulate " + description + " --out " + (kDir / "n8").string()),
                "study.description = 42: expected a string");
  const std::string name(1 << 20, 'c');  // 1 MB (a 50 MB file is past the study file's size)
  const std::string long_name = write_text(kDir, "long_name.toml",
                                           "[study]\ncontrollers = [\"" + name + "\"]\n[controller.passive]\n" +
                                               fixtures::class_c_road("road", 36, 0.3, 0.1));
  const Outcome cut = run_hydroride("simulate " + long_name + " --out " + (kDir / "n8").string());
  check_refused(cut, "(1048576 bytes)");
  CHECK(cut.output.size() < 600);
  write_text(kDir, "big.toml", "# " + std::string(17 << 20, 'x') + "\n");
  check_refused(run_hydroride("simulate " + (kDir / "big.toml").string() + " --out " + (kDir / "n8").string()),
                "bytes a study file (TOML) may have");
}
