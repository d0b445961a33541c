// The optimize library's version string: the project's (studies/version.hpp), so there
// is one number; the file also gives the library a translation unit of its own.
#include "hydroride/optimize/common/version.hpp"

#include "hydroride/studies/version.hpp"

namespace hydroride::optimize {

const char* version() { return studies::project_version(); }

}  // namespace hydroride::optimize
