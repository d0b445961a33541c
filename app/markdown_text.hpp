// Text made safe for one cell of a Markdown table (the generated references of
// `hydroride params` and `hydroride metrics`): a `|` would end the cell, a `*` start
// emphasis and a `<` open an HTML tag.
#pragma once

#include <string>

namespace hydroride::app {

inline std::string markdown_cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|' || c == '*') out += '\\';
    if (c == '<') {
      out += "&lt;";
      continue;
    }
    out += c;
  }
  return out;
}

}  // namespace hydroride::app
