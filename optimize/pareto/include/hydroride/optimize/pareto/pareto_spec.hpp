// What a Pareto study asks for: the [pareto] section of a study file, with the
// [design.<name>] variables and [[constraint]] limits exactly as `optimize` reads them
// (optimize_spec.hpp). Read and checked here, once; every error names the file, the key,
// the value and what was expected.
//
//   [pareto]
//   controller = "compensated_skyhook"   the controller of the study being designed
//   scenarios = ["class_c_50kmh"]        evaluated at every point (default: the study's)
//   fidelity = "time"                    or "spectral": every point from the linear model,
//                                        as [optimize]'s (optimize_spec.hpp); the markers
//                                        need a linear form too; the front is simulated
//                                        at the end (ParetoRun::confirmation)
//   reference = "passive"                normalises every objective (default "passive")
//   markers = ["passive", "skyhook", "compensated_skyhook"]
//                                        study controllers shown on the front (default:
//                                        every controller of the study)
//   reference_point = [1.5, 1.5]         hypervolume reference, one per objective
//   methods = ["screen", "weighted", "epsilon"]   any of them and "chebyshev", "ends"
//                                        (default: those three)
//   seed = 1
//
//   [[pareto.objective]]                 2 or 3 of them, in axis order (default: ride =
//   name = "ride"                        iso2631_wk_rms_mps2 and attitude = the RMS of the
//   terms = [{ metric = "iso2631_wk_rms_mps2" }]   pitch and roll ratios)
//   combine = "sum"                      "sum": sum_k weight_k r_k (as optimize);
//                                        "rms": sqrt(sum_k weight_k r_k^2 / sum_k weight_k)
//   aggregate = "mean"                   over each term's scenarios: "mean" or "worst"
//                                        r_k = metric_k / metric_k(reference), so the
//                                        reference design scores 1 on a "rms" objective
//                                        and sum_k weight_k on a "sum" one
//
//   [pareto.screen]  sampler = "sobol" | "latin_hypercube", points = 256
//   [pareto.weighted] divisions = 6, algorithm = "LN_BOBYQA"
//   [pareto.epsilon] bounds = 12, sweeps = 1, reach = 0.3, minimise = "ride",
//                    algorithm = "LN_BOBYQA"
//   [pareto.chebyshev] divisions = 8 (reference points: divisions + 1 for 2 objectives),
//                    sweeps = 1, reach = 0.3, evaluations = (per subproblem; default
//                    [pareto.local]'s), algorithm = "LN_BOBYQA"
//   [pareto.ends]    evaluations = 300 (per end, one per objective; its algorithm is
//                    [pareto.weighted]'s)
//   [pareto.local]   evaluations = 80 (per subproblem), step = 0.1, xtol_rel = 1e-4,
//                    penalty = 1e5 (weight of a constraint's squared excess), margin =
//                    1e-4 (the excess counts from this far inside the normalised limit;
//                    1000 and 1e-3 left the shipped study's searches 0.5% beyond its
//                    tyre-load limit, where the front lies)
//   The subproblems' algorithms are NLopt's local derivative-free ones (LN_...); they see
//   the constraints and the epsilon bounds as penalties (pareto_method.hpp).
//   [pareto.peer]    algorithm = "nsga2", population = 32, seed = 1; off: enabled = false.
//                    Its generations are chosen so that it evaluates at least as many
//                    points as the method did: the comparison is at equal budget.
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
