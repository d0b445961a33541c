// `hydroride optimize`: a design study (NLopt searches over the [design] variables of a
// study file), recorded as it goes in DIR/evaluations.csv and summarised at the end in
// DIR/best.json, DIR/summary.md and DIR/convergence.svg. Killed, it continues with
// --resume. The study-file sections it reads are described in
// docs/study-files.md.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "study_run_command.hpp"
#include "hydroride/optimize/study/optimize_report.hpp"
#include "hydroride/optimize/study/optimize_run.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

namespace {

void run_optimize(const StudyRunOptions& options, cluster::CellExecutor& executor) {
  const OpenedStudyRun opened = open_study_run(options, "runs/optimize", "optimize");
  const optimize::OptimizeSpec spec = optimize::read_optimize_spec(opened.document, opened.study);
  const optimize::OptimizeRun run =
      optimize::run_optimization(opened.document, opened.study, spec, driver_options(opened, options), executor);
  const std::filesystem::path& out = opened.out;
  optimize::write_optimize_outputs(out, opened.study, spec, run);

  const auto& best = run.evaluations[run.best];
  std::printf("Best design of %s: objective %.6g (reference %s = %.6g), %s\n", spec.controller.c_str(),
              best.score.objective, spec.objective.reference.c_str(), run.reference_objective,
              best.score.feasible ? "feasible" : ("NOT feasible: " + optimize::infeasibility(spec, best)).c_str());
  for (std::size_t i = 0; i < spec.variables.size(); ++i)
    std::printf("  %s = %.6g\n", spec.variables[i].name.c_str(), best.values[i]);
  std::printf("%zu evaluations (%d this session), %.1f s this session.\n", run.evaluations.size(),
              run.session_evaluations, run.session_time_s);
  std::printf("Wrote %s: evaluations.csv, best.json, summary.md, convergence.svg.\n", out.string().c_str());
  if (!best.score.feasible) std::fprintf(stderr, "hydroride: warning: no feasible design was found\n");
}

}  // namespace

void register_optimize_command(CLI::App& app, cluster::CellExecutor& executor) {
  auto options = std::make_shared<StudyRunOptions>();
  CLI::App* cmd = app.add_subcommand("optimize", R"(Search the design space of a study for its best design.
The study's [design.<name>] tables name the variables (any numeric key of the truck,
its struts or the designed controller, with bounds and scale), [objective] the
weighted metrics normalised by a reference design, [[constraint]] the limits, and
[optimize] the controller, scenarios, NLopt algorithms and budget (see
studies/tune_gains.toml). Writes DIR/evaluations.csv as it goes (one row per
evaluation), then DIR/best.json (apply it with simulate --design), DIR/summary.md
and DIR/convergence.svg. The result depends only on the study, not on --threads.
Over a scenario set ([scenario_set.<name>]) a term or constraint takes an aggregate
(mean, worst, quantile, cvar, mean_plus_k_std; for constraints also probability), and
[validation] seeds = "101..116" holds out roads the search never sees: the best
design runs on them at the end, reported beside training with 95% intervals and a
warning where it falls short (overfitting).)");
  add_study_run_options(cmd, *options, "runs/optimize", "optimize.max_evaluations=50");
  cmd->callback([options, &executor] { run_optimize(*options, executor); });
}

}  // namespace hydroride::app
