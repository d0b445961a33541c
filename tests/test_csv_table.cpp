// CsvTable: numeric columns by name, comments and blank lines, and one-line errors that
// name the file, the row (file line), the column, the cell and what was expected.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/csv_table.hpp"

using Catch::Contains;
using hydroride::InputError;
using hydroride::studies::CsvOptions;
using hydroride::studies::CsvTable;
using hydroride::studies::parse_csv_table;
using hydroride::studies::read_csv_table;

namespace {

CsvOptions bench_columns() {
  CsvOptions options;
  options.required_columns = {"velocity_m_per_s", "force_N"};
  return options;
}

// The message of the InputError that parsing `text` as "bench.csv" throws.
std::string error_of(const std::string& text, const CsvOptions& options = bench_columns()) {
  try {
    parse_csv_table(text, "bench.csv", options);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

bool one_line(const std::string& message) { return message.find('\n') == std::string::npos; }

}  // namespace

TEST_CASE("a CSV table is read into named numeric columns") {
  const std::string text =
      "\xEF\xBB\xBF# damper bench, rig 2\n"
      "velocity_m_per_s, force_N ,\"x_e\"\r\n"
      "\n"
      "0.1, 1.2e4, 0.5   # first point\r\n"
      "   # a comment line\n"
      "-0.25,-3000,+1\n"
      "\"0.5\",7.5E3,1";
  const CsvTable table = parse_csv_table(text, "bench.csv", bench_columns());
  REQUIRE(table.rows() == 3);
  REQUIRE(table.names == std::vector<std::string>{"velocity_m_per_s", "force_N", "x_e"});
  CHECK(table.column("velocity_m_per_s") == std::vector<double>{0.1, -0.25, 0.5});
  CHECK(table.column("force_N") == std::vector<double>{1.2e4, -3000.0, 7.5e3});
  CHECK(table.column("x_e") == std::vector<double>{0.5, 1.0, 1.0});
  CHECK(table.line_numbers == std::vector<std::size_t>{4, 6, 7});
  CHECK(table.has("x_e"));
  CHECK_FALSE(table.has("stroke_m"));
  CHECK_THROWS_WITH(table.column("stroke_m"), Contains("bench.csv") && Contains("stroke_m"));
  CHECK(table.cell_message(1, "force_N", "too large") ==
        "bench.csv: row 6, column force_N: too large");
}

TEST_CASE("a bad cell names the file, the row, the column and the cell") {
  const std::string message = error_of("velocity_m_per_s,force_N\n0.1,100\n\n0.2,abc\n");
  CHECK(message == "bench.csv: row 4, column force_N: \"abc\" is not a number");
  CHECK_THAT(error_of("velocity_m_per_s,force_N\n0.1,12x\n"),
             Contains("row 2, column force_N: \"12x\" is not a number"));
  CHECK_THAT(error_of("velocity_m_per_s,force_N\n0.1,1e999\n"),
             Contains("\"1e999\" is out of the range"));
  CHECK_THAT(error_of("velocity_m_per_s,force_N\n0.1, \n"),
             Contains("row 2, column force_N: empty cell, expected a number"));
  CHECK_THAT(error_of("velocity_m_per_s,force_N\n--1,1\n"),
             Contains("column velocity_m_per_s: \"--1\""));
  CHECK(one_line(message));
}

TEST_CASE("NaN and infinity are not accepted") {
  for (const char* cell : {"nan", "NaN", "inf", "-inf", "infinity"}) {
    const std::string message =
        error_of(std::string("velocity_m_per_s,force_N\n0.1,") + cell + "\n");
    CHECK_THAT(message, Contains("row 2, column force_N") && Contains(cell) &&
                            Contains("is not a finite number"));
    CHECK(one_line(message));
  }
}

TEST_CASE("missing and extra cells are errors that name the row") {
  const std::string missing = error_of("velocity_m_per_s,force_N,x_e\n0.1,1,1\n0.2,2\n");
  CHECK_THAT(missing, Contains("bench.csv: row 3, column x_e: missing cell") &&
                          Contains("2 cells, the header 3"));
  const std::string extra = error_of("velocity_m_per_s,force_N\n0.1,1,7\n");
  CHECK_THAT(extra, Contains("bench.csv: row 2: extra cell \"7\"") && Contains("force_N"));
  CHECK(one_line(missing));
  CHECK(one_line(extra));
}

TEST_CASE("an empty file, a header alone and a missing column are errors") {
  CHECK_THAT(error_of(""), Contains("bench.csv: empty file"));
  CHECK_THAT(error_of("# only a comment\n\n  \n"), Contains("bench.csv: empty file"));
  CHECK_THAT(error_of("velocity_m_per_s,force_N\n# nothing yet\n"),
             Contains("no data rows after the header (row 1)"));
  const std::string missing = error_of("# rig\nvelocity_m_per_s,force_kN\n0.1,1\n");
  CHECK_THAT(missing, Contains("bench.csv: row 2 (header): missing column force_N") &&
                          Contains("velocity_m_per_s, force_kN"));
  CHECK_THAT(error_of("0.1,1\n0.2,2\n"), Contains("no header row"));
  CHECK_THAT(error_of("velocity_m_per_s,force_N,force_N\n1,2,3\n"),
             Contains("column force_N appears twice"));
  CHECK_THAT(error_of("velocity_m_per_s,,force_N\n1,2,3\n"),
             Contains("column 2: empty column name"));
  CHECK(one_line(missing));
}

TEST_CASE("bad rows can be skipped and counted") {
  CsvOptions options = bench_columns();
  options.skip_bad_rows = true;
  const CsvTable table = parse_csv_table(
      "velocity_m_per_s,force_N\n0.1,1\n0.2,oops\n0.3\n0.4,4\n0.5,nan\n", "bench.csv", options);
  CHECK(table.rows() == 2);
  CHECK(table.column("force_N") == std::vector<double>{1.0, 4.0});
  CHECK(table.line_numbers == std::vector<std::size_t>{2, 5});
  CHECK(table.skipped_rows == 3);
  CHECK_THAT(table.first_skip_reason, Contains("row 3, column force_N: \"oops\""));
  CHECK_THAT(error_of("velocity_m_per_s,force_N\nx,1\n", options),
             Contains("no valid data rows (1 skipped"));
}

TEST_CASE("columns outside the required ones can be left unparsed") {
  CsvOptions options = bench_columns();
  options.parse_other_columns = false;
  const CsvTable table =
      parse_csv_table("note,velocity_m_per_s,force_N\nrig 2,0.1,5\n,0.2,6\n", "bench.csv", options);
  CHECK(table.names == std::vector<std::string>{"velocity_m_per_s", "force_N"});
  CHECK(table.column("force_N") == std::vector<double>{5.0, 6.0});
  CHECK_THAT(error_of("note,velocity_m_per_s,force_N\nrig 2,0.1,5\n"),
             Contains("column note: \"rig 2\" is not a number"));
}

TEST_CASE("reading a file names it; a missing file is an InputError") {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hydroride_test_csv_table_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "bench.csv";
  std::ofstream(path) << "velocity_m_per_s,force_N\n0.1,1\n0.2,abc\n";
  CHECK_THROWS_WITH(read_csv_table(path, bench_columns()),
                    Contains(path.string() + ": row 3, column force_N: \"abc\" is not a number"));
  std::ofstream(path) << "velocity_m_per_s,force_N\n0.1,1\n";
  CHECK(read_csv_table(path, bench_columns()).rows() == 1);
  CHECK_THROWS_WITH(read_csv_table(dir / "absent.csv"), Contains("absent.csv: cannot open"));
  CHECK_THROWS_WITH(read_csv_table(dir), Contains("is a directory"));
  std::filesystem::remove_all(dir);
}
