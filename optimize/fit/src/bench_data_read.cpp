// Reading damper bench CSV files (bench_data.hpp): which columns and units the header
// names, the cells through CsvTable (which names row and column in its errors), and the
// checks that only bench data needs (opening range, motion).
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <optional>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/fit/bench_data.hpp"
#include "hydroride/studies/csv_table.hpp"
#include "hydroride/studies/text_file.hpp"

namespace hydroride::optimize {

namespace {

struct HeaderLine {
  std::vector<std::string> names;
  std::size_t line_number = 0;
};

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '"'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

// The column names of the first line with content, read the way CsvTable reads them, so
// the columns to parse (and their units) can be chosen before the table is parsed.
std::optional<HeaderLine> peek_header(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::size_t line_number = 0;
  while (!text.empty()) {
    const auto newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    ++line_number;
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    HeaderLine header{{}, line_number};
    for (;;) {
      const auto comma = line.find(',');
      header.names.emplace_back(trim(line.substr(0, comma)));
      if (comma == std::string_view::npos) return header;
      line.remove_prefix(comma + 1);
    }
  }
  return std::nullopt;
}

bool has_name(const HeaderLine& header, std::string_view name) {
  for (const auto& n : header.names) {
    if (n == name) return true;
  }
  return false;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

// A quantity that the file may give in one of several units.
struct UnitChoice {
  std::string_view name;
  double to_si;
};

// The one column of `choices` the header has, or an InputError naming what is missing
// (or doubled): a bench file in two units at once is ambiguous.
UnitChoice pick_column(const HeaderLine& header, const std::string& source,
                       std::initializer_list<UnitChoice> choices) {
  std::optional<UnitChoice> found;
  std::string alternatives;
  for (const auto& choice : choices) {
    alternatives += std::string(alternatives.empty() ? "" : " or ") + std::string(choice.name);
    if (!has_name(header, choice.name)) continue;
    if (found) {
      throw InputError(source + ": row " + std::to_string(header.line_number) +
                       " (header): columns " + std::string(found->name) + " and " +
                       std::string(choice.name) + " both give the same quantity; keep one");
    }
    found = choice;
  }
  if (!found) {
    throw InputError(source + ": row " + std::to_string(header.line_number) +
                     " (header): missing column " + alternatives + " (the header has " +
                     joined(header.names) + ")");
  }
  return *found;
}

std::string number_text(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

struct ConventionLine {
  SignConvention convention;
  std::size_t line_number;
};

// A comment line `# convention = rebound-positive` (or `: `) anywhere in the file.
std::optional<ConventionLine> convention_line(std::string_view text, const std::string& source) {
  std::size_t line_number = 0;
  while (!text.empty()) {
    const auto newline = text.find('\n');
    std::string_view line = trim(text.substr(0, newline));
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    ++line_number;
    if (line.empty() || line.front() != '#') continue;
    line = trim(line.substr(1));
    constexpr std::string_view kKey = "convention";
    if (line.substr(0, kKey.size()) != kKey) continue;
    line = trim(line.substr(kKey.size()));
    if (line.empty() || (line.front() != '=' && line.front() != ':')) continue;
    const std::string where = source + ": row " + std::to_string(line_number) + ": convention";
    return ConventionLine{parse_sign_convention(trim(line.substr(1)), where), line_number};
  }
  return std::nullopt;
}

}  // namespace

BenchData parse_bench_csv(std::string_view text, std::string source, const BenchReadOptions& options) {
  const auto header = peek_header(text);
  if (!header) throw InputError(source + ": empty file, expected a header row of column names");

  const UnitChoice velocity = pick_column(*header, source, {{"velocity_m_per_s", 1.0}, {"velocity_mm_per_s", 1e-3}});
  const UnitChoice force = pick_column(*header, source, {{"force_N", 1.0}, {"force_kN", 1e3}});
  studies::CsvOptions csv;
  csv.required_columns = {std::string(velocity.name), std::string(force.name)};
  for (const char* optional_column : {"valve_opening", "stroke_m", "temperature_K"}) {
    if (has_name(*header, optional_column)) csv.required_columns.emplace_back(optional_column);
  }
  csv.parse_other_columns = false;
  csv.skip_bad_rows = options.skip_bad_rows;
  const studies::CsvTable table = studies::parse_csv_table(text, source, csv);

  BenchData data;
  data.source = source;
  data.files = {source};
  const auto stated = convention_line(text, source);
  if (stated && options.convention && *options.convention != stated->convention)
    throw InputError(source + ": row " + std::to_string(stated->line_number) + ": the file says convention = " +
                     sign_convention_name(stated->convention) + ", --convention says " +
                     sign_convention_name(*options.convention) + "; keep one");
  data.convention = options.convention ? *options.convention
                    : stated           ? stated->convention
                                       : SignConvention::compression_positive;
  // Rebound-positive: v > 0 and F > 0 in rebound, the negatives of ours.
  const double sign = data.convention == SignConvention::rebound_positive ? -1.0 : 1.0;
  if (sign < 0.0)
    data.notes.push_back(source + ": rebound-positive, velocity and force negated to compression-positive");
  data.rejected_rows = table.skipped_rows;
  data.first_rejection = table.first_skip_reason;
  data.opening_measured = table.has("valve_opening");
  if (velocity.to_si != 1.0) data.notes.push_back(std::string(velocity.name) + " converted to m/s");
  if (force.to_si != 1.0) data.notes.push_back(std::string(force.name) + " converted to N");
  for (const char* unused : {"stroke_m", "temperature_K"}) {
    if (table.has(unused))
      data.notes.push_back(std::string(unused) + " read but not used: the orifice model does not depend on it");
  }

  const auto& v = table.column(velocity.name);
  const auto& f = table.column(force.name);
  const auto* opening = data.opening_measured ? &table.column("valve_opening") : nullptr;
  const auto* stroke = table.has("stroke_m") ? &table.column("stroke_m") : nullptr;
  const auto* temperature = table.has("temperature_K") ? &table.column("temperature_K") : nullptr;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    std::string problem;
    if (opening && !((*opening)[r] >= 0.0 && (*opening)[r] <= 1.0)) {
      problem = table.cell_message(r, "valve_opening",
                                   number_text((*opening)[r]) + " must be within [0, 1] (relative opening x_e)");
    } else if (temperature && !((*temperature)[r] > 0.0)) {
      problem = table.cell_message(r, "temperature_K",
                                   number_text((*temperature)[r]) + " must be > 0 (absolute temperature)");
    }
    if (!problem.empty()) {
      if (!options.skip_bad_rows) throw InputError(problem);
      if (data.rejected_rows++ == 0) data.first_rejection = problem;
      continue;
    }
    data.velocity_mps.push_back(sign * v[r] * velocity.to_si);
    data.force_N.push_back(sign * f[r] * force.to_si);
    data.opening.push_back(opening ? (*opening)[r] : options.opening_when_absent);
    data.line_numbers.push_back(table.line_numbers[r]);
    if (stroke) data.stroke_m.push_back((*stroke)[r]);
    if (temperature) data.temperature_K.push_back((*temperature)[r]);
    else if (options.temperature_when_absent_K) data.temperature_K.push_back(*options.temperature_when_absent_K);
    data.file_index.push_back(0);
  }
  if (data.size() == 0) {
    throw InputError(source + ": no valid data rows (" + std::to_string(data.rejected_rows) +
                     " skipped; the first: " + data.first_rejection + ")");
  }
  bool moving = false;
  for (const double speed : data.velocity_mps) moving = moving || speed != 0.0;
  if (!moving) {
    throw InputError(source + ": column " + std::string(velocity.name) + ": every velocity is zero (" +
                     std::to_string(data.size()) +
                     " rows); a damper fit needs samples with the damper in motion");
  }
  return data;
}

BenchData read_bench_csv(const std::filesystem::path& path, const BenchReadOptions& options) {
  return parse_bench_csv(studies::read_text_file(path, "a bench CSV file"), path.string(), options);
}

}  // namespace hydroride::optimize
