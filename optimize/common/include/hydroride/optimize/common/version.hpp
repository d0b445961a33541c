// Version of hydroride::optimize.
#pragma once

namespace hydroride::optimize {

const char* version();

}  // namespace hydroride::optimize
