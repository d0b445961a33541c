// A number as text by a printf format: how the studies, the fit and the commands put a
// number into a message, a label or a table cell. One definition, so that every file does
// not keep its own copy of these four lines.
#pragma once

#include <cstdio>
#include <string>

namespace hydroride::studies {

// `value` printed by `format` (one conversion of a double, e.g. "%.6g"); 63 characters at
// the most, far more than any such conversion of a finite or non-finite double needs.
inline std::string number_text(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace hydroride::studies
