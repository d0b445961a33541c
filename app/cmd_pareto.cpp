// `hydroride pareto`: the trade-off between two or three objectives (by default ride
// comfort against body attitude) over the [design] variables of a study, recorded as
// it goes in DIR/evaluations.csv and summarised in DIR/front.csv, DIR/front.json and
// DIR/summary.md; scripts/plot_front.py draws DIR/front.png from them. Killed, it
// continues with --resume. The [pareto] section is described in
// optimize/pareto/include/hydroride/optimize/pareto/pareto_spec.hpp.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "hydroride/optimize/pareto/pareto_report.hpp"
#include "hydroride/optimize/pareto/pareto_run.hpp"
#include "hydroride/optimize/pareto/pareto_spec.hpp"
#include "hydroride/optimize/common/progress_line.hpp"
#include "hydroride/studies/run_lock.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

namespace {

struct ParetoOptions {
  std::string study;
  std::string out;  // empty: results/pareto/<study name>
  std::vector<std::string> overrides;
  bool resume = false;
  int threads = 0;
};

void run_pareto_command(const ParetoOptions& options) {
  const studies::StudyDocument document = studies::study_document(options.study, options.overrides);
  studies::Study study = studies::load_study(document);
  if (study.name.empty()) study.name = std::filesystem::path(options.study).stem().string();
  const optimize::ParetoSpec spec = optimize::read_pareto_spec(document, study);
  const std::filesystem::path out = options.out.empty() ? std::filesystem::path("results/pareto") / study.name
                                                        : std::filesystem::path(options.out);
  const studies::RunDirectoryLock lock(out, "pareto");
  optimize::ParetoRunOptions run_options;
  run_options.out = out;
  run_options.resume = options.resume;
  run_options.threads = options.threads;
  run_options.progress = optimize::ProgressLine::stderr_is_terminal();
  const optimize::ParetoRun run = optimize::run_pareto(document, study, spec, run_options);
  optimize::write_pareto_outputs(out, study, spec, run);

  std::cout << optimize::pareto_summary_markdown(study, spec, run);
  std::printf("\n%zu evaluations in all (%d this session), %.1f s this session.\n", run.evaluations.size(),
              run.session_evaluations, run.session_time_s);
  std::printf("Wrote %s: evaluations.csv, front.csv, front.json, summary.md (plot: scripts/plot_front.py %s).\n",
              out.string().c_str(), out.string().c_str());
  if (run.front.points.empty()) std::fprintf(stderr, "hydroride: warning: no feasible design was found\n");
}

}  // namespace

void register_pareto_command(CLI::App& app) {
  auto options = std::make_shared<ParetoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "pareto",
      "Find the Pareto front of a study: the designs no other design beats in every objective.\n"
      "The study's [design.<name>] tables name the variables, [[constraint]] the limits, and\n"
      "[pareto] the controller, scenarios, 2 or 3 objectives (default: ride = ISO 2631 Wk\n"
      "acceleration and attitude = RMS of the pitch and roll accelerations, both over\n"
      "passive), the hypervolume's reference point and the methods: a Sobol or Latin\n"
      "hypercube screen, then NLopt searches of weighted sums, epsilon-constraint sweeps,\n"
      "Chebyshev (Pascoletti-Serafini) sweeps toward the ideal and the front's ends, with\n"
      "NSGA-II (pagmo2) run on the same budget as the peer to beat (see\n"
      "studies/pareto_ride_attitude.toml). Writes DIR/evaluations.csv as it goes, then\n"
      "DIR/front.csv, DIR/front.json and DIR/summary.md. The result depends only on the\n"
      "study, not on --threads.\n"
      "With [validation] (seeds = \"101..116\"), every front point runs at the end on roads the\n"
      "search never saw; front.json and summary.md give its objectives, constraints and paired\n"
      "improvements there, with a warning for points that break a constraint on them.\n"
      "Every result file is written whole or not at all (to a temporary file, flushed, then\n"
      "renamed over the old one), and DIR/hydroride.lock is held for the whole run: a second\n"
      "command on DIR stops at once with exit code 2 and the pid that holds it.");
  cmd->add_option("study", options->study, "Study file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out, "Output directory (default: results/pareto/<study name>)");
  cmd->add_flag("--resume", options->resume,
                "Continue the run recorded in DIR/evaluations.csv: every step is replayed against the recorded "
                "evaluations, so none is redone or lost and the front is the uninterrupted run's");
  cmd->add_option("--set", options->overrides,
                  "Override a study value, e.g. --set pareto.screen.points=64 (repeatable)");
  cmd->add_option("--threads", options->threads, "Threads evaluating the designs (0: all cores)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->callback([options] { run_pareto_command(*options); });
}

}  // namespace hydroride::app
