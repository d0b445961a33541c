// What the resumable study commands (optimize, pareto, and the drivers to come) share on
// the command line: the study file, --out, --resume, --set and --threads, and the
// opening of a run: the study read and checked, its output directory chosen and locked.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "hydroride/studies/run_lock.hpp"
#include "hydroride/studies/study.hpp"
#include "hydroride/studies/study_document.hpp"

namespace hydroride::app {

struct StudyRunOptions {
  std::string study;
  std::string out;  // empty: results/<command's folder>/<study name>
  std::vector<std::string> overrides;
  bool resume = false;
  int threads = 0;
};

// Adds the study positional and --out, --resume, --set, --threads to `cmd`. The help
// names `results_folder` as the default parent of DIR and `set_example` as an override.
void add_study_run_options(CLI::App* cmd, StudyRunOptions& options, const std::string& results_folder,
                           const std::string& set_example);

// A study opened for a run: its document (with the overrides), the checked study (named
// after its file when it names itself nothing) and the locked output directory.
struct OpenedStudyRun {
  studies::StudyDocument document;
  studies::Study study;
  std::filesystem::path out;
  studies::RunDirectoryLock lock;
};

// Throws InputError (one line naming the file, key and value) for a bad study, and when
// another command holds the output directory.
OpenedStudyRun open_study_run(const StudyRunOptions& options, const std::string& results_folder,
                              const std::string& command);

}  // namespace hydroride::app
