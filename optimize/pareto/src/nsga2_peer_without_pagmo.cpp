// The NSGA-II peer in a build without pagmo2 (HYDRORIDE_WITH_PAGMO off or pagmo not
// found): it says so instead of running.
#include <stdexcept>

#include "hydroride/optimize/pareto/nsga2_peer.hpp"

namespace hydroride::optimize {

bool nsga2_available() { return false; }

Nsga2Result run_nsga2(const Nsga2Settings&, int, int, const BatchObjectives&) {
  throw std::runtime_error(
      "nsga2: this build of hydroride has no pagmo2, so the NSGA-II peer is unavailable; install pagmo2 "
      "(Debian: libpagmo-dev) and configure with -DHYDRORIDE_WITH_PAGMO=ON");
}

}  // namespace hydroride::optimize
