// The output directory of a resumable run (internal): DIR/run.json names the study that
// started it by a fingerprint of its document, and DIR/evaluations.csv is created fresh
// or, with resume, reopened after checking that both belong to this study.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hydroride/optimize/common/evaluation_log.hpp"
#include "hydroride/studies/study_document.hpp"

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
