// evaluations.csv: one row per evaluation, append-only, each row written whole by one
// write() and so on disk (in the page cache) before the next evaluation starts. It is
// the run's record and, on --resume, its replay cache: a search run again with the same
// seed asks for the same points in the same order, and takes them from here.
//
// Columns: search, eval (index within the search), phase (reference, passive, start,
// global, local), algorithm, one column per design variable (physical value), objective
// (or, for a front, one obj_<name> column per objective), feasible, constraint.<name> (normalised, <= 0 holds), status, reason, then
// <scenario>.<metric> for every evaluated scenario and metric, and time_s (seconds since
// the run first started). Numbers are written with 17 significant digits, so a value
// read back is the value written, bit for bit. Search -1 holds the reference designs.
#pragma once

#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/common/score.hpp"

namespace hydroride::optimize {

struct LoggedEvaluation {
  int search = 0;
  int eval = 0;
  std::string phase;
  std::string algorithm;
  std::vector<double> values;  // physical, per variable; NaN for a reference design
  std::vector<double> objectives;  // a front's objectives; empty: the one score.objective
  PointResult result;
  Score score;                 // recomputed from `result` when read back
  double time_s = 0.0;
};

class EvaluationLog {
 public:
  EvaluationLog(std::filesystem::path file, std::vector<std::string> variables,
                std::vector<std::string> scenarios, std::vector<std::string> metrics,
                std::vector<std::string> constraints);
  // A log with several objective columns (a front's obj_<name>) in place of `objective`.
  EvaluationLog(std::filesystem::path file, std::vector<std::string> variables,
                std::vector<std::string> objective_columns, std::vector<std::string> scenarios,
                std::vector<std::string> metrics, std::vector<std::string> constraints);
  ~EvaluationLog();
  EvaluationLog(const EvaluationLog&) = delete;
  EvaluationLog& operator=(const EvaluationLog&) = delete;

  const std::filesystem::path& file() const { return file_; }
  std::string header() const;
  std::string format(const LoggedEvaluation& row) const;
  // Parses one data line (score left empty); `line_number` is for messages.
  LoggedEvaluation parse(std::string_view line, std::size_t line_number) const;

  // Creates the file with its header; it must not exist yet.
  void create();
  // Opens an existing file to continue it: checks the header, drops a row cut short by
  // a kill (the text after the last newline), checks that every search's rows run 0, 1,
  // 2, ... with no duplicate or gap, and returns the rows in file order.
  std::vector<LoggedEvaluation> resume();
  // Appends one row (thread-safe).
  void append(const LoggedEvaluation& row);

 private:
  std::filesystem::path file_;
  std::vector<std::string> variables_, objective_columns_, scenarios_, metrics_, constraints_;
  int fd_ = -1;
  std::mutex mutex_;
};

// Splits one CSV line into fields, honouring double quotes ("" inside is one quote).
std::vector<std::string> split_csv_line(std::string_view line);

}  // namespace hydroride::optimize
