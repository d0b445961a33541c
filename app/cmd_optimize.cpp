// `hydroride optimize`: a design study (NLopt searches over the [design] variables of a
// study file), recorded as it goes in DIR/evaluations.csv and summarised at the end in
// DIR/best.json, DIR/summary.md and DIR/convergence.svg. Killed, it continues with
// --resume. The study-file sections it reads are described in
// optimize/common/include/hydroride/optimize/common/optimize_spec.hpp.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "study_run_command.hpp"
#include "hydroride/optimize/study/optimize_report.hpp"
#include "hydroride/optimize/study/optimize_run.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/optimize/common/progress_line.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

namespace {

void run_optimize(const StudyRunOptions& options, cluster::CellExecutor& executor) {
  const OpenedStudyRun opened = open_study_run(options, "results/optimize", "optimize");
  const studies::StudyDocument& document = opened.document;
  const studies::Study& study = opened.study;
  const std::filesystem::path& out = opened.out;
  const optimize::OptimizeSpec spec = optimize::read_optimize_spec(document, study);
  optimize::RunOptions run_options;
  run_options.out = out;
  run_options.resume = options.resume;
  run_options.threads = options.threads;
  run_options.progress = optimize::ProgressLine::stderr_is_terminal();
  const optimize::OptimizeRun run = optimize::run_optimization(document, study, spec, run_options, executor);
  optimize::write_optimize_outputs(out, study, spec, run);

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
  CLI::App* cmd = app.add_subcommand(
      "optimize",
      "Search the design space of a study for its best design.\n"
      "The study's [design.<name>] tables name the variables (any numeric key of the truck,\n"
      "its struts or the designed controller, with bounds and scale), [objective] the\n"
      "weighted metrics normalised by a reference design, [[constraint]] the limits, and\n"
      "[optimize] the controller, scenarios, NLopt algorithms and budget (see\n"
      "studies/tune_gains.toml). Writes DIR/evaluations.csv as it goes (one row per\n"
      "evaluation), then DIR/best.json (apply it with simulate --design), DIR/summary.md\n"
      "and DIR/convergence.svg. The result depends only on the study, not on --threads.\n"
      "Over a scenario set ([scenario_set.<name>]) a term or constraint takes an aggregate\n"
      "(mean, worst, quantile, cvar, mean_plus_k_std; for constraints also probability), and\n"
      "[validation] seeds = \"101..116\" holds out roads the search never sees: the best\n"
      "design runs on them at the end, reported beside training with 95% intervals and a\n"
      "warning where it falls short (overfitting).\n"
      "Every result file is written whole or not at all (to a temporary file, flushed, then\n"
      "renamed over the old one), and DIR/hydroride.lock is held for the whole run: a second\n"
      "command on DIR stops at once with exit code 2 and the pid that holds it.\n"
      "evaluations.csv is append-only: a row torn by a kill is cut off by --resume.");
  add_study_run_options(cmd, *options, "results/optimize", "optimize.max_evaluations=50");
  cmd->callback([options, &executor] { run_optimize(*options, executor); });
}

}  // namespace hydroride::app
