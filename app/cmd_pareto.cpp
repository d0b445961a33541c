// `hydroride pareto`: the trade-off between two or three objectives (by default ride
// comfort against body attitude) over the [design] variables of a study, recorded as
// it goes in DIR/evaluations.csv and summarised in DIR/front.csv, DIR/front.json and
// DIR/summary.md; scripts/plot_front.py draws DIR/front.png from them. Killed, it
// continues with --resume. The [pareto] section is described in
// optimize/pareto/include/hydroride/optimize/pareto/pareto_spec.hpp.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "study_run_command.hpp"
#include "hydroride/optimize/pareto/pareto_report.hpp"
#include "hydroride/optimize/pareto/pareto_run.hpp"
#include "hydroride/optimize/pareto/pareto_spec.hpp"
#include "hydroride/optimize/common/progress_line.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

namespace {

void run_pareto_command(const StudyRunOptions& options, cluster::CellExecutor& executor) {
  const OpenedStudyRun opened = open_study_run(options, "results/pareto", "pareto");
  const studies::StudyDocument& document = opened.document;
  const studies::Study& study = opened.study;
  const std::filesystem::path& out = opened.out;
  const optimize::ParetoSpec spec = optimize::read_pareto_spec(document, study);
  optimize::ParetoRunOptions run_options;
  run_options.out = out;
  run_options.resume = options.resume;
  run_options.threads = options.threads;
  run_options.progress = optimize::ProgressLine::stderr_is_terminal();
  const optimize::ParetoRun run = optimize::run_pareto(document, study, spec, run_options, executor);
  optimize::write_pareto_outputs(out, study, spec, run);

  std::cout << optimize::pareto_summary_markdown(study, spec, run);
  std::printf("\n%zu evaluations in all (%d this session), %.1f s this session.\n", run.evaluations.size(),
              run.session_evaluations, run.session_time_s);
  std::printf("Wrote %s: evaluations.csv, front.csv, front.json, summary.md (plot: scripts/plot_front.py %s).\n",
              out.string().c_str(), out.string().c_str());
  if (run.front.points.empty()) std::fprintf(stderr, "hydroride: warning: no feasible design was found\n");
}

}  // namespace

void register_pareto_command(CLI::App& app, cluster::CellExecutor& executor) {
  auto options = std::make_shared<StudyRunOptions>();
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
  add_study_run_options(cmd, *options, "results/pareto", "pareto.screen.points=64");
  cmd->callback([options, &executor] { run_pareto_command(*options, executor); });
}

}  // namespace hydroride::app
