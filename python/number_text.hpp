// A double as the module's error lines give it: 17 significant digits, so the value a
// user reads back is the one that was refused.
#pragma once

#include <cstdio>
#include <string>

namespace hydroride::python {

inline std::string number_text(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace hydroride::python
