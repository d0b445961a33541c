// A design file (optimize's best.json: {"design": {"<key>": value, ...}}) read as study
// overrides, for every command that takes --design.
#pragma once

#include <string>
#include <vector>

namespace hydroride::app {

// "key=value" overrides, in the file's order, to apply before the command line's --set.
// Throws InputError naming the file (and the key) when it cannot be read.
std::vector<std::string> design_overrides(const std::string& file);

}  // namespace hydroride::app
