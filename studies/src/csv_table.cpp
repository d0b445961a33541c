// Reading numeric CSV tables: the header, the cells, and one-line errors that say where
// and what (see csv_table.hpp).
#include "hydroride/studies/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/text_file.hpp"

namespace hydroride::studies {

namespace {

// A cell longer than this is cut in messages, so an error stays one readable line.
constexpr std::size_t kMaxQuotedCell = 40;

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string_view unquote(std::string_view s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return trim(s.substr(1, s.size() - 2));
  return s;
}

std::string quoted(std::string_view cell) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + string.
  std::string out(1, '"');
  out.append(cell.substr(0, kMaxQuotedCell));
  if (cell.size() > kMaxQuotedCell) out.append("...");
  out.push_back('"');
  return out;
}

// The line without its comment and surrounding blanks ('#' never occurs in a number).
std::string_view content(std::string_view line) {
  const auto hash = line.find('#');
  return trim(hash == std::string_view::npos ? line : line.substr(0, hash));
}

std::vector<std::string_view> split_cells(std::string_view line, char delimiter) {
  std::vector<std::string_view> cells;
  for (;;) {
    const auto at = line.find(delimiter);
    cells.push_back(unquote(trim(line.substr(0, at))));
    if (at == std::string_view::npos) return cells;
    line.remove_prefix(at + 1);
  }
}

// Why a cell is not a finite number, or nothing when it is one (then stored in `value`).
std::optional<std::string> parse_number(std::string_view cell, double& value) {
  if (cell.empty()) return std::string("empty cell, expected a number");
  std::string_view digits = cell;
  // from_chars rejects the leading '+' that some exporters write.
  if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-' && digits[1] != '+') {
    digits.remove_prefix(1);
  }
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range)
    return quoted(cell) + " is out of the range of a double";
  if (ec != std::errc() || ptr != end) return quoted(cell) + " is not a number";
  if (!std::isfinite(value)) return quoted(cell) + " is not a finite number";
  return std::nullopt;
}

struct Header {
  std::vector<std::string> names;   // every column of the file
  std::vector<std::size_t> parsed;  // indices into `names` of the columns kept
  std::size_t line_number = 0;
};

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

Header read_header(std::string_view line, std::size_t line_number, const std::string& source,
                   const CsvOptions& options) {
  Header header;
  header.line_number = line_number;
  const std::string where = source + ": row " + std::to_string(line_number) + " (header)";
  bool all_numeric = true;
  for (const auto cell : split_cells(line, options.delimiter)) {
    double ignored = 0.0;
    all_numeric = all_numeric && !parse_number(cell, ignored);
    if (cell.empty()) {
      throw InputError(where + ", column " + std::to_string(header.names.size() + 1) +
                       ": empty column name");
    }
    if (std::find(header.names.begin(), header.names.end(), cell) != header.names.end()) {
      throw InputError(where + ": column " + std::string(cell) + " appears twice");
    }
    header.names.emplace_back(cell);
  }
  for (const auto& required : options.required_columns) {
    if (std::find(header.names.begin(), header.names.end(), required) == header.names.end()) {
      throw InputError(
          where + ": missing column " + required + " (the header has " + join(header.names) + ")" +
          (all_numeric ? "; the file seems to have no header row of column names" : ""));
    }
  }
  for (std::size_t c = 0; c < header.names.size(); ++c) {
    const bool required =
        std::find(options.required_columns.begin(), options.required_columns.end(),
                  header.names[c]) != options.required_columns.end();
    if (required || options.parse_other_columns) header.parsed.push_back(c);
  }
  return header;
}

// Parses one data row into `values` (one per parsed column), or says what is wrong.
std::optional<std::string> read_row(std::string_view line, const Header& header,
                                    const CsvOptions& options, std::vector<double>& values) {
  const auto cells = split_cells(line, options.delimiter);
  const std::size_t width = header.names.size();
  if (cells.size() < width) {
    return "column " + header.names[cells.size()] + ": missing cell (the row has " +
           std::to_string(cells.size()) + " cells, the header " + std::to_string(width) + ")";
  }
  if (cells.size() > width) {
    return "extra cell " + quoted(cells[width]) + " beyond the header's " + std::to_string(width) +
           " columns (the last is " + header.names.back() + ")";
  }
  values.resize(header.parsed.size());
  for (std::size_t i = 0; i < header.parsed.size(); ++i) {
    const std::size_t c = header.parsed[i];
    if (auto problem = parse_number(cells[c], values[i])) {
      return "column " + header.names[c] + ": " + *problem;
    }
  }
  return std::nullopt;
}

}  // namespace

bool CsvTable::has(std::string_view name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double>& CsvTable::column(std::string_view name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw InputError(source + ": missing column " + std::string(name) + " (the table has " +
                     join(names) + ")");
  }
  return columns[static_cast<std::size_t>(it - names.begin())];
}

std::string CsvTable::cell_message(std::size_t row, std::string_view name,
                                   std::string_view what) const {
  return source + ": row " + std::to_string(line_numbers.at(row)) + ", column " +
         std::string(name) + ": " + std::string(what);
}

CsvTable parse_csv_table(std::string_view text, std::string source, const CsvOptions& options) {
  CsvTable table;
  table.source = std::move(source);
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark

  std::optional<Header> header;
  std::vector<double> values;
  std::size_t line_number = 0;
  while (!text.empty()) {
    const auto newline = text.find('\n');
    const std::string_view line = content(text.substr(0, newline));
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    ++line_number;
    if (line.empty()) continue;
    if (!header) {
      header = read_header(line, line_number, table.source, options);
      for (const std::size_t c : header->parsed) table.names.push_back(header->names[c]);
      table.columns.resize(table.names.size());
      continue;
    }
    if (auto problem = read_row(line, *header, options, values)) {
      const std::string message = table.source + ": row " + std::to_string(line_number) +
                                  (problem->rfind("column ", 0) == 0 ? ", " : ": ") + *problem;
      if (!options.skip_bad_rows) throw InputError(message);
      if (table.skipped_rows++ == 0) table.first_skip_reason = message;
      continue;
    }
    for (std::size_t i = 0; i < values.size(); ++i) table.columns[i].push_back(values[i]);
    table.line_numbers.push_back(line_number);
  }

  if (!header)
    throw InputError(table.source + ": empty file, expected a header row of column names");
  if (table.rows() == 0) {
    if (table.skipped_rows > 0) {
      throw InputError(table.source + ": no valid data rows (" +
                       std::to_string(table.skipped_rows) +
                       " skipped; the first: " + table.first_skip_reason + ")");
    }
    throw InputError(table.source + ": no data rows after the header (row " +
                     std::to_string(header->line_number) + ")");
  }
  return table;
}

CsvTable read_csv_table(const std::filesystem::path& path, const CsvOptions& options) {
  return parse_csv_table(read_text_file(path, "a CSV file"), path.string(), options);
}

}  // namespace hydroride::studies
