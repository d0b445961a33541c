// What a Pareto study asks for: the [pareto] section of a study file, with the
// [design.<name>] variables and [[constraint]] limits exactly as `optimize` reads them
// (optimize_spec.hpp). Read and checked here, once; every error names the file, the key,
// the value and what was expected.
//
// Every key of [pareto], [[pareto.objective]] and the methods' tables ([pareto.screen],
// .weighted, .epsilon, .chebyshev, .ends, .local, .peer), with its default, bounds and an
// example, is documented in docs/study-files.md. The subproblems' algorithms are NLopt's
// local derivative-free ones (LN_...); they see the constraints and the epsilon bounds as
// penalties (pareto_method.hpp). The peer's generations are chosen so that it evaluates
// at least `budget` times as many points as the method did (1: the comparison is at
// equal budget; 2: the method at half the peer's).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/optimize/pareto/pareto_method.hpp"

namespace hydroride::optimize {

enum class Combine { sum, rms };

struct ParetoObjective {
  std::string name;     // [A-Za-z0-9_]+; the column obj_<name>
  Objective objective;  // terms and reference, as optimize's
  Combine combine = Combine::sum;
  std::string label;    // axis label for people: "ride: iso2631_wk_rms_mps2 / passive"
};

struct PeerSettings {
  bool enabled = true;
  std::string algorithm = "nsga2";
  int population = 32;
  std::uint64_t seed = 1;
  double budget = 1.0;  // the peer's evaluations over the method's, in [1, 100]
};

struct ParetoSpec {
  OptimizeSpec design;  // controller, variables, start, scenarios, constraints
  std::vector<ParetoObjective> objectives;
  std::string reference = "passive";
  std::vector<std::string> markers;      // study controllers marked on the plot
  std::vector<double> reference_point;   // one per objective
  ParetoMethodSettings method;           // dimension and objectives filled in
  PeerSettings peer;
};

ParetoSpec read_pareto_spec(const studies::StudyDocument& document, const studies::Study& study);

}  // namespace hydroride::optimize
