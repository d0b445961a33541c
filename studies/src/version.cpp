// The build's version and commit, from the header CMake generates at configure time.
#include "hydroride/studies/version.hpp"

#include "hydroride_build_version.hpp"

namespace hydroride::studies {

const char* project_version() { return HYDRORIDE_PROJECT_VERSION; }
const char* build_commit() { return HYDRORIDE_BUILD_COMMIT; }

}  // namespace hydroride::studies
