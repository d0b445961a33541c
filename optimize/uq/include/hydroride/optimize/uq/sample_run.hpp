// Runs samples of a UQ study through the model, recorded as they go in
// DIR/evaluations.csv (optimize's evaluation log: one row per sample with its input
// values, its outputs as obj_<output> columns, and every scenario's metrics), so a run
// killed part way continues with --resume: the design of experiments is drawn again
// from the seed, each recorded row must match its sample bit for bit (values are written
// with 17 digits), and only the samples not yet recorded are evaluated.
//
// Rows of one design of experiments form one "search" of the log (Morris 0 and Sobol 1
// for `sensitivity`, design 0 and baseline 1 for `uncertainty`), in sample order; each
// batch of `batch` samples goes to the evaluator in one call and is appended when it
// returns. DIR/study.fingerprint holds a hash of the study document and the command: a
// resume with another study is refused.
//
// Throws InputError when DIR already holds a run and --resume is not given, when the
// recorded run is another study's, or when a recorded row is not the sample the seed
// draws (the study or the program changed).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <openturns/OT.hxx>

#include "hydroride/optimize/common/evaluation_log.hpp"
#include "hydroride/optimize/common/progress_line.hpp"
#include "hydroride/optimize/common/run_directory.hpp"
#include "hydroride/optimize/uq/uq_model.hpp"
#include "hydroride/studies/study_document.hpp"

namespace hydroride::optimize::uq {

// The resumable drivers' run options (DIR, --resume, --threads, progress), and the UQ
// drivers' own: the batch size and the executor.
struct SampleRunOptions : RunOptions {
  int batch = 4096;
  cluster::CellExecutor* executor = nullptr;  // where the runs go (run_main's); required
};

class SampleRecorder {
 public:
  // Opens (or, with resume, continues) DIR/evaluations.csv for `model`'s inputs and
  // metrics, with one obj_<name> column per output.
  SampleRecorder(const SampleRunOptions& options, const studies::StudyDocument& document, const std::string& command,
                 const UqModel& model, const std::vector<OutputSpec>& outputs);

  // Every row of `rows` on the model, as search `search` of the log.
  std::vector<PointResult> run(const UqModel& model, const OT::Sample& rows, int search, const std::string& phase);

  int session_evaluations() const { return session_evaluations_; }
  int replayed_evaluations() const { return replayed_; }

 private:
  SampleRunOptions options_;
  std::vector<OutputSpec> outputs_;
  std::unique_ptr<EvaluationLog> log_;
  std::map<int, std::vector<LoggedEvaluation>> recorded_;  // by search, in eval order
  int session_evaluations_ = 0, replayed_ = 0;
};

}  // namespace hydroride::optimize::uq
