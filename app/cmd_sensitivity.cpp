// `hydroride sensitivity`: which parameters matter. Morris screening and Sobol indices
// (OpenTURNS' estimators, bootstrap intervals) of chosen metrics over a study's design
// variables and uncertain parameters, on the real model; recorded in DIR/evaluations.csv
// as it goes (--resume continues a killed run), summarised in DIR/sensitivity.json,
// DIR/summary.md and CSV tables. The sections it reads are described in
// docs/study-files.md.
#include <cstdio>

#include "commands.hpp"
#include "study_run_command.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/optimize/uq/sensitivity_report.hpp"
#include "hydroride/optimize/uq/sensitivity_run.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

namespace {

void run_sensitivity_command(const StudyRunOptions& options, cluster::CellExecutor& executor) {
  const OpenedStudyRun opened = open_study_run(options, "runs/sensitivity", "sensitivity");
  const optimize::OptimizeSpec spec = optimize::read_optimize_spec(opened.document, opened.study);
  optimize::uq::SampleRunOptions run_options;
  static_cast<optimize::RunOptions&>(run_options) = driver_options(opened, options);
  run_options.executor = &executor;
  const optimize::uq::SensitivityRun run =
      optimize::uq::run_sensitivity(opened.document, opened.study, spec, run_options);
  const std::filesystem::path& out = opened.out;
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
  auto options = std::make_shared<StudyRunOptions>();
  CLI::App* cmd = app.add_subcommand("sensitivity", R"(Which parameters matter: Morris screening and Sobol indices of a study's metrics.
Inputs: the study's [design.<name>] variables (uniform over their bounds, in their
scale) and [uncertain.<name>] parameters (key = a numeric key of the candidate, or
scenario.payload_fraction, scenario.gas_temperature_K; distribution = uniform, normal,
lognormal, triangular, truncated_normal; factor = true for a tolerance on the nominal).
[sensitivity] names the outputs (metrics = [...], aggregated over the [optimize]
scenarios by aggregate = mean|worst|quantile|cvar|mean_plus_k_std), methods = ["morris",
"sobol"], sobol_samples = N (N (d + 2) runs per scenario for d inputs), estimator =
saltelli|jansen|martinez, bootstrap (95% intervals), morris_trajectories, morris_levels,
seed. Sobol: first-order S1 (the share of the output's variance the input explains
alone) and total ST (with its interactions), and whether the sample was large enough
(every interval at most half its index wide, or at most 0.05). Morris: mu* (importance)
and sigma (nonlinearity, interactions) per input. Every sample must run (bounds where
the truck stands). Writes DIR/evaluations.csv as it goes (--resume continues it), then
DIR/sensitivity.json, DIR/summary.md (inputs ranked per output), DIR/sobol_indices.csv,
DIR/morris_effects.csv; plot with scripts/plot_uq.py DIR. The numbers depend only on
the study and its seed, not on --threads or MPI ranks. See studies/sensitivity_full_design.toml.)");
  add_study_run_options(cmd, *options, "runs/sensitivity", "sensitivity.sobol_samples=200");
  cmd->callback([options, &executor] { run_sensitivity_command(*options, executor); });
}

}  // namespace hydroride::app
