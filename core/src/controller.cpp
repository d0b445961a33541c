#include "hydroride/controller.hpp"

#include <iterator>

namespace hydroride {

static_assert(std::size(kControlLawNames) == static_cast<std::size_t>(ControlLaw::clipped_lq) + 1,
              "a control law without a name in kControlLawNames");

const char* control_law_name(ControlLaw law) {
  const auto index = static_cast<std::size_t>(law);
  return index < std::size(kControlLawNames) ? kControlLawNames[index].data() : "?";
}

bool has_linear_form(ControlLaw law) {
  return law != ControlLaw::skyhook_onoff && law != ControlLaw::add && law != ControlLaw::sh_add;
}

bool parse_control_law(const std::string& name, ControlLaw& law) {
  for (std::size_t k = 0; k < std::size(kControlLawNames); ++k) {
    if (name == kControlLawNames[k]) {
      law = static_cast<ControlLaw>(k);
      return true;
    }
  }
  return false;
}

}  // namespace hydroride
