// What the report writers of the optimiser share (internal): opening an output file and
// formatting a number for people.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "hydroride/input_error.hpp"

namespace hydroride::optimize::detail {

// Creates the parent directories; throws InputError naming the file when it cannot write.
inline std::ofstream open_output(const std::filesystem::path& file) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot write the file");
  return out;
}

// A number for a table, "-" for one that is not finite.
inline std::string fmt(double value, const char* format = "%.4g") {
  if (!std::isfinite(value)) return "-";
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace hydroride::optimize::detail
