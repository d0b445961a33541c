// `hydroride pareto`: the trade-off between two or three objectives (by default ride
// comfort against body attitude) over the [design] variables of a study, recorded as
// it goes in DIR/evaluations.csv and summarised in DIR/front.csv, DIR/front.json and
// DIR/summary.md; scripts/plot_front.py draws DIR/front.png from them. Killed, it
// continues with --resume. The [pareto] section is described in
// docs/study-files.md.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "study_run_command.hpp"
#include "hydroride/optimize/pareto/pareto_report.hpp"
#include "hydroride/optimize/pareto/pareto_run.hpp"
#include "hydroride/optimize/pareto/pareto_spec.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

namespace {

void run_pareto_command(const StudyRunOptions& options, cluster::CellExecutor& executor) {
  const OpenedStudyRun opened = open_study_run(options, "runs/pareto", "pareto");
  const studies::Study& study = opened.study;
  const optimize::ParetoSpec spec = optimize::read_pareto_spec(opened.document, study);
  const optimize::ParetoRun run =
      optimize::run_pareto(opened.document, study, spec, driver_options(opened, options), executor);
  const std::filesystem::path& out = opened.out;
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
  CLI::App* cmd = app.add_subcommand("pareto", R"(Find the Pareto front of a study: the designs no other design beats in every objective.
The study's [design.<name>] tables name the variables, [[constraint]] the limits, and
[pareto] the controller, scenarios, 2 or 3 objectives (default: ride = ISO 2631 Wk
acceleration and attitude = RMS of the pitch and roll accelerations, both over
passive), the hypervolume's reference point and the methods: a Sobol or Latin
hypercube screen, then NLopt searches of weighted sums, epsilon-constraint sweeps,
Chebyshev (Pascoletti-Serafini) sweeps toward the ideal and the front's ends, with
NSGA-II (pagmo2) run on the same budget as the peer to beat (see
studies/pareto_ride_attitude.toml). Writes DIR/evaluations.csv as it goes, then
DIR/front.csv, DIR/front.json and DIR/summary.md. The result depends only on the
study, not on --threads.
With [validation] (seeds = "101..116"), every front point runs at the end on roads the
search never saw; front.json and summary.md give its objectives, constraints and paired
improvements there, with a warning for points that break a constraint on them.)");
  add_study_run_options(cmd, *options, "runs/pareto", "pareto.screen.points=64");
  cmd->callback([options, &executor] { run_pareto_command(*options, executor); });
}

}  // namespace hydroride::app
