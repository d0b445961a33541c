// What the report writers of the optimiser share (internal): formatting a number for
// people. Files are written whole through studies::AtomicFile (atomic_file.hpp).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace hydroride::optimize::detail {

// A number for a table, "-" for one that is not finite.
inline std::string fmt(double value, const char* format = "%.4g") {
  if (!std::isfinite(value)) return "-";
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace hydroride::optimize::detail
