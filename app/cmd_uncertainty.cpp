// `hydroride uncertainty`: how the metrics spread when the truck differs from the drawing.
// The study's [uncertain.*] laws propagated (Monte Carlo or LHS) through a design, or two
// on the same samples; recorded in DIR/evaluations.csv as it goes (--resume continues a
// killed run), summarised in DIR/uncertainty.json, DIR/summary.md and DIR/samples.csv.
// The sections it reads are described in docs/study-files.md.
#include <cstdio>
#include <optional>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "design_file.hpp"
#include "study_run_command.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/optimize/uq/uncertainty_report.hpp"
#include "hydroride/optimize/uq/uncertainty_run.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

namespace {

struct UncertaintyOptions {
  StudyRunOptions run;   // the study, --out, --resume, --set, --threads
  std::string design;    // empty: the study's own values
  std::string baseline;  // empty: no comparison; "study": the study's own values
};

// A design file's values (none: the study as written), then the --set overrides.
std::vector<std::string> design_then_set(const UncertaintyOptions& options, const std::string& design_file) {
  std::vector<std::string> overrides;
  if (!design_file.empty()) overrides = design_overrides(design_file);
  overrides.insert(overrides.end(), options.run.overrides.begin(), options.run.overrides.end());
  return overrides;
}

std::string label_of(const std::string& file, const std::string& fallback) {
  return file.empty() || file == "study" ? fallback : std::filesystem::path(file).stem().string();
}

void run_uncertainty_command(const UncertaintyOptions& options, cluster::CellExecutor& executor) {
  // The design's study names the output directory and holds its lock; the baseline (the
  // same study with other values) is only read.
  StudyRunOptions design_run = options.run;
  design_run.overrides = design_then_set(options, options.design);
  const OpenedStudyRun opened = open_study_run(design_run, "runs/uncertainty", "uncertainty");
  const optimize::OptimizeSpec design_spec = optimize::read_optimize_spec(opened.document, opened.study);
  std::string design_label = options.design.empty() ? "study" : label_of(options.design, "design");
  std::vector<optimize::uq::DesignUnderStudy> designs{
      {design_label, &opened.document, &opened.study, &design_spec}};

  std::optional<LoadedStudy> baseline;
  optimize::OptimizeSpec baseline_spec;
  if (!options.baseline.empty()) {
    baseline = load_study_file(options.run.study,
                               design_then_set(options, options.baseline == "study" ? "" : options.baseline));
    baseline_spec = optimize::read_optimize_spec(baseline->document, baseline->study);
    std::string baseline_label = options.baseline == "study" ? "study" : label_of(options.baseline, "baseline");
    if (baseline_label == design_label) {
      designs.front().label = "design";
      baseline_label = "baseline";
    }
    designs.push_back({baseline_label, &baseline->document, &baseline->study, &baseline_spec});
  }
  const std::filesystem::path& out = opened.out;
  optimize::uq::SampleRunOptions run_options;
  static_cast<optimize::RunOptions&>(run_options) = driver_options(opened, options.run);
  run_options.executor = &executor;
  const optimize::uq::UncertaintyRun run = optimize::uq::run_uncertainty(designs, run_options);
  optimize::uq::write_uncertainty_outputs(out, run);

  for (const auto& d : run.designs) {
    std::printf("%s (%zu samples, %d did not run):\n", d.label.c_str(), run.sample.size(), d.failed);
    for (std::size_t o = 0; o < run.outputs.size(); ++o) {
      const auto& s = d.summaries[o];
      std::printf("  %-32s mean %.5g [%.5g, %.5g]  std %.4g  95%% %.5g\n", run.outputs[o].c_str(), s.mean.mean,
                  s.mean.low, s.mean.high, s.std.value, s.quantiles[2].estimate.value);
    }
    for (std::size_t e = 0; e < run.events.size(); ++e)
      std::printf("  P(%s) = %.4f [%.4f, %.4f]\n", run.events[e].c_str(), d.event_rates[e].p, d.event_rates[e].low,
                  d.event_rates[e].high);
  }
  std::printf("%d samples this session (%d replayed), %.1f s.\n", run.session_evaluations, run.replayed,
              run.session_time_s);
  std::printf("Wrote %s: evaluations.csv, uncertainty.json, summary.md, samples.csv.\n", out.string().c_str());
}

}  // namespace

void register_uncertainty_command(CLI::App& app, cluster::CellExecutor& executor) {
  auto options = std::make_shared<UncertaintyOptions>();
  CLI::App* cmd = app.add_subcommand("uncertainty", R"(How the metrics spread when the truck differs from the drawing.
The study's [uncertain.<name>] parameters (key = a numeric key of the candidate, or
scenario.payload_fraction, scenario.gas_temperature_K; distribution = uniform, normal,
lognormal, triangular, truncated_normal; factor = true for a tolerance on the nominal)
are sampled ([uncertainty] samples = N, sampling = lhs|monte_carlo, seed) and every
sample runs on the [optimize] scenarios with the design: the study's own values, or
--design best.json. [uncertainty] metrics = [...] (aggregated over the scenarios by
aggregate = mean|worst|...) get mean, std and 5/50/95% quantiles with 95% intervals;
events = [{ metric = "bumpstop_hits", event = "> 0" }] (the metric's worst over the
scenarios by default) get their probability with a Wilson interval. --baseline FILE|study
runs a second design on the same samples (common random numbers) and reports the
paired difference design - baseline of every output and event with its interval: is
the design better under uncertainty, and how sure is that. Writes DIR/evaluations.csv
as it goes (--resume continues it), then DIR/uncertainty.json, DIR/summary.md and
DIR/samples.csv; plot with scripts/plot_uq.py DIR. The numbers depend only on the study
and its seed, not on --threads or MPI ranks. See studies/uncertainty_full_design.toml.)");
  add_study_run_options(cmd, options->run, "runs/uncertainty", "uncertainty.samples=200");
  cmd->add_option("--design", options->design, "Design file (optimize's best.json) to propagate")
      ->check(existing_file());
  cmd->add_option("--baseline", options->baseline,
                  "Second design on the same samples: a design file, or 'study' for the study's own values");
  cmd->callback([options, &executor] { run_uncertainty_command(*options, executor); });
}

}  // namespace hydroride::app
