// A mutational fuzzer of what a user hands `hydroride`: study files, CSV inputs and
// command-line values. Seeded with issue 29's hostile cases and small valid inputs (a
// 0.3 s road: each run is milliseconds), it mutates them with a fixed seed, runs each as
// the real process and classifies the outcome:
//   ran      exit 0, and every file a "Wrote" line names exists and is not empty (and,
//            for a run on a "full disk", is not cut at its limit);
//   refused  exit 2 with exactly one line on stderr, "hydroride: error: ...", naming the
//            input (its file, a file beside it, or an option) and no "Wrote" on stdout;
//   long     still running at the time limit after announcing its estimate (a valid run
//            that is long, said before it started);
// anything else (a signal, exit 1 or 3, more lines, a false "Wrote", a silent hang) fails
// the test with the input kept for a rerun. One input in four runs on a "full disk": a
// file-size limit (RLIMIT_FSIZE) of kDiskBytes, as full_disk.sh does, so that a writer
// that does not check its writes says "Wrote" over a file cut at the limit.
//
// HYDRORIDE_FUZZ_INPUTS=N (default 300) and HYDRORIDE_FUZZ_SEED=S (default 29) give a
// longer or another run; HYDRORIDE_FUZZ_KEEP=DIR keeps the inputs there.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cli_fixtures.hpp"
#include "scratch_dir.hpp"
#include "study_parts.hpp"

namespace fs = std::filesystem;

namespace {

// ---- the seed corpus ------------------------------------------------------------------

std::string tiny_study(const std::string& extra = "") {
  return fixtures::study_of_controllers({"passive", "skyhook"}) + fixtures::class_c_road("road", 36, 0.3, 0.1) + extra;
}

std::string repeated(const std::string& part, int times, const std::string& separator) {
  std::string out;
  for (int k = 0; k < times; ++k) out += (k ? separator : "") + part;
  return out;
}

// The study seeds: valid small studies and the issue's hostile ones (shortened where the
// original is large: the fuzzer's mutations grow them again).
std::vector<std::string> study_seeds() {
  return {
      tiny_study(),
      tiny_study("[scenario_set.roads]\ntemplate = \"road\"\ngrid = { seed = [1, 2] }\n"),
      tiny_study("[scenario_set.duty]\ntemplate = [\"road\", \"road\"]\n"),
      fixtures::study_of_controllers({"passive"}) + fixtures::class_c_road("a", 36, 0.3, 0.1) +
          fixtures::class_c_road("b", 36, 0.3, 0.1, "seed = 9\n") +
          "[scenario_set.duty]\ntemplate = [\"a\", \"b\"]\nweights = { template = [1e308, 1e308] }\n",
      tiny_study("[truck.point.cab]\nx_behind_front_axle_m = 1.5\nheight_m = 2.0\n"),
      tiny_study("[truck.point.cab]\nx_behind_front_axle_m = 1e308\n"),
      tiny_study("[validation]\nseeds = \"5..6\"\n"),
      tiny_study("[scenario.slope]\nroad = \"long_slope\"\nspeed_kmh = 20\nduration_s = 0.3\n"),
      tiny_study("[scenario.flat]\nroad = \"flat\"\nspeed_kmh = 20\nduration_s = 0.3\n"),
      tiny_study(repeated("k", 70, ".") + " = 1\n"),
      tiny_study("x = " + std::string(40, '[') + std::string(40, ']') + "\n"),
      "[study]\nname = \"../../../x\"\n" + tiny_study(),
      "[study]\ndescription = 42\n" + tiny_study(),
      fixtures::study_of_controllers({"passive"}, "scenarios = []\n") + fixtures::class_c_road("road", 36, 0.3, 0.1),
      fixtures::study_of_controllers({"passive"}, "scenarios = [" + repeated("\"road\"", 2000, ",") + "]\n") +
          fixtures::class_c_road("road", 36, 0.3, 0.1),
      "include = [\"/dev/zero\"]\n" + tiny_study(),
      "include = [\"part.toml\", \"part.toml\"]\n" + tiny_study(),
      tiny_study("\n" +
    fixtures::design("c", {"controller.skyhook.c_sky_front_Nspm"}, "1e5", "3e5") +
    fixtures::objective({"rms_heave_acc_mps2"}) +
    fixtures::constraint("max_stroke_use", "<=", "0.98") +
    "aggregate = \"mean\"\n" +
    fixtures::optimize_head("skyhook") +
    R"(algorithms = ["GN_DIRECT_L"]
max_evaluations = 3
local_evaluations = 0
)"),
  };
}

const char* const kPart = "[controller.passive]\npassive_opening = 0.6\n";

std::string rainflow_seed() {
  std::string csv = "time_s,twist_load_N\n";
  // 200 rows of an irregular signal: some 100 cycles, a few kB of output (past the full
  // disk's limit, so an unchecked write of it is cut there).
  for (int k = 0; k < 200; ++k)
    csv += std::to_string(k * 0.01) + "," + std::to_string(1000.0 * std::sin(0.7 * k) + 13.37 * (k % 7)) + "\n";
  return csv;
}

std::string fit_seed() {
  std::string csv = "velocity_m_per_s,force_N,valve_opening\n";
  for (int k = 1; k <= 16; ++k) {
    const double v = (k % 2 ? 1 : -1) * 0.08 * k;
    csv += std::to_string(v) + "," + std::to_string(v * 4e4 + (v > 0 ? 500 : -500)) + ",0.5\n";
  }
  return csv;
}

// ---- mutations --------------------------------------------------------------------------

const std::vector<std::string> kNumbers = {"0",    "-1",   "1e308", "-1e308", "nan",  "inf",   "-inf", "1e-300",
                                           "1e6",  "2147483648", "-0.0", "0.5", "3", "1e307", "100000", "\"x\""};
const std::vector<std::string> kLines = {
    "a.b.c = 1",          "include = \"/dev/zero\"",        "[scenario.road]",    "name = \"/tmp/x\"",
    "k = [[[[[[1]]]]]]",  "description = 1",                "[study]",            "scenarios = []",
    "controllers = []",   "law = \"nope\"",                 "seed = \"1..20000\"", "[controller.x]",
    "weights = { template = [6e-170, 4e-170] }", "x = \"\\u0000\"", "road = \"csv\"", "\"q.r\" = { s = 1 }",
    "[[paper_result]]",   "dt_s = 1e-7",                    "duration_s = 1e9",   "speed_kmh = 200"};
const std::string kBytes = "[]{}\"'=.,#\n\\0123456789e-+ x";

class Mutator {
 public:
  explicit Mutator(unsigned seed) : rng_(seed) {}

  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  template <class T>
  const T& pick(const std::vector<T>& items) {
    return items[below(items.size())];
  }

  std::string mutate(std::string text, const std::vector<std::string>& others) {
    const int count = 1 + static_cast<int>(below(3));
    for (int k = 0; k < count; ++k) text = once(text, others);
    return text;
  }

 private:
  std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start < text.size()) {
      const auto end = text.find('\n', start);
      out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
      if (end == std::string::npos) break;
      start = end + 1;
    }
    return out;
  }
  static std::string joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    return out;
  }

  std::string once(const std::string& text, const std::vector<std::string>& others) {
    std::vector<std::string> ls = lines(text);
    if (ls.empty()) ls.push_back("");
    switch (below(6)) {
      case 0: {  // a number replaced by an extreme or a wrong type
        std::vector<std::size_t> starts;
        for (std::size_t i = 0; i < text.size(); ++i) {
          const bool digit = text[i] >= '0' && text[i] <= '9';
          if (digit && (i == 0 || !(std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '.' ||
                                   text[i - 1] == '_')))
            starts.push_back(i);
        }
        if (starts.empty()) break;
        const std::size_t at = starts[below(starts.size())];
        std::size_t end = at;
        while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '.' ||
                                     text[end] == '-' || text[end] == '+'))
          ++end;
        return text.substr(0, at) + pick(kNumbers) + text.substr(end);
      }
      case 1:  // a line deleted
        ls.erase(ls.begin() + static_cast<std::ptrdiff_t>(below(ls.size())));
        return joined(ls);
      case 2: {  // a line repeated
        const std::size_t at = below(ls.size());
        ls.insert(ls.begin() + static_cast<std::ptrdiff_t>(at), ls[at]);
        return joined(ls);
      }
      case 3:  // a hostile line inserted
        ls.insert(ls.begin() + static_cast<std::ptrdiff_t>(below(ls.size() + 1)), pick(kLines));
        return joined(ls);
      case 4: {  // a byte changed
        std::string out = text;
        if (out.empty()) return std::string(1, kBytes[below(kBytes.size())]);
        out[below(out.size())] = kBytes[below(kBytes.size())];
        return out;
      }
      default: {  // a line of another input spliced in
        const std::vector<std::string> other = lines(pick(others));
        if (other.empty()) break;
        ls.insert(ls.begin() + static_cast<std::ptrdiff_t>(below(ls.size() + 1)), other[below(other.size())]);
        return joined(ls);
      }
    }
    return joined(ls);
  }

  std::mt19937 rng_;
};

// ---- one input, run and classified --------------------------------------------------------

struct Input {
  std::string kind;               // study, csv or cli
  std::vector<std::string> args;  // after the binary
  fs::path dir;                   // everything of this input
  bool full_disk = false;         // run with files limited to kDiskBytes
};

constexpr long kDiskBytes = 512;

// cli_parser: CLI11's own exit code (104-115) and its two lines, for a value it cannot
// convert or check; the `conventions` branch turns these into one line and exit 2. It
// fails the test like any other failure, but is counted apart.
enum class Outcome { ran, refused, long_run, cli_parser, failed };

struct Verdict {
  Outcome outcome = Outcome::failed;
  std::string why;
};

std::string read_all(const fs::path& file) { return fixtures::read_text(file); }

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const auto end = text.find('\n', start);
    out.push_back(text.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

// The first path a "Wrote <path>[, ...]" line names, without the sentence's end.
std::string wrote_path(const std::string& line) {
  std::string path = line.substr(6);
  const auto cut = path.find_first_of(", (");
  if (cut != std::string::npos) path.resize(cut);
  while (!path.empty() && (path.back() == '.' || path.back() == ':')) path.pop_back();
  return path;
}

Verdict classify(const Input& input, int status, bool timed_out) {
  const std::string out = read_all(input.dir / "stdout"), err = read_all(input.dir / "stderr");
  const auto err_lines = split_lines(err);
  if (timed_out) {
    if (err.find("(estimated from the step counts)") != std::string::npos) return {Outcome::long_run, ""};
    return {Outcome::failed, "no end within the time limit and no estimate said so"};
  }
  if (!WIFEXITED(status)) return {Outcome::failed, "killed by signal " + std::to_string(WTERMSIG(status))};
  const int code = WEXITSTATUS(status);
  if (code == 0) {
    for (const auto& line : split_lines(out)) {
      if (line.rfind("Wrote ", 0) != 0) continue;
      const fs::path file = wrote_path(line);
      std::error_code error;
      const bool present = fs::is_directory(file, error) ? !fs::is_empty(file, error)
                                                         : fs::exists(file, error) && fs::file_size(file, error) > 0;
      if (!present) return {Outcome::failed, "\"" + line + "\" but " + file.string() + " is missing or empty"};
      if (input.full_disk && fs::is_regular_file(file, error) &&
          fs::file_size(file, error) == static_cast<std::uintmax_t>(kDiskBytes))
        return {Outcome::failed, "\"" + line + "\" but " + file.string() + " is cut at the full disk's limit"};
    }
    return {Outcome::ran, ""};
  }
  if (code >= 100 && code <= 115 && err.find("Run with --help") != std::string::npos)
    return {Outcome::cli_parser, "CLI11's exit code " + std::to_string(code)};
  if (code != 2) return {Outcome::failed, "exit code " + std::to_string(code)};
  if (err_lines.size() != 1) return {Outcome::failed, std::to_string(err_lines.size()) + " lines on stderr"};
  const std::string& line = err_lines.front();
  if (line.rfind("hydroride: error: ", 0) != 0) return {Outcome::failed, "not a hydroride error line"};
  if (out.find("Wrote") != std::string::npos) return {Outcome::failed, "a \"Wrote\" line with the error"};
  const bool names_input = line.find(input.dir.string()) != std::string::npos || line.find("--") != std::string::npos ||
                           line.find("/dev/zero") != std::string::npos || line.find("/tmp/x") != std::string::npos;
  if (!names_input) return {Outcome::failed, "the error line names no input"};
  return {Outcome::refused, ""};
}

// A running input: its process and the pipes of its stdout and stderr (pipes, not files:
// a file-size limit would cut them too), read as they fill.
struct Child {
  pid_t pid = -1;
  int out = -1, err = -1;
  std::string out_text, err_text;

  void drain() {
    char buffer[4096];
    for (auto [fd, text] : {std::pair<int, std::string*>{out, &out_text}, {err, &err_text}}) {
      for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) text->append(buffer, static_cast<std::size_t>(n));
    }
  }
  void finish(const Input& input) {
    drain();
    ::close(out);
    ::close(err);
    fixtures::write_text(input.dir, "stdout", out_text);
    fixtures::write_text(input.dir, "stderr", err_text);
  }
};

Child start(const Input& input) {
  std::vector<std::string> args = {HYDRORIDE_BINARY};
  args.insert(args.end(), input.args.begin(), input.args.end());
  int out[2], err[2];
  REQUIRE(::pipe(out) == 0);
  REQUIRE(::pipe(err) == 0);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    dup2(err[1], STDERR_FILENO);
    for (const int fd : {out[0], out[1], err[0], err[1]}) ::close(fd);
    if (chdir(input.dir.c_str()) != 0) _exit(126);
    setenv("OMP_NUM_THREADS", "1", 1);
    if (input.full_disk) {
      const rlimit limit{static_cast<rlim_t>(kDiskBytes), static_cast<rlim_t>(kDiskBytes)};
      setrlimit(RLIMIT_FSIZE, &limit);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  ::close(out[1]);
  ::close(err[1]);
  fcntl(out[0], F_SETFL, O_NONBLOCK);
  fcntl(err[0], F_SETFL, O_NONBLOCK);
  return {pid, out[0], err[0], {}, {}};
}

int env_or(const char* name, int fallback) {
  const char* value = std::getenv(name);
  return value ? std::atoi(value) : fallback;
}

// ---- the inputs -----------------------------------------------------------------------------

std::vector<Input> make_inputs(const fs::path& root, int count, unsigned seed) {
  Mutator m(seed);
  const auto studies = study_seeds();
  const std::vector<std::string> csvs = {rainflow_seed(), fit_seed()};
  const std::vector<std::string> threads = {"0", "1", "2", "-1", "100000", "1000", "abc", "2147483648"};
  const std::vector<std::string> budgets = {"1", "0", "-1", "nan", "inf", "1e300", "2"};
  const std::vector<std::string> set_keys = {"controller.skyhook.c_sky_front_Nspm", "scenario.road.duration_s",
                                             "scenario.road.speed_kmh", "strut.front.precharge_Pa",
                                             "scenario.road.seed", "study.name", repeated("k", 70, ".")};
  const std::vector<std::string> rainflow_values = {"0", "1", "10", "100000", "-1", "inf", "nan", "1e308", "x"};
  std::vector<Input> inputs;
  for (int n = 0; n < count; ++n) {
    Input in;
    in.dir = root / std::to_string(n);
    in.full_disk = m.below(4) == 0;
    fs::create_directories(in.dir);
    fixtures::write_text(in.dir, "part.toml", kPart);
    const std::size_t which = m.below(10);
    if (which < 6) {  // a study file, mutated, on a command
      in.kind = "study";
      const std::string text = m.below(8) == 0 ? m.pick(studies) : m.mutate(m.pick(studies), studies);
      const std::string file = fixtures::write_text(in.dir, "study.toml", text);
      const bool optimizes = text.find("[optimize]") != std::string::npos;
      const std::size_t command = m.below(4);
      if (optimizes && command == 0) {
        in.args = {"optimize", file, "--out", (in.dir / "out").string(), "--threads", "1"};
      } else if (command == 1) {
        in.args = {"modes", file, "--out", (in.dir / "out").string()};
      } else {
        in.args = {"simulate", file, "--out", (in.dir / "out").string(), "--threads", "1"};
      }
    } else if (which < 9) {  // a CSV file, mutated, on rainflow or fit
      in.kind = "csv";
      const bool fit = m.below(3) == 0;
      const std::string text = m.mutate(fit ? csvs[1] : csvs[0], csvs);
      const std::string file = fixtures::write_text(in.dir, "input.csv", text);
      if (fit) {
        in.args = {"fit", file, "--axle", "front", "--out", (in.dir / "out").string()};
      } else {
        in.args = {"rainflow", file, "--out", (in.dir / "out").string()};
        if (m.below(2) == 0) in.args.insert(in.args.end(), {"--from-s", m.pick(rainflow_values)});
        if (m.below(3) == 0) {
          const std::string bins = m.pick(rainflow_values);
          in.args.insert(in.args.end(), {"--range-bins", bins, "--mean-bins", m.below(2) ? bins : "4"});
        }
        if (m.below(4) == 0) in.args.insert(in.args.end(), {"--wohler-exponent", m.pick(rainflow_values)});
      }
    } else {  // command-line values on a valid study
      in.kind = "cli";
      const std::string file = fixtures::write_text(in.dir, "study.toml", tiny_study());
      in.args = {"simulate", file, "--out", (in.dir / "out").string()};
      if (m.below(2) == 0) in.args.insert(in.args.end(), {"--threads", m.pick(threads)});
      if (m.below(3) == 0) in.args.insert(in.args.end(), {"--budget", m.pick(budgets)});
      if (m.below(2) == 0) in.args.insert(in.args.end(), {"--set", m.pick(set_keys) + "=" + m.pick(kNumbers)});
    }
    inputs.push_back(std::move(in));
  }
  return inputs;
}

}  // namespace

TEST_CASE("fuzz: mutated study files, CSV inputs and command-line values end in results or one line") {
  const int count = env_or("HYDRORIDE_FUZZ_INPUTS", 240);
  const auto seed = static_cast<unsigned>(env_or("HYDRORIDE_FUZZ_SEED", 29));
  const char* keep = std::getenv("HYDRORIDE_FUZZ_KEEP");
  const fs::path root = keep ? fs::path(keep) : fixtures::scratch_dir("hydroride_fuzz");
  fs::remove_all(root);
  const std::vector<Input> inputs = make_inputs(root, count, seed);

  // A few processes at a time; each is killed at the time limit.
  constexpr int kParallel = 4;
  constexpr auto kLimit = std::chrono::seconds(60);
  struct Running {
    std::size_t index;
    Child child;
    std::chrono::steady_clock::time_point started;
  };
  std::vector<Running> running;
  std::vector<Verdict> verdicts(inputs.size());
  std::size_t next = 0;
  const auto begun = std::chrono::steady_clock::now();
  while (next < inputs.size() || !running.empty()) {
    while (next < inputs.size() && running.size() < kParallel) {
      running.push_back({next, start(inputs[next]), std::chrono::steady_clock::now()});
      ++next;
    }
    bool any = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      bool timed_out = false;
      it->child.drain();
      pid_t done = waitpid(it->child.pid, &status, WNOHANG);
      if (done == 0 && std::chrono::steady_clock::now() - it->started > kLimit) {
        kill(it->child.pid, SIGKILL);
        waitpid(it->child.pid, &status, 0);
        timed_out = true;
        done = it->child.pid;
      }
      if (done == it->child.pid) {
        it->child.finish(inputs[it->index]);
        verdicts[it->index] = classify(inputs[it->index], status, timed_out);
        it = running.erase(it);
        any = true;
      } else {
        ++it;
      }
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();

  std::map<std::string, std::map<Outcome, int>> tally;
  int failures = 0;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    tally[inputs[k].kind][verdicts[k].outcome] += 1;
    if (verdicts[k].outcome != Outcome::failed && verdicts[k].outcome != Outcome::cli_parser) continue;
    ++failures;
    std::string command;
    for (const auto& a : inputs[k].args) command += " " + a;
    UNSCOPED_INFO("input " << k << " (" << inputs[k].kind << (inputs[k].full_disk ? ", full disk" : "") << "):" << command << "\n  " << verdicts[k].why
                           << "\n  stderr: " << read_all(inputs[k].dir / "stderr"));
  }
  std::cout << "fuzz: " << inputs.size() << " inputs (seed " << seed << ") in " << seconds << " s:";
  for (const auto& [kind, outcomes] : tally) {
    const auto of = [&outcomes = outcomes](Outcome o) {
      const auto it = outcomes.find(o);
      return it == outcomes.end() ? 0 : it->second;
    };
    std::cout << " " << kind << " {ran " << of(Outcome::ran) << ", refused " << of(Outcome::refused) << ", long "
              << of(Outcome::long_run) << ", CLI11's code " << of(Outcome::cli_parser) << ", failed "
              << of(Outcome::failed) << "}";
  }
  std::cout << std::endl;
  CHECK(failures == 0);
}
