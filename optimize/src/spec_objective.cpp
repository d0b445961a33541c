// Reads [objective] (weighted, reference-normalised metric terms) and the [[constraint]]
// tables, checking every metric name against the metrics a candidate reports.
#include <set>

#include "hydroride/input_error.hpp"
#include "spec_reading.hpp"

namespace hydroride::optimize::detail {

namespace {

using studies::StudyDocument;
using studies::TableReader;

std::string read_metric(TableReader& table, const std::vector<std::string>& metrics) {
  const std::string metric = table.string("metric");
  for (const auto& known : metrics) {
    if (known == metric) return metric;
  }
  std::string list;
  for (const auto& known : metrics) list += (list.empty() ? "" : ", ") + known;
  table.fail("metric", "not a metric (known: " + list + ")");
}

Aggregate read_aggregate(TableReader& table, Aggregate fallback) {
  const std::string text =
      table.choice_or("aggregate", {"mean", "worst"}, fallback == Aggregate::worst ? "worst" : "mean");
  return text == "worst" ? Aggregate::worst : Aggregate::mean;
}

}  // namespace

Objective read_objective_table(const StudyDocument& document, TableReader& table, const studies::Study& study,
                               const std::vector<std::string>& evaluated, const std::vector<std::string>& metrics) {
  Objective objective;
  const Aggregate aggregate = read_aggregate(table, Aggregate::mean);
  objective.reference = table.string_or("reference", "passive");
  bool known = false;
  std::string names;
  for (const auto& c : study.controllers) {
    known = known || c.name == objective.reference;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  if (!known) table.fail("reference", "the study runs no controller of that name (it runs: " + names + ")");
  if (!table.has("terms")) table.fail("terms", "missing (a list of {metric, weight} is required)");
  for_each_table(document, table, "terms", [&](TableReader term_table) {
    ObjectiveTerm term;
    term.metric = read_metric(term_table, metrics);
    term.weight = term_table.positive_or("weight", 1.0);
    term.scenarios = scenario_indices(term_table, "scenarios", evaluated);
    term.aggregate = read_aggregate(term_table, aggregate);
    term_table.finish();
    objective.terms.push_back(std::move(term));
  });
  if (objective.terms.empty()) table.fail("terms", "must hold at least one term");
  return objective;
}

Objective read_objective(const StudyDocument& document, const studies::Study& study,
                         const std::vector<std::string>& evaluated, const std::vector<std::string>& metrics) {
  TableReader root = TableReader::root(document);
  auto table = root.optional_table("objective");
  if (!table) throw InputError(document.name() + ": the study has no [objective] table");
  Objective objective = read_objective_table(document, *table, study, evaluated, metrics);
  table->finish();
  return objective;
}

std::vector<Constraint> read_constraints(const StudyDocument& document,
                                         const std::vector<std::string>& evaluated,
                                         const std::vector<std::string>& metrics) {
  TableReader root = TableReader::root(document);
  std::vector<Constraint> constraints;
  std::set<std::string> names;
  for_each_table(document, root, "constraint", [&](TableReader table) {
    Constraint c;
    c.metric = read_metric(table, metrics);
    const std::string op = table.choice_or("op", {"<=", ">=", "=="}, "<=");
    c.op = op == "<=" ? ConstraintOp::less_equal : op == ">=" ? ConstraintOp::greater_equal : ConstraintOp::equal;
    c.value = table.number("value");
    c.relative = table.boolean_or("relative", false);
    if (c.relative && !(c.value > 0.0)) table.fail("value", "a relative bound must be > 0");
    c.scenarios = scenario_indices(table, "scenarios", evaluated);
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
