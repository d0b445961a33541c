// CsvTable: a numeric table with a header row of column names, read from a CSV file
// (measured road profiles, damper bench data).
//
//   # comments and blank lines are skipped; '#' also ends a data line
//   velocity_m_per_s, force_N
//   0.1, 12000
//
// Cells are trimmed; a cell or header name may sit in double quotes (spreadsheet
// exports). Every cell of a read column must be a finite number (std::from_chars).
// Errors are InputError, one line naming the file, the row (the 1-based line number in
// the file), the column, the cell text and what was expected:
//   bench.csv: row 17, column force_N: "abc" is not a number
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hydroride::studies {

struct CsvOptions {
  // Columns that must be in the header (an InputError names the first missing one).
  std::vector<std::string> required_columns;
  // false: only the required columns are parsed; the others may hold anything.
  bool parse_other_columns = true;
  // true: a data row with a bad cell, a missing or an extra cell is left out and counted
  // instead of throwing; a bad header always throws.
  bool skip_bad_rows = false;
  char delimiter = ',';
};

struct CsvTable {
  std::string source;                        // the file, as messages name it
  std::vector<std::string> names;            // parsed columns, in header order
  std::vector<std::vector<double>> columns;  // columns[c][r]: row r of names[c]
  std::vector<std::size_t> line_numbers;     // file line of each kept row (1-based)
  std::size_t skipped_rows = 0;              // with skip_bad_rows
  std::string first_skip_reason;             // the message the first skipped row would throw

  std::size_t rows() const { return line_numbers.size(); }
  bool has(std::string_view name) const;
  // Throws InputError naming the file and the missing column.
  const std::vector<double>& column(std::string_view name) const;
  // "<source>: row <line of row r>, column <name>: <what>", for checks made after reading.
  std::string cell_message(std::size_t row, std::string_view name, std::string_view what) const;
};

// Throws InputError if the file cannot be read or the table is bad (see above), or has
// no data row.
CsvTable read_csv_table(const std::filesystem::path& path, const CsvOptions& options = {});
// The same from text in memory; `source` stands for the file in messages.
CsvTable parse_csv_table(std::string_view text, std::string source, const CsvOptions& options = {});

}  // namespace hydroride::studies
