// `hydroride sensitivity`: which parameters matter. Morris screening and Sobol indices
// (OpenTURNS' estimators, bootstrap intervals) of chosen metrics over a study's design
// variables and uncertain parameters, on the real model; recorded in DIR/evaluations.csv
// as it goes (--resume continues a killed run), summarised in DIR/sensitivity.json,
// DIR/summary.md and CSV tables. The sections it reads are described in
// optimize/uq/include/hydroride/optimize/uq/uq_spec.hpp.
#include <cstdio>

#include "commands.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/optimize/common/progress_line.hpp"
#include "hydroride/optimize/uq/sensitivity_report.hpp"
#include "hydroride/optimize/uq/sensitivity_run.hpp"
#include "hydroride/studies/run_lock.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

namespace {

struct SensitivityOptions {
  std::string study;
  std::string out;  // empty: results/sensitivity/<study name>
  std::vector<std::string> overrides;
  bool resume = false;
  int threads = 0;
};

void run_sensitivity_command(const SensitivityOptions& options, cluster::CellExecutor& executor) {
  const studies::StudyDocument document = studies::study_document(options.study, options.overrides);
  studies::Study study = studies::load_study(document);
  if (study.name.empty()) study.name = std::filesystem::path(options.study).stem().string();
  const optimize::OptimizeSpec spec = optimize::read_optimize_spec(document, study);
  const std::filesystem::path out = options.out.empty() ? std::filesystem::path("results/sensitivity") / study.name
                                                        : std::filesystem::path(options.out);
  const studies::RunDirectoryLock lock(out, "sensitivity");
  optimize::uq::SampleRunOptions run_options;
  run_options.out = out;
  run_options.resume = options.resume;
  run_options.threads = options.threads;
  run_options.executor = &executor;
  run_options.progress = optimize::ProgressLine::stderr_is_terminal();
  const optimize::uq::SensitivityRun run = optimize::uq::run_sensitivity(document, study, spec, run_options);
  optimize::uq::write_sensitivity_outputs(out, run);

  if (run.sobol) {
    for (const auto& o : run.sobol->outputs) {
      std::printf("%s: Sobol %s\n", o.name.c_str(),
                  o.constant ? "(constant)" : o.converged ? "(converged)" : "(NOT converged: raise sobol_samples)");
      for (std::size_t i = 0; i < run.sobol->inputs.size(); ++i)
        std::printf("  %-24s S1 %6.3f [%6.3f, %6.3f]  ST %6.3f [%6.3f, %6.3f]\n", run.sobol->inputs[i].c_str(),
                    o.first[i].value, o.first[i].low, o.first[i].high, o.total[i].value, o.total[i].low,
                    o.total[i].high);
    }
  }
  std::printf("%d samples this session (%d replayed), %.1f s.\n", run.session_evaluations, run.replayed,
              run.session_time_s);
  std::printf("Wrote %s: evaluations.csv, sensitivity.json, summary.md%s%s.\n", out.string().c_str(),
              run.sobol ? ", sobol_indices.csv" : "", run.morris ? ", morris_effects.csv" : "");
}

}  // namespace

void register_sensitivity_command(CLI::App& app, cluster::CellExecutor& executor) {
  auto options = std::make_shared<SensitivityOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sensitivity",
      "Which parameters matter: Morris screening and Sobol indices of a study's metrics.\n"
      "Inputs: the study's [design.<name>] variables (uniform over their bounds, in their\n"
      "scale) and [uncertain.<name>] parameters (key = a numeric key of the candidate, or\n"
      "scenario.payload_fraction, scenario.gas_temperature_K; distribution = uniform, normal,\n"
      "lognormal, triangular, truncated_normal; factor = true for a tolerance on the nominal).\n"
      "[sensitivity] names the outputs (metrics = [...], aggregated over the [optimize]\n"
      "scenarios by aggregate = mean|worst|quantile|cvar|mean_plus_k_std), methods = [\"morris\",\n"
      "\"sobol\"], sobol_samples = N (N (d + 2) runs per scenario for d inputs), estimator =\n"
      "saltelli|jansen|martinez, bootstrap (95% intervals), morris_trajectories, morris_levels,\n"
      "seed. Sobol: first-order S1 (the share of the output's variance the input explains\n"
      "alone) and total ST (with its interactions), and whether the sample was large enough\n"
      "(every interval at most half its index wide, or at most 0.05). Morris: mu* (importance)\n"
      "and sigma (nonlinearity, interactions) per input. Every sample must run (bounds where\n"
      "the truck stands). Writes DIR/evaluations.csv as it goes (--resume continues it), then\n"
      "DIR/sensitivity.json, DIR/summary.md (inputs ranked per output), DIR/sobol_indices.csv,\n"
      "DIR/morris_effects.csv; plot with scripts/plot_uq.py DIR. The numbers depend only on\n"
      "the study and its seed, not on --threads or MPI ranks. See studies/sensitivity_full_design.toml.");
  cmd->add_option("study", options->study, "Study file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out, "Output directory (default: results/sensitivity/<study name>)");
  cmd->add_flag("--resume", options->resume,
                "Continue the run recorded in DIR/evaluations.csv: the designs are drawn again from the seed "
                "and only the samples not yet recorded are run");
  cmd->add_option("--set", options->overrides,
                  "Override a study value, e.g. --set sensitivity.sobol_samples=200 (repeatable)");
  cmd->add_option("--threads", options->threads, "Threads evaluating the samples (0: all cores)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->callback([options, &executor] { run_sensitivity_command(*options, executor); });
}

}  // namespace hydroride::app
