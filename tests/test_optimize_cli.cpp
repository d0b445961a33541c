// `hydroride optimize` end to end: a run SIGKILLed twice mid-way and resumed ends with
// the uninterrupted run's best.json and an evaluations.csv with no duplicate and no gap,
// and `simulate --design best.json` reproduces its metrics; bad studies are one line on
// stderr and exit code 2; no progress line into a pipe.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "hydroride/optimize/common/evaluation_log.hpp"
#include "hydroride/studies/version.hpp"
#include "cli_fixtures.hpp"
#include "study_parts.hpp"
#include "scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kDir = fixtures::scratch_dir("hydroride_test_optimize_cli");

const std::string kStudy =
    fixtures::study_of_controllers({"passive", "compensated_skyhook"}) +
    fixtures::class_c_road("short_c", 50, 4.0, 1.0) +
    fixtures::class_c_road("short_c_empty", 50, 3.0, 1.0, "load_case = \"empty\"\n") +
    fixtures::design("c_sky_front", {"controller.compensated_skyhook.c_sky_front_Nspm"}, "1.0e5", "3.0e6", "log") +
    fixtures::design("c_sky_rear", {"controller.compensated_skyhook.c_sky_rear_Nspm"}, "1.0e5", "3.0e6", "log") +
    fixtures::design("k_roll", {"controller.compensated_skyhook.k_roll"}, "0.0", "3.0") +
    fixtures::objective({"rms_heave_acc_mps2", "rms_roll_acc_radps2"}) +
    fixtures::constraint("bumpstop_hits", "==", "0") + fixtures::optimize_head("compensated_skyhook") +
    R"(algorithms = ["GN_DIRECT_L", "GN_ISRES", "GN_CRS2_LM", "GN_ESCH"]
searches = 3
max_evaluations = 120
local_evaluations = 40
)";

std::string with(const std::string& replace, const std::string& by) { return fixtures::replaced(kStudy, replace, by); }

using fixtures::read_json;
using fixtures::read_text;

std::size_t line_count(const fs::path& file) { return fixtures::line_count(read_text(file)); }

// Starts `hydroride optimize <study> --out <out> [--resume]` with its output discarded.
pid_t start_optimize(const std::string& study, const fs::path& out, bool resume) {
  std::vector<std::string> args = {"optimize", study, "--out", out.string(), "--threads", "2"};
  if (resume) args.push_back("--resume");
  return fixtures::start_quiet(args);
}

// Runs until evaluations.csv holds at least `lines` lines, then SIGKILLs the run.
// Returns false if the run ended by itself first.
bool kill_after(pid_t pid, const fs::path& csv, std::size_t lines) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    if (fs::exists(csv) && line_count(csv) >= lines) break;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

// (search, eval) of every row, and the rows without their time column, sorted.
struct Rows {
  std::vector<std::pair<int, int>> keys;
  std::vector<std::string> content;
};

Rows read_rows(const fs::path& csv) {
  Rows rows;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto fields = hydroride::optimize::split_csv_line(line);
    rows.keys.emplace_back(std::stoi(fields[0]), std::stoi(fields[1]));
    rows.content.push_back(line.substr(0, line.rfind(',')));
  }
  std::sort(rows.content.begin(), rows.content.end());
  return rows;
}

}  // namespace

TEST_CASE("a run killed twice and resumed ends as the uninterrupted run, without duplicates or gaps") {
  const std::string study = fixtures::write_text(kDir, "kill.toml", kStudy);
  const fs::path whole = kDir / "whole", killed = kDir / "killed";
  fs::remove_all(whole);
  fs::remove_all(killed);
  fixtures::run_expecting("optimize " + study + " --out " + whole.string(), 0);
  const std::size_t total = line_count(whole / "evaluations.csv");
  REQUIRE(total > 300);

  REQUIRE(kill_after(start_optimize(study, killed, false), killed / "evaluations.csv", 40));
  const std::size_t after_first = line_count(killed / "evaluations.csv");
  CHECK(after_first < total);
  // The second kill lands well into the searches, past the first session's rows.
  REQUIRE(kill_after(start_optimize(study, killed, true), killed / "evaluations.csv",
                     std::max(after_first + 60, total * 3 / 5)));
  CHECK(line_count(killed / "evaluations.csv") < total);
  CHECK_FALSE(fs::exists(killed / "best.json"));
  fixtures::run_expecting("optimize " + study + " --out " + killed.string() + " --resume", 0);

  CHECK(read_text(killed / "best.json") == read_text(whole / "best.json"));
  const Rows a = read_rows(whole / "evaluations.csv"), b = read_rows(killed / "evaluations.csv");
  CHECK(b.content == a.content);
  std::map<int, std::vector<int>> evals;
  for (const auto& [search, eval] : b.keys) evals[search].push_back(eval);
  for (auto& [search, list] : evals) {
    INFO("search " << search);
    std::sort(list.begin(), list.end());
    for (std::size_t k = 0; k < list.size(); ++k) CHECK(list[k] == static_cast<int>(k));
  }
  CHECK(b.keys.size() == a.keys.size());

  // best.json is a design simulate applies: the same metrics, bit for bit.
  fixtures::run_expecting(
      "simulate " + study + " --design " + (killed / "best.json").string() + " --out " + (kDir / "sim").string(), 0);
  const auto best = read_json(killed / "best.json");
  // Which build wrote it.
  CHECK(best.at("version").get<std::string>() == hydroride::studies::project_version());
  CHECK(best.at("commit").get<std::string>() == hydroride::studies::build_commit());
  const auto metrics = read_json(kDir / "sim" / "metrics.json");
  for (const auto& [scenario, values] : best.at("metrics").items()) {
    for (const auto& [metric, value] : values.items()) {
      INFO(scenario << " " << metric);
      CHECK(metrics.at(scenario).at("compensated_skyhook").at(metric).get<double>() == value.get<double>());
    }
  }
}

TEST_CASE("bad optimisation studies are one line on stderr and exit code 2") {
  struct Case { std::string study, expected; };
  const Case cases[] = {
      {with("controller.compensated_skyhook.k_roll", "controller.compensated_skyhook.k_rol"),
       "design.k_roll.key = \"controller.compensated_skyhook.k_rol\": 'controller.compensated_skyhook.k_rol' is not "
       "a numeric key"},
      {with("lower = 0.0\nupper = 3.0", "lower = 3.0\nupper = 0.0"), "design.k_roll.upper = 0: must exceed lower"},
      {with("\"GN_ESCH\"", "\"GN_ESCHH\""), "'GN_ESCHH': NLopt has no algorithm of that name"},
      {with("metric = \"bumpstop_hits\"", "metric = \"bump_hits\""),
       "constraint[0].metric = \"bump_hits\": not a metric"},
  };
  for (const auto& c : cases) {
    INFO(c.expected);
    const fs::path out = fixtures::check_bad_study(kDir, "optimize", c.study, c.expected);
    CHECK_FALSE(fs::exists(out / "evaluations.csv"));
  }
  int code = -1;
  fs::remove_all(kDir / "nothing");
  const std::string good = fixtures::write_text(kDir, "good.toml", kStudy);
  const std::string output =
      fixtures::run_command("optimize " + good + " --out " + (kDir / "nothing").string() + " --resume", code);
  CHECK(code == 2);
  CHECK_THAT(output, Catch::Contains("cannot be resumed"));
}

TEST_CASE("into a pipe there is no progress line, only the result") {
  const std::string study = fixtures::write_text(kDir, "small.toml", with("searches = 3", "searches = 1"));
  fs::remove_all(kDir / "small");
  const std::string output =
      fixtures::run_expecting("optimize " + study + " --out " + (kDir / "small").string(), 0);
  CHECK(output.find('\r') == std::string::npos);
  CHECK(output.find("ETA") == std::string::npos);
  CHECK_THAT(output, Catch::StartsWith("Best design of compensated_skyhook"));
  for (const char* file : {"evaluations.csv", "best.json", "summary.md", "convergence.svg", "run.json"})
    CHECK(fs::exists(kDir / "small" / file));
}
