// The command-line options and the opening of a resumable study run.
#include "study_run_command.hpp"

namespace hydroride::app {

void add_study_run_options(CLI::App* cmd, StudyRunOptions& options, const std::string& results_folder,
                           const std::string& set_example) {
  cmd->add_option("study", options.study, "Study file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", options.out, "Output directory (default: " + results_folder + "/<study name>)");
  cmd->add_flag("--resume", options.resume,
                "Continue the run recorded in DIR/evaluations.csv: the evaluations are replayed from the "
                "record, so none is redone or lost and the result is the uninterrupted run's");
  cmd->add_option("--set", options.overrides, "Override a study value, e.g. --set " + set_example + " (repeatable)");
  cmd->add_option("--threads", options.threads, "Threads evaluating the designs (0: all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

OpenedStudyRun open_study_run(const StudyRunOptions& options, const std::string& results_folder,
                              const std::string& command) {
  studies::StudyDocument document = studies::study_document(options.study, options.overrides);
  studies::Study study = studies::load_study(document);
  if (study.name.empty()) study.name = std::filesystem::path(options.study).stem().string();
  const std::filesystem::path out =
      options.out.empty() ? std::filesystem::path(results_folder) / study.name : std::filesystem::path(options.out);
  return OpenedStudyRun{std::move(document), std::move(study), out, studies::RunDirectoryLock(out, command)};
}

}  // namespace hydroride::app
