// What the generated references (`hydroride params`, `hydroride metrics`) share: text
// made safe for one cell of a Markdown table (a `|` would end the cell, a `*` start
// emphasis and a `<` open an HTML tag), and the --format option that prints either the
// text for a terminal or the Markdown page of docs/reference/.
#pragma once

#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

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

// --format text|markdown on `command`, which then prints `text()` or `markdown()`; `page`
// names the file of docs/reference/ that a test holds equal to the Markdown.
inline void add_reference_format(CLI::App* command, const std::string& page, std::string (*text)(),
                                 std::string (*markdown)()) {
  auto format = std::make_shared<std::string>("text");
  command->add_option("--format", *format, "text or markdown (docs/reference/" + page + ")")
      ->check(CLI::IsMember({"text", "markdown"}))
      ->capture_default_str();
  command->callback([format, text, markdown] { std::cout << (*format == "markdown" ? markdown() : text()); });
}

}  // namespace hydroride::app
