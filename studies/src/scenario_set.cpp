// Expansion of [scenario_set.<name>] tables into member scenario tables (grid and sample).
#include "hydroride/studies/scenario_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <sstream>

#include <boost/math/distributions/normal.hpp>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/integer_range.hpp"
#include "hydroride/studies/table_reader.hpp"

namespace hydroride::studies {

namespace {

// One grid axis or sampled variable: the scenario key and its values, in order.
struct Axis {
  std::string key;
  toml::array values;
  std::vector<double> weights;  // empty: all 1
};

// Weights scaled by a power of two (exact: the shares, and every draw made from them, are
// unchanged) so that the largest is in [0.5, 1): their cumulative sums cannot overflow
// ([1e308, 1e308]) and the draws depend on the shares only, not on the scale.
void scale_to_unit(std::vector<double>& weights) {
  double largest = 0.0;
  for (const double w : weights) largest = std::max(largest, w);
  if (!(largest > 0.0)) return;
  int exponent = 0;
  std::frexp(largest, &exponent);
  for (double& w : weights) w = std::ldexp(w, -exponent);
}

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// "a..b" (integers, inclusive), a list, or { from, to, step } (numbers).
toml::array axis_values(TableReader& grid, const std::string& key) {
  const toml::node* node = grid.node(key);
  toml::array values;
  if (const auto* text = node->as_string()) {
    const std::optional<IntegerRange> range = integer_range(text->get());
    if (!range) grid.fail(key, "expected a list, a range of integers \"a..b\" or { from, to, step }");
    if (range->last < range->first) grid.fail(key, "a range with no members (a..b needs a <= b)");
    if (range->count() > 100000) grid.fail(key, "a range of more than 100000 members");
    for (long long v = range->first; v <= range->last; ++v) values.push_back(static_cast<std::int64_t>(v));
  } else if (const auto* list = node->as_array()) {
    if (list->empty()) grid.fail(key, "a list with no members");
    for (const auto& item : *list) {
      if (item.is_table() || item.is_array()) grid.fail(key, "expected a list of numbers, strings or booleans");
      values.push_back(item);
    }
  } else if (node->is_table()) {
    TableReader range = grid.table(key);
    const double from = range.number("from"), to = range.number("to"), step = range.number("step");
    if (!(step > 0.0)) range.fail("step", "must be > 0");
    if (to < from) range.fail("to", "a range with no members (needs to >= from)");
    const double count = std::floor((to - from) / step * (1.0 + 1e-12)) + 1.0;
    if (count > 100000) range.fail("step", "a range of more than 100000 members");
    for (int k = 0; k < static_cast<int>(count); ++k) values.push_back(from + k * step);
    range.finish();
  } else {
    grid.fail(key, "expected a list, a range of integers \"a..b\" or { from, to, step }");
  }
  return values;
}

double normal_cdf(double x) { return boost::math::cdf(boost::math::normal(), x); }
double normal_inverse(double p) { return boost::math::quantile(boost::math::normal(), p); }

// A sampled variable: draws values for the members from a uniform number in (0, 1).
struct Variable {
  std::string key, distribution;
  double a = 0, b = 0, lower = 0, upper = 0;  // parameters by distribution
  toml::array values;                          // discrete and sequence
  std::vector<double> cumulative;              // discrete: cumulative weights

  void append_draw(double u, int member, toml::array& out) const {
    if (distribution == "uniform") {
      out.push_back(lower + u * (upper - lower));
    } else if (distribution == "normal") {
      out.push_back(a + b * normal_inverse(u));
    } else if (distribution == "truncated_normal") {
      // Inverse CDF of the normal restricted to [lower, upper], clamped against rounding.
      const double pa = normal_cdf((lower - a) / b), pb = normal_cdf((upper - a) / b);
      const double x = a + b * normal_inverse(pa + u * (pb - pa));
      out.push_back(std::clamp(x, lower, upper));
    } else if (distribution == "discrete") {
      const double target = u * cumulative.back();
      std::size_t k = 0;
      while (k + 1 < cumulative.size() && cumulative[k] < target) ++k;
      out.push_back(*values.get(k));
    } else {  // sequence
      out.push_back(*values.get(static_cast<std::size_t>(member)));
    }
  }
};

Variable read_variable(TableReader sample, const std::string& key, int count) {
  Variable v;
  v.key = key;
  TableReader t = sample.table(key);
  v.distribution = t.choice_or("distribution", {"uniform", "normal", "truncated_normal", "discrete", "sequence"}, "");
  if (v.distribution.empty())
    t.fail("distribution", "missing (uniform, normal, truncated_normal, discrete or sequence)");
  if (v.distribution == "uniform") {
    v.lower = t.number("lower");
    v.upper = t.number("upper");
    if (!(v.upper > v.lower)) t.fail("upper", "must exceed lower");
  } else if (v.distribution == "normal" || v.distribution == "truncated_normal") {
    v.a = t.number("mean");
    v.b = t.number("std");
    if (!(v.b > 0.0)) t.fail("std", "must be > 0");
    if (v.distribution == "truncated_normal") {
      v.lower = t.number("lower");
      v.upper = t.number("upper");
      if (!(v.upper > v.lower)) t.fail("upper", "must exceed lower");
      const double mass = normal_cdf((v.upper - v.a) / v.b) - normal_cdf((v.lower - v.a) / v.b);
      if (!(mass > 1e-9)) t.fail("lower", "the bounds hold no probability of the normal (mean, std)");
    }
  } else {
    if (!t.has("values")) t.fail("values", "missing (the values to draw from)");
    t.skip("values");
    v.values = axis_values(t, "values");
    if (v.distribution == "sequence") {
      if (static_cast<int>(v.values.size()) != count)
        t.fail("values", "a sequence needs one value per sample (count = " + std::to_string(count) + ", got " +
                             std::to_string(v.values.size()) + ")");
    } else {
      std::vector<double> weights(v.values.size(), 1.0);
      if (t.has("weights")) {
        weights = t.number_array("weights");
        if (weights.size() != v.values.size()) t.fail("weights", "needs one weight per value");
        for (const double w : weights) {
          if (!(w >= 0.0) || !std::isfinite(w)) t.fail("weights", "weights must be finite and >= 0");
        }
      }
      scale_to_unit(weights);
      double total = 0.0;
      for (const double w : weights) v.cumulative.push_back(total += w);
      if (!(total > 0.0)) t.fail("weights", "the weights sum to zero");
    }
  }
  t.finish();
  return v;
}

// Uniform in (0, 1) from 53 random bits, the same on every platform (std's
// distributions are not specified bit for bit; the engine is).
double uniform_open(std::mt19937_64& engine) {
  return (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53;
}

}  // namespace

std::string member_value_text(const toml::node& node) {
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return format_number(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  return "?";
}

std::string scenario_table_text(const toml::table& table, bool without_seed) {
  toml::table copy = table;
  if (without_seed) copy.erase("seed");
  std::ostringstream out;
  out << copy;
  return out.str();
}

namespace {

// A set's templates: the [scenario.<name>] tables its members copy, the first axis of its
// grid.
Axis read_templates(TableReader& set, const toml::table* scenarios) {
  Axis templates{"template", {}, {}};
  set.skip("template");
  const toml::node* t = set.node("template");
  if (!t) set.fail("template", "missing (the [scenario.<name>] table the members copy)");
  if (t->is_string()) {
    templates.values.push_back(*t->value<std::string>());
  } else if (const auto* list = t->as_array(); list && !list->empty()) {
    for (const auto& item : *list) {
      if (!item.is_string()) set.fail("template", "expected a scenario name or a list of them");
      templates.values.push_back(item);
    }
  } else {
    set.fail("template", "expected a scenario name or a non-empty list of them");
  }
  for (const auto& item : templates.values) {
    const std::string tname = *item.value<std::string>();
    if (!scenarios || !scenarios->get_as<toml::table>(tname))
      set.fail("template", "'" + tname + "' has no [scenario." + tname + "] table");
  }
  return templates;
}

// The set's [grid]: an axis per key.
std::vector<Axis> read_grid(TableReader& set) {
  std::vector<Axis> axes;
  if (auto grid = set.optional_table("grid")) {
    for (const auto& key : grid->keys()) {
      if (key == "template") grid->fail(key, "list the templates in the set's own template key");
      grid->skip(key);
      axes.push_back({key, axis_values(*grid, key), {}});
    }
    if (axes.empty()) grid->fail_table("an empty grid: give at least one key with a list or range");
    grid->finish();
  }
  return axes;
}

// The set's [weights]: one per value of an axis of the grid, or of the templates.
void read_axis_weights(TableReader& set, Axis& templates, std::vector<Axis>& axes) {
  if (auto weights = set.optional_table("weights")) {
    for (const auto& key : weights->keys()) {
      Axis* axis = key == "template" ? &templates : nullptr;
      for (auto& a : axes) {
        if (a.key == key) axis = &a;
      }
      if (!axis) weights->fail(key, "not a key of the set's grid (nor template)");
      axis->weights = weights->number_array(key);
      if (axis->weights.size() != axis->values.size())
        weights->fail(key, "needs one weight per value (" + std::to_string(axis->values.size()) + ")");
      for (const double w : axis->weights) {
        if (!(w > 0.0) || !std::isfinite(w)) weights->fail(key, "weights must be finite and > 0");
      }
    }
    weights->finish();
  }
}

// The set's [sample]: its variables and their values, drawn once, member by member,
// variables in key order.
struct Samples {
  int count = 0;  // 0: the set samples nothing
  std::vector<Variable> variables;
  std::vector<toml::array> draws;  // per sample, the variables' values
};

Samples read_samples(TableReader& set, const std::vector<Axis>& axes) {
  Samples drawn;
  if (auto sample = set.optional_table("sample")) {
    if (!sample->has("count")) sample->fail("count", "missing (the number of members to draw)");
    drawn.count = static_cast<int>(sample->integer_or("count", 0, 1, 100000));
    // The draws' own seed: not "seed", which is the scenario key of the road's seed.
    const auto seed = static_cast<std::uint64_t>(sample->integer_or("sample_seed", 1, 0, INT64_MAX));
    for (const auto& key : sample->keys()) {
      if (key == "count" || key == "sample_seed") continue;
      sample->skip(key);
      if (!sample->node(key)->is_table())
        sample->fail(key, "expected a distribution table { distribution = \"...\", ... }");
      for (const auto& a : axes) {
        if (a.key == key) sample->fail(key, "is also a grid key; vary it in one of the two");
      }
      drawn.variables.push_back(read_variable(*sample, key, drawn.count));
    }
    if (drawn.variables.empty()) sample->fail_table("samples nothing: give at least one variable's distribution");
    std::mt19937_64 engine(seed);
    for (int i = 0; i < drawn.count; ++i) {
      toml::array values;
      for (const auto& v : drawn.variables) v.append_draw(uniform_open(engine), i, values);
      drawn.draws.push_back(std::move(values));
    }
    sample->finish();
  }
  return drawn;
}

// The members, the product of the templates, then the grid's keys (last fastest), then the
// samples; each weighs the set's weight times its values' weights.
std::vector<ScenarioMember> members_of(const TableReader& set, const std::string& name, const toml::table* scenarios,
                                       const Axis& templates, const std::vector<Axis>& axes, double set_weight,
                                       const Samples& drawn) {
  std::vector<const Axis*> all{&templates};
  for (const auto& a : axes) all.push_back(&a);
  std::size_t total = 1;
  for (const Axis* a : all) total *= a->values.size();
  const std::size_t samples = drawn.count > 0 ? static_cast<std::size_t>(drawn.count) : 1;
  if (total * samples > 100000) set.fail_table("expands to more than 100000 members");
  std::vector<ScenarioMember> members;
  std::vector<std::size_t> index(all.size(), 0);
  for (std::size_t g = 0; g < total; ++g) {
    std::size_t rest = g;
    for (std::size_t k = all.size(); k-- > 0;) {
      index[k] = rest % all[k]->values.size();
      rest /= all[k]->values.size();
    }
    const std::string tname = *templates.values.get(index[0])->value<std::string>();
    ScenarioMember base;
    base.group = name;
    // Messages name the template's key (where a value not in the grid was written); the
    // scenario reader adds which member of which set it was.
    base.path = "scenario." + tname;
    base.template_name = tname;
    base.table = *scenarios->get_as<toml::table>(tname);
    base.name = tname;
    base.weight = set_weight;
    for (std::size_t k = 0; k < all.size(); ++k) {
      const Axis& a = *all[k];
      if (!a.weights.empty()) base.weight *= a.weights[index[k]];
      // The members' weights are reported as written (their shares are taken, scale-free,
      // by set_statistics); a product of them past a double's range has no share.
      if (!(std::isfinite(base.weight) && base.weight > 0.0))
        set.fail_table("the weights of the set and its axes multiply past a double's range for member " +
                       std::to_string(g + 1) + ": scale them down (only their shares matter)");
      if (k == 0) continue;
      const toml::node& value = *a.values.get(index[k]);
      base.table.insert_or_assign(a.key, value);
      base.name += "/" + a.key + "=" + member_value_text(value);
    }
    if (drawn.count == 0) {
      members.push_back(std::move(base));
      continue;
    }
    for (int i = 0; i < drawn.count; ++i) {
      ScenarioMember m = base;
      m.name += "/sample=" + std::to_string(i + 1);
      for (std::size_t v = 0; v < drawn.variables.size(); ++v) {
        const toml::node& value = *drawn.draws[i].get(v);
        m.table.insert_or_assign(drawn.variables[v].key, value);
        m.name += "/" + drawn.variables[v].key + "=" + member_value_text(value);
      }
      members.push_back(std::move(m));
    }
  }
  return members;
}

}  // namespace

std::vector<ScenarioMember> expand_scenario_entry(const StudyDocument& document, const std::string& name) {
  const toml::table& root = document.root();
  const auto* scenarios = root.get_as<toml::table>("scenario");
  const auto* sets = root.get_as<toml::table>("scenario_set");
  const bool is_scenario = scenarios && scenarios->get_as<toml::table>(name);
  const bool is_set = sets && sets->get_as<toml::table>(name);
  if (is_scenario && is_set)
    throw InputError(document.origin("scenario_set." + name) + ": [scenario_set." + name +
                     "]: a [scenario." + name + "] has the same name; give the set another");
  if (is_scenario) {
    ScenarioMember m;
    m.name = m.group = m.template_name = name;
    m.path = "scenario." + name;
    m.table = *scenarios->get_as<toml::table>(name);
    return {m};
  }
  if (!is_set) throw InputError(document.name() + ": no [scenario." + name + "] or [scenario_set." + name + "] table");

  const std::string path = "scenario_set." + name;
  TableReader set(document, *sets->get_as<toml::table>(name), path);
  Axis templates = read_templates(set, scenarios);
  const double set_weight = set.positive_or("weight", 1.0);
  std::vector<Axis> axes = read_grid(set);
  read_axis_weights(set, templates, axes);
  const Samples drawn = read_samples(set, axes);
  if (axes.empty() && drawn.variables.empty() && templates.values.size() < 2)
    set.fail_table("an empty set: give a [" + path + ".grid] or a [" + path + ".sample]");
  set.finish();
  return members_of(set, name, scenarios, templates, axes, set_weight, drawn);
}

}  // namespace hydroride::studies
