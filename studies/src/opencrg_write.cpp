// Writing a road's two wheel tracks as an OpenCRG file (see opencrg_file.hpp): a header
// every reader agrees on (the data format given, END_U given, both V borders given,
// numbers to 17 digits), then the rows in LDFI text or KDBI binary.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/opencrg_file.hpp"

namespace hydroride::studies {

namespace {

constexpr std::size_t kLdfiWidth = 20;

std::string header_number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string header(const RoadProfile& profile, double track_m, CrgFormat format) {
  const double half = 0.5 * track_m;
  std::string text = "$CT\n";
  text += "hydroride road: two wheel tracks on a straight reference line along x\n";
  text += "long section 1: right track (v = -track/2); long section 2: left track\n";
  text += "$\n$ROAD_CRG\n";
  text += "REFERENCE_LINE_START_U = " + header_number(profile.x_start_m) + "\n";
  text += "REFERENCE_LINE_END_U = " + header_number(profile.x_end_m()) + "\n";
  text += "REFERENCE_LINE_INCREMENT = " + header_number(profile.dx_m) + "\n";
  text += "LONG_SECTION_V_RIGHT = " + header_number(-half) + "\n";
  text += "LONG_SECTION_V_LEFT = " + header_number(half) + "\n";
  text += "LONG_SECTION_V_INCREMENT = " + header_number(track_m) + "\n";
  text += "$\n$KD_Definition\n#:" + std::string(crg_format_name(format)) + "\n";
  text += "D:long section 1,m\nD:long section 2,m\n$\n";
  text += std::string(72, '$') + "\n";
  return text;
}

void put_big_endian(std::string& out, double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, 8);
  for (int b = 7; b >= 0; --b) out += static_cast<char>((bits >> (8 * b)) & 0xFF);
}

}  // namespace

std::string crg_ldfi_field(double value) {
  char text[32];
  const auto shortest = std::to_chars(text, text + sizeof text, value);
  std::string s(text, shortest.ptr);
  // Otherwise the most significant digits that fit the field.
  for (int digits = 17; s.size() > kLdfiWidth && digits > 0; --digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    s = text;
  }
  return std::string(kLdfiWidth - s.size(), ' ') + s;
}

void write_opencrg(const std::filesystem::path& file, const RoadProfile& profile, double track_m, CrgFormat format) {
  const std::string name = file.string();
  if (format != CrgFormat::ldfi && format != CrgFormat::kdbi)
    throw InputError(name + ": hydroride writes OpenCRG as LDFI or KDBI, not " + crg_format_name(format));
  if (profile.z_left_m.size() < 2)
    throw InputError(name + ": a road of " + std::to_string(profile.z_left_m.size()) +
                     " samples; an OpenCRG surface needs at least 2");
  if (!(std::isfinite(track_m) && track_m > 0.0))
    throw InputError(name + ": track width " + header_number(track_m) + " m: must be > 0");
  AtomicFile out(file);
  std::string text = header(profile, track_m, format);
  const std::size_t n = profile.z_left_m.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (format == CrgFormat::kdbi) {
      put_big_endian(text, profile.z_right_m[i]);
      put_big_endian(text, profile.z_left_m[i]);
    } else {
      text += crg_ldfi_field(profile.z_right_m[i]) + crg_ldfi_field(profile.z_left_m[i]) + "\n";
    }
    if (text.size() >= (1u << 20)) {  // a long road: a megabyte at a time
      out.stream() << text;
      text.clear();
    }
  }
  // Binary data are padded with NaN to a whole number of 80-byte records.
  if (format == CrgFormat::kdbi)
    for (std::size_t k = 2 * n; k % 10 != 0; ++k) put_big_endian(text, std::nan(""));
  out.stream() << text;
  out.commit();
}

}  // namespace hydroride::studies
