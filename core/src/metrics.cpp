#include "hydroride/metrics.hpp"

#include <stdexcept>

namespace hydroride {

const char* run_status_name(RunStatus status) {
  switch (status) {
    case RunStatus::ok: return "ok";
    case RunStatus::infeasible: return "infeasible";
    case RunStatus::diverged: return "diverged";
  }
  return "?";
}

double RunResult::metric(const std::string& key) const {
  for (const auto& [name, value] : metrics) {
    if (name == key) return value;
  }
  throw std::out_of_range("no metric '" + key + "' in the result");
}

}  // namespace hydroride
