// Reads [optimize] and assembles the whole OptimizeSpec from the section readers.
#include "hydroride/optimize/common/optimize_spec.hpp"

#include <cstdio>
#include <numeric>

#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/algorithms.hpp"
#include "hydroride/optimize/common/spec_reading.hpp"

namespace hydroride::optimize {

const char* constraint_op_text(ConstraintOp op) { return kConstraintOpNames.name(op); }

namespace detail {

using studies::TableReader;

std::vector<std::string> string_list(TableReader& table, std::string_view key) {
  table.skip(key);
  const auto* node = table.node(key);
  const auto* array = node ? node->as_array() : nullptr;
  if (!array) table.fail(key, "expected a list of names (strings)");
  std::vector<std::string> names;
  for (const auto& item : *array) {
    if (!item.is_string()) table.fail(key, "expected a list of names (strings)");
    names.push_back(*item.value<std::string>());
  }
  return names;
}

std::vector<int> scenario_indices(TableReader& table, std::string_view key, const EvaluatedScenarios& evaluated) {
  std::vector<int> indices;
  if (!table.has(key)) {
    for (std::size_t s = 0; s < evaluated.names.size(); ++s) indices.push_back(static_cast<int>(s));
    return indices;
  }
  std::string known;
  for (std::size_t s = 0; s < evaluated.names.size(); ++s) {
    if (s == 0 || evaluated.groups[s] != evaluated.groups[s - 1])
      known += (known.empty() ? "" : ", ") + evaluated.groups[s];
  }
  for (const auto& name : string_list(table, key)) {
    bool found = false;
    for (std::size_t s = 0; s < evaluated.names.size(); ++s) {
      if (evaluated.names[s] != name && evaluated.groups[s] != name) continue;
      found = true;
      for (const int i : indices) {
        if (i == static_cast<int>(s)) table.fail(key, "'" + name + "' is listed twice (or in a set listed too)");
      }
      indices.push_back(static_cast<int>(s));
    }
    if (!found) table.fail(key, "'" + name + "' is not among the evaluated scenarios or sets (" + known + ")");
  }
  if (indices.empty()) table.fail(key, "must name at least one scenario");
  return indices;
}

EvaluatedScenarios read_evaluated_scenarios(const studies::StudyDocument& document, TableReader& table,
                                            const studies::Study& study, OptimizeSpec& spec) {
  EvaluatedScenarios all, evaluated;
  for (std::size_t s = 0; s < study.scenarios.size(); ++s) {
    all.names.push_back(study.scenarios[s].name);
    all.groups.push_back(study.scenario_info[s].group);
    // The linear model drives at a steady speed on a road spectrum, under a load case.
    const Scenario& scenario = study.scenarios[s];
    all.spectral.push_back(study.road_spectra[s].has_value() && scenario.speed_mps > 0.0 &&
                           scenario.payload_fraction < 0.0 && scenario.longitudinal.value_mps2 == 0.0 &&
                           scenario.lateral.value_mps2 == 0.0);
  }
  if (all.names.empty()) throw InputError(document.name() + ": the study runs no scenario");
  spec.scenarios = scenario_indices(table, "scenarios", all);
  for (const int s : spec.scenarios) {
    evaluated.names.push_back(all.names[s]);
    evaluated.groups.push_back(all.groups[s]);
    evaluated.spectral.push_back(all.spectral[s]);
    spec.scenario_weights.push_back(study.scenario_info[s].weight);
  }
  return evaluated;
}

void link_validation(const studies::Study& study, OptimizeSpec& spec) {
  std::vector<int> every(study.validation.scenarios.size()), positions(spec.scenarios.size());
  std::iota(every.begin(), every.end(), 0);
  std::iota(positions.begin(), positions.end(), 0);
  for (const int v : validation_of(positions, spec.scenarios, study, every)) {
    spec.validation.push_back(v);
    spec.validation_weights.push_back(study.validation.info[v].weight);
  }
  for (const auto& c : spec.constraints)
    spec.validation_constraints.push_back(validation_of(c.scenarios, spec.scenarios, study, spec.validation));
}

std::vector<int> validation_of(const std::vector<int>& training, const std::vector<int>& evaluated,
                               const studies::Study& study, const std::vector<int>& validation) {
  std::vector<int> out;
  for (std::size_t v = 0; v < validation.size(); ++v) {
    const auto& identity = study.validation.info[validation[v]].identity;
    bool matched = false;
    for (const int t : training) matched = matched || study.scenario_info[evaluated[t]].identity == identity;
    if (matched) out.push_back(static_cast<int>(v));
  }
  return out;
}

bool is_plain_name(std::string_view name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

std::string exact_number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  std::string out = text;
  // A whole number would read back as a TOML integer; keep it a float.
  if (out.find_first_of(".eEn") == std::string::npos) out += ".0";
  return out;
}

}  // namespace detail

namespace {

using studies::TableReader;

// A term or constraint that aggregates its scenarios (mean, a quantile, a probability:
// anything but `worst`, which holds on each scenario there is) needs at least one
// validation scenario of its kind (the same table up to its seed: validation_of). With
// none, the held-out score of every design would aggregate nothing, which is found only
// after the whole search; such a study cannot be validated as written, so it is refused
// here. (A set sampled in training and another set in [validation] scenarios is such a
// study: the other set's members are other tables, not the training members' roads.)
void check_validation_covers(const studies::StudyDocument& document, const studies::Study& study,
                             const OptimizeSpec& spec) {
  if (study.validation.scenarios.empty()) return;
  const std::string why =
      " has no validation scenario of its kind (the same scenario table up to its seed), so the held-out "
      "score could not aggregate it; give [validation] seeds = \"a..b\" (its scenarios on other roads) or "
      "validation scenarios of its kind";
  for (std::size_t c = 0; c < spec.constraints.size(); ++c) {
    const Constraint& constraint = spec.constraints[c];
    if (constraint.aggregate.kind != studies::AggregateKind::worst && spec.validation_constraints[c].empty())
      throw InputError(document.origin("validation") + ": [validation]: constraint '" + constraint.name + "' (" +
                       constraint.metric + ", an aggregate over its scenarios)" + why);
  }
  for (std::size_t t = 0; t < spec.objective.terms.size(); ++t) {
    const ObjectiveTerm& term = spec.objective.terms[t];
    if (term.aggregate.kind != studies::AggregateKind::worst && spec.validation_terms[t].empty())
      throw InputError(document.origin("validation") + ": [validation]: objective term " + std::to_string(t + 1) +
                       " (" + term.metric + ")" + why);
  }
}

AlgorithmInfo check_algorithm(TableReader& table, std::string_view key, const std::string& name) {
  std::string why;
  const auto info = find_algorithm(name, why);
  if (!info) table.fail(key, "'" + name + "': " + why);
  return *info;
}

SearchSettings read_settings(TableReader& table, int design_dimension) {
  SearchSettings s;
  if (!table.has("algorithms")) table.fail("algorithms", "missing (a list of NLopt algorithm names is required)");
  s.algorithms = detail::string_list(table, "algorithms");
  if (s.algorithms.empty()) table.fail("algorithms", "must name at least one algorithm");
  s.local = table.string_or("local", s.local);
  bool needs_local = false;
  for (const auto& name : s.algorithms)
    needs_local = check_algorithm(table, "algorithms", name).needs_local || needs_local;
  if (s.local != "none") {
    if (check_algorithm(table, "local", s.local).global)
      table.fail("local", "must be a local algorithm (LN_...) or \"none\"");
  } else if (needs_local) {
    table.fail("local", "MLSL needs a local algorithm (for example \"LN_BOBYQA\")");
  }
  s.searches = static_cast<int>(table.integer_or("searches", s.searches, 1, 256));
  s.seed = static_cast<std::uint64_t>(table.integer_or("seed", 1, 0, INT32_MAX));
  s.max_evaluations = static_cast<int>(table.integer_or("max_evaluations", s.max_evaluations, 1, 10000000));
  s.local_evaluations = static_cast<int>(table.integer_or("local_evaluations", s.local_evaluations, 0, 10000000));
  s.max_time_s = table.non_negative_or("max_time_s", s.max_time_s);
  s.xtol_rel = table.non_negative_or("xtol_rel", s.xtol_rel);
  s.ftol_rel = table.non_negative_or("ftol_rel", s.ftol_rel);
  s.local_xtol_rel = table.non_negative_or("local_xtol_rel", s.local_xtol_rel);
  s.local_step = table.in_range_or("local_step", 1e-6, 0.5, s.local_step);
  s.population = static_cast<int>(table.integer_or("population", s.population, 0, 100000));
  if (s.population > 0 && s.population <= design_dimension)
    table.fail("population", "must exceed the number of design variables (" +
                                 std::to_string(design_dimension) + "), or be 0 for NLopt's default");
  s.auglag_rounds = static_cast<int>(table.integer_or("auglag_rounds", s.auglag_rounds, 1, 1000));
  s.failure_objective = table.non_negative_or("failure_objective", s.failure_objective);
  return s;
}

}  // namespace

Candidate base_candidate(const studies::Study& study, const OptimizeSpec& spec) {
  for (const auto& controller : study.controllers) {
    if (controller.name == spec.controller) return {study.truck, controller};
  }
  throw InputError("optimize.controller: the study runs no controller '" + spec.controller + "'");
}

OptimizeSpec read_optimize_spec(const studies::StudyDocument& document, const studies::Study& study) {
  OptimizeSpec spec;
  TableReader root = TableReader::root(document);
  auto table = root.optional_table("optimize");
  if (!table) throw InputError(document.name() + ": the study has no [optimize] table");

  spec.controller = table->string("controller");
  std::string names;
  const ControllerParams* controller = nullptr;
  for (const auto& c : study.controllers) {
    if (c.name == spec.controller) controller = &c;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  if (!controller) table->fail("controller", "the study runs no controller of that name (it runs: " + names + ")");
  const Candidate base{study.truck, *controller};

  const auto evaluated = detail::read_evaluated_scenarios(document, *table, study, spec);

  spec.variables = detail::read_design(document, base, spec.start);
  spec.settings = read_settings(*table, static_cast<int>(spec.variables.size()));
  spec.fidelity = detail::read_fidelity(*table, evaluated, {controller});
  table->finish();

  auto metrics = detail::metric_catalog(base, spec.fidelity);
  metrics.controllers = {controller};
  spec.objective = detail::read_objective(document, study, evaluated, metrics);
  spec.constraints = detail::read_constraints(document, evaluated, metrics);
  spec.spectral_columns = metrics.spectral_columns;
  detail::promote_all_spectral(spec, {&spec.objective});

  detail::link_validation(study, spec);
  for (const auto& t : spec.objective.terms)
    spec.validation_terms.push_back(detail::validation_of(t.scenarios, spec.scenarios, study, spec.validation));
  check_validation_covers(document, study, spec);
  return spec;
}

}  // namespace hydroride::optimize
