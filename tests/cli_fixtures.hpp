// Shared fixtures of the tests that write studies and read back what a run wrote, most of
// them through the real `hydroride` binary. Each such test file used to carry its own copy
// of these helpers (issue 19); here they are once, so a test file keeps only its study and
// its checks. Paths are the caller's: pair these with scratch_dir.hpp.
#pragma once

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim_fixtures.hpp"

namespace fixtures {

// Writes `text` to `dir`/`name`, creating `dir` first; returns the file's path.
inline std::string write_text(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// The whole text of `file`; empty when it cannot be read, so a missing file fails the
// comparison it is in rather than the test's set-up.
inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

inline std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// `text` with the first occurrence of `what` replaced by `by`. REQUIREs that `what`
// occurs at least once (not exactly once: the helpers this replaces took the first
// occurrence, and the tests' edits were written against that).
inline std::string replaced(std::string text, const std::string& what, const std::string& by) {
  const auto at = text.find(what);
  INFO("replacing: " << what);
  REQUIRE(at != std::string::npos);
  return text.replace(at, what.size(), by);
}

// Runs `hydroride <arguments>` and REQUIREs its exit code; returns stdout and stderr,
// which the failure message shows.
inline std::string run_expecting(const std::string& arguments, int expected_exit_code) {
  int code = -1;
  const std::string output = run_command(arguments, code);
  INFO(output);
  REQUIRE(code == expected_exit_code);
  return output;
}

// How every command refuses bad input: exit code 2 and one line on stderr, starting
// "hydroride: error: " and containing `expected`. CHECKs, so a table of cases reports
// every case that fails.
inline void check_one_line_error(const std::string& output, int exit_code, const std::string& expected) {
  INFO(output);
  CHECK(exit_code == 2);
  CHECK_THAT(output, Catch::StartsWith("hydroride: error: ") && Catch::Contains(expected));
  CHECK(line_count(output) == 1);
}

// A study the command must refuse: writes `study_text` to `dir`/bad.toml, runs
// `hydroride <command> <that file> --out <dir>/bad` on an emptied output directory and
// checks the one-line refusal naming `expected` (check_one_line_error). Returns the output
// directory, for the caller to check that nothing was written there.
inline std::filesystem::path check_bad_study(const std::filesystem::path& dir, const std::string& command,
                                             const std::string& study_text, const std::string& expected) {
  const auto out = dir / "bad";
  std::filesystem::remove_all(out);
  const std::string study = write_text(dir, "bad.toml", study_text);
  int code = -1;
  const std::string output = run_command(command + " " + study + " --out " + out.string(), code);
  check_one_line_error(output, code, expected);
  return out;
}

// Starts `hydroride <arguments>` as a child process with its output discarded and, when
// `environment_name` is given, that variable set to `environment_value`; returns its pid
// without waiting. The caller waits for it (waitpid).
inline pid_t start_quiet(const std::vector<std::string>& arguments, const std::string& environment_name = "",
                         const std::string& environment_value = "") {
  std::vector<std::string> args = {HYDRORIDE_BINARY};
  args.insert(args.end(), arguments.begin(), arguments.end());
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    if (!environment_name.empty()) setenv(environment_name.c_str(), environment_value.c_str(), 1);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace fixtures
