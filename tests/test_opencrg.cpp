// OpenCRG surfaces (docs/model.md 4.4): hand-made files in each of the four data formats
// read back to known heights (a NaN cell, interpolation between long sections, the
// banking and slope channels, a curved reference line), files written by the project
// read back exactly, and malformed files refused with one line naming the file.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hydroride/input_error.hpp"
#include "hydroride/road.hpp"
#include "hydroride/studies/opencrg_file.hpp"
#include "hydroride/studies/opencrg_road.hpp"
#include "scratch_dir.hpp"

using namespace hydroride;
using namespace hydroride::studies;
using Catch::Contains;

namespace {

const std::filesystem::path kDir = fixtures::scratch_dir("hydroride_test_opencrg");

std::string write_file(const std::string& name, const std::string& bytes) {
  std::filesystem::create_directories(kDir);
  const auto path = kDir / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

// The test grid: 4 cross sections from u = 10 m by 0.5 m, long sections at v = -1, 0, 1
// m, one NaN cell (row 1, v = 0). Every value is exact in float32.
const double kNaN = std::nan("");
const std::vector<std::vector<double>> kGrid = {
    {0.0, 0.25, 0.5}, {0.125, kNaN, 0.75}, {-0.5, 0.0, 1.0}, {1.5, -0.25, 2.0}};

const char* kIndexHeader = R"($CT
hand-made test surface
$
$ROAD_CRG
REFERENCE_LINE_START_U = 10.0   ! m
REFERENCE_LINE_INCREMENT = 0.5
LONG_SECTION_V_RIGHT = -1.0
LONG_SECTION_V_LEFT = 1.0
LONG_SECTION_V_INCREMENT = 1.0
$!**********
)";

// LRFI: 10-character fields, no blank needed between them, `*missing*` for NaN.
std::string lrfi_file() {
  return std::string(kIndexHeader) + "* a comment line\n$KD_Definition\n#:LRFI\nD:long section 1,m\n"
         "D:long section 2,m\nD:long section 3,m\n$\n" + std::string(80, '$') + "\n"
         " 0.0000000 0.2500000 0.5000000\n"
         " 0.1250000 *missing* 0.7500000\n"
         "-0.5000000 0.0000000 1.0000000\n"
         " 1.5000000-0.2500000 2.0000000\n";
}

// LDFI: position long sections in another order, a column hydroride does not use and a
// banking channel of zeros: 5 columns, so each row takes two records (4 fields, then 1).
std::string ldfi_file() {
  return R"($CT
$
$ROAD_CRG
REFERENCE_LINE_START_U = 10
REFERENCE_LINE_INCREMENT = 0.5
REFERENCE_LINE_END_U = 11.5
$
$KD_Definition
#:LDFI
D:long section at v = 1,m
D:friction,-
D:long section at v = -1,m
D:long section at v = 0.0,m
D:reference line banking,m/m
$
$$$$$$$$$$
)"
         "                 0.5                 0.8                   0                0.25\n"
         "                   0\n"
         "                0.75                 0.8               0.125           *missing*\n"
         "                   0\n"
         "  1.0000000000000000  0.8000000000000000 -0.5000000000000000  0.0000000000000000\n"
         "  0.0000000000000000\n"
         "                 2.0                 0.8                 1.5               -0.25\n"
         "                 0.0\n";
}

void put32(std::string& out, float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, 4);
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>(bits >> shift & 0xFF);
}
void put64(std::string& out, double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, 8);
  for (int shift = 56; shift >= 0; shift -= 8) out += static_cast<char>(bits >> shift & 0xFF);
}

// KRBI: the row count from END_U, the payload padded with NaN to 80 bytes.
std::string krbi_file(int rows_in_header = 4, int rows_of_data = 4) {
  char end_u[32];
  std::snprintf(end_u, sizeof end_u, "%g", 10.0 + 0.5 * (rows_in_header - 1));
  std::string text = std::string(kIndexHeader) + "$ROAD_CRG\nREFERENCE_LINE_END_U = " + end_u +
                     "\n$\n$KD_Definition\n#:KRBI\nD:long section 1,m\nD:long section 2,m\nD:long section 3,m\n$\n" +
                     std::string(72, '$') + "\n";
  std::size_t values = 0;
  for (int i = 0; i < rows_of_data; ++i)
    for (const double z : kGrid[i % 4]) put32(text, static_cast<float>(z)), ++values;
  for (; values % 20 != 0; ++values) put32(text, std::nanf(""));
  return text;
}

// KDBI: V_LEFT only, no END_U (the rows are the whole ones, less trailing all-NaN ones).
std::string kdbi_file() {
  std::string text = "$CT\n$\n$ROAD_CRG\nREFERENCE_LINE_START_U = 10\nREFERENCE_LINE_INCREMENT = 0.5\n"
                     "LONG_SECTION_V_LEFT = 1\nLONG_SECTION_V_INCREMENT = 1\n$\n$KD_DEFINITION\n#:KDBI\n"
                     "D:long section 1,m\nD:long section 2,m\nD:long section 3,m\n$\n$$$$$$$$\n";
  std::size_t values = 0;
  for (const auto& row : kGrid)
    for (const double z : row) put64(text, z), ++values;
  for (; values % 10 != 0; ++values) put64(text, std::nan(""));
  return text;
}

void check_test_grid(const CrgSurface& s) {
  REQUIRE(s.n_u == 4);
  CHECK(s.u_start_m == 10.0);
  CHECK(s.du_m == 0.5);
  CHECK(s.v_m == std::vector<double>{-1.0, 0.0, 1.0});
  CHECK(s.nan_cells == 1);
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      INFO("row " << i << " column " << j);
      if (std::isnan(kGrid[i][j])) CHECK(std::isnan(s.grid(i, j)));
      else CHECK(s.grid(i, j) == kGrid[i][j]);
    }
  // Between long sections: v = 0.5 halfway from 0 to 1; the NaN at (1, v = 0) takes the
  // height to its right (v = -1): 0.5 * 0.125 + 0.5 * 0.75.
  CHECK(crg_heights_along(s, 0.5) == std::vector<double>{0.375, 0.4375, 0.5, 0.875});
  // v = -0.25: a quarter of the way from 0 to -1.
  CHECK(crg_heights_along(s, -0.25) == std::vector<double>{0.1875, 0.125, -0.125, 0.1875});
  CHECK(crg_heights_along(s, 1.0) == std::vector<double>{0.5, 0.75, 1.0, 2.0});
}

}  // namespace

TEST_CASE("a hand-made LRFI file reads back to its heights") {
  const CrgSurface s = read_opencrg(write_file("lrfi.crg", lrfi_file()));
  CHECK(s.format == CrgFormat::lrfi);
  check_test_grid(s);
}

TEST_CASE("a hand-made LDFI file with position long sections in any order reads back") {
  const CrgSurface s = read_opencrg(write_file("ldfi.crg", ldfi_file()));
  CHECK(s.format == CrgFormat::ldfi);
  check_test_grid(s);
}

TEST_CASE("a hand-made KRBI file reads back, its rows counted from END_U") {
  const CrgSurface s = read_opencrg(write_file("krbi.crg", krbi_file()));
  CHECK(s.format == CrgFormat::krbi);
  check_test_grid(s);
}

TEST_CASE("a hand-made KDBI file reads back, its NaN padding dropped") {
  const CrgSurface s = read_opencrg(write_file("kdbi.crg", kdbi_file()));
  CHECK(s.format == CrgFormat::kdbi);
  check_test_grid(s);
}

TEST_CASE("CR LF line ends read as LF") {
  std::string text;
  for (const char c : lrfi_file()) {
    if (c == '\n') text += '\r';
    text += c;
  }
  check_test_grid(read_opencrg(write_file("crlf.crg", text)));
}

TEST_CASE("the banking and slope channels add to the heights") {
  // z = grid + zref(u) + b(u) v; zref from START_Z and the slope, row 0's slope unused.
  const std::string text = R"($CT
$
$ROAD_CRG
REFERENCE_LINE_INCREMENT = 2
REFERENCE_LINE_START_Z = 1.5
LONG_SECTION_V_RIGHT = -2
LONG_SECTION_V_INCREMENT = 4
$
$KD_Definition
#:LRFI
D:long section 1,m
D:long section 2,m
D:reference line slope,m/m
D:reference line banking,m/m
$
$$$$
       0.0       0.0  *unused*      0.01
       0.0       0.0      0.25     -0.02
       0.0       0.5     -0.50       0.0
)";
  const CrgSurface s = read_opencrg(write_file("channels.crg", text));
  CHECK(s.reference_z_m == std::vector<double>{1.5, 2.0, 1.0});
  // Left side (v = +2): 1.5 + 0.02, 2.0 - 0.04, 1.0 + 0.5; at v = 1 the grid is halfway.
  CHECK(crg_heights_along(s, 2.0) == std::vector<double>{1.5 + 0.01 * 2.0, 2.0 - 0.02 * 2.0, 0.5 + 1.0});
  CHECK(crg_heights_along(s, 1.0) == std::vector<double>{1.5 + 0.01, 2.0 - 0.02, 0.75 * 0.5 + 1.0});
}

TEST_CASE("a driving line off a curved reference line is shorter on the inside of the turn") {
  // A circular arc of radius 50 m: the heading grows by du / R per step. The line 2 m to
  // the left (inside a left turn) has the length u (1 - 2 / 50).
  std::string text = "$CT\n$\n$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 0.5\nLONG_SECTION_V_RIGHT = -3\n"
                     "LONG_SECTION_V_INCREMENT = 6\n$\n$KD_Definition\n#:LDFI\nD:reference line phi,rad\n"
                     "D:long section 1,m\nD:long section 2,m\n$\n$$$$\n";
  char row[128];
  for (int i = 0; i < 21; ++i) {
    std::snprintf(row, sizeof row, "%20s%20s%20s\n", i == 0 ? "*unused*" : std::to_string(0.01 * (i - 1)).c_str(),
                  "0.0", "0.0");
    text += row;
  }
  const CrgSurface s = read_opencrg(write_file("arc.crg", text));
  const std::vector<double> inside = crg_distance_along(s, 2.0), outside = crg_distance_along(s, -2.0);
  const std::vector<double> straight = crg_distance_along(s, 0.0);
  for (std::size_t i = 0; i < 21; ++i) {
    CHECK(straight[i] == 0.5 * static_cast<double>(i));
    CHECK(inside[i] == Approx(0.5 * static_cast<double>(i) * (1.0 - 2.0 / 50.0)).margin(1e-12));
    CHECK(outside[i] == Approx(0.5 * static_cast<double>(i) * (1.0 + 2.0 / 50.0)).margin(1e-12));
  }
  // A line 60 m inside the 50 m radius would run backwards.
  std::vector<double> heights = crg_heights_along(s, 0.0);
  CHECK(heights.size() == 21);
  CHECK_THROWS_WITH(crg_distance_along(s, 60.0), Contains("arc.crg") && Contains("turns tighter"));
  // A drive 2 m inside the turn: its road is 10 m (1 - 2 / 50) long.
  CrgDrive drive;
  drive.lateral_offset_m = 2.0;
  drive.track_m = 2.0;
  drive.start_u_m = 0.0;
  CHECK(crg_drive_road(s, drive, -1.0, 12.0, 0.5).surface_end_x_m == Approx(9.6).margin(1e-12));
}

TEST_CASE("a drive's road: the tracks half the track either side, x from the start, heights from the start's") {
  const CrgSurface s = read_opencrg(write_file("drive.crg", lrfi_file()));
  CrgDrive drive;
  drive.track_m = 1.0;
  drive.lateral_offset_m = -0.25;  // tracks at v = 0.25 (left) and -0.75 (right)
  drive.start_u_m = 10.5;
  const CrgRoad road = crg_drive_road(s, drive, -1.0, 3.0, 0.25);
  CHECK(road.surface_end_x_m == 1.0);
  REQUIRE(road.profile.z_left_m.size() == 13);
  // At x = 0 (u = 10.5): left 0.75 * 0.125 (NaN filled) + 0.25 * 0.75 = 0.28125; right
  // 0.25 * 0.125 + 0.75 * 0.125 = 0.125 (v = -0.75 between -1 and 0): datum 0.203125.
  const double datum = 0.203125;
  CHECK(road.profile.z_left_m[4] == 0.28125 - datum);
  CHECK(road.profile.z_right_m[4] == 0.125 - datum);
  // Before the surface (x = -1, u = 9.5): held at the first cross section (v = 0.25 is a
  // quarter of the way from 0 to 1).
  CHECK(road.profile.z_left_m[0] == (0.75 * 0.25 + 0.25 * 0.5) - datum);
  // Between cross sections: x = 0.25 is halfway from u = 10.5 to 11.
  const double left_at_11 = 0.75 * 0.0 + 0.25 * 1.0;
  CHECK(road.profile.z_left_m[5] == Approx(0.5 * (0.28125 + left_at_11) - datum).margin(1e-15));
  // Past the end (x = 1.5 > 1): held at the last.
  CHECK(road.profile.z_left_m[10] == (0.75 * -0.25 + 0.25 * 2.0) - datum);
  drive.lateral_offset_m = 0.75;  // the left track at v = 1.25, off the surface
  CHECK_THROWS_WITH(crg_drive_road(s, drive, -1.0, 3.0, 0.25), Contains("v = 1.25") && Contains("off the surface"));
}

TEST_CASE("a road written by the project reads back: KDBI bit for bit, LDFI to its printed digits") {
  Iso8608Params p;
  RoadProfile road = iso8608_harmonic(p, -12.3, 200.0, 0.05, 7);
  blend_in(road, 10.0);  // its first sample is -0 or +0
  for (const CrgFormat format : {CrgFormat::kdbi, CrgFormat::ldfi}) {
    const std::string file = (kDir / (std::string("written_") + crg_format_name(format) + ".crg")).string();
    write_opencrg(file, road, 5.3, format);
    const CrgSurface s = read_opencrg(file);
    CHECK(s.format == format);
    REQUIRE(s.n_u == road.z_left_m.size());
    CHECK(s.u_start_m == road.x_start_m);
    CHECK(s.du_m == road.dx_m);
    CHECK(s.v_m == std::vector<double>{-2.65, 2.65});
    const std::vector<double> left = crg_heights_along(s, 2.65), right = crg_heights_along(s, -2.65);
    if (format == CrgFormat::kdbi) {
      CHECK(std::memcmp(left.data(), road.z_left_m.data(), 8 * left.size()) == 0);
      CHECK(std::memcmp(right.data(), road.z_right_m.data(), 8 * right.size()) == 0);
      continue;
    }
    // Each height is exactly the number its 20-character field prints, and that keeps
    // 14 significant digits or more (a negative height below 1e-4 m has 14).
    double worst = 0.0;
    for (std::size_t i = 0; i < left.size(); ++i) {
      CHECK(left[i] == std::stod(crg_ldfi_field(road.z_left_m[i])));
      CHECK(right[i] == std::stod(crg_ldfi_field(road.z_right_m[i])));
      if (road.z_left_m[i] != 0.0) worst = std::max(worst, std::abs(left[i] / road.z_left_m[i] - 1.0));
    }
    CHECK(worst < 5e-14);
    CHECK(worst > 5e-16);  // the text does round: the comparison above is not vacuous
  }
}

TEST_CASE("the LDFI field keeps the shortest exact form when it fits") {
  CHECK(crg_ldfi_field(0.25) == "                0.25");
  CHECK(crg_ldfi_field(-1e-3) == "              -0.001");
  CHECK(crg_ldfi_field(0.1) == "                 0.1");
  CHECK(crg_ldfi_field(-0.0123456789012345678).size() == 20);
}

TEST_CASE("malformed OpenCRG files are refused with one line naming the file") {
  const std::string lrfi = lrfi_file(), ldfi = ldfi_file();
  std::string many_columns;  // with the file's 3, one more than a file may have
  for (int k = 0; k < 99998; ++k) many_columns += "D:unused,-\n";
  const auto edit = [](std::string text, const std::string& what, const std::string& by) {
    const auto at = text.find(what);
    REQUIRE(at != std::string::npos);
    return text.replace(at, what.size(), by);
  };
  struct Case {
    std::string name, text, expected;
  };
  const std::vector<Case> cases = {
      {"no_ct", edit(lrfi, "$CT", "$ROAD_CRG"), ":1: not an OpenCRG file"},
      {"unknown_format", edit(lrfi, "#:LRFI", "#:LRBX"), "unknown data format #:LRBX"},
      {"no_format", edit(lrfi, "#:LRFI\n", ""), "gives no data format"},
      {"unknown_block", edit(lrfi, "$KD_Definition", "$KD_DEFINITIONS"), "unknown block $KD_DEFINITIONS"},
      {"unclosed_block", edit(lrfi, "$!**********\n", ""), "$KD_DEFINITION inside the $ROAD_CRG block"},
      {"no_increment", edit(lrfi, "REFERENCE_LINE_INCREMENT = 0.5\n", ""), "no REFERENCE_LINE_INCREMENT"},
      {"nan_increment", edit(lrfi, "REFERENCE_LINE_INCREMENT = 0.5", "REFERENCE_LINE_INCREMENT = nan"),
       "REFERENCE_LINE_INCREMENT = 'nan': expected a finite number"},
      {"bad_v_left", edit(lrfi, "LONG_SECTION_V_LEFT = 1.0", "LONG_SECTION_V_LEFT = 1.5"),
       "LONG_SECTION_V_LEFT = 1.5"},
      {"no_v_border", edit(edit(lrfi, "LONG_SECTION_V_LEFT = 1.0\n", ""), "LONG_SECTION_V_RIGHT = -1.0\n", ""),
       "need LONG_SECTION_V_RIGHT or LONG_SECTION_V_LEFT"},
      {"section_index", edit(lrfi, "D:long section 3,m", "D:long section 4,m"), "'long section 4' with 3"},
      {"one_section", edit(edit(lrfi, "D:long section 2,m\n", "D:height,m\n"), "D:long section 3,m\n", "D:x2,m\n"),
       "1 long sections"},
      {"cut_header", lrfi.substr(0, lrfi.find("$$$$")), "cut file: the header ends"},
      {"short_record", lrfi.substr(0, lrfi.size() - 6) + "\n", ":22: 25 characters; this record holds 3 fields"},
      {"cut_ldfi_row", ldfi.substr(0, ldfi.size() - 21), "cut file: the last cross section has 1 of its 2 records"},
      {"ldfi_end_u", edit(ldfi, "REFERENCE_LINE_END_U = 11.5", "REFERENCE_LINE_END_U = 12"),
       "REFERENCE_LINE_END_U = 12, but the data hold 4 cross sections"},
      {"blank_field", edit(lrfi, "-0.5000000", "          "), "field 1: an empty field"},
      {"fortran_exponent", edit(lrfi, " 1.5000000", "  1.5000D0"), "has a D exponent"},
      {"not_a_number", edit(lrfi, " 1.5000000", " 1.5.0000-"), "'1.5.0000-' is not a number"},
      {"krbi_cut", krbi_file().substr(0, krbi_file().size() - 40),
       "cut file: 40 bytes of data; REFERENCE_LINE_END_U = 11.5 needs 4 cross sections"},
      {"krbi_counts", krbi_file(3, 4), "a number after the last cross section"},
      {"krbi_absurd", edit(krbi_file(), "REFERENCE_LINE_END_U = 11.5", "REFERENCE_LINE_END_U = 1e15"),
       "cut file: 80 bytes of data"},
      {"kdbi_torn", kdbi_file().substr(0, kdbi_file().size() - 3), "not 6 cross sections of 24 bytes"},
      {"file_reference", edit(lrfi, "$KD_Definition", "$ROAD_CRG_FILE\n  other.crg\n$\n$KD_Definition"),
       "$ROAD_CRG_FILE: a reference to another file is not supported"},
      {"mixed_sections", edit(ldfi, "D:long section at v = 0.0,m", "D:long section 2,m"), "mixes 'long section N'"},
      {"same_v", edit(ldfi, "D:long section at v = 0.0,m", "D:long section at v = 1.0000001,m"),
       "long sections at v = 1 and 1.0000001"},
      {"too_many_columns", edit(lrfi, "D:long section 3,m\n", "D:long section 3,m\n" + many_columns),
       ":100014: more than 100000 data columns"},
      {"nan_banking", edit(ldfi, "0000\n  0.0000000000000000\n", "0000\n           *missing*\n"),
       "cross section 3 (u = 11): the reference line's banking is missing"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const std::string file = write_file(c.name + ".crg", c.text);
    try {
      (void)read_opencrg(file);
      FAIL("no error");
    } catch (const InputError& error) {
      const std::string message = error.what();
      CHECK_THAT(message, Catch::StartsWith(file) && Contains(c.expected));
      CHECK(message.find('\n') == std::string::npos);
    }
  }
}
