// ASAM OpenCRG road surfaces (docs/model.md 4.4): the file read into a grid of heights
// over (u, v), and a road's two wheel tracks written as one.
//
// Coordinates: u is the distance along the file's reference line (m), v the lateral
// offset from it, positive to the left of the direction of travel (m). The grid holds a
// cross section (fixed u) per row and a long section (fixed v) per column.
//
// Reading takes the four data formats (text LRFI / LDFI, big-endian binary KRBI / KDBI),
// index and position long sections, the reference line's heading, slope and banking
// channels. Every malformed file (a bad header, an unknown format, a cut file, counts that
// do not match, a non-finite value where none may be) is an InputError of one line naming
// the file and, where it helps, the line or byte. Sizes are checked against the file's
// length before anything is allocated from them. Cost: one pass over the file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "hydroride/road.hpp"

namespace hydroride::studies {

// The data format of `#:XXXX`: Long (text) or Kernel (binary), Real (float32) or Double.
enum class CrgFormat { lrfi, ldfi, krbi, kdbi };
const char* crg_format_name(CrgFormat format);  // "LRFI", ...

// At most this many data columns (the largest sample file has 342).
inline constexpr std::size_t kMaxCrgColumns = 100000;

struct CrgSurface {
  std::string source;       // the file, for error lines
  CrgFormat format = CrgFormat::kdbi;
  double u_start_m = 0.0;   // u of the first cross section
  double du_m = 0.0;        // spacing of the cross sections
  std::size_t n_u = 0;      // cross sections (>= 2)
  std::vector<double> v_m;  // the long sections' offsets, increasing (>= 2)
  // Grid heights (m), cross section by cross section: z_m[i * v_m.size() + j]; NaN where
  // the file marks a cell missing. Float32 formats are widened exactly.
  std::vector<double> z_m;
  std::size_t nan_cells = 0;
  // Per cross section: the reference line's height (START_Z plus the integrated slope),
  // its banking dz/dv (m/m), and the heading of the segment that ends there (rad; the
  // first is REFERENCE_LINE_START_PHI).
  std::vector<double> reference_z_m;
  std::vector<double> banking;
  std::vector<double> heading_rad;

  double u_m(std::size_t i) const { return u_start_m + static_cast<double>(i) * du_m; }
  double u_end_m() const { return u_m(n_u - 1); }
  double grid(std::size_t i, std::size_t j) const { return z_m[i * v_m.size() + j]; }
};

// Reads an OpenCRG file. Throws InputError "<file>: ..." (with ":<line>" in the header
// and text data, "byte N" in binary data).
CrgSurface read_opencrg(const std::filesystem::path& file);

// Writes `profile`'s two tracks as an OpenCRG surface of two index long sections on a
// straight reference line along x: right track at v = -track/2, left at +track/2,
// u_i = x_start + i dx. KDBI (binary doubles) reads back bit for bit; LDFI (text, 20
// characters a field) holds each height in its shortest exact form when that fits a
// field, else to the most significant digits that fit (14 at least: a relative error
// below 5e-14). Only LDFI and KDBI are written.
// Through an AtomicFile; throws InputError naming the file when it cannot be written, or
// for a profile of fewer than 2 samples or a track width that is not > 0.
void write_opencrg(const std::filesystem::path& file, const RoadProfile& profile, double track_m,
                   CrgFormat format);

// The 20-character LDFI field of `value`, as write_opencrg prints it (right-aligned).
std::string crg_ldfi_field(double value);

}  // namespace hydroride::studies
