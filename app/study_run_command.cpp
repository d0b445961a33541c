// The command-line options and the opening of a resumable study run.
#include "study_run_command.hpp"

#include "cli_checks.hpp"
#include "hydroride/optimize/common/progress_line.hpp"
#include "hydroride/studies/input_limits.hpp"
#include "hydroride/thread_team.hpp"
#include "study_lookup.hpp"

namespace hydroride::app {

void add_study_run_options(CLI::App* cmd, StudyRunOptions& options, const std::string& runs_folder,
                           const std::string& set_example) {
  cmd->description(cmd->get_description() + R"(
Every result file is written whole or not at all (to a temporary file, flushed, then
renamed over the old one), and DIR/hydroride.lock is held for the whole run: a second
command on DIR stops at once with exit code 2 and the pid that holds it.
evaluations.csv is append-only: a row torn by a kill is cut off by --resume.)");
  cmd->add_option("study", options.study, "Study file (TOML), or a shipped study's name")->required()->transform(study_file());
  cmd->add_option("--out", options.out, "Output directory (default: " + runs_folder + "/<study name>)");
  cmd->add_flag("--resume", options.resume,
                "Continue the run recorded in DIR/evaluations.csv: the evaluations are replayed from the "
                "record, so none is redone or lost and the result is the uninterrupted run's");
  cmd->add_option("--set", options.overrides, "Override a study value, e.g. --set " + set_example + " (repeatable)");
  cmd->add_option("--threads", options.threads, "Threads evaluating the designs (0: all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--budget", options.budget, "Factor on every limit of the work a run may take (docs/limits.md)")
      ->capture_default_str();
}

LoadedStudy load_study_file(const std::string& path, const std::vector<std::string>& overrides,
                            const studies::RunBudget& budget) {
  LoadedStudy loaded{studies::study_document(path, overrides), {}};
  loaded.study = studies::load_study(loaded.document, budget);
  if (loaded.study.name.empty()) loaded.study.name = studies::plain_name(std::filesystem::path(path).stem().string());
  return loaded;
}

OpenedStudyRun open_study_run(const StudyRunOptions& options, const std::string& runs_folder,
                              const std::string& command) {
  check_thread_count(options.threads);
  studies::check_budget_scale(options.budget);
  const studies::RunBudget budget{options.budget};
  LoadedStudy loaded = load_study_file(options.study, options.overrides, budget);
  // One candidate on every training and validation road: the least any evaluation costs.
  studies::check_work(options.study + ": " + command + ", one evaluation",
                      studies::estimate_work(loaded.study, 1.0, true), budget);
  const std::filesystem::path out = options.out.empty() ? std::filesystem::path(runs_folder) / loaded.study.name
                                                        : std::filesystem::path(options.out);
  return OpenedStudyRun{std::move(loaded.document), std::move(loaded.study), out,
                        studies::RunDirectoryLock(out, command)};
}

optimize::RunOptions driver_options(const OpenedStudyRun& run, const StudyRunOptions& options) {
  optimize::RunOptions driver;
  driver.out = run.out;
  driver.resume = options.resume;
  driver.threads = options.threads;
  driver.progress = optimize::ProgressLine::stderr_is_terminal();
  driver.budget = studies::RunBudget{options.budget};
  return driver;
}

}  // namespace hydroride::app
