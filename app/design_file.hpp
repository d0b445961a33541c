// A design file (optimize's best.json: {"design": {"<key>": value, ...}, "controller":
// "<name>"}) read as study overrides, for every command that takes --design.
#pragma once

#include <string>
#include <vector>

namespace hydroride::app {

struct DesignFile {
  std::vector<std::string> overrides;  // "key=value", in the file's order
  std::string controller;              // the designed controller; empty when the file names none
  bool hardware = false;               // it sets a value outside controller.* (struts, truck)
};

// Throws InputError naming the file (and the key) when it cannot be read.
DesignFile read_design_file(const std::string& file);
// The overrides alone, to apply before the command line's --set.
std::vector<std::string> design_overrides(const std::string& file);

}  // namespace hydroride::app
