// `hydroride simulate`: every controller of a study on every scenario, reported as
// metrics.json, comparison.md / .csv and, on request, one time series per run.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "design_file.hpp"
#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/simulate.hpp"
#include "hydroride/optimize/common/progress_line.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/report.hpp"
#include "hydroride/studies/run_lock.hpp"
#include "hydroride/studies/scenario_limits.hpp"
#include "hydroride/studies/study.hpp"
#include "hydroride/studies/version.hpp"
#include "hydroride/thread_team.hpp"
#include "study_lookup.hpp"

namespace hydroride::app {

namespace {

struct SimulateOptions {
  std::string study;
  std::string out;  // empty: runs/simulate/<study name>
  std::vector<std::string> overrides;
  std::string design;
  std::vector<std::string> scenarios;  // empty: every scenario of the study
  bool timeseries = false;
  bool quiet = false;
  int record_every = 1;
  int threads = 0;
  double budget = 1.0;
};

// Keeps only the scenarios --scenario names (a scenario's own name, or a set's for all
// its members), with the lists that run parallel to them.
void keep_scenarios(studies::Study& study, const std::vector<std::string>& names) {
  if (names.empty()) return;
  const std::vector<int> chosen = studies::select_scenarios(names, study.scenarios, study.scenario_info, "--scenario");
  studies::Study kept = study;
  kept.scenarios.clear();
  kept.scenario_descriptions.clear();
  kept.scenario_info.clear();
  kept.road_spectra.clear();
  for (const int s : chosen) {
    kept.scenarios.push_back(study.scenarios[s]);
    kept.scenario_descriptions.push_back(study.scenario_descriptions[s]);
    kept.scenario_info.push_back(study.scenario_info[s]);
    kept.road_spectra.push_back(study.road_spectra[s]);
  }
  study = std::move(kept);
}

// A recorded run holds every step in memory until it is written (48 columns of doubles
// and a row's own allocation), and each thread holds one run.
constexpr double kSeriesBytesPerStep = 48 * sizeof(double) + 40;
constexpr double kMaxSeriesBytes = 4e9;

void check_timeseries_memory(const studies::Study& study, int team) {
  for (const auto& scenario : study.scenarios) {
    const double bytes = studies::run_steps(scenario) * kSeriesBytesPerStep * team;
    if (bytes > kMaxSeriesBytes) {
      char text[320];
      std::snprintf(text, sizeof text,
                    "--timeseries: scenario.%s.duration_s = %g at dt_s = %g s records %.3g steps a run, %.3g GB "
                    "in memory on %d threads (every step is held until its run is written); at most %.0f GB: "
                    "shorten the scenario, use fewer --threads or run without --timeseries",
                    scenario.name.c_str(), scenario.duration_s, scenario.dt_s, studies::run_steps(scenario),
                    bytes / 1e9, team, kMaxSeriesBytes / 1e9);
      throw InputError(text);
    }
  }
}

// The command's time, estimated from the step counts (scenario_limits.hpp): a recorded
// run per candidate, or a cell of up to kBlockSize candidates that costs a block's step
// however few lanes it uses; the runs or cells share the threads.
double estimated_time_s(const studies::Study& study, std::size_t candidates, int team, bool timeseries) {
  double step_cost_s = 0.0;
  std::size_t jobs = 0;
  const double cost = timeseries         ? studies::kEstimatedRecordedStepCost_s
                      : candidates == 1 ? studies::kEstimatedStepCost_s
                                        : studies::kEstimatedBlockStepCost_s;
  for (const auto& scenario : study.scenarios) {
    const std::size_t per_scenario =
        timeseries ? candidates : (candidates + kBlockSize - 1) / static_cast<std::size_t>(kBlockSize);
    step_cost_s += studies::run_steps(scenario) * static_cast<double>(per_scenario) * cost;
    jobs += per_scenario;
  }
  return step_cost_s / static_cast<double>(std::max<std::size_t>(1, std::min<std::size_t>(jobs, team)));
}

// Elapsed time against the estimate, redrawn on a terminal while the runs go on.
class SimulateProgress {
 public:
  SimulateProgress(bool enabled, double estimate_s, int runs)
      : line_(enabled), estimate_s_(estimate_s), runs_(runs), start_(std::chrono::steady_clock::now()) {
    if (enabled) ticker_ = std::thread([this] { tick(); });
  }
  ~SimulateProgress() { stop(); }
  void run_finished() { ++finished_; }
  // Ends the line before the results are printed.
  void stop() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    if (ticker_.joinable()) ticker_.join();
    line_.finish();
  }

 private:
  void tick() {
    std::unique_lock lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::milliseconds(500), [this] { return done_; })) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      char text[200];
      std::snprintf(text, sizeof text, "simulate: %d/%d runs done, %s elapsed, about %s left (estimated)",
                    finished_.load(), runs_, optimize::format_duration(elapsed).c_str(),
                    elapsed < estimate_s_ ? optimize::format_duration(estimate_s_ - elapsed).c_str() : "?");
      line_.update(text);
    }
  }

  optimize::ProgressLine line_;
  double estimate_s_;
  int runs_;
  std::atomic<int> finished_{0};
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread ticker_;
};

// DIR/run.json: which study, scenarios and build made the results beside it.
void write_run_json(const std::filesystem::path& file, const studies::Study& study, const SimulateOptions& options) {
  nlohmann::ordered_json run = {{"command", "simulate"}, {"study", study.name}, {"study_file", options.study}};
  nlohmann::ordered_json scenarios = nlohmann::ordered_json::array();
  for (const auto& scenario : study.scenarios) scenarios.push_back(scenario.name);
  run["scenarios"] = std::move(scenarios);
  run["set"] = options.overrides;
  run["design"] = options.design;
  studies::write_stamped_json(file, run);
}

void run_simulate(const SimulateOptions& options, cluster::CellExecutor& executor) {
  check_thread_count(options.threads);
  studies::check_budget_scale(options.budget);
  const studies::RunBudget budget{options.budget};
  studies::Study study = studies::load_study(options.study, options.overrides, budget);
  if (study.controllers.empty())
    throw InputError(options.study + ": the study defines no [controller.<name>] table");
  if (study.scenarios.empty())
    throw InputError(options.study + ": the study defines no [scenario.<name>] table");
  keep_scenarios(study, options.scenarios);
  for (const auto& warning : study.warnings) std::cerr << "hydroride: warning: " << warning << "\n";
  const std::string name = study.name.empty() ? std::filesystem::path(options.study).stem().string() : study.name;
  const std::filesystem::path out = options.out.empty() ? std::filesystem::path("runs/simulate") / name
                                                        : std::filesystem::path(options.out);
  const std::vector<Candidate> candidates = design_candidates(study, options.study, options.design, options.overrides);
  studies::check_work(options.study + ": simulate", studies::estimate_work(study, candidates.size(), false), budget);
  const studies::RunDirectoryLock lock(out, "simulate");
  studies::ResultGrid results(study.scenarios.size());
  const int runs = static_cast<int>(study.scenarios.size() * candidates.size());
  const int team = thread_team(options.threads);
  if (options.timeseries) check_timeseries_memory(study, std::min(team, runs));
  const double estimate_s = estimated_time_s(study, candidates.size(), team, options.timeseries);
  if (estimate_s > 60.0)
    std::fprintf(stderr, "hydroride: simulate: %d runs, about %s on %d threads (estimated from the step counts)\n",
                 runs, optimize::format_duration(estimate_s).c_str(), team);
  SimulateProgress progress(optimize::ProgressLine::stderr_is_terminal() && estimate_s > 5.0, estimate_s, runs);

  // Through the cell executor: spread over the ranks under mpirun, the same numbers.
  results = executor.run(study.scenarios, candidates, options.threads);
  if (options.timeseries) {
    // One recorded run per scenario and controller; of a set, its first member only,
    // under the set's name (the others differ in their road's realization).
    std::vector<std::size_t> recorded;
    for (std::size_t s = 0; s < study.scenarios.size(); ++s) {
      if (s == 0 || study.scenario_info[s].group != study.scenario_info[s - 1].group) recorded.push_back(s);
    }
    const int recorded_runs = static_cast<int>(recorded.size() * candidates.size());
    // An exception must not leave an OpenMP region: the first one is kept and rethrown.
    std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
    for (int run = 0; run < recorded_runs; ++run) {
      const std::size_t s = recorded[run / candidates.size()], c = run % candidates.size();
      try {
        TimeSeries series;
        simulate(study.scenarios[s], candidates[c], &series);
        studies::write_timeseries_csv(out / study.scenario_info[s].group / (study.controllers[c].name + ".csv"),
                                      series, options.record_every);
        progress.run_finished();
      } catch (...) {
#pragma omp critical(simulate_failure)
        if (!failure) failure = std::current_exception();
      }
    }
    if (failure) std::rethrow_exception(failure);
  }
  progress.stop();
  studies::write_metrics_json(out / "metrics.json", study, results);
  studies::write_comparison_csv(out / "comparison.csv", study, results);
  studies::write_comparison_markdown(out / "comparison.md", study, results);
  write_run_json(out / "run.json", study, options);
  if (options.quiet) return;
  std::cout << studies::comparison_summary(study, results);
  std::cout << "Wrote " << (out / "metrics.json").string() << ", comparison.md (every metric), comparison.csv, "
            << "run.json" << (options.timeseries ? " and one time series per run" : "") << ".\n";
}

}  // namespace

void register_simulate_command(CLI::App& app, cluster::CellExecutor& executor) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", R"(Run every controller of a study on every scenario and compare them.
The study is layered over the embedded reference truck, so it needs to give only
what differs (see studies/paper.toml). Writes DIR/metrics.json, DIR/comparison.md
and DIR/comparison.csv (every metric, improvements over `passive` in percent, the
paper's figures beside them), DIR/run.json (study, scenarios, version and commit)
and, with --timeseries, DIR/<scenario>/<controller>.csv. DIR is --out, by default
runs/simulate/<study name>. stdout gets a short summary (RMS heave, pitch and roll
accelerations per scenario and controller, improvements with their 95% intervals
over a set); --quiet leaves it out.
A scenario set ([scenario_set.<name>]) is reported as the mean over its members with
its 95% interval, improvements paired road by road; metrics.json has every road.
--design gives the designed controller (best.json's "controller") the design's
hardware and gains; the other controllers keep the study's truck, and a column
<controller>_failsafe shows the designed hardware with the valve at the passive opening.
Every result file is written whole or not at all (to a temporary file, flushed, then
renamed over the old one), and DIR/hydroride.lock is held for the whole run: a second
command on DIR stops at once with exit code 2 and the pid that holds it.
A scenario beyond what a run can do (dt_s < 1e-6 s, over 1e9 steps, a road over 1e8
samples) is an input error; a run estimated at over a minute says so before it starts,
and on a terminal shows its progress.)");
  cmd->add_option("study", options->study, "Study file (TOML), or a shipped study's name")->required()->transform(study_file());
  cmd->add_option("--out", options->out, "Output directory (default: runs/simulate/<study name>)");
  cmd->add_option("--scenario", options->scenarios,
                  "Run only this scenario, or every member of this scenario set (repeatable). Default: "
                  "every scenario of the study");
  cmd->add_flag("--quiet", options->quiet, "Print nothing on stdout (the files are written as always)");
  cmd->add_option("--set", options->overrides,
                  "Override a study value, e.g. --set strut.front.precharge_Pa=3.1e6 (repeatable)");
  cmd->add_option("--design", options->design,
                  "A design file (optimize's best.json) for its controller, applied before the --set overrides")
      ->check(existing_file());
  cmd->add_flag("--timeseries", options->timeseries,
                "Also write the runs' time series (body states and accelerations, strut "
                "strokes and forces, valve openings, tyre forces): every scenario's, and of a set "
                "its first member's, in DIR/<scenario or set>/<controller>.csv");
  cmd->add_option("--record-every", options->record_every,
                  "Keep every n-th step in the time series")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--threads", options->threads, "Threads (0: all cores)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--budget", options->budget, "Factor on every limit of the work a run may take (docs/limits.md)")
      ->capture_default_str();
  cmd->callback([options, &executor] { run_simulate(*options, executor); });
}

}  // namespace hydroride::app
