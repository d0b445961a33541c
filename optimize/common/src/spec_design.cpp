// Reads the [design.<name>] tables: the variables, their keys, bounds, scale and start.
// Each bound is also put through the study loader, as if the file had set the key to
// it, so a bound the loader would reject (a precharge below the atmosphere, a negative
// gain) is an error here rather than a wasted search.
#include <algorithm>
#include <cstdio>
#include <set>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/spec_reading.hpp"

namespace hydroride::optimize::detail {

namespace {

using studies::StudyDocument;
using studies::TableReader;

std::vector<std::string> read_keys(TableReader& table) {
  if (table.has("key") && table.has("keys")) table.fail("keys", "give key or keys, not both");
  if (table.has("key")) return {table.string("key")};
  if (!table.has("keys")) table.fail_table("needs key = \"...\" or keys = [...]");
  auto keys = string_list(table, "keys");
  if (keys.empty()) table.fail("keys", "must name at least one key");
  return keys;
}

// The loader's verdict on `bound` for every key of the variable.
void check_bound_with_loader(const StudyDocument& document, const DesignVariable& v, double bound,
                             TableReader& table, std::string_view which) {
  StudyDocument copy = document;
  for (const auto& key : v.keys) copy.apply_override(key + "=" + exact_number(bound));
  try {
    studies::load_study(copy);
  } catch (const InputError& error) {
    // The loader names the override as the value's origin; the bound is the origin here.
    std::string why = error.what();
    if (why.rfind("--set: ", 0) == 0) why.erase(0, 7);
    table.fail(which, "not a valid value (" + why + ")");
  }
}

DesignVariable read_variable(TableReader table, const std::string& name, const Candidate& base,
                             double& start) {
  DesignVariable v;
  v.name = name;
  v.keys = read_keys(table);
  const std::string keys_key = table.has("key") ? "key" : "keys";
  std::set<std::string> seen;
  for (const auto& key : v.keys) {
    if (!is_design_key(base, key))
      table.fail(keys_key, "'" + key + "' is not a numeric key of the truck, its struts or controller '" +
                               base.controller.name +
                               "' (keys look like strut.front.precharge_Pa, truck.rear.tyre_stiffness_Npm, "
                               "controller." + base.controller.name + ".c_sky_front_Nspm)");
    if (!seen.insert(key).second) table.fail(keys_key, "'" + key + "' is listed twice");
  }
  v.lower = table.number("lower");
  v.upper = table.number("upper");
  if (!(v.lower < v.upper)) table.fail("upper", "must exceed lower = " + exact_number(v.lower));
  v.scale = table.choice_or("scale", {"linear", "log"}, "linear") == "log" ? Scale::log : Scale::linear;
  if (v.scale == Scale::log && !(v.lower > 0.0)) table.fail("lower", "must be > 0 on a log scale");
  Candidate copy = base;
  const double study_value = *candidate_value(copy, v.keys.front());
  if (table.has("start")) {
    start = table.number("start");
    if (start < v.lower || start > v.upper)
      table.fail("start", "must lie within [lower, upper] = [" + exact_number(v.lower) + ", " +
                              exact_number(v.upper) + "]");
  } else {
    start = std::clamp(study_value, v.lower, v.upper);
  }
  table.finish();
  return v;
}

}  // namespace

std::vector<DesignVariable> read_design(const StudyDocument& document, const Candidate& base,
                                        std::vector<double>& start) {
  TableReader root = TableReader::root(document);
  auto design = root.optional_table("design");
  if (!design || design->keys().empty())
    throw InputError(document.name() + ": the study has no [design.<name>] table: nothing to optimise");
  std::vector<DesignVariable> variables;
  std::set<std::string> all_keys;
  for (const auto& name : design->keys()) {
    if (!is_plain_name(name)) design->fail(name, "a design variable's name must be letters, digits and _");
    double value = 0.0;
    variables.push_back(read_variable(design->table(name), name, base, value));
    start.push_back(value);
    for (const auto& key : variables.back().keys) {
      if (!all_keys.insert(key).second)
        design->fail(name, "sets '" + key + "', which another design variable sets too");
    }
  }
  // Bounds through the loader last, once the cheap checks have passed.
  for (std::size_t i = 0; i < variables.size(); ++i) {
    TableReader table = design->table(variables[i].name);
    check_bound_with_loader(document, variables[i], variables[i].lower, table, "lower");
    check_bound_with_loader(document, variables[i], variables[i].upper, table, "upper");
  }
  return variables;
}

}  // namespace hydroride::optimize::detail
