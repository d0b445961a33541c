// `hydroride uncertainty`: how the metrics spread when the truck differs from the drawing.
// The study's [uncertain.*] laws propagated (Monte Carlo or LHS) through a design, or two
// on the same samples; recorded in DIR/evaluations.csv as it goes (--resume continues a
// killed run), summarised in DIR/uncertainty.json, DIR/summary.md and DIR/samples.csv.
// The sections it reads are described in optimize/uq/include/hydroride/optimize/uq/uq_spec.hpp.
#include <cstdio>

#include "commands.hpp"
#include "design_file.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/optimize/common/progress_line.hpp"
#include "hydroride/optimize/uq/uncertainty_report.hpp"
#include "hydroride/optimize/uq/uncertainty_run.hpp"
#include "hydroride/studies/run_lock.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

namespace {

struct UncertaintyOptions {
  std::string study;
  std::string out;       // empty: results/uncertainty/<study name>
  std::string design;    // empty: the study's own values
  std::string baseline;  // empty: no comparison; "study": the study's own values
  std::vector<std::string> overrides;
  bool resume = false;
  int threads = 0;
};

// The study with a design file's values (none: as written), then the --set overrides.
struct LoadedDesign {
  studies::StudyDocument document;
  studies::Study study;
  optimize::OptimizeSpec spec;
};

LoadedDesign load_design(const UncertaintyOptions& options, const std::string& design_file) {
  std::vector<std::string> overrides;
  if (!design_file.empty()) overrides = design_overrides(design_file);
  overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
  LoadedDesign d{studies::study_document(options.study, overrides), {}, {}};
  d.study = studies::load_study(d.document);
  if (d.study.name.empty()) d.study.name = std::filesystem::path(options.study).stem().string();
  d.spec = optimize::read_optimize_spec(d.document, d.study);
  return d;
}

std::string label_of(const std::string& file, const std::string& fallback) {
  return file.empty() || file == "study" ? fallback : std::filesystem::path(file).stem().string();
}

void run_uncertainty_command(const UncertaintyOptions& options, cluster::CellExecutor& executor) {
  std::vector<std::unique_ptr<LoadedDesign>> loaded;
  loaded.push_back(std::make_unique<LoadedDesign>(load_design(options, options.design)));
  std::string design_label = options.design.empty() ? "study" : label_of(options.design, "design");
  std::string baseline_label;
  if (!options.baseline.empty()) {
    loaded.push_back(std::make_unique<LoadedDesign>(
        load_design(options, options.baseline == "study" ? std::string() : options.baseline)));
    baseline_label = options.baseline == "study" ? "study" : label_of(options.baseline, "baseline");
    if (baseline_label == design_label) {
      design_label = "design";
      baseline_label = "baseline";
    }
  }
  std::vector<optimize::uq::DesignUnderStudy> designs;
  for (std::size_t k = 0; k < loaded.size(); ++k)
    designs.push_back({k == 0 ? design_label : baseline_label, &loaded[k]->document, &loaded[k]->study, &loaded[k]->spec});
  const std::string name = loaded.front()->study.name;
  const std::filesystem::path out = options.out.empty() ? std::filesystem::path("results/uncertainty") / name
                                                        : std::filesystem::path(options.out);
  const studies::RunDirectoryLock lock(out, "uncertainty");
  optimize::uq::SampleRunOptions run_options;
  run_options.out = out;
  run_options.resume = options.resume;
  run_options.threads = options.threads;
  run_options.executor = &executor;
  run_options.progress = optimize::ProgressLine::stderr_is_terminal();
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
  CLI::App* cmd = app.add_subcommand(
      "uncertainty",
      "How the metrics spread when the truck differs from the drawing.\n"
      "The study's [uncertain.<name>] parameters (key = a numeric key of the candidate, or\n"
      "scenario.payload_fraction, scenario.gas_temperature_K; distribution = uniform, normal,\n"
      "lognormal, triangular, truncated_normal; factor = true for a tolerance on the nominal)\n"
      "are sampled ([uncertainty] samples = N, sampling = lhs|monte_carlo, seed) and every\n"
      "sample runs on the [optimize] scenarios with the design: the study's own values, or\n"
      "--design best.json. [uncertainty] metrics = [...] (aggregated over the scenarios by\n"
      "aggregate = mean|worst|...) get mean, std and 5/50/95% quantiles with 95% intervals;\n"
      "events = [{ metric = \"bumpstop_hits\", event = \"> 0\" }] (the metric's worst over the\n"
      "scenarios by default) get their probability with a Wilson interval. --baseline FILE|study\n"
      "runs a second design on the same samples (common random numbers) and reports the\n"
      "paired difference design - baseline of every output and event with its interval: is\n"
      "the design better under uncertainty, and how sure is that. Writes DIR/evaluations.csv\n"
      "as it goes (--resume continues it), then DIR/uncertainty.json, DIR/summary.md and\n"
      "DIR/samples.csv; plot with scripts/plot_uq.py DIR. The numbers depend only on the study\n"
      "and its seed, not on --threads or MPI ranks. See studies/uncertainty_full_design.toml.");
  cmd->add_option("study", options->study, "Study file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out, "Output directory (default: results/uncertainty/<study name>)");
  cmd->add_option("--design", options->design, "Design file (optimize's best.json) to propagate")
      ->check(CLI::ExistingFile);
  cmd->add_option("--baseline", options->baseline,
                  "Second design on the same samples: a design file, or 'study' for the study's own values");
  cmd->add_flag("--resume", options->resume,
                "Continue the run recorded in DIR/evaluations.csv: the sample is drawn again from the seed and "
                "only the samples not yet recorded are run");
  cmd->add_option("--set", options->overrides,
                  "Override a study value, e.g. --set uncertainty.samples=200 (repeatable)");
  cmd->add_option("--threads", options->threads, "Threads evaluating the samples (0: all cores)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->callback([options, &executor] { run_uncertainty_command(*options, executor); });
}

}  // namespace hydroride::app
