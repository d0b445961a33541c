#include "design_file.hpp"

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "hydroride/input_error.hpp"

namespace hydroride::app {

DesignFile read_design_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open the design file");
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw InputError(file + ": not valid JSON");
  }
  if (!json.is_object() || !json.contains("design") || !json["design"].is_object())
    throw InputError(file + ": expected an object with a \"design\" object of key: value pairs");
  DesignFile design;
  if (json.contains("controller")) {
    if (!json["controller"].is_string()) throw InputError(file + ": controller: expected a controller's name");
    design.controller = json["controller"].get<std::string>();
  }
  for (const auto& [key, value] : json["design"].items()) {
    if (!value.is_number())
      throw InputError(file + ": design." + key + " = " + value.dump() + ": expected a number");
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", value.get<double>());
    design.overrides.push_back(key + "=" + text);
    design.hardware = design.hardware || key.rfind("controller.", 0) != 0;
  }
  return design;
}

std::vector<std::string> design_overrides(const std::string& file) { return read_design_file(file).overrides; }

}  // namespace hydroride::app
