// A double as the module's error lines give it: 17 significant digits, so the value a
// user reads back is the one that was refused.
#pragma once

#include <string>

#include "hydroride/studies/number_text.hpp"

namespace hydroride::python {

inline std::string number_text(double value) { return studies::number_text("%.17g", value); }

}  // namespace hydroride::python
