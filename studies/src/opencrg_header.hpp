// The header of an OpenCRG file (docs/model.md 4.4): its blocks read into the values the
// data section needs. Private to the reader (opencrg_read.cpp).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hydroride/studies/opencrg_file.hpp"

namespace hydroride::studies::crg {

// What one data column holds, in the order of its `D:` line.
enum class ColumnKind { long_section, phi, slope, banking, other };
struct Column {
  ColumnKind kind = ColumnKind::other;
  int index = 0;       // `long section N`: N
  double v_m = 0.0;    // `long section at v = X`: X
  bool at_position = false;
};

struct Header {
  std::map<std::string, double> road;  // $ROAD_CRG, keys in upper case; the last one given wins
  std::optional<CrgFormat> format;
  std::vector<Column> columns;
  std::optional<double> virtual_u0_m, virtual_du_m;  // a `U:reference line u,m,U0,DU` line
  std::size_t data_offset = 0;  // the byte after the separator line
  int data_line = 0;            // the separator's line number
};

// Reads the blocks up to the separator line (the first `$$` line). Throws InputError
// "<name>:<line>: ..." for a header that is not an OpenCRG one.
Header read_header(const std::string& text, const std::string& name);

// The value of a $ROAD_CRG key, or `fallback`.
double road_value(const Header& header, const std::string& key, double fallback);

}  // namespace hydroride::studies::crg
