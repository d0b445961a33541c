// What the resumable study commands (optimize, pareto, sensitivity, uncertainty) share on
// the command line: the study file, --out, --resume, --set and --threads, and the
// opening of a run: the study read and checked, its output directory chosen and locked.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "hydroride/optimize/common/run_directory.hpp"
#include "hydroride/studies/run_lock.hpp"
#include "hydroride/studies/study.hpp"
#include "hydroride/studies/study_document.hpp"

namespace hydroride::app {

struct StudyRunOptions {
  std::string study;
  std::string out;  // empty: runs/<command>/<study name>
  std::vector<std::string> overrides;
  bool resume = false;
  int threads = 0;
  double budget = 1.0;  // --budget: the factor on every limit (studies/run_budget.hpp)
};

// Adds the study positional and --out, --resume, --set, --threads to `cmd`, and to its
// description the paragraph on how a run keeps its files safe. The help names
// `runs_folder` (runs/<command>) as the default parent of DIR and `set_example` as an override.
void add_study_run_options(CLI::App* cmd, StudyRunOptions& options, const std::string& runs_folder,
                           const std::string& set_example);

// A study file read with `overrides` (applied in order: a design file's values first, then
// --set) and checked; the study is named after its file when it names itself nothing.
// Throws InputError (one line naming the file, key and value) for a bad study.
struct LoadedStudy {
  studies::StudyDocument document;
  studies::Study study;
};
LoadedStudy load_study_file(const std::string& path, const std::vector<std::string>& overrides,
                            const studies::RunBudget& budget = {});

// A study opened for a run: its document (with the overrides), the checked study and the
// locked output directory.
struct OpenedStudyRun {
  studies::StudyDocument document;
  studies::Study study;
  std::filesystem::path out;
  studies::RunDirectoryLock lock;
};

// Throws InputError (one line naming the file, key and value) for a bad study, and when
// another command holds the output directory.
OpenedStudyRun open_study_run(const StudyRunOptions& options, const std::string& runs_folder,
                              const std::string& command);

// The driver's options of an opened run: its directory, --resume, --threads, and a
// progress line when stderr is a terminal.
optimize::RunOptions driver_options(const OpenedStudyRun& run, const StudyRunOptions& options);

}  // namespace hydroride::app
