// `hydroride simulate`: every controller of a study on every scenario, reported as
// metrics.json, comparison.md / .csv and, on request, one time series per run.
#include <omp.h>

#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "design_file.hpp"
#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/simulate.hpp"
#include "hydroride/studies/report.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

namespace {

struct SimulateOptions {
  std::string study;
  std::string out = "results/simulate";
  std::vector<std::string> overrides;
  std::string design;
  bool timeseries = false;
  int record_every = 1;
  int threads = 0;
};

void run_simulate(const SimulateOptions& options) {
  std::vector<std::string> overrides;
  if (!options.design.empty()) overrides = design_overrides(options.design);
  overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
  const studies::Study study = studies::load_study(options.study, overrides);
  if (study.controllers.empty())
    throw InputError(options.study + ": the study defines no [controller.<name>] table");
  if (study.scenarios.empty())
    throw InputError(options.study + ": the study defines no [scenario.<name>] table");
  const std::filesystem::path out(options.out);
  studies::ResultGrid results(study.scenarios.size());
  std::vector<Candidate> candidates;
  for (const auto& controller : study.controllers) candidates.push_back({study.truck, controller});

  if (options.timeseries) {
    const int runs = static_cast<int>(study.scenarios.size() * candidates.size());
    for (auto& row : results) row.resize(candidates.size());
    const int team = options.threads > 0 ? options.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
    for (int run = 0; run < runs; ++run) {
      const std::size_t s = run / candidates.size(), c = run % candidates.size();
      TimeSeries series;
      results[s][c] = simulate(study.scenarios[s], candidates[c], &series);
      studies::write_timeseries_csv(
          out / study.scenarios[s].name / (study.controllers[c].name + ".csv"), series,
          options.record_every);
    }
  } else {
    // Through the cell executor: spread over the ranks under mpirun, the same numbers.
    results = cluster::evaluate_grid(study.scenarios, candidates, options.threads);
  }
  studies::write_metrics_json(out / "metrics.json", study, results);
  studies::write_comparison_csv(out / "comparison.csv", study, results);
  studies::write_comparison_markdown(out / "comparison.md", study, results);
  std::cout << studies::comparison_markdown(study, results);
  std::cout << "Wrote " << (out / "metrics.json").string() << ", comparison.md and comparison.csv"
            << (options.timeseries ? " and one time series per run" : "") << ".\n";
}

}  // namespace

void register_simulate_command(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Run every controller of a study on every scenario and compare them.\n"
      "The study is layered over the embedded reference truck, so it needs to give only\n"
      "what differs (see studies/paper.toml). Writes DIR/metrics.json, DIR/comparison.md\n"
      "and DIR/comparison.csv (improvements over `passive` in percent, the paper's figures\n"
      "beside them) and, with --timeseries, DIR/<scenario>/<controller>.csv.");
  cmd->add_option("study", options->study, "Study file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out, "Output directory")->capture_default_str();
  cmd->add_option("--set", options->overrides,
                  "Override a study value, e.g. --set strut.front.precharge_Pa=3.1e6 (repeatable)");
  cmd->add_option("--design", options->design,
                  "Apply a design file (optimize's best.json) before the --set overrides")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--timeseries", options->timeseries,
                "Also write every run's time series (body states and accelerations, strut "
                "strokes and forces, valve openings, tyre forces)");
  cmd->add_option("--record-every", options->record_every,
                  "Keep every n-th step in the time series")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--threads", options->threads, "Threads (0: all cores)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->callback([options] { run_simulate(*options); });
}

}  // namespace hydroride::app
