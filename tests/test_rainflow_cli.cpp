// `hydroride rainflow` end to end on the worked example of ASTM E1049-85 (its load history
// as a CSV, its cycles as the standard lists them), and the validation of the fatigue keys
// of the shipped frame study (studies/pareto_ride_frame.toml): one line naming the key,
// exit code 2, before anything runs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_dir.hpp"
#include "sim_fixtures.hpp"

namespace {

const std::filesystem::path kDir = fixtures::scratch_dir("hydroride_test_rainflow_cli");

// The standard's example history (fig. 6 of E1049-85, section 5.4.4): 9 points, every
// one a peak or a valley.
const std::vector<double> kAstmHistory = {-2, 1, -3, 5, -1, 3, -4, 4, -2};

// Writes the history as a CSV with a time column (0.1 s apart) and an extra column the
// command must ignore; returns its path.
std::string write_history(const std::vector<double>& history) {
  std::filesystem::create_directories(kDir);
  const auto path = kDir / "history.csv";
  std::ofstream out(path);
  out << "time_s,load_kN,other\n";
  for (std::size_t k = 0; k < history.size(); ++k) out << 0.1 * k << "," << history[k] << ",7\n";
  return path.string();
}

std::vector<std::string> lines_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

long line_count(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

}  // namespace

TEST_CASE("rainflow counts the ASTM E1049-85 example history as the standard's cycle table") {
  const std::string csv = write_history(kAstmHistory);
  const auto out = kDir / "cycles";
  int code = -1;
  const std::string output = fixtures::run_command(
      "rainflow " + csv + " --column load_kN --wohler-exponent 3 --del-reference-cycles 1 --out " + out.string(), code);
  INFO(output);
  REQUIRE(code == 0);
  // The standard's counting (5.4.4, fig. 6c): A-B (3) and B-C (4) leave as half cycles
  // because they hold the starting point; E-F (-1 to 3) is the one whole cycle; then C-D
  // (8) a half; the residue D-G (9), G-H (8), H-I (6) halves. Closed cycles in the order
  // they close, then the residue's halves from its start. Summed per range it is the
  // standard's table: 9: 0.5, 8: 1.0, 6: 0.5, 4: 1.5, 3: 0.5.
  const std::vector<std::string> expected = {
      "range,mean,count", "3,-0.5,0.5", "4,-1,0.5", "4,1,1", "8,1,0.5", "9,0.5,0.5", "8,0,0.5", "6,1,0.5"};
  CHECK(lines_of(out / "load_kN_cycles.csv") == expected);
  // The printed DEL at m = 3, N_ref = 1: (sum n S^3)^(1/3), the sum worked by hand:
  // 0.5 (27 + 64 + 512 + 729 + 512 + 216) + 64 = 1094.
  CHECK_THAT(output, Catch::Contains("9 samples, 4 cycles (7 ranges)"));  // 6 halves and 1 whole
  const std::string printed = "DEL (m = 3, N_ref = 1 cycles): ";
  const auto at = output.find(printed);
  REQUIRE(at != std::string::npos);
  const double del = std::stod(output.substr(at + printed.size()));
  CHECK(del == Approx(std::cbrt(1094.0)).epsilon(1e-5));
  CHECK_THAT(output, Catch::Contains(" kN\n"));  // the column's unit
}

TEST_CASE("rainflow counts only the rows from --from-s, and bins the matrix when asked") {
  // The example history after a prefix the count must leave out (rows before 1 s).
  std::vector<double> history = {100, -100, 100, -100, 100, -100, 100, -100, 100, -100};
  history.insert(history.end(), kAstmHistory.begin(), kAstmHistory.end());
  const std::string csv = write_history(history);
  int code = -1;
  const auto cycles = kDir / "from";
  const std::string output =
      fixtures::run_command("rainflow " + csv + " --column load_kN --from-s 1.0 --out " + cycles.string(), code);
  INFO(output);
  REQUIRE(code == 0);
  CHECK(lines_of(cycles / "load_kN_cycles.csv").size() == 8);  // the header and the example's 7 ranges
  CHECK_THAT(output, Catch::Contains("9 samples, 4 cycles"));
  // 9 range bins over [0, 9] and 1 mean bin: bin r holds the ranges in [r, r + 1), the
  // top edge 9 in the last; the counts are the standard's table.
  const auto matrix = kDir / "matrix";
  fixtures::run_command("rainflow " + csv + " --column load_kN --from-s 1.0 --range-bins 9 --mean-bins 1 --out " +
                            matrix.string(),
                        code);
  REQUIRE(code == 0);
  const auto rows = lines_of(matrix / "load_kN_matrix.csv");
  REQUIRE(rows.size() == 10);
  std::vector<double> counts;
  for (std::size_t r = 1; r < rows.size(); ++r) counts.push_back(std::stod(rows[r].substr(rows[r].rfind(',') + 1)));
  CHECK(counts == std::vector<double>{0, 0, 0, 0.5, 1.5, 0, 0.5, 0, 1.5});  // [8, 9] holds 8 and 9
}

TEST_CASE("rainflow's bad options are one line naming the option, exit code 2") {
  const std::string csv = write_history(kAstmHistory);
  const std::string out = (kDir / "bad").string();
  struct Case {
    std::string arguments, named;
  };
  for (const Case& c : {Case{"--column load_kN --wohler-exponent 0", "--wohler-exponent"},
                        Case{"--column load_kN --wohler-exponent -3", "--wohler-exponent"},
                        Case{"--column load_kN --del-reference-cycles 0", "--del-reference-cycles"},
                        Case{"--column load_kN --del-reference-cycles-per-hour -1", "--del-reference-cycles-per-hour"},
                        Case{"--column no_such_column", "no_such_column"}}) {
    int code = -1;
    const std::string output = fixtures::run_command("rainflow " + csv + " " + c.arguments + " --out " + out, code);
    INFO(c.arguments << "\n" << output);
    CHECK(code == 2);
    CHECK_THAT(output, Catch::Contains(c.named));
    CHECK(line_count(output) == 1);
  }
}

namespace {

// The shipped frame study copied (with the scenarios file it includes) into the scratch
// directory, with `extra` appended: a [truck.fatigue] table of bad keys.
std::string frame_study_with(const std::string& extra) {
  std::filesystem::create_directories(kDir);
  const std::filesystem::path studies = std::filesystem::path(HYDRORIDE_SOURCE_DIR) / "studies";
  std::filesystem::copy_file(studies / "scenarios.toml", kDir / "scenarios.toml",
                             std::filesystem::copy_options::overwrite_existing);
  std::ifstream in(studies / "pareto_ride_frame.toml");
  std::stringstream text;
  text << in.rdbuf() << "\n" << extra;
  const auto path = kDir / "pareto_ride_frame.toml";
  std::ofstream(path) << text.str();
  return path.string();
}

}  // namespace

TEST_CASE("pareto_ride_frame.toml's bad fatigue keys stop the front at once: one line naming the key, exit 2") {
  struct Case {
    std::string table, key_named, why;
  };
  const std::vector<Case> cases = {
      {"[truck.fatigue]\nwohler_exponent = 0.0\n", "truck.fatigue.wohler_exponent = 0", "must be > 0"},
      {"[truck.fatigue.twist]\nwohler_exponent = -5.0\n", "truck.fatigue.twist.wohler_exponent = -5", "must be > 0"},
      {"[truck.fatigue]\nreference_cycles = 0.0\n", "truck.fatigue.reference_cycles = 0", "must be > 0"},
      {"[truck.fatigue]\ndel_reference_cycles_per_hour = -3600.0\n",
       "truck.fatigue.del_reference_cycles_per_hour = -3600", "must be > 0"},
      {"[truck.fatigue.strut_XX_force]\nwohler_exponent = 3.0\n", "truck.fatigue.strut_XX_force",
       "unknown force channel"},
  };
  for (const Case& c : cases) {
    const std::string study = frame_study_with(c.table);
    int code = -1;
    const std::string output =
        fixtures::run_command("pareto " + study + " --out " + (kDir / "front").string(), code);
    INFO(c.table << "\n" << output);
    CHECK(code == 2);
    CHECK_THAT(output, Catch::Contains(c.key_named) && Catch::Contains(c.why) &&
                           Catch::Contains("pareto_ride_frame.toml"));
    CHECK(line_count(output) == 1);
    CHECK_FALSE(std::filesystem::exists(kDir / "front" / "front.json"));
  }
  // The same keys through --set on the shipped file itself.
  struct Set {
    std::string set, key_named;
  };
  for (const Set& c : {Set{"truck.fatigue.wohler_exponent=0", "truck.fatigue.wohler_exponent = 0"},
                       Set{"truck.fatigue.reference_cycles=-1", "truck.fatigue.reference_cycles = -1"},
                       Set{"truck.fatigue.strut_XX_force.wohler_exponent=3", "truck.fatigue.strut_XX_force"}}) {
    const std::string& set = c.set;
    int code = -1;
    const std::string output = fixtures::run_command("pareto " + std::string(HYDRORIDE_SOURCE_DIR) +
                                                         "/studies/pareto_ride_frame.toml --out " +
                                                         (kDir / "front_set").string() + " --set " + set,
                                                     code);
    INFO(set << "\n" << output);
    CHECK(code == 2);
    CHECK_THAT(output, Catch::Contains(c.key_named));  // the source named is --set
    CHECK(line_count(output) == 1);
  }
}
