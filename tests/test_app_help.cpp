// `hydroride --help` lists each command in one line, as git and cargo do, and the
// paragraphs stay in `hydroride <command> --help`.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "cli_fixtures.hpp"

namespace {

// The lines of the help's subcommand list: those after "SUBCOMMANDS:" / "Subcommands:".
std::vector<std::string> command_lines(const std::string& help) {
  std::istringstream in(help);
  std::vector<std::string> lines;
  std::string line;
  bool listing = false;
  while (std::getline(in, line)) {
    if (line.find("ubcommands:") != std::string::npos || line.find("UBCOMMANDS:") != std::string::npos) {
      listing = true;
      continue;
    }
    if (listing && !line.empty()) lines.push_back(line);
  }
  return lines;
}

}  // namespace

TEST_CASE("hydroride --help gives every command one line") {
  const std::string help = fixtures::run_expecting("--help", 0);
  INFO(help);
  const auto lines = command_lines(help);
  const std::vector<std::string> commands = {"strut", "road", "simulate", "optimize", "pareto",
                                             "fit", "bench-data", "modes", "bench", "rainflow", "params", "metrics",
                                             "sensitivity", "uncertainty"};
  REQUIRE(lines.size() >= commands.size());
  for (const auto& command : commands) {
    INFO(command);
    int found = 0;
    for (const auto& line : lines) {
      std::istringstream words(line);
      std::string first;
      words >> first;
      if (first == command) ++found;
    }
    CHECK(found == 1);
  }
  for (const auto& line : lines) {
    INFO(line);
    CHECK(line.size() <= 100);
    CHECK(line.rfind("  ", 0) == 0);  // each line is a command: none is a wrapped continuation
    CHECK(line[2] != ' ');
  }
}

TEST_CASE("hydroride <command> --help keeps its paragraphs") {
  const std::string help = fixtures::run_expecting("optimize --help", 0);
  CHECK_THAT(help, Catch::Contains("[validation] seeds"));
  CHECK_THAT(help, Catch::Contains("--resume"));
}
