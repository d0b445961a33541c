// Helpers shared by the readers of the optimiser's study sections (internal header).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hydroride/optimize/optimize_spec.hpp"
#include "hydroride/studies/table_reader.hpp"

namespace hydroride::optimize::detail {

// A list of strings under `key`; fails naming the key when it is anything else.
std::vector<std::string> string_list(studies::TableReader& table, std::string_view key);

// Names of a `scenarios` list resolved to indices into `evaluated` (the scenarios every
// point runs); a name outside it fails naming the key. Absent key: every index.
std::vector<int> scenario_indices(studies::TableReader& table, std::string_view key,
                                  const std::vector<std::string>& evaluated);

// True for [A-Za-z0-9_]+: such a name is safe as a CSV column and a JSON key.
bool is_plain_name(std::string_view name);

// %.17g: the shortest text that reads back as the same double.
std::string exact_number(double value);

// Readers of the sections, in the order read_optimize_spec calls them.
std::vector<DesignVariable> read_design(const studies::StudyDocument& document, const Candidate& base,
                                        std::vector<double>& start);
Objective read_objective(const studies::StudyDocument& document, const studies::Study& study,
                         const std::vector<std::string>& evaluated, const std::vector<std::string>& metrics);
std::vector<Constraint> read_constraints(const studies::StudyDocument& document,
                                         const std::vector<std::string>& evaluated,
                                         const std::vector<std::string>& metrics);

}  // namespace hydroride::optimize::detail
