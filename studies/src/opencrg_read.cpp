// Reading an OpenCRG file (see opencrg_file.hpp): the header's blocks (opencrg_header.cpp),
// then the grid's geometry, the data rows in one of the four formats, and the reference
// line's channels.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/number_text.hpp"
#include "hydroride/studies/opencrg_file.hpp"
#include "hydroride/studies/text_file.hpp"
#include "opencrg_header.hpp"

namespace hydroride::studies {

namespace {

using crg::Column;
using crg::ColumnKind;
using crg::Header;

std::string text_of(double value) { return number_text("%.17g", value); }

// u0 and du: REFERENCE_LINE_INCREMENT is mandatory (the libraries' fallback, 0.01 m, is
// not the spec's); a virtual U: channel must agree with the header where both give one.
void read_u_grid(const Header& header, CrgSurface& s) {
  const std::string& name = s.source;
  s.u_start_m = crg::road_value(header, "REFERENCE_LINE_START_U", header.virtual_u0_m.value_or(0.0));
  const double du = crg::road_value(header, "REFERENCE_LINE_INCREMENT", header.virtual_du_m.value_or(NAN));
  if (std::isnan(du)) throw InputError(name + ": $ROAD_CRG gives no REFERENCE_LINE_INCREMENT (the spacing of u)");
  if (!(du > 0.0)) throw InputError(name + ": REFERENCE_LINE_INCREMENT = " + text_of(du) + ": must be > 0");
  s.du_m = du;
  // The U: line is printed to 3 decimals by some writers: half a unit of the last is the tolerance.
  if (header.virtual_u0_m && std::abs(*header.virtual_u0_m - s.u_start_m) > 5e-4)
    throw InputError(name + ": U:reference line u starts at " + text_of(*header.virtual_u0_m) +
                     ", REFERENCE_LINE_START_U = " + text_of(s.u_start_m) + " (they must agree)");
  if (header.virtual_du_m && std::abs(*header.virtual_du_m - s.du_m) > 5e-4)
    throw InputError(name + ": U:reference line u has the increment " + text_of(*header.virtual_du_m) +
                     ", REFERENCE_LINE_INCREMENT = " + text_of(s.du_m) + " (they must agree)");
}

// The offsets of the long sections and, per data column, the index of its long section
// in the sorted v_m (or -1 for another column).
std::vector<long> read_v_grid(const Header& header, CrgSurface& s) {
  const std::string& name = s.source;
  std::vector<std::pair<double, std::size_t>> sections;  // (v, column)
  bool by_index = false, by_position = false;
  for (std::size_t c = 0; c < header.columns.size(); ++c) {
    const Column& column = header.columns[c];
    if (column.kind != ColumnKind::long_section) continue;
    (column.at_position ? by_position : by_index) = true;
    sections.emplace_back(column.v_m, c);
  }
  if (by_index && by_position)
    throw InputError(name + ": $KD_Definition mixes 'long section N' and 'long section at v = X' columns");
  const std::size_t n = sections.size();
  if (n < 2) throw InputError(name + ": " + std::to_string(n) + " long sections; a surface needs at least 2");
  if (by_index) {
    std::vector<bool> seen(n, false);
    for (auto& [v, c] : sections) {
      const auto index = static_cast<std::size_t>(header.columns[c].index);
      if (index > n || seen[index - 1])
        throw InputError(name + ": 'long section " + std::to_string(index) + "' with " + std::to_string(n) +
                         " long sections (expected each of 1.." + std::to_string(n) + " once)");
      seen[index - 1] = true;
    }
    const double dv = crg::road_value(header, "LONG_SECTION_V_INCREMENT", 0.01);
    if (!(dv > 0.0)) throw InputError(name + ": LONG_SECTION_V_INCREMENT = " + text_of(dv) + ": must be > 0");
    const double span = static_cast<double>(n - 1) * dv;
    const double right = crg::road_value(header, "LONG_SECTION_V_RIGHT", NAN);
    const double left = crg::road_value(header, "LONG_SECTION_V_LEFT", NAN);
    if (std::isnan(right) && std::isnan(left))
      throw InputError(name + ": index long sections need LONG_SECTION_V_RIGHT or LONG_SECTION_V_LEFT "
                              "(the libraries' defaults differ)");
    const double v_right = std::isnan(right) ? left - span : right;
    if (!std::isnan(left) && std::abs(v_right + span - left) > 1e-6)
      throw InputError(name + ": LONG_SECTION_V_LEFT = " + text_of(left) + ", but V_RIGHT + (" +
                       std::to_string(n - 1) + " x V_INCREMENT) = " + text_of(v_right + span));
    for (auto& [v, c] : sections) v = v_right + static_cast<double>(header.columns[c].index - 1) * dv;
  }
  std::sort(sections.begin(), sections.end());
  std::vector<long> slot(header.columns.size(), -1);
  for (std::size_t j = 0; j < n; ++j) {
    if (j > 0 && !(sections[j].first - sections[j - 1].first >= 1e-6))
      throw InputError(name + ": long sections at v = " + text_of(sections[j - 1].first) + " and " +
                       text_of(sections[j].first) + " m (they must differ by at least 1e-6 m)");
    s.v_m.push_back(sections[j].first);
    slot[sections[j].second] = static_cast<long>(j);
  }
  return slot;
}

// One field of a text row: a number, NaN for a placeholder (any character but digits,
// signs, points, exponents and blanks, such as `*missing*`), refused when blank (0 to one
// library, missing to another) or with a Fortran D exponent (both misread it).
double text_field(std::string_view field, const std::string& where) {
  bool blank = true, placeholder = false, fortran = false;
  for (const char c : field) {
    if (c == ' ' || c == '\t') continue;
    blank = false;
    if (c == 'd' || c == 'D') fortran = true;
    else if (!(std::isdigit(static_cast<unsigned char>(c)) || std::strchr("+-.eE", c))) placeholder = true;
  }
  if (placeholder) return NAN;
  if (blank) throw InputError(where + ": an empty field (write a number, or *missing* for a missing height)");
  if (fortran) throw InputError(where + ": '" + std::string(field) + "' has a D exponent (write E)");
  std::size_t a = field.find_first_not_of(" \t"), b = field.find_last_not_of(" \t");
  const std::string s(field.substr(a, b - a + 1));
  char* end = nullptr;
  const double value = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) throw InputError(where + ": '" + s + "' is not a number");
  if (!std::isfinite(value)) throw InputError(where + ": '" + s + "' is out of range");
  return value;
}

// LRFI / LDFI: a row of nc values takes ceil(nc / k) records of k fields of w characters.
std::vector<double> text_rows(const std::string& text, const Header& header, const CrgSurface& s, std::size_t nc) {
  const bool real = s.format == CrgFormat::lrfi;
  const std::size_t width = real ? 10 : 20, per_record = real ? 8 : 4;
  const std::size_t records = (nc + per_record - 1) / per_record;
  std::vector<std::string_view> lines;
  for (std::size_t pos = header.data_offset; pos < text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = std::string_view(text).substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    pos = end + 1;
  }
  while (!lines.empty() && lines.back().find_first_not_of(" \t") == std::string_view::npos) lines.pop_back();
  const int first_line = header.data_line + 1;
  if (lines.size() % records != 0)
    throw InputError(s.source + ":" + std::to_string(first_line + static_cast<int>(lines.size()) - 1) +
                     ": cut file: the last cross section has " + std::to_string(lines.size() % records) + " of its " +
                     std::to_string(records) + " records (" + std::to_string(nc) + " values)");
  std::vector<double> values;
  values.reserve(lines.size() / records * nc);
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const std::size_t fields = std::min(per_record, nc - (l % records) * per_record);
    const std::string where = s.source + ":" + std::to_string(first_line + static_cast<int>(l));
    const std::string_view line = lines[l];
    if (line.size() < fields * width || line.find_first_not_of(" \t", fields * width) != std::string_view::npos)
      throw InputError(where + ": " + std::to_string(line.size()) + " characters; this record holds " +
                       std::to_string(fields) + " fields of " + std::to_string(width) + " characters" +
                       (line.size() < fields * width ? " (a cut or wrongly counted row)" : " and nothing after them"));
    for (std::size_t f = 0; f < fields; ++f)
      values.push_back(text_field(line.substr(f * width, width),
                                  where + " field " + std::to_string(f + 1)));
  }
  return values;
}

double big_endian(const unsigned char* p, bool real) {
  std::uint64_t bits = 0;
  for (int b = 0; b < (real ? 4 : 8); ++b) bits = bits << 8 | p[b];
  if (real) {
    float f;
    const auto b32 = static_cast<std::uint32_t>(bits);
    std::memcpy(&f, &b32, 4);
    return f;
  }
  double d;
  std::memcpy(&d, &bits, 8);
  return d;
}

// KRBI / KDBI: rows of big-endian floats, then NaN padding to a multiple of 80 bytes. The
// row count comes from REFERENCE_LINE_END_U when given (the C library's rule), else from
// the whole rows, less any trailing rows that are all NaN.
std::vector<double> binary_rows(const std::string& text, const Header& header, const CrgSurface& s, std::size_t nc) {
  const bool real = s.format == CrgFormat::krbi;
  const std::size_t size = real ? 4 : 8, row_bytes = nc * size;
  const std::size_t payload = text.size() - header.data_offset;
  const auto* data = reinterpret_cast<const unsigned char*>(text.data() + header.data_offset);
  std::size_t rows = payload / row_bytes;
  const double end_u = crg::road_value(header, "REFERENCE_LINE_END_U", NAN);
  if (!std::isnan(end_u)) {
    const double counted = std::floor((end_u - s.u_start_m) / s.du_m + 0.5) + 1.0;
    if (!(counted >= 2.0))
      throw InputError(s.source + ": REFERENCE_LINE_END_U = " + text_of(end_u) + " gives fewer than 2 cross sections");
    if (counted > static_cast<double>(rows))
      throw InputError(s.source + ": cut file: " + std::to_string(payload) + " bytes of data; REFERENCE_LINE_END_U = " +
                       text_of(end_u) + " needs " + text_of(counted) + " cross sections of " +
                       std::to_string(row_bytes) + " bytes");
    rows = static_cast<std::size_t>(counted);
  }
  const std::size_t used = rows * row_bytes;
  if ((payload - used) % size != 0 || (!std::isnan(end_u) && payload - used >= 80))
    throw InputError(s.source + ": " + std::to_string(payload) + " bytes of data: not " + std::to_string(rows) +
                     " cross sections of " + std::to_string(row_bytes) +
                     " bytes and NaN padding (a cut file or wrong counts)");
  for (std::size_t at = used; at < payload; at += size)
    if (!std::isnan(big_endian(data + at, real)))
      throw InputError(s.source + ": byte " + std::to_string(header.data_offset + at) +
                       ": a number after the last cross section (the padding must be NaN: a cut file or wrong counts)");
  std::vector<double> values(rows * nc);
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = big_endian(data + k * size, real);
  if (std::isnan(end_u))
    while (rows > 0 && std::all_of(values.end() - nc, values.end(), [](double v) { return std::isnan(v); })) {
      values.resize(values.size() - nc);
      --rows;
    }
  return values;
}

// The grid and the reference line's channels from the data rows; the channels must be
// finite where they are used (phi and slope from the second row on, banking everywhere).
void fill_surface(const std::vector<double>& values, const Header& header, const std::vector<long>& slot,
                  std::size_t nc, CrgSurface& s) {
  s.n_u = values.size() / nc;
  if (s.n_u < 2)
    throw InputError(s.source + ": " + std::to_string(s.n_u) + " cross sections; a surface needs at least 2");
  const std::size_t nv = s.v_m.size();
  s.z_m.assign(s.n_u * nv, 0.0);
  const double start_z = crg::road_value(header, "REFERENCE_LINE_START_Z", 0.0);
  const double start_s = crg::road_value(header, "REFERENCE_LINE_START_S", 0.0);
  s.reference_z_m.assign(s.n_u, start_z);
  s.banking.assign(s.n_u, crg::road_value(header, "REFERENCE_LINE_START_B", 0.0));
  s.heading_rad.assign(s.n_u, crg::road_value(header, "REFERENCE_LINE_START_PHI", 0.0));
  bool slope_channel = false;
  for (std::size_t i = 0; i < s.n_u; ++i) {
    for (std::size_t c = 0; c < nc; ++c) {
      const double value = values[i * nc + c];
      const ColumnKind kind = header.columns[c].kind;
      if (kind == ColumnKind::long_section) {
        s.z_m[i * nv + static_cast<std::size_t>(slot[c])] = value;
        s.nan_cells += std::isnan(value) ? 1 : 0;
        continue;
      }
      if (kind == ColumnKind::other || (i == 0 && kind != ColumnKind::banking)) continue;
      if (!std::isfinite(value))
        throw InputError(s.source + ": cross section " + std::to_string(i + 1) + " (u = " + text_of(s.u_m(i)) +
                         "): the reference line's " +
                         (kind == ColumnKind::phi ? "phi" : kind == ColumnKind::slope ? "slope" : "banking") +
                         " is missing (only heights may be)");
      if (kind == ColumnKind::phi) s.heading_rad[i] = value;
      if (kind == ColumnKind::banking) s.banking[i] = value;
      if (kind == ColumnKind::slope) {
        slope_channel = true;
        s.reference_z_m[i] = s.reference_z_m[i - 1] + s.du_m * value;
      }
    }
    if (!slope_channel) s.reference_z_m[i] = start_z + start_s * (s.u_m(i) - s.u_start_m);
  }
}

}  // namespace

const char* crg_format_name(CrgFormat format) {
  switch (format) {
    case CrgFormat::lrfi: return "LRFI";
    case CrgFormat::ldfi: return "LDFI";
    case CrgFormat::krbi: return "KRBI";
    case CrgFormat::kdbi: return "KDBI";
  }
  return "?";
}

CrgSurface read_opencrg(const std::filesystem::path& file) {
  CrgSurface s;
  s.source = file.string();
  const std::string text = read_text_file(file, "an OpenCRG file");
  const Header header = crg::read_header(text, s.source);
  if (!header.format)
    throw InputError(s.source + ": $KD_Definition gives no data format (#:LRFI, #:LDFI, #:KRBI or #:KDBI)");
  s.format = *header.format;
  read_u_grid(header, s);
  const std::vector<long> slot = read_v_grid(header, s);
  const std::size_t nc = header.columns.size();
  const bool text_format = s.format == CrgFormat::lrfi || s.format == CrgFormat::ldfi;
  const std::vector<double> values = text_format ? text_rows(text, header, s, nc) : binary_rows(text, header, s, nc);
  fill_surface(values, header, slot, nc, s);
  const double end_u = crg::road_value(header, "REFERENCE_LINE_END_U", NAN);
  if (text_format && !std::isnan(end_u) && std::abs(end_u - s.u_end_m()) > 1e-3 * s.du_m)
    throw InputError(s.source + ": REFERENCE_LINE_END_U = " + text_of(end_u) + ", but the data hold " +
                     std::to_string(s.n_u) + " cross sections, to u = " + text_of(s.u_end_m()) +
                     " (a cut file or wrong counts)");
  return s;
}

}  // namespace hydroride::studies
