#include "hydroride/controller.hpp"

#include <array>
#include <utility>

namespace hydroride {

namespace {
constexpr std::array<std::pair<ControlLaw, const char*>, 7> kLawNames{{
    {ControlLaw::passive, "passive"},
    {ControlLaw::skyhook, "skyhook"},
    {ControlLaw::skyhook_onoff, "skyhook_onoff"},
    {ControlLaw::groundhook, "groundhook"},
    {ControlLaw::hybrid, "hybrid"},
    {ControlLaw::modal_skyhook, "modal_skyhook"},
    {ControlLaw::compensated_skyhook, "compensated_skyhook"},
}};
}  // namespace

const char* control_law_name(ControlLaw law) {
  for (const auto& [value, name] : kLawNames) {
    if (value == law) return name;
  }
  return "?";
}

bool parse_control_law(const std::string& name, ControlLaw& law) {
  for (const auto& [value, law_name] : kLawNames) {
    if (name == law_name) {
      law = value;
      return true;
    }
  }
  return false;
}

}  // namespace hydroride
