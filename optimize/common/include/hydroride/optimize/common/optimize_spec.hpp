// What a design study asks of the optimiser: the sections of a study file that
// load_study leaves alone (`design`, `objective`, `constraint`, `optimize`), read and
// checked here, once, where they enter (every error names the file, key and value).
//
//   [design.<name>]                 one design variable; <name> is [A-Za-z0-9_]+
//   key = "strut.front.precharge_Pa"          the value it sets, or
//   keys = ["strut.front.orifice_diameter_m",  several values tied to one variable
//           "strut.rear.orifice_diameter_m"]
//   lower = 0.002                   bounds, physical units, lower < upper; each bound is
//   upper = 0.008                   checked by the study loader as if the file set the key to it
//   scale = "linear"                or "log" (lower > 0): searched evenly in log(value)
//   start = 0.004                   optional; default: the study's value of the first key
//
//   [objective]                     minimised: sum_k weight_k * term_k, where term_k is
//   terms = [                       metric_k / metric_k(reference), aggregated over its
//     { metric = "rms_heave_acc_mps2", weight = 1.0 },       scenarios
//     { metric = "rms_pitch_acc_radps2", fidelity = "spectral" },  a term (or constraint)
//                                   of a time-domain study may take its metric from the
//                                   linear model: it reads the column
//                                   spectral_<metric>, and its scenarios must be ISO 8608;
//                                   when every term and constraint is spectral the
//                                   study is a spectral one (nothing is simulated)
//     { metric = "rms_roll_acc_radps2", weight = 1.0, scenarios = ["class_c_50kmh"],
//       aggregate = "worst" },
//   ]
//   aggregate = "mean"              default aggregation of the terms over their scenarios
//                                   (weighted by the sets' weights): "mean", "worst",
//                                   "quantile" (q = 0.9), "cvar" (q = 0.9: the mean of the
//                                   worst 1 - q share), "mean_plus_k_std" (k = 1)
//   reference = "passive"           a controller of the study, on the study's truck; the
//                                   reference design scores sum_k weight_k
//
//   [[constraint]]                  every one must hold on each of its scenarios
//   metric = "max_stroke_use"
//   op = "<="                       "<=", ">=" or "=="
//   value = 0.95
//   relative = false                true: value is a ratio to the reference's metric
//   scenarios = ["class_c_50kmh"]   optional; default: every evaluated scenario (a set's
//                                   name stands for all its members)
//   name = "stroke"                 optional; default "<metric>_le|ge|eq"
//   aggregate = "worst"             default: it must hold on each scenario; or any of the
//                                   terms' aggregates of the metric over the scenarios, or
//   aggregate = "probability"       the (weighted) share of scenarios where the event holds:
//   event = "> 0"                   P(bumpstop_hits > 0) <= value. A count metric
//                                   (bumpstop_hits) defaults to "> 0"; others need an event.
//
//   [optimize]
//   controller = "compensated_skyhook"   the controller of the study being designed
//   fidelity = "time"               "time": every point simulated (the default);
//                                   "spectral": every point answered by the linear model
//                                   (linear_model.hpp, spectral.hpp), no simulation: every
//                                   evaluated scenario an ISO 8608 road, every metric one
//                                   with a spectral form (kSpectralMetricKeys), every
//                                   controller evaluated passive, linear or skyhook-type
//                                   (as its ideal linear counterpart). The designs kept
//                                   are confirmed in the time domain at the end.
//   scenarios = ["class_c_50kmh", ...]   evaluated at every point (default: the study's);
//                                   names of scenarios or of sets
//
//   [validation]                    held-out roads (study.hpp): the best design is run on
//                                   them at the end and reported beside the training roads
//   algorithms = ["GN_DIRECT_L", "GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "GN_MLSL_LDS"]
//   local = "LN_BOBYQA"             polish of each search's best, and MLSL's local
//                                   search; "none" for no polish
//   searches = 4                    searches per algorithm that depends on a seed or a
//                                   start (DIRECT and MLSL_LDS run once); all run at
//                                   once, their points evaluated together in batches
//   seed = 1                        search j uses seed + j; the first search of each
//                                   algorithm starts at the start design, the others at
//                                   seeded random points
//   max_evaluations = 400           per search, global phase (NLopt evaluations)
//   local_evaluations = 100         per search, polish phase
//   max_time_s = 0                  whole run (all sessions), wall clock; 0: no limit.
//                                   A time limit makes the result depend on the machine.
//   xtol_rel = 0, ftol_rel = 0      NLopt tolerances of the global phase (0: off)
//   local_xtol_rel = 1e-4           tolerance of the polish and of MLSL's local searches
//   local_step = 0.1                initial step of local searches, unit-cube coordinates
//                                   (<= 0.5)
//   population = 0                  CRS2, ISRES, ESCH, MLSL population (0: NLopt's default)
//   auglag_rounds = 1               with constraints, algorithms that cannot take them run
//                                   inside AUGLAG; a global one gets 1/rounds of the budget
//                                   per AUGLAG round (AUGLAG ends once a round's result is
//                                   feasible), a local one runs each round to its tolerance
//   failure_objective = 0           objective of a point that does not run (0: 10 x the
//                                   reference's objective); it also scores +1 on every
//                                   constraint, so the optimiser sees it as infeasible
//
// Every load case of the truck must stand (static stroke inside the free stroke), or
// the point is infeasible without being simulated. The best design is the feasible one
// of lowest objective (or, with none feasible, the least violating one).
//
// The optimiser works in the unit cube: coordinate u in [0, 1] per variable, mapped to
// the bounds linearly or geometrically (DesignSpace), so NLopt sees a well-scaled box.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hydroride/design_space.hpp"
#include "hydroride/enum_names.hpp"
#include "hydroride/studies/set_statistics.hpp"
#include "hydroride/studies/study.hpp"
#include "hydroride/studies/study_document.hpp"

namespace hydroride::optimize {

// Where a point's metrics come from: the simulator, or the linear model's spectra.
enum class Fidelity { time, spectral };
const char* fidelity_name(Fidelity fidelity);  // "time", "spectral"
// The column a spectral term of a time-domain study reads: "spectral_<metric>".
inline constexpr const char* kSpectralColumnPrefix = "spectral_";

// How a term or constraint reduces its scenarios (a set's members) to one number.
using Aggregate = studies::AggregateKind;
enum class ConstraintOp { less_equal, greater_equal, equal };
inline constexpr EnumNames<ConstraintOp, 3> kConstraintOpNames{{"<=", ">=", "=="}};

const char* constraint_op_text(ConstraintOp op);  // "<=", ">=", "=="

struct ObjectiveTerm {
  std::string metric;
  double weight = 1.0;
  std::vector<int> scenarios;  // indices into OptimizeSpec::scenarios' order
  studies::AggregateSpec aggregate;
};

struct Objective {
  std::vector<ObjectiveTerm> terms;
  std::string reference = "passive";  // controller name
};

struct Constraint {
  std::string name;
  std::string metric;
  ConstraintOp op = ConstraintOp::less_equal;
  double value = 0.0;
  bool relative = false;
  std::vector<int> scenarios;  // indices into OptimizeSpec::scenarios' order
  // worst: must hold on each scenario (the default); any other aggregate bounds the
  // aggregate of the scenarios' values (probability: of an event over them).
  studies::AggregateSpec aggregate{studies::AggregateKind::worst};
};

struct SearchSettings {
  std::vector<std::string> algorithms;
  std::string local = "LN_BOBYQA";  // "none": no polish
  int searches = 1;
  std::uint64_t seed = 1;
  int max_evaluations = 200;
  int local_evaluations = 50;
  double max_time_s = 0.0;
  double xtol_rel = 0.0;
  double ftol_rel = 0.0;
  double local_xtol_rel = 1e-4;
  double local_step = 0.1;
  int population = 0;
  int auglag_rounds = 1;
  double failure_objective = 0.0;  // 0: 10 x the reference objective
};

struct OptimizeSpec {
  std::string controller;                 // name of the controller designed
  Fidelity fidelity = Fidelity::time;     // of the whole study
  // The spectral_<metric> columns that spectral terms and constraints of a time-domain
  // study read (empty for a study of one fidelity), in the order first read.
  std::vector<std::string> spectral_columns;
  std::vector<DesignVariable> variables;  // sorted by name (the [design] tables' order)
  std::vector<double> start;              // physical start value per variable, in bounds
  std::vector<int> scenarios;             // indices into Study::scenarios, evaluated per point
  std::vector<double> scenario_weights;   // per evaluated scenario: its weight in the aggregates
  // Held-out validation: indices into Study::validation, and for each term and
  // constraint the validation scenarios of its kind (indices into `validation`).
  std::vector<int> validation;
  std::vector<double> validation_weights;
  std::vector<std::vector<int>> validation_terms, validation_constraints;
  Objective objective;
  std::vector<Constraint> constraints;
  SearchSettings settings;
};

// Reads and checks the design, objective, constraint and optimize sections of
// `document` against the loaded `study`. Throws InputError with one line naming the
// file, the key, the value and what was expected.
OptimizeSpec read_optimize_spec(const studies::StudyDocument& document, const studies::Study& study);

// The candidate the design starts from: the study's truck with the designed controller.
Candidate base_candidate(const studies::Study& study, const OptimizeSpec& spec);

}  // namespace hydroride::optimize
