// Nothing lost, with real processes: a run directory has one writer (a second command on
// it stops at once with exit code 2 naming the directory and the holder's pid, with or
// without --resume, while the first finishes; a lock left by a killed process does not
// block), a writer SIGKILLed between writing a result file and renaming it leaves the
// previous complete file, and a scenario beyond what a run can do is one line naming the
// key. The writer is stopped at the worst moment by the test hook of atomic_file.hpp
// (HYDRORIDE_TEST_STOP_BEFORE_RENAME), so no test depends on timing.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scratch_dir.hpp"
#include "cli_fixtures.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kDir = fixtures::scratch_dir("hydroride_test_run_safety_cli");
const std::string kStudy = std::string(HYDRORIDE_SOURCE_DIR) + "/tests/mpi/tiny_study.toml";

using fixtures::line_count;
using fixtures::read_text;

// Starts `hydroride <args>` with HYDRORIDE_TEST_STOP_BEFORE_RENAME=<stop_at>, its output
// discarded, and waits until it has stopped itself there. Returns its pid.
pid_t start_stopped_at(const std::vector<std::string>& arguments, const std::string& stop_at) {
  const pid_t pid = fixtures::start_quiet(arguments, "HYDRORIDE_TEST_STOP_BEFORE_RENAME", stop_at);
  int status = 0;
  REQUIRE(waitpid(pid, &status, WUNTRACED) == pid);
  REQUIRE(WIFSTOPPED(status));
  return pid;
}

// Lets a stopped process go on; returns its exit code.
int resume_and_wait(pid_t pid) {
  kill(pid, SIGCONT);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void kill_and_wait(pid_t pid) {
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(WTERMSIG(status) == SIGKILL);
}

// A second command on a held directory: one line naming it and the holder, exit code 2.
void check_refused(const std::string& command, const fs::path& dir, pid_t holder) {
  int code = -1;
  const std::string output = fixtures::run_command(command, code);
  INFO(command << "\n" << output);
  CHECK(code == 2);
  CHECK(line_count(output) == 1);
  CHECK_THAT(output, Catch::StartsWith("hydroride: error: " + dir.string() + ": in use by another hydroride command") &&
                         Catch::Contains("pid " + std::to_string(holder)));
}

std::vector<fs::path> temporaries(const fs::path& dir) {
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().find(".hydroride-tmp.") != std::string::npos) found.push_back(entry.path());
  }
  return found;
}

// The one-writer protocol of `command` (optimize, pareto) on kDir / command: the first run,
// stopped holding the lock with its evaluations all logged, before `result` is renamed; a
// second run, with or without --resume, refused and adding no row; the first let go to
// finish; resumed afterwards, the same `result` with no row added or repeated.
void check_one_writer(const std::string& command, const std::string& result) {
  const fs::path dir = kDir / command;
  fs::remove_all(dir);
  const std::string run = command + " " + kStudy + " --threads 1 --out " + dir.string();
  const pid_t first = start_stopped_at({command, kStudy, "--threads", "1", "--out", dir.string()}, result);
  const std::string log = read_text(dir / "evaluations.csv");
  REQUIRE(line_count(log) > 10);
  check_refused(run, dir, first);
  check_refused(run + " --resume", dir, first);
  CHECK(read_text(dir / "evaluations.csv") == log);  // the refused runs added no row
  REQUIRE(resume_and_wait(first) == 0);
  const std::string finished = read_text(dir / result);
  REQUIRE_FALSE(finished.empty());
  CHECK(read_text(dir / "evaluations.csv") == log);

  fixtures::run_expecting(run + " --resume", 0);
  CHECK(read_text(dir / result) == finished);
  CHECK(read_text(dir / "evaluations.csv") == log);
  CHECK(temporaries(dir).empty());
}

}  // namespace

TEST_CASE("optimize: a second run on the directory refuses, with or without --resume, and the first finishes") {
  check_one_writer("optimize", "best.json");
}

TEST_CASE("optimize: killed before best.json is renamed, the lock does not block and --resume ends as the whole run") {
  const fs::path whole = kDir / "optimize_whole", dir = kDir / "optimize_killed";
  fs::remove_all(whole);
  fs::remove_all(dir);
  fixtures::run_expecting("optimize " + kStudy + " --out " + whole.string(), 0);

  const pid_t first = start_stopped_at({"optimize", kStudy, "--out", dir.string()}, "best.json");
  REQUIRE(temporaries(dir).size() == 1);  // the complete new best.json, not yet in place
  kill_and_wait(first);
  CHECK_FALSE(fs::exists(dir / "best.json"));  // never half of one
  REQUIRE(fs::exists(dir / "hydroride.lock"));  // left behind by the killed holder

  fixtures::run_expecting("optimize " + kStudy + " --out " + dir.string() + " --resume", 0);
  CHECK(read_text(dir / "best.json") == read_text(whole / "best.json"));
  CHECK(read_text(dir / "evaluations.csv").size() > 0);
  CHECK(temporaries(dir).empty());  // the killed writer's temporary file is cleared away
}

TEST_CASE("pareto: a second run refuses, with or without --resume; the first finishes; --resume gives its front") {
  check_one_writer("pareto", "front.json");
  CHECK(read_text(kDir / "pareto" / "front.csv").size() > 0);
}

TEST_CASE("simulate: a second run refuses; a writer killed before the rename leaves the previous file") {
  const fs::path dir = kDir / "simulate";
  fs::remove_all(dir);
  fixtures::run_expecting("simulate " + kStudy + " --out " + dir.string(), 0);
  const std::string before = read_text(dir / "metrics.json");

  // Another design: its metrics.json differs, so a torn or early rename would show.
  const std::vector<std::string> other = {"simulate", kStudy, "--set", "controller.skyhook.c_sky_front_Nspm=1e5",
                                          "--out", dir.string()};
  pid_t writer = start_stopped_at(other, "metrics.json");
  const auto pending = temporaries(dir);
  REQUIRE(pending.size() == 1);
  CHECK(read_text(pending.front()) != before);  // the new file, complete, beside the old one
  CHECK_NOTHROW(nlohmann::json::parse(read_text(pending.front())));
  check_refused("simulate " + kStudy + " --out " + dir.string(), dir, writer);
  kill_and_wait(writer);
  CHECK(read_text(dir / "metrics.json") == before);

  // The dead holder's lock does not block; the run clears its temporary file away.
  fixtures::run_expecting(
      "simulate " + kStudy + " --set controller.skyhook.c_sky_front_Nspm=1e5 --out " + dir.string(), 0);
  CHECK(temporaries(dir).empty());
  const std::string after = read_text(dir / "metrics.json");
  CHECK(after != before);

  // Let go after the stop, a writer finishes its rename: the file is the new one.
  writer = start_stopped_at({"simulate", kStudy, "--out", dir.string()}, "metrics.json");
  CHECK(read_text(dir / "metrics.json") == after);
  REQUIRE(resume_and_wait(writer) == 0);
  CHECK(read_text(dir / "metrics.json") == before);
}

TEST_CASE("a scenario beyond what a run can do is one line naming the key, exit code 2, at once") {
  struct Case {
    std::string set, expected;
  };
  const Case cases[] = {
      {"scenario.short_c.dt_s=1e-12", "scenario.short_c.dt_s = 1e-12: must be >= 1e-06 s"},
      {"scenario.short_c.duration_s=1e12", "scenario.short_c.duration_s = 1e+12: at dt_s = 0.001 s that is 1e+15 steps"},
      {"scenario.short_c.duration_s=2e5", "scenario.short_c.duration_s = 200000: the road of"},
      {"scenario.short_c.road_dx_m=1e-7", "scenario.short_c.road_dx_m = 1e-07: the road of"},
  };
  for (const auto& c : cases) {
    for (const char* command : {"simulate", "optimize", "pareto"}) {
      INFO(command << " --set " << c.set);
      const fs::path dir = kDir / "bounds";
      fs::remove_all(dir);
      int code = -1;
      const auto start = std::chrono::steady_clock::now();
      const std::string output = fixtures::run_command(
          std::string(command) + " " + kStudy + " --set " + c.set + " --out " + dir.string(), code);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      fixtures::check_one_line_error(output, code, c.expected);
      // Not a timing test: the unbounded runs would take hours, so any finish at all
      // shows the bound acted before the run (a correct build answers in under a second).
      CHECK(seconds < 60.0);
    }
  }
}
