// The references the manual is generated from: `hydroride metrics` names every metric
// key of core's lists with the unit its suffix says, and `hydroride params --format
// markdown` has one table row per parameter. (tests/docs_reference.sh holds the committed
// docs/reference/ pages equal to these outputs.)
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "cli_fixtures.hpp"
#include "hydroride/frame_loads.hpp"
#include "hydroride/metrics.hpp"
#include "hydroride/parameter_tables.hpp"

namespace {

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

}  // namespace

TEST_CASE("hydroride metrics lists every metric key once, with its unit") {
  const std::string text = fixtures::run_expecting("metrics", 0);
  for (const char* key : hydroride::kMetricKeys) {
    INFO(key);
    CHECK(occurrences(text, "  " + std::string(key)) == 1);
  }
  for (const char* key : hydroride::kFrameMetricKeys) {
    INFO(key);
    CHECK(occurrences(text, "  " + std::string(key)) == 1);
  }
  for (const char* suffix : hydroride::kPointMetricSuffixes) {
    INFO(suffix);
    CHECK(occurrences(text, "  <point>_" + std::string(suffix)) == 1);
  }
  // Units read from the suffix: each kind once at least, and a count or ratio as "-".
  CHECK_THAT(text, Catch::Contains("rms_heave_acc_mps2* ") && Catch::Contains("[m/s^2] RMS of the body's vertical"));
  CHECK_THAT(text, Catch::Contains("[rad/s^2] RMS of the body's pitch"));
  CHECK_THAT(text, Catch::Contains("[m/s^1.75] vibration dose value"));
  CHECK_THAT(text, Catch::Contains("[N m] RMS of the torsion"));
  CHECK_THAT(text, Catch::Contains("[1/(1000 km)] Miner damage of the frame's twist load"));
  CHECK_THAT(text, Catch::Contains("bumpstop_hits") && Catch::Contains("[-] entries into either bump stop"));
  // Exactly the metrics with a spectral form are starred: the 6 run keys and the 4 point keys.
  std::istringstream lines(text);
  int starred = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string key;
    if (line.rfind("  ", 0) == 0 && words >> key && key.back() == '*') ++starred;
  }
  CHECK(starred == 10);
}

TEST_CASE("hydroride params --format markdown has one row per parameter") {
  const std::string text = fixtures::run_expecting("params --format markdown", 0);
  std::size_t rows = 0;
  for (const auto& table : hydroride::parameter_reference_rows()) {
    rows += table.rows.size();
    CHECK_THAT(text, Catch::Contains("## `" + table.heading.substr(0, table.heading.find(" (")) + "`"));
  }
  CHECK(occurrences(text, "\n| `") == rows);
  CHECK_THAT(text, Catch::Contains("| `precharge_Pa` | Pa | 3600000 |"));
  // A bar inside a cell is escaped, or the choices would split the row.
  CHECK_THAT(text, Catch::Contains("hydropneumatic \\| linear"));
}
