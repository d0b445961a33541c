// What a design study asks of the optimiser: the sections of a study file that
// load_study leaves alone (`design`, `objective`, `constraint`, `optimize`), read and
// checked here, once, where they enter (every error names the file, key and value).
//
// Every key of these sections, with its type, default, bounds and an example, and the
// aggregates a term or constraint takes, is documented in docs/study-files.md.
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
