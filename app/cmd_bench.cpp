// `hydroride bench`: the evaluator's speed on the reference scenario (class C, 50 km/h,
// 40 s at dt 1 ms, loaded reference truck, compensated skyhook, every metric), with
// candidates spread over the controller gains so no two are alike. Repeated runs, median
// reported; figures printed and written to DIR/bench.json.
#include <omp.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/kernel_path.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/version.hpp"
#include "hydroride/studies/run_lock.hpp"
#include "hydroride/studies/study.hpp"
#include "hydroride/studies/run_budget.hpp"
#include "hydroride/thread_team.hpp"

namespace hydroride::app {

namespace {

struct BenchOptions {
  int threads = 0;
  double budget = 1.0;
  int candidates = 256;
  int repeats = 3;
  std::string out = "runs/bench/bench";
  bool frame_cost = false;  // time the frame metrics' cost instead (bench_frame_metrics.json)
};

constexpr const char* kReferenceScenario = R"(
[scenario.bench]
road = "iso8608"
road_class = "C"
seed = 1
speed_kmh = 50.0
duration_s = 40.0
warmup_s = 5.0
dt_s = 0.001
load_case = "loaded"
[controller.compensated_skyhook]
)";

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// Candidates spread over the gains by an additive recurrence (golden-ratio steps), so
// each differs from every other and the set is the same on every run.
std::vector<Candidate> spread_candidates(const studies::Study& study, int count) {
  std::vector<Candidate> candidates;
  const double steps[4] = {0.6180339887, 0.7548776662, 0.5698402910, 0.8191725134};
  for (int k = 0; k < count; ++k) {
    Candidate c{study.truck, study.controllers.front()};
    double u[4];
    for (int d = 0; d < 4; ++d) u[d] = std::fmod(0.5 + steps[d] * (k + 1), 1.0);
    c.controller.c_sky_front_Nspm = 1.0e5 + 4.0e5 * u[0];
    c.controller.c_sky_rear_Nspm = 2.0e5 + 8.0e5 * u[1];
    c.controller.k_pitch = 0.5 + 1.0 * u[2];
    c.controller.k_roll = 0.5 + 1.0 * u[3];
    candidates.push_back(std::move(c));
  }
  return candidates;
}

// The process's CPU time (s), all threads.
double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct Timing {
  double wall_s, cpu_s;
};

// Wall and CPU time of evaluating `candidates` on `scenario` once.
Timing time_once(const Scenario& scenario, const std::vector<Candidate>& candidates, int threads) {
  const auto start = Clock::now();
  const double cpu_start = process_cpu_s();
  const MetricsTable table = evaluate({scenario}, candidates, {threads});
  const Timing timing{seconds_since(start), process_cpu_s() - cpu_start};
  if (table.status(0, 0) != RunStatus::ok)
    throw InputError("bench: the reference candidate did not run: " + table.reason(0, 0));
  return timing;
}

// Median wall time (s) of evaluating `candidates` on `scenario`.
double time_batch(const Scenario& scenario, const std::vector<Candidate>& candidates, int threads,
                  int repeats) {
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) times.push_back(time_once(scenario, candidates, threads).wall_s);
  return median(times);
}

// Median wall and CPU times of the batch on one thread and on `threads`, and the median
// wall time of its first candidate alone (3 runs a turn), all taking turns, so that
// they see the same spells of a shared machine: the parallel efficiency does not depend
// on when each was timed, and a brief slow spell does not decide the lone figure.
struct OneAndAll {
  Timing one, all;
  double lone_s;
};
OneAndAll time_one_and_all(const Scenario& scenario, const std::vector<Candidate>& candidates, int threads,
                           int repeats) {
  std::vector<double> one_wall, one_cpu, all_wall, all_cpu, lone;
  for (int r = 0; r < repeats; ++r) {
    for (int k = 0; k < 3; ++k) lone.push_back(time_once(scenario, {candidates.front()}, 1).wall_s);
    const Timing one = time_once(scenario, candidates, 1);
    const Timing all = time_once(scenario, candidates, threads);
    one_wall.push_back(one.wall_s);
    one_cpu.push_back(one.cpu_s);
    all_wall.push_back(all.wall_s);
    all_cpu.push_back(all.cpu_s);
  }
  return {{median(one_wall), median(one_cpu)}, {median(all_wall), median(all_cpu)}, median(lone)};
}

double peak_rss_MB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

// The host's 1-minute load average (what else the shared cores were running), -1 if unknown.
double load_average() {
  double load[1];
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

void progress(const std::string& text) {
  if (isatty(2)) std::cerr << "bench: " << text << "\n";
}

void run_bench(const BenchOptions& options) {
  const studies::RunDirectoryLock lock(options.out, "bench");
  auto document = studies::StudyDocument::from_string(kReferenceScenario, "<bench scenario>");
  document.merge_under(studies::StudyDocument::embedded_reference_truck());
  const auto road_start = Clock::now();
  const studies::Study study = studies::load_study(document);
  const double road_ms = seconds_since(road_start) * 1e3;  // dominated by sampling the road
  const Scenario& scenario = study.scenarios.front();
  const int all_threads = thread_team(options.threads);
  const auto candidates = spread_candidates(study, options.candidates);

  progress("a lone candidate, and the batch of " + std::to_string(options.candidates) + " on 1 and on " +
           std::to_string(all_threads) + " threads, in turn");
  const OneAndAll batch = time_one_and_all(scenario, candidates, all_threads, options.repeats);
  const double one_thread_s = batch.one.wall_s, all_threads_s = batch.all.wall_s, lone_s = batch.lone_s;

  // Linearity: cost against simulated time and against batch size.
  nlohmann::ordered_json by_duration = nlohmann::ordered_json::array();
  for (const double duration : {10.0, 20.0, 40.0}) {
    progress("duration " + std::to_string(duration) + " s");
    Scenario shorter = scenario;
    shorter.duration_s = duration;
    const int n = std::max(8, options.candidates / 4);
    const double s = time_batch(shorter, spread_candidates(study, n), all_threads, options.repeats);
    by_duration.push_back({{"duration_s", duration}, {"candidates", n}, {"wall_s", s},
                           {"wall_s_per_simulated_s", s / duration}, {"peak_rss_MB", peak_rss_MB()}});
  }
  nlohmann::ordered_json by_count = nlohmann::ordered_json::array();
  for (const int n : {options.candidates / 4, options.candidates / 2, options.candidates}) {
    progress("batch of " + std::to_string(n));
    const double s = time_batch(scenario, spread_candidates(study, std::max(1, n)), all_threads, options.repeats);
    by_count.push_back({{"candidates", n}, {"wall_s", s}, {"wall_s_per_candidate", s / std::max(1, n)}});
  }

  const double per_s_1 = options.candidates / one_thread_s;
  const double per_s_all = options.candidates / all_threads_s;
  nlohmann::ordered_json result = {
      {"scenario", "class C (mean), 50 km/h, 40 s, dt 1 ms, loaded reference truck, compensated_skyhook"},
      {"candidates", options.candidates},
      {"evals_per_s_1_thread", per_s_1},
      {"evals_per_s_all_threads", per_s_all},
      {"threads", all_threads},
      {"lone_candidate_ms", lone_s * 1e3},
      {"parallel_efficiency", per_s_all / (per_s_1 * all_threads)},
      // CPU time per evaluation: on a shared virtual machine the wall times above move
      // with the host's load; these move only when the cores themselves slow down.
      {"cpu_ms_per_eval_1_thread", batch.one.cpu_s / options.candidates * 1e3},
      {"cpu_ms_per_eval_all_threads", batch.all.cpu_s / options.candidates * 1e3},
      {"block_size", kBlockSize},
      {"kernel_path", kernel_path()},
      {"road_generation_ms", road_ms},
      {"repeats", options.repeats},
      {"cost_against_duration", by_duration},
      {"cost_against_candidates", by_count},
      {"machine", {{"cores", std::thread::hardware_concurrency()}, {"cpu_model", cpu_model()}}},
  };
  const auto file = std::filesystem::path(options.out) / "bench.json";
  studies::write_stamped_json(file, result);
  std::cout << result.dump(2) << "\nWrote " << file.string() << "\n";
}

// The frame metrics' cost (docs/model.md 12: twist, rainflow, DEL): the same batch with them
// and without them (truck.fatigue.enabled = false), the two taking turns (which goes first
// alternates) so both see the same spells of the host.
nlohmann::ordered_json time_with_and_without(const Scenario& scenario, const std::vector<Candidate>& with,
                                             int threads, int repeats, const std::string& what) {
  auto without = with;
  for (Candidate& c : without) c.truck.fatigue.enabled = false;
  std::vector<double> on_wall, off_wall, on_cpu, off_cpu, cost_wall, cost_cpu, loss_cpu;
  for (int r = 0; r < repeats; ++r) {
    progress("frame metrics on and off, " + what + ", " + std::to_string(threads) + " thread(s), turn " +
             std::to_string(r + 1));
    Timing on{}, off{};
    if (r % 2 == 0) {
      on = time_once(scenario, with, threads);
      off = time_once(scenario, without, threads);
    } else {
      off = time_once(scenario, without, threads);
      on = time_once(scenario, with, threads);
    }
    on_wall.push_back(on.wall_s);
    off_wall.push_back(off.wall_s);
    on_cpu.push_back(on.cpu_s);
    off_cpu.push_back(off.cpu_s);
    cost_wall.push_back(100.0 * (on.wall_s / off.wall_s - 1.0));
    cost_cpu.push_back(100.0 * (on.cpu_s / off.cpu_s - 1.0));
    loss_cpu.push_back(100.0 * (1.0 - off.cpu_s / on.cpu_s));  // of the evaluations per CPU second
  }
  const double n = static_cast<double>(with.size());
  auto range = [](const std::vector<double>& v) {
    return nlohmann::ordered_json::array({*std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())});
  };
  return {
      {"evals_per_s_with_frame_metrics", n / median(on_wall)},
      {"evals_per_s_without_frame_metrics", n / median(off_wall)},
      {"cpu_ms_per_eval_with", median(on_cpu) / n * 1e3},
      {"cpu_ms_per_eval_without", median(off_cpu) / n * 1e3},
      {"cost_pct_wall_median", median(cost_wall)},
      {"cost_pct_wall_range", range(cost_wall)},
      {"cost_pct_cpu_median", median(cost_cpu)},
      {"cost_pct_cpu_range", range(cost_cpu)},
      {"cost_pct_wall_per_turn", cost_wall},
      {"cost_pct_cpu_per_turn", cost_cpu},
      // The share of the throughput the metrics take, 1 - (evaluations/s with)/(without):
      // a cost of +c% in time is c/(1 + c/100)% of the throughput.
      {"throughput_loss_pct_cpu_median", median(loss_cpu)},
      // The fastest turn of each against the other's: a host's spells only slow a run, so
      // the fastest are the least disturbed.
      {"cost_pct_cpu_fastest", 100.0 * (*std::min_element(on_cpu.begin(), on_cpu.end()) /
                                            *std::min_element(off_cpu.begin(), off_cpu.end()) - 1.0)},
  };
}

// The cost on one and on all threads, and on one thread with a body point on the truck
// (a cab: its DEL counter runs with the frame metrics; its RMS keys run in both).
void run_frame_cost(const BenchOptions& options) {
  const studies::RunDirectoryLock lock(options.out, "bench");
  const double load_before = load_average();
  auto document = studies::StudyDocument::from_string(kReferenceScenario, "<bench scenario>");
  document.merge_under(studies::StudyDocument::embedded_reference_truck());
  const studies::Study study = studies::load_study(document);
  const Scenario& scenario = study.scenarios.front();
  const int all_threads = thread_team(options.threads);
  const auto with = spread_candidates(study, options.candidates);
  nlohmann::ordered_json runs = nlohmann::ordered_json::object();
  for (const int threads : {1, all_threads}) {
    runs[std::to_string(threads) + "_thread" + (threads > 1 ? "s" : "")] =
        time_with_and_without(scenario, with, threads, options.repeats, "reference truck");
  }
  auto with_cab = with;
  for (Candidate& c : with_cab) c.truck.points = {{"cab", -1.0, 1.5, 5.0}};
  runs["1_thread_with_a_body_point"] = time_with_and_without(scenario, with_cab, 1, options.repeats, "with a cab point");
  nlohmann::ordered_json result = {
      {"what", "cost of the frame metrics (twist, rainflow of 5 force channels, DEL, damage; with a body "
               "point also its vertical-acceleration DEL): the batch with them against the same batch with "
               "truck.fatigue.enabled = false, in turns"},
      {"scenario", "class C (mean), 50 km/h, 40 s, dt 1 ms, loaded reference truck, compensated_skyhook"},
      {"candidates", options.candidates},
      {"repeats", options.repeats},
      {"threads", all_threads},
      {"block_size", kBlockSize},
      {"kernel_path", kernel_path()},
      {"runs", runs},
      {"machine", {{"cores", std::thread::hardware_concurrency()}, {"cpu_model", cpu_model()},
                   {"load_average_1min_before", load_before}, {"load_average_1min_after", load_average()}}},
  };
  const auto file = std::filesystem::path(options.out) / "bench_frame_metrics.json";
  studies::write_stamped_json(file, result);
  std::cout << result.dump(2) << "\nWrote " << file.string() << "\n";
}

}  // namespace

void register_bench_command(CLI::App& app, cluster::CellExecutor& /*executor: evaluates nothing*/) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", R"(Time the batched evaluator on the reference scenario.
The scenario: class C, 50 km/h, 40 s at dt 1 ms, loaded reference truck, compensated
skyhook, every metric. It reports evaluations per second on one and on all threads, a
lone candidate's time, the parallel efficiency, and the cost at three run lengths and
three batch sizes. Writes DIR/bench.json (DIR is --out, by default runs/bench/bench;
scripts/bench.sh gives results/bench), whole or not at all, and holds
DIR/hydroride.lock while it runs, so a second command on DIR stops at once (exit code 2).)");
  cmd->add_option("--threads", options->threads, "Threads for the parallel runs (0: all cores)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--candidates", options->candidates, "Candidates in the batch")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--repeats", options->repeats, "Repeats of each timing (the median is reported)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--out", options->out, "Output directory")->capture_default_str();
  cmd->add_flag("--frame-cost", options->frame_cost,
                "Instead: time the batch with and without the frame metrics (twist, rainflow,\n"
                "DEL; truck.fatigue.enabled), in turns, and write DIR/bench_frame_metrics.json");
  cmd->add_option("--budget", options->budget, "Factor on every limit of the work a run may take (docs/limits.md)")
      ->capture_default_str();
  cmd->callback([options] {
    check_thread_count(options->threads);
    studies::check_budget_scale(options->budget);
    // Each repeat times the batch at least twice (one thread and all), 40 s of road each.
    const studies::RunBudget budget{options->budget};
    studies::check_within_budget("bench: --candidates x --repeats", 2.0 * options->candidates * options->repeats,
                                 budget.max_cells(), "runs", budget);
    if (options->frame_cost) {
      run_frame_cost(*options);
    } else {
      run_bench(*options);
    }
  });
}

}  // namespace hydroride::app
