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

std::vector<Candidate> design_candidates(studies::Study& study, const std::string& study_file,
                                         const std::string& design_file, const std::vector<std::string>& overrides) {
  std::vector<Candidate> candidates;
  if (design_file.empty()) {
    for (const auto& controller : study.controllers) candidates.push_back({study.truck, controller});
    return candidates;
  }
  const DesignFile design = read_design_file(design_file);
  if (design.controller.empty())
    throw InputError(design_file + ": expected a \"controller\" naming the designed controller (as optimize's "
                     "best.json has)");
  std::vector<std::string> designed_overrides = design.overrides;
  designed_overrides.insert(designed_overrides.end(), overrides.begin(), overrides.end());
  const studies::Study designed = studies::load_study(study_file, designed_overrides);
  const ControllerParams* designed_controller = nullptr;
  for (const auto& c : designed.controllers) {
    if (c.name == design.controller) designed_controller = &c;
  }
  if (!designed_controller)
    throw InputError(design_file + ": controller = \"" + design.controller + "\": the study " + study_file +
                     " runs no controller of that name");
  for (const auto& controller : study.controllers) {
    if (controller.name == design.controller) {
      candidates.push_back({designed.truck, *designed_controller});
    } else {
      candidates.push_back({study.truck, controller});
    }
  }
  if (const ControllerParams* passive = studies::passive_controller(study); passive && design.hardware) {
    ControllerParams failsafe = *passive;
    failsafe.name = design.controller + "_failsafe";
    candidates.push_back({designed.truck, failsafe});
    study.controllers.push_back(failsafe);
  }
  return candidates;
}

}  // namespace hydroride::app
