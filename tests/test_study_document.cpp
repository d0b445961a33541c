// StudyDocument and TableReader: includes, overrides, and one-line errors that name the
// file, the key, the value and what was expected.
#include <catch2/catch.hpp>

#include <filesystem>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/study_document.hpp"
#include "hydroride/studies/table_reader.hpp"
#include "cli_fixtures.hpp"
#include "scratch_dir.hpp"

using hydroride::InputError;
using hydroride::studies::StudyDocument;
using hydroride::studies::TableReader;

namespace {

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  static const auto dir = fixtures::scratch_dir("hydroride_test_study_document");
  return fixtures::write_text(dir, name, text);
}

}  // namespace

TEST_CASE("an included file is overridden by the including file and by --set") {
  write_file("base.toml", "[strut.front]\nprecharge_Pa = 3.6e6\nbore_m = 0.28\n");
  const auto top = write_file("top.toml",
                              "include = [\"base.toml\"]\n[strut.front]\nprecharge_Pa = 3.0e6\n");
  auto document = StudyDocument::from_file(top);
  TableReader front = TableReader::root(document).table("strut").table("front");
  CHECK(front.number("precharge_Pa") == 3.0e6);
  CHECK(front.number("bore_m") == 0.28);
  CHECK(document.origin("strut.front.bore_m").find("base.toml") != std::string::npos);

  document.apply_override("strut.front.precharge_Pa=3.1e6");
  TableReader again = TableReader::root(document).table("strut").table("front");
  CHECK(again.number("precharge_Pa") == 3.1e6);
  CHECK(document.origin("strut.front.precharge_Pa") == "--set");
}

TEST_CASE("errors name the file, the key, the value and the expectation") {
  const auto path = write_file("bad.toml", "[strut.front]\nbore_m = -0.2\nbroe_m = 1\n");
  auto document = StudyDocument::from_file(path);
  TableReader front = TableReader::root(document).table("strut").table("front");
  REQUIRE_THROWS_WITH(front.positive("bore_m"),
                      Catch::Contains("bad.toml") && Catch::Contains("strut.front.bore_m = -0.2") &&
                          Catch::Contains("must be > 0"));
  REQUIRE_THROWS_WITH(front.number("stroke_m"), Catch::Contains("strut.front.stroke_m: missing"));
  REQUIRE_THROWS_WITH(front.finish(), Catch::Contains("strut.front.broe_m") &&
                                          Catch::Contains("unknown key"));
}

TEST_CASE("a value of the wrong type and a bad choice are rejected") {
  auto document = StudyDocument::from_string("x = \"abc\"\nmode = \"fast\"\n", "t.toml");
  TableReader root = TableReader::root(document);
  REQUIRE_THROWS_WITH(root.number("x"), Catch::Contains("x = \"abc\": expected a number"));
  REQUIRE_THROWS_WITH(root.choice_or("mode", {"isothermal", "polytropic"}, "isothermal"),
                      Catch::Contains("expected one of: isothermal, polytropic"));
}

TEST_CASE("malformed TOML and include cycles are one-line errors") {
  REQUIRE_THROWS_WITH(StudyDocument::from_string("a = = 1", "broken.toml"),
                      Catch::StartsWith("broken.toml:1:"));
  write_file("loop_a.toml", "include = \"loop_b.toml\"\n");
  const auto b = write_file("loop_b.toml", "include = \"loop_a.toml\"\n");
  REQUIRE_THROWS_WITH(StudyDocument::from_file(b), Catch::Contains("include cycle"));
  REQUIRE_THROWS_AS(StudyDocument::from_file("/nonexistent/study.toml"), InputError);
}

TEST_CASE("a command-line override creates tables and reads bare words as strings") {
  auto document = StudyDocument::from_string("", "empty.toml");
  document.apply_override("controller.skyhook.c_sky_front_Nspm=2.5e5");
  document.apply_override("scenario.a.road_class=D");
  TableReader root = TableReader::root(document);
  CHECK(root.table("controller").table("skyhook").number("c_sky_front_Nspm") == 2.5e5);
  CHECK(root.table("scenario").table("a").string("road_class") == "D");
  REQUIRE_THROWS_AS(document.apply_override("novalue"), InputError);
}

TEST_CASE("the embedded reference truck parses") {
  auto document = StudyDocument::embedded_reference_truck();
  TableReader root = TableReader::root(document);
  CHECK(root.table("truck").number("wheelbase_m") == 5.9);
}
