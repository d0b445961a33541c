// The optimize library's version string, so the library always has a translation unit.
#include "hydroride/optimize/common/version.hpp"

namespace hydroride::optimize {

const char* version() { return "0.1.0"; }

}  // namespace hydroride::optimize
