// Reads [pareto], its sub-tables and [[pareto.objective]], with the design variables and
// constraints through optimize's readers.
#include "hydroride/optimize/pareto/pareto_spec.hpp"

#include <cstdio>
#include <set>

#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/algorithms.hpp"
#include "hydroride/optimize/pareto/nsga2_peer.hpp"
#include "hydroride/optimize/common/spec_reading.hpp"

namespace hydroride::optimize {

namespace {

using studies::TableReader;

std::string controller_list(const studies::Study& study) {
  std::string names;
  for (const auto& c : study.controllers) names += (names.empty() ? "" : ", ") + c.name;
  return names;
}

bool runs_controller(const studies::Study& study, const std::string& name) {
  for (const auto& c : study.controllers) {
    if (c.name == name) return true;
  }
  return false;
}

std::string subproblem_algorithm(TableReader& table, std::string_view key, const std::string& fallback) {
  const std::string name = table.string_or(key, fallback);
  std::string why;
  const auto info = find_algorithm(name, why);
  if (!info) table.fail(key, "'" + name + "': " + why);
  if (info->needs_local) table.fail(key, "not offered for subproblems (it needs a local optimiser of its own)");
  return name;
}

std::string describe(const ParetoObjective& o, const std::string& reference) {
  std::string text = o.name + ": ";
  if (o.combine == Combine::rms) text += "rms(";
  for (std::size_t k = 0; k < o.objective.terms.size(); ++k)
    text += (k ? ", " : "") + o.objective.terms[k].metric;
  if (o.combine == Combine::rms) text += ")";
  return text + " / " + reference;
}

// ride = ISO 2631 weighted vertical acceleration, attitude = RMS of the pitch and roll
// ratios; both over passive, so passive sits at (1, 1).
std::vector<ParetoObjective> default_objectives(int scenario_count, const std::string& reference) {
  std::vector<int> all;
  for (int s = 0; s < scenario_count; ++s) all.push_back(s);
  ParetoObjective ride{"ride", {{{"iso2631_wk_rms_mps2", 1.0, all, Aggregate::mean}}, reference}, Combine::sum, ""};
  ParetoObjective attitude{"attitude",
                           {{{"rms_pitch_acc_radps2", 1.0, all, Aggregate::mean},
                             {"rms_roll_acc_radps2", 1.0, all, Aggregate::mean}},
                            reference},
                           Combine::rms,
                           ""};
  return {ride, attitude};
}

}  // namespace

ParetoSpec read_pareto_spec(const studies::StudyDocument& document, const studies::Study& study) {
  ParetoSpec spec;
  TableReader root = TableReader::root(document);
  auto table = root.optional_table("pareto");
  if (!table) throw InputError(document.name() + ": the study has no [pareto] table");

  OptimizeSpec& design = spec.design;
  design.controller = table->string("controller");
  if (!runs_controller(study, design.controller))
    table->fail("controller", "the study runs no controller of that name (it runs: " + controller_list(study) + ")");
  const Candidate base = base_candidate(study, design);
  const auto evaluated = detail::read_evaluated_scenarios(document, *table, study, design);
  design.variables = detail::read_design(document, base, design.start);
  design.fidelity = detail::read_fidelity(*table, evaluated, {&base.controller});
  auto metrics = detail::metric_catalog(base, design.fidelity);
  metrics.controllers = {&base.controller};
  design.constraints = detail::read_constraints(document, evaluated, metrics);
  detail::link_validation(study, design);

  spec.reference = table->string_or("reference", "passive");
  if (!runs_controller(study, spec.reference))
    table->fail("reference", "the study runs no controller of that name (it runs: " + controller_list(study) + ")");
  if (table->has("markers")) {
    spec.markers = detail::string_list(*table, "markers");
    for (const auto& name : spec.markers) {
      if (!runs_controller(study, name))
        table->fail("markers", "'" + name + "': the study runs no controller of that name (it runs: " +
                                   controller_list(study) + ")");
    }
  } else {
    for (const auto& c : study.controllers) spec.markers.push_back(c.name);
  }
  if (design.fidelity == Fidelity::spectral) {
    std::vector<std::string> evaluated_designs = spec.markers;
    evaluated_designs.push_back(spec.reference);
    for (const auto& name : evaluated_designs) {
      for (const auto& c : study.controllers) {
        if (c.name == name && !has_linear_form(c.law))
          table->fail(table->has("markers") ? "markers" : "fidelity",
                      "controller " + name + " (" + control_law_name(c.law) +
                          ") has no linear form, so a spectral study cannot "
                          "evaluate it; leave it out of pareto.markers (and reference)");
      }
    }
  }

  if (table->has("objective")) {
    std::set<std::string> names;
    detail::for_each_table(document, *table, "objective", [&](TableReader t) {
      ParetoObjective o;
      o.name = t.string("name");
      if (!detail::is_plain_name(o.name)) t.fail("name", "must be letters, digits and _");
      if (!names.insert(o.name).second) t.fail("name", "another objective has this name");
      const bool own_reference = t.has("reference");
      o.objective = detail::read_objective_table(document, t, study, evaluated, metrics);
      if (!own_reference) o.objective.reference = spec.reference;
      o.combine = t.choice_or("combine", {"sum", "rms"}, "sum") == "rms" ? Combine::rms : Combine::sum;
      t.finish();
      spec.objectives.push_back(std::move(o));
    });
  } else {
    spec.objectives = default_objectives(static_cast<int>(evaluated.names.size()), spec.reference);
  }
  design.spectral_columns = metrics.spectral_columns;
  {
    std::vector<Objective*> objectives;
    for (auto& o : spec.objectives) objectives.push_back(&o.objective);
    // The markers are evaluated too: a law without a linear form among them keeps the study
    // simulated.
    bool linear_markers = true;
    for (const auto& name : spec.markers) {
      for (const auto& c : study.controllers) linear_markers = linear_markers && !(c.name == name && !has_linear_form(c.law));
    }
    if (linear_markers) detail::promote_all_spectral(design, objectives);
  }
  const int m = static_cast<int>(spec.objectives.size());
  if (m < 2 || m > 3)
    table->fail("objective", std::to_string(m) + " objective" + (m == 1 ? "" : "s") +
                                 " given: a front needs 2 or 3 (for one, use `hydroride optimize`)");
  for (auto& o : spec.objectives) o.label = describe(o, o.objective.reference);

  if (!table->has("reference_point"))
    table->fail("reference_point", "missing: the hypervolume needs a reference point, one value per objective "
                                   "(for objectives over passive, e.g. [1.5, 1.5])");
  spec.reference_point = table->number_array("reference_point");
  if (static_cast<int>(spec.reference_point.size()) != m)
    table->fail("reference_point", "expected " + std::to_string(m) + " numbers, one per objective");
  // Every term is a ratio to its reference design, which therefore scores 1 on an "rms"
  // objective and the sum of the weights on a "sum" one, before anything runs. A
  // reference point that beats it would leave out every design no better than the
  // reference: the front would be measured against the wrong corner.
  for (int i = 0; i < m; ++i) {
    const ParetoObjective& o = spec.objectives[i];
    double at_reference = 1.0;
    if (o.combine == Combine::sum) {
      at_reference = 0.0;
      for (const auto& term : o.objective.terms) at_reference += term.weight;
    }
    if (!(spec.reference_point[i] > at_reference)) {
      char why[256];
      std::snprintf(why, sizeof why,
                    "objective %s: the reference design %s scores %.6g there, so the point must be worse (above "
                    "it): the front would dominate the reference point, not be bounded by it",
                    o.name.c_str(), o.objective.reference.c_str(), at_reference);
      table->fail("reference_point", why);
    }
  }

  ParetoMethodSettings& method = spec.method;
  method.dimension = static_cast<int>(design.variables.size());
  method.objectives = m;
  method.seed = static_cast<std::uint64_t>(table->integer_or("seed", 1, 0, INT32_MAX));
  std::set<std::string> methods{"screen", "weighted", "epsilon"};
  const std::set<std::string> known{"screen", "weighted", "epsilon", "chebyshev", "ends"};
  if (table->has("methods")) {
    methods.clear();
    for (const auto& name : detail::string_list(*table, "methods")) {
      if (!known.count(name))
        table->fail("methods", "'" + name + "': expected screen, weighted, epsilon, chebyshev or ends");
      methods.insert(name);
    }
    if (methods.empty()) table->fail("methods", "name at least one of screen, weighted, epsilon, chebyshev, ends");
  }

  auto screen = table->optional_table("screen");
  method.sampler = Sampler::sobol;
  if (screen) {
    method.sampler = screen->choice_or("sampler", {"sobol", "latin_hypercube"}, "sobol") == "sobol"
                         ? Sampler::sobol
                         : Sampler::latin_hypercube;
    method.screen_points = static_cast<int>(screen->integer_or("points", method.screen_points, 1, 1000000));
    screen->finish();
  }
  if (!methods.count("screen")) method.screen_points = 0;

  auto weighted = table->optional_table("weighted");
  if (weighted) {
    method.weight_divisions = static_cast<int>(weighted->integer_or("divisions", method.weight_divisions, 1, 200));
    method.weighted_algorithm = subproblem_algorithm(*weighted, "algorithm", method.weighted_algorithm);
    method.weighted_evaluations = static_cast<int>(weighted->integer_or("evaluations", 0, 0, 1000000));
    weighted->finish();
  }
  if (!methods.count("weighted")) method.weight_divisions = 0;

  auto epsilon = table->optional_table("epsilon");
  if (epsilon) {
    method.epsilon_bounds = static_cast<int>(epsilon->integer_or("bounds", method.epsilon_bounds, 1, 1000));
    method.epsilon_sweeps = static_cast<int>(epsilon->integer_or("sweeps", method.epsilon_sweeps, 1, 100));
    method.epsilon_reach = epsilon->in_range_or("reach", 0.0, 2.0, method.epsilon_reach);
    method.epsilon_algorithm = subproblem_algorithm(*epsilon, "algorithm", method.epsilon_algorithm);
    if (epsilon->has("minimise")) {
      const std::string name = epsilon->string("minimise");
      method.epsilon_objective = -1;
      for (int i = 0; i < m; ++i) {
        if (spec.objectives[i].name == name) method.epsilon_objective = i;
      }
      if (method.epsilon_objective < 0) epsilon->fail("minimise", "not the name of an objective");
    }
    epsilon->finish();
  }
  if (!methods.count("epsilon")) method.epsilon_bounds = 0;

  method.chebyshev_divisions = 8;
  auto chebyshev = table->optional_table("chebyshev");
  if (chebyshev) {
    method.chebyshev_divisions =
        static_cast<int>(chebyshev->integer_or("divisions", method.chebyshev_divisions, 1, 1000));
    method.chebyshev_sweeps = static_cast<int>(chebyshev->integer_or("sweeps", method.chebyshev_sweeps, 1, 100));
    method.chebyshev_reach = chebyshev->in_range_or("reach", 0.0, 2.0, method.chebyshev_reach);
    method.chebyshev_evaluations = static_cast<int>(chebyshev->integer_or("evaluations", 0, 0, 1000000));
    method.chebyshev_algorithm = subproblem_algorithm(*chebyshev, "algorithm", method.chebyshev_algorithm);
    chebyshev->finish();
  }
  if (!methods.count("chebyshev")) method.chebyshev_divisions = 0;

  method.end_evaluations = 300;
  auto ends = table->optional_table("ends");
  if (ends) {
    method.end_evaluations = static_cast<int>(ends->integer_or("evaluations", method.end_evaluations, 1, 1000000));
    ends->finish();
  }
  if (!methods.count("ends")) method.end_evaluations = 0;

  auto local = table->optional_table("local");
  if (local) {
    method.subproblem_evaluations =
        static_cast<int>(local->integer_or("evaluations", method.subproblem_evaluations, 1, 1000000));
    method.local_step = local->in_range_or("step", 1e-6, 0.5, method.local_step);
    method.xtol_rel = local->non_negative_or("xtol_rel", method.xtol_rel);
    method.constraint_penalty = local->in_range_or("penalty", 1.0, 1e12, method.constraint_penalty);
    method.constraint_margin = local->in_range_or("margin", 0.0, 0.1, method.constraint_margin);
    local->finish();
  }

  auto peer = table->optional_table("peer");
  if (peer) {
    spec.peer.enabled = peer->boolean_or("enabled", true);
    spec.peer.algorithm = peer->choice_or("algorithm", {"nsga2"}, "nsga2");
    spec.peer.population = static_cast<int>(peer->integer_or("population", spec.peer.population, 8, 100000));
    if (spec.peer.population % 4 != 0) peer->fail("population", "NSGA-II needs a multiple of 4");
    spec.peer.seed = static_cast<std::uint64_t>(peer->integer_or("seed", 1, 0, INT32_MAX));
    spec.peer.budget = peer->number_or("budget", 1.0);
    if (!(spec.peer.budget >= 1.0 && spec.peer.budget <= 100.0))
      peer->fail("budget", "the peer's evaluations over the method's: a number in [1, 100]");
    peer->finish();
  }
  if (spec.peer.enabled && !nsga2_available())
    throw InputError(document.name() + ": pareto.peer: this build has no pagmo2, so NSGA-II cannot run; set "
                     "pareto.peer.enabled = false or build with pagmo2 (libpagmo-dev)");
  table->finish();
  return spec;
}

}  // namespace hydroride::optimize
