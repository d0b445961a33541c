// Scenario sets: many scenarios written as one, from a template. A set expands, at the
// level of the study file, into one scenario table per member, which is then read and
// checked like any hand-written [scenario.<name>] table.
//
//   [scenario_set.class_c_roads]
//   template = "class_c_50kmh"        a [scenario.<name>] table, or a list of them (a grid axis)
//   weight = 1.0                      optional: multiplies every member's weight
//   [scenario_set.class_c_roads.grid] the template crossed with every list (the product)
//   seed = "1..16"                    integers a..b inclusive,
//   load_case = ["loaded", "empty"]   a list of values,
//   speed_kmh = { from = 30.0, to = 50.0, step = 10.0 }   or a range of numbers
//   [scenario_set.class_c_roads.weights]   optional: each grid value's share of operating
//   load_case = [0.7, 0.3]            time (a member's weight is the product of its values')
//   [scenario_set.class_c_roads.sample]    optional: N members drawn with a seed of their own
//   count = 32                        (crossed with the grid when both are given)
//   sample_seed = 7                   the draws' own seed (seed is the road's)
//   payload_fraction = { distribution = "truncated_normal", mean = 1.0, std = 0.07,
//                        lower = 0.8, upper = 1.2 }
//   gas_temperature_K = { distribution = "uniform", lower = 263.0, upper = 313.0 }
//   load_case = { distribution = "discrete", values = ["loaded", "empty"], weights = [0.6, 0.4] }
//   seed = { distribution = "sequence", values = "101..132" }   the i-th member takes the i-th
//   (distributions: uniform, normal, truncated_normal, discrete, sequence)
//
// Member names are stable and say what varies: "class_c_50kmh/seed=7/load_case=empty",
// and, for sampled members, "class_c_50kmh/sample=3/payload_fraction=1.052".
#pragma once

#include <string>
#include <vector>

#include <toml++/toml.h>

#include "hydroride/studies/study_document.hpp"

namespace hydroride::studies {

// One scenario of a study before it is read: its table and where it came from.
struct ScenarioMember {
  std::string name;        // the scenario's name in reports
  std::string group;       // the entry of the study's scenario list it came from
  std::string path;        // key path for messages: its template's ("scenario.<template>")
  std::string template_name;  // the [scenario.<name>] table it copies (its own name when hand-written)
  toml::table table;       // the scenario's keys
  double weight = 1.0;     // its share of operating time within the aggregates
};

// The members of [scenario.<name>] (one) or [scenario_set.<name>] (its expansion), in a
// stable order: the grid's product with the last key fastest, then the samples. Throws
// InputError naming the key for an empty set, a range with no members, bad weights or a
// distribution with bad parameters.
std::vector<ScenarioMember> expand_scenario_entry(const StudyDocument& document, const std::string& name);

// Canonical text of a scenario table, leaving out `seed` when `without_seed`: two
// members with the same text (with the seed) drive the same road; members whose text
// without the seed is the same differ only in the realization of their road.
std::string scenario_table_text(const toml::table& table, bool without_seed);

// The table's value as a short text for names ("7", "1.052", "empty").
std::string member_value_text(const toml::node& node);

}  // namespace hydroride::studies
