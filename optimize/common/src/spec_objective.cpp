// Reads [objective] (weighted, reference-normalised metric terms) and the [[constraint]]
// tables, checking every metric name against the metrics a candidate reports.
#include <cmath>
#include <cstdio>
#include <set>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/report_writing.hpp"
#include "hydroride/optimize/common/spec_reading.hpp"

namespace hydroride::optimize::detail {

namespace {

using studies::StudyDocument;
using studies::TableReader;

// Metrics that count events: their probability aggregate needs no event ("> 0").
bool is_count_metric(const std::string& metric) { return metric == "bumpstop_hits"; }

// A chance aggregate's coverage, confidence and bound; none of them on another aggregate.
void read_chance(TableReader& table, studies::AggregateSpec& spec) {
  const bool chance = spec.kind == Aggregate::chance;
  for (const char* key : {"coverage", "confidence", "bound"}) {
    if (!chance && table.has(key)) table.fail(key, "only a chance aggregate takes a " + std::string(key));
  }
  if (!chance) return;
  spec.coverage = table.number_or("coverage", spec.coverage);
  if (!(spec.coverage > 0.0 && spec.coverage < 1.0)) table.fail("coverage", "a share of roads must lie in (0, 1)");
  spec.confidence = table.number_or("confidence", spec.confidence);
  if (!(spec.confidence > 0.0 && spec.confidence < 1.0)) table.fail("confidence", "a confidence must lie in (0, 1)");
  if (table.has("bound")) {
    const auto bound = studies::parse_chance_bound(table.string("bound"));
    if (!bound) table.fail("bound", "expected normal or clopper_pearson");
    spec.bound = *bound;
  }
}

}  // namespace

studies::AggregateSpec read_aggregate(TableReader& table, const studies::AggregateSpec& fallback, bool constraint,
                                      const std::string& metric) {
  studies::AggregateSpec spec = fallback;
  if (table.has("aggregate")) {
    const auto kind = studies::parse_aggregate_kind(table.string("aggregate"));
    if (!kind)
      table.fail("aggregate", constraint
                                  ? "expected worst, mean, quantile, cvar, mean_plus_k_std, probability or chance"
                                  : "expected mean, worst, quantile, cvar or mean_plus_k_std");
    spec.kind = *kind;
  }
  if ((spec.kind == Aggregate::probability || spec.kind == Aggregate::chance) && !constraint)
    table.fail("aggregate", std::string("a ") + studies::aggregate_kind_name(spec.kind) +
                                " bounds a constraint; an objective term takes mean, worst, quantile, cvar or "
                                "mean_plus_k_std");
  read_chance(table, spec);
  const bool tail = spec.kind == Aggregate::quantile || spec.kind == Aggregate::cvar;
  if (tail || table.has("q")) {
    if (!tail) table.fail("q", "only a quantile or cvar aggregate takes a level q");
    const double q = table.number_or("q", spec.q);
    if (!(q > 0.0 && q < 1.0)) table.fail("q", "a quantile level must lie in (0, 1)");
    spec.q = q;
  }
  if (table.has("k")) {
    if (spec.kind != Aggregate::mean_plus_k_std) table.fail("k", "only a mean_plus_k_std aggregate takes k");
    spec.k = table.non_negative_or("k", spec.k);
  }
  if (spec.kind == Aggregate::probability) {
    if (table.has("event")) {
      const std::string event = table.string("event");
      char op[3] = {0, 0, 0};
      double threshold = 0.0;
      char rest = 0;
      const int n = std::sscanf(event.c_str(), " %2[<>=] %lf %c", op, &threshold, &rest);
      const auto parsed = n == 2 ? studies::parse_event_op(op) : std::nullopt;
      if (!parsed || !std::isfinite(threshold))
        table.fail("event", "expected a comparison with a number, such as \"> 0\" or \">= 0.01\"");
      spec.event_op = *parsed;
      spec.event_threshold = threshold;
    } else if (is_count_metric(metric)) {
      spec.event_op = studies::EventOp::greater;
      spec.event_threshold = 0.0;
    } else {
      table.fail("aggregate", "the probability of " + metric + ", which is not a count, needs an event "
                              "(event = \"> 0.01\", say)");
    }
  } else if (table.has("event")) {
    table.fail("event", "only a probability aggregate takes an event");
  }
  return spec;
}

Objective read_objective_table(const StudyDocument& document, TableReader& table, const studies::Study& study,
                               const EvaluatedScenarios& evaluated, MetricCatalog& metrics) {
  Objective objective;
  const studies::AggregateSpec aggregate = read_aggregate(table, studies::AggregateSpec{}, false, "");
  objective.reference = table.string_or("reference", "passive");
  bool known = false;
  std::string names;
  for (const auto& c : study.controllers) {
    known = known || c.name == objective.reference;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  if (!known) table.fail("reference", "the study runs no controller of that name (it runs: " + names + ")");
  const ControllerParams* reference = nullptr;
  for (const auto& c : study.controllers) {
    if (c.name == objective.reference) reference = &c;
  }
  if (metrics.fidelity == Fidelity::spectral && !has_linear_form(reference->law))
    table.fail("reference", std::string(control_law_name(reference->law)) +
                                " has no linear form, so a spectral study cannot evaluate it");
  if (!table.has("terms")) table.fail("terms", "missing (a list of {metric, weight} is required)");
  for_each_table(document, table, "terms", [&](TableReader term_table) {
    ObjectiveTerm term;
    term.weight = term_table.positive_or("weight", 1.0);
    term.scenarios = scenario_indices(term_table, "scenarios", evaluated);
    term.metric = read_metric(term_table, metrics, evaluated, term.scenarios, reference);
    term.aggregate = read_aggregate(term_table, aggregate, false, term.metric);
    term_table.finish();
    objective.terms.push_back(std::move(term));
  });
  if (objective.terms.empty()) table.fail("terms", "must hold at least one term");
  return objective;
}

Objective read_objective(const StudyDocument& document, const studies::Study& study,
                         const EvaluatedScenarios& evaluated, MetricCatalog& metrics) {
  TableReader root = TableReader::root(document);
  auto table = root.optional_table("objective");
  if (!table) throw InputError(document.name() + ": the study has no [objective] table");
  Objective objective = read_objective_table(document, *table, study, evaluated, metrics);
  table->finish();
  return objective;
}

namespace {

// A chance constraint bounds the upper tail (op "<=") or the lower one (">="), and the
// roads it is taken over must be able to show its coverage: a normal limit needs two,
// Clopper-Pearson as many as chance_members_needed (every one of them keeping the bound).
void check_chance_constraint(TableReader& table, Constraint& c) {
  if (c.op == ConstraintOp::equal)
    table.fail("op", "a chance constraint bounds the share of roads on one side of its value: op must be \"<=\" "
                     "or \">=\"");
  c.aggregate.lower_tail = c.op == ConstraintOp::greater_equal;
  const auto& a = c.aggregate;
  const std::size_t roads = c.scenarios.size();
  if (a.bound == studies::ChanceBound::normal && roads < 2)
    table.fail("scenarios", "a normal chance bound needs at least 2 scenarios, the constraint has " +
                                std::to_string(roads));
  if (a.bound == studies::ChanceBound::clopper_pearson) {
    const int needed = studies::chance_members_needed(a.coverage, a.confidence);
    if (roads < static_cast<std::size_t>(needed))
      table.fail("coverage", std::to_string(roads) + " scenarios cannot show a coverage of " + fmt(a.coverage) +
                                 " with confidence " + fmt(a.confidence) + " by Clopper-Pearson (it takes " +
                                 std::to_string(needed) + " that all keep the bound); give more roads, a lower "
                                 "coverage or confidence, or bound = \"normal\"");
  }
}

}  // namespace

std::vector<Constraint> read_constraints(const StudyDocument& document, const EvaluatedScenarios& evaluated,
                                         MetricCatalog& metrics) {
  TableReader root = TableReader::root(document);
  std::vector<Constraint> constraints;
  std::set<std::string> names;
  for_each_table(document, root, "constraint", [&](TableReader table) {
    Constraint c;
    c.op = table.enum_or("op", kConstraintOpNames, ConstraintOp::less_equal);
    c.value = table.number("value");
    c.relative = table.boolean_or("relative", false);
    if (c.relative && !(c.value > 0.0)) table.fail("value", "a relative bound must be > 0");
    c.scenarios = scenario_indices(table, "scenarios", evaluated);
    // A relative bound divides by the reference, whose law read_objective checks.
    c.metric = read_metric(table, metrics, evaluated, c.scenarios, nullptr);
    c.aggregate = read_aggregate(table, studies::AggregateSpec{Aggregate::worst}, true, c.metric);
    if (c.aggregate.kind == Aggregate::probability && !(c.value >= 0.0 && c.value <= 1.0))
      table.fail("value", "a probability bound must lie in [0, 1]");
    if (c.aggregate.kind == Aggregate::chance) check_chance_constraint(table, c);
    const char* suffix = c.op == ConstraintOp::less_equal ? "_le" : c.op == ConstraintOp::greater_equal ? "_ge" : "_eq";
    c.name = table.string_or("name", c.metric + suffix);
    if (!is_plain_name(c.name)) table.fail("name", "must be letters, digits and _");
    if (!names.insert(c.name).second)
      table.fail("name", "another constraint has this name; give each a different name = \"...\"");
    table.finish();
    constraints.push_back(std::move(c));
  });
  return constraints;
}

}  // namespace hydroride::optimize::detail
