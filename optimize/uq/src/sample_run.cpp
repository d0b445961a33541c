// The recorded, resumable evaluation of a UQ study's samples.
#include "hydroride/optimize/uq/sample_run.hpp"

#include <chrono>
#include <cstdint>
#include <sstream>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/text_file.hpp"

namespace hydroride::optimize::uq {

namespace {

std::string fingerprint(const studies::StudyDocument& document, const std::string& command) {
  std::ostringstream text;
  text << command << "\n" << document.root();
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a, 64 bits: stable across builds
  for (const unsigned char c : text.str()) hash = (hash ^ c) * 1099511628211ull;
  std::ostringstream out;
  out << command << " " << std::hex << hash << "\n";
  return out.str();
}

}  // namespace

SampleRecorder::SampleRecorder(const SampleRunOptions& options, const studies::StudyDocument& document,
                               const std::string& command, const UqModel& model,
                               const std::vector<OutputSpec>& outputs)
    : options_(options), outputs_(outputs) {
  std::vector<std::string> objective_columns;
  for (const auto& o : outputs_) objective_columns.push_back("obj_" + output_name(o));
  log_ = std::make_unique<EvaluationLog>(options_.out / "evaluations.csv", model.input_names(), objective_columns,
                                         model.problem().scenario_names(), model.problem().metric_names(),
                                         std::vector<std::string>{});
  const std::filesystem::path print_file = options_.out / "study.fingerprint";
  const std::string print = fingerprint(document, command);
  const bool exists = std::filesystem::exists(log_->file());
  if (exists && !options_.resume)
    throw InputError(log_->file().string() + " exists: continue that run with --resume, or choose another --out");
  if (exists) {
    if (studies::read_text_file(print_file) != print)
      throw InputError(options_.out.string() + ": the recorded run is not of this study and command (" +
                       print_file.string() + " differs): choose another --out");
    for (auto& row : log_->resume()) recorded_[row.search].push_back(std::move(row));
  } else {
    studies::write_file_atomically(print_file, print);
    log_->create();
  }
}

std::vector<PointResult> SampleRecorder::run(const UqModel& model, const OT::Sample& rows, int search,
                                             const std::string& phase) {
  const std::size_t n = rows.getSize(), d = rows.getDimension();
  std::vector<PointResult> results(n);
  const auto& recorded = recorded_[search];
  std::size_t done = 0;
  for (; done < recorded.size() && done < n; ++done) {
    const LoggedEvaluation& row = recorded[done];
    for (std::size_t j = 0; j < d; ++j) {
      if (row.values[j] != rows(done, j))
        throw InputError("resume: " + log_->file().string() + " records another sample " + std::to_string(done) +
                         " of " + phase + " than the seed draws: the run cannot be continued (the study or the "
                         "program changed)");
    }
    results[done] = row.result;
  }
  replayed_ += static_cast<int>(done);
  const std::size_t first_new = done;
  ProgressLine progress(options_.progress);
  const auto start = std::chrono::steady_clock::now();
  while (done < n) {
    const std::size_t count = std::min<std::size_t>(options_.batch, n - done);
    OT::Sample batch(count, d);
    for (std::size_t i = 0; i < count; ++i) {
      for (std::size_t j = 0; j < d; ++j) batch(i, j) = rows(done + i, j);
    }
    std::vector<PointResult> answered = model.evaluate(batch, *options_.executor, options_.threads);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t i = 0; i < count; ++i) {
      LoggedEvaluation row;
      row.search = search;
      row.eval = static_cast<int>(done + i);
      row.phase = phase;
      row.algorithm = phase;
      for (std::size_t j = 0; j < d; ++j) row.values.push_back(batch(i, j));
      for (const auto& o : outputs_) row.objectives.push_back(model.output(o, answered[i]));
      row.result = std::move(answered[i]);
      row.score.ran = row.score.feasible = row.result.status == RunStatus::ok;
      row.time_s = elapsed;
      log_->append(row);
      results[done + i] = std::move(row.result);
    }
    done += count;
    session_evaluations_ += static_cast<int>(count);
    char text[160];
    std::snprintf(text, sizeof text, "%s: %zu/%zu samples, %.1f/s", phase.c_str(), done, n,
                  elapsed > 0 ? (done - first_new) / elapsed : 0.0);
    progress.update(text, true);
  }
  progress.finish();
  return results;
}

}  // namespace hydroride::optimize::uq
