// The output directory of a resumable run: how a driver is asked to run (RunOptions, the
// same for every driver), and (internal) DIR/run.json, which names the study that
// started it by a fingerprint of its document, and DIR/evaluations.csv, created fresh
// or, with resume, reopened after checking that both belong to this study.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hydroride/optimize/common/evaluation_log.hpp"
#include "hydroride/studies/run_budget.hpp"
#include "hydroride/studies/study_document.hpp"

namespace hydroride::optimize {

// How a resumable driver runs: where, whether it continues a killed run, on how many
// threads per process, whether it draws a progress line, and the budget its whole run is
// checked against once the driver has read its counts (studies::check_study_run).
struct RunOptions {
  std::filesystem::path out;  // DIR
  bool resume = false;        // continue DIR/evaluations.csv; else it must not exist
  int threads = 0;            // <= 0: all cores
  bool progress = false;      // draw a progress line on stderr
  studies::RunBudget budget;
};

}  // namespace hydroride::optimize

namespace hydroride::optimize::detail {

// A hash of the command and the whole study document (includes and --set applied).
std::string document_fingerprint(const std::string& command, const studies::StudyDocument& document);

// Creates DIR, then either creates DIR/run.json and the log (it must not exist yet) and
// returns no rows, or (resume) checks DIR/run.json against the fingerprint and returns
// the log's rows. Throws InputError naming the file on any mismatch.
std::vector<LoggedEvaluation> open_run_directory(const std::filesystem::path& dir, EvaluationLog& log,
                                                 const std::string& fingerprint, const std::string& study_name,
                                                 bool resume);

}  // namespace hydroride::optimize::detail
