// The NLopt algorithms a design study may name, and what each can do. A simulation has
// no gradient, so only derivative-free algorithms with bound constraints are offered;
// whether one handles inequality constraints itself decides if AUGLAG must wrap it.
#pragma once

#include <optional>
#include <string>

#include <nlopt.hpp>

namespace hydroride::optimize {

struct AlgorithmInfo {
  nlopt::algorithm id = nlopt::GN_DIRECT_L;
  std::string name;                 // NLopt's name without the NLOPT_ prefix: "GN_DIRECT_L"
  bool global = false;              // a global search (GN_), else a local one (LN_)
  bool native_constraints = false;  // takes nonlinear inequality constraints itself
  bool needs_local = false;         // MLSL: runs a local optimiser from its samples
  bool repeatable = true;           // depends on the seed or the start, so several runs differ
  bool takes_population = false;    // set_population means something to it
};

// The algorithm of that name, or nullopt with `why` saying what is wrong with the name
// (NLopt has no such algorithm, or it needs gradients, or it is applied automatically).
std::optional<AlgorithmInfo> find_algorithm(const std::string& name, std::string& why);

// The names find_algorithm accepts, comma separated, for messages.
std::string supported_algorithm_names();

}  // namespace hydroride::optimize
