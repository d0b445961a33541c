// Scenario sets: many scenarios written as one, from a template. A set expands, at the
// level of the study file, into one scenario table per member, which is then read and
// checked like any hand-written [scenario.<name>] table.
//
// The keys of [scenario_set.<name>] (template, weight, grid, weights, sample and its
// distributions), with an example, are documented in docs/study-files.md.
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
