// read_text_file: every reader's file comes in whole and byte for byte (a CRLF and a
// NUL stay), and a path that is no readable file is one line naming it and the reason.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/text_file.hpp"
#include "scratch_dir.hpp"

using Catch::Equals;
using hydroride::InputError;
using hydroride::studies::read_text_file;

namespace {

namespace fs = std::filesystem;
const fs::path kDir = fixtures::scratch_dir("hydroride_test_text_file");

}  // namespace

TEST_CASE("a file is read whole, byte for byte") {
  fs::create_directories(kDir);
  const std::string bytes = std::string("x_m,z_m\r\n0,1\r\n") + '\0' + "tail without newline";
  std::ofstream(kDir / "table.csv", std::ios::binary) << bytes;
  CHECK(read_text_file(kDir / "table.csv") == bytes);
  std::ofstream(kDir / "empty.csv", std::ios::binary).flush();
  CHECK(read_text_file(kDir / "empty.csv").empty());
}

TEST_CASE("a directory or a missing file is one line naming it") {
  fs::create_directories(kDir / "folder");
  const std::string folder = (kDir / "folder").string();
  CHECK_THROWS_AS(read_text_file(folder, "a CSV file"), InputError);
  CHECK_THROWS_WITH(read_text_file(folder, "a CSV file"), Equals(folder + ": is a directory, expected a CSV file"));
  const std::string missing = (kDir / "missing.toml").string();
  CHECK_THROWS_AS(read_text_file(missing), InputError);
  CHECK_THROWS_WITH(read_text_file(missing), Equals(missing + ": cannot open the file"));
}
