// evaluations.csv: formatting, parsing, and the append-only file behind --resume.
#include "hydroride/optimize/common/evaluation_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "hydroride/input_error.hpp"

namespace hydroride::optimize {

namespace {

std::string number(double value) {
  if (std::isnan(value)) return "";
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += "\"\"";
    else out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out + "\"";
}

RunStatus parse_status(const std::string& text, bool& known) {
  known = true;
  if (text == "ok") return RunStatus::ok;
  if (text == "infeasible") return RunStatus::infeasible;
  if (text == "diverged") return RunStatus::diverged;
  known = false;
  return RunStatus::ok;
}

// Writes all of `text`; 0, or the errno of the write that failed (a short write is
// followed by one that says why: EFBIG at the file-size limit, ENOSPC on a full disk).
int write_all(int fd, const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return EIO;
    written += static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace

std::vector<std::string> split_csv_line(std::string_view line) {
  std::vector<std::string> fields(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

EvaluationLog::EvaluationLog(std::filesystem::path file, std::vector<std::string> variables,
                             std::vector<std::string> scenarios, std::vector<std::string> metrics,
                             std::vector<std::string> constraints)
    : EvaluationLog(std::move(file), std::move(variables), {"objective"}, std::move(scenarios), std::move(metrics),
                    std::move(constraints)) {}

EvaluationLog::EvaluationLog(std::filesystem::path file, std::vector<std::string> variables,
                             std::vector<std::string> objective_columns, std::vector<std::string> scenarios,
                             std::vector<std::string> metrics, std::vector<std::string> constraints)
    : file_(std::move(file)),
      variables_(std::move(variables)),
      objective_columns_(std::move(objective_columns)),
      scenarios_(std::move(scenarios)),
      metrics_(std::move(metrics)),
      constraints_(std::move(constraints)) {}

EvaluationLog::~EvaluationLog() {
  if (fd_ >= 0) ::close(fd_);
}

std::string EvaluationLog::header() const {
  std::string h = "search,eval,phase,algorithm";
  for (const auto& v : variables_) h += "," + v;
  for (const auto& o : objective_columns_) h += "," + o;
  h += ",feasible";
  for (const auto& c : constraints_) h += ",constraint." + c;
  h += ",status,reason";
  for (const auto& s : scenarios_) {
    for (const auto& m : metrics_) h += "," + s + "." + m;
  }
  return h + ",time_s";
}

std::string EvaluationLog::format(const LoggedEvaluation& row) const {
  std::string line;
  auto add = [&line](std::string_view field) {
    if (!line.empty()) line += ',';
    line += field;
  };
  add(std::to_string(row.search));
  add(std::to_string(row.eval));
  add(row.phase);
  add(row.algorithm);
  for (const double v : row.values) add(number(v));
  if (row.objectives.empty()) {
    add(number(row.score.objective));
  } else {
    for (const double f : row.objectives) add(number(f));
  }
  add(row.score.feasible ? "1" : "0");
  for (const double g : row.score.constraints) add(number(g));
  add(run_status_name(row.result.status));
  add(quoted(row.result.reason));
  for (const auto& scenario : row.result.metrics) {
    for (const double m : scenario) add(number(m));
  }
  add(number(row.time_s));
  return line;
}

LoggedEvaluation EvaluationLog::parse(std::string_view line, std::size_t line_number) const {
  const auto fields = split_csv_line(line);
  const std::size_t expected = 4 + variables_.size() + objective_columns_.size() + 1 + constraints_.size() + 2 +
                               scenarios_.size() * metrics_.size() + 1;
  const std::string where = file_.string() + ": line " + std::to_string(line_number);
  if (fields.size() != expected)
    throw InputError(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                     std::to_string(expected));
  std::size_t at = 0;
  auto next_number = [&](bool allow_empty) {
    const std::string& text = fields[at++];
    if (text.empty() && allow_empty) return std::numeric_limits<double>::quiet_NaN();
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size())
      throw InputError(where + ", field " + std::to_string(at) + ": \"" + text + "\" is not a number");
    return value;
  };
  auto next_integer = [&]() {
    const std::string& text = fields[at++];
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size())
      throw InputError(where + ", field " + std::to_string(at) + ": \"" + text + "\" is not an integer");
    return value;
  };
  LoggedEvaluation row;
  row.search = next_integer();
  row.eval = next_integer();
  row.phase = fields[at++];
  row.algorithm = fields[at++];
  for (std::size_t v = 0; v < variables_.size(); ++v) row.values.push_back(next_number(true));
  at += objective_columns_.size() + 1 + constraints_.size();  // objectives, feasible, constraints: recomputed
  bool known = false;
  row.result.status = parse_status(fields[at++], known);
  if (!known) throw InputError(where + ": status \"" + fields[at - 1] + "\" is not ok, infeasible or diverged");
  row.result.reason = fields[at++];
  row.result.metrics.assign(scenarios_.size(), std::vector<double>(metrics_.size()));
  for (auto& scenario : row.result.metrics) {
    for (double& m : scenario) m = next_number(true);
  }
  row.time_s = next_number(false);
  return row;
}

void EvaluationLog::create() {
  fd_ = ::open(file_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_EXCL, 0644);
  if (fd_ < 0) throw InputError(file_.string() + ": cannot create the file (" + std::strerror(errno) + ")");
  if (const int error = write_all(fd_, header() + "\n"))
    throw InputError(file_.string() + ": cannot write (" + std::strerror(error) + ")");
}

std::vector<LoggedEvaluation> EvaluationLog::resume() {
  std::ifstream in(file_, std::ios::binary);
  if (!in) throw InputError(file_.string() + ": cannot open the file to resume it");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  in.close();
  // Only whole lines count: a kill may have cut the last row short.
  const auto last_newline = text.rfind('\n');
  if (last_newline == std::string::npos)
    throw InputError(file_.string() + ": has no header line; start a new run instead of resuming");
  if (last_newline + 1 != text.size()) std::filesystem::resize_file(file_, last_newline + 1);

  std::vector<LoggedEvaluation> rows;
  std::map<int, int> next_eval;
  std::size_t start = 0, line_number = 0;
  while (start <= last_newline) {
    const auto end = text.find('\n', start);
    const std::string_view line(text.data() + start, end - start);
    ++line_number;
    start = end + 1;
    if (line_number == 1) {
      if (line != header())
        throw InputError(file_.string() + ": its columns are not this study's (the design, constraints, "
                         "scenarios or metrics changed): resume with the study that wrote it, or start "
                         "a new run in another --out");
      continue;
    }
    LoggedEvaluation row = parse(line, line_number);
    int& expected = next_eval[row.search];
    if (row.eval != expected)
      throw InputError(file_.string() + ": line " + std::to_string(line_number) + ": search " +
                       std::to_string(row.search) + " evaluation " + std::to_string(row.eval) +
                       " where " + std::to_string(expected) + " was due (a duplicate or a gap)");
    ++expected;
    rows.push_back(std::move(row));
  }
  fd_ = ::open(file_.c_str(), O_WRONLY | O_APPEND);
  if (fd_ < 0) throw InputError(file_.string() + ": cannot open for appending (" + std::strerror(errno) + ")");
  return rows;
}

void EvaluationLog::append(const LoggedEvaluation& row) {
  const std::string line = format(row) + "\n";
  std::lock_guard lock(mutex_);
  // A full disk or a file-size limit is the user's to fix, like a bad input: exit code 2.
  if (const int error = write_all(fd_, line))
    throw InputError(file_.string() + ": cannot append a row (" + std::strerror(error) + ")");
}

}  // namespace hydroride::optimize
