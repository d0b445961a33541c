// The table of derivative-free NLopt algorithms a study may name, with their traits.
#include "hydroride/optimize/common/algorithms.hpp"

#include <array>

namespace hydroride::optimize {

namespace {

struct Entry {
  const char* name;
  bool global, native_constraints, needs_local, repeatable, takes_population;
};

// The DIRECT variants without "_RAND" ignore both the seed and the start point, and
// MLSL_LDS takes only its first point from the start (its samples are a fixed Sobol
// sequence): a second run would repeat the first, so they are not repeatable.
constexpr std::array<Entry, 19> kAlgorithms = {{
    {"GN_DIRECT", true, false, false, false, false},
    {"GN_DIRECT_L", true, false, false, false, false},
    {"GN_DIRECT_L_RAND", true, false, false, true, false},
    {"GN_DIRECT_NOSCAL", true, false, false, false, false},
    {"GN_DIRECT_L_NOSCAL", true, false, false, false, false},
    {"GN_DIRECT_L_RAND_NOSCAL", true, false, false, true, false},
    {"GN_ORIG_DIRECT", true, true, false, false, false},
    {"GN_ORIG_DIRECT_L", true, true, false, false, false},
    {"GN_CRS2_LM", true, false, false, true, true},
    {"GN_ISRES", true, true, false, true, true},
    {"GN_ESCH", true, false, false, true, true},
    {"GN_MLSL", true, false, true, true, true},
    {"GN_MLSL_LDS", true, false, true, false, true},
    {"LN_BOBYQA", false, false, false, true, false},
    {"LN_COBYLA", false, true, false, true, false},
    {"LN_SBPLX", false, false, false, true, false},
    {"LN_NELDERMEAD", false, false, false, true, false},
    {"LN_PRAXIS", false, false, false, true, false},
    {"LN_NEWUOA_BOUND", false, false, false, true, false},
}};

}  // namespace

std::optional<AlgorithmInfo> find_algorithm(const std::string& name, std::string& why) {
  const int id = static_cast<int>(nlopt_algorithm_from_string(name.c_str()));
  if (id < 0 || id >= NLOPT_NUM_ALGORITHMS) {
    why = "NLopt has no algorithm of that name (supported here: " + supported_algorithm_names() + ")";
    return std::nullopt;
  }
  for (const auto& entry : kAlgorithms) {
    if (name != entry.name) continue;
    AlgorithmInfo info;
    info.id = static_cast<nlopt::algorithm>(id);
    info.name = entry.name;
    info.global = entry.global;
    info.native_constraints = entry.native_constraints;
    info.needs_local = entry.needs_local;
    info.repeatable = entry.repeatable;
    info.takes_population = entry.takes_population;
    return info;
  }
  if (name.find("AUGLAG") != std::string::npos)
    why = "AUGLAG is applied automatically to algorithms that cannot take the constraints";
  else if (name.size() > 2 && name[1] == 'D' && name[2] == '_')  // GD_..., LD_...
    why = "needs gradients, which a simulation does not give (supported here: " +
          supported_algorithm_names() + ")";
  else
    why = "not offered for design studies (supported here: " + supported_algorithm_names() + ")";
  return std::nullopt;
}

std::string supported_algorithm_names() {
  std::string names;
  for (const auto& entry : kAlgorithms) names += (names.empty() ? "" : ", ") + std::string(entry.name);
  return names;
}

}  // namespace hydroride::optimize
