// Helpers shared by the readers of the optimiser's study sections (internal header).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/studies/table_reader.hpp"

namespace hydroride::optimize::detail {

// A list of strings under `key`; fails naming the key when it is anything else.
std::vector<std::string> string_list(studies::TableReader& table, std::string_view key);

// The scenarios every point runs: their names and the set (group) each came from.
struct EvaluatedScenarios {
  std::vector<std::string> names, groups;
  std::vector<bool> spectral;  // an ISO 8608 road, with a spectrum for the linear model
};

// What the term and constraint readers check a metric against: the study's fidelity (every
// term's default), the metrics of each kind a candidate reports, and the controllers whose
// laws a spectral term evaluates. A spectral term of a time-domain study adds its column
// (spectral_<metric>) to `spectral_columns`.
struct MetricCatalog {
  Fidelity fidelity = Fidelity::time;
  std::vector<std::string> time, spectral;
  std::vector<const ControllerParams*> controllers;  // the designed one first
  std::vector<std::string> spectral_columns;
};
MetricCatalog metric_catalog(const Candidate& base, Fidelity fidelity);

// When every term and constraint of a time-domain study reads a spectral_<metric>
// column, the study is spectral: nothing needs simulating. Turns spec (and the terms of
// `objectives`) into the spectral study they are, the columns back to the metrics'
// names; a study that mixes the two stays as it is.
void promote_all_spectral(OptimizeSpec& spec, const std::vector<Objective*>& objectives);

// The `fidelity` key of [optimize] or [pareto]. "spectral" fails naming the key unless
// every evaluated scenario is an ISO 8608 road and every controller of the catalog has
// a linear form.
Fidelity read_fidelity(studies::TableReader& table, const EvaluatedScenarios& evaluated,
                       const std::vector<const ControllerParams*>& controllers);
// The `metric` (and `fidelity`) keys of a term or constraint over `scenarios`: the column
// of the results it reads. `reference`: the controller it is normalised by (or null).
std::string read_metric(studies::TableReader& table, MetricCatalog& catalog, const EvaluatedScenarios& evaluated,
                        const std::vector<int>& scenarios, const ControllerParams* reference);

// Names of a `scenarios` list (scenarios, or sets for all their members) resolved to
// indices into `evaluated`; a name outside it fails naming the key. Absent key: every index.
std::vector<int> scenario_indices(studies::TableReader& table, std::string_view key,
                                  const EvaluatedScenarios& evaluated);

// Reads the `scenarios` key of [optimize] or [pareto] into spec.scenarios and their
// weights; returns their names and groups.
EvaluatedScenarios read_evaluated_scenarios(const studies::StudyDocument& document, studies::TableReader& table,
                                            const studies::Study& study, OptimizeSpec& spec);
// Fills spec.validation (the validation scenarios of the evaluated kinds), their weights
// and each constraint's validation scenarios (after the constraints are read).
void link_validation(const studies::Study& study, OptimizeSpec& spec);

// The validation scenarios (positions in `validation`, indices into Study::validation)
// of the same kind as any of the `training` scenarios (positions in `evaluated`, indices
// into Study::scenarios): the same scenario table up to the road seed.
std::vector<int> validation_of(const std::vector<int>& training, const std::vector<int>& evaluated,
                               const studies::Study& study, const std::vector<int>& validation);

// True for [A-Za-z0-9_]+: such a name is safe as a CSV column and a JSON key.
bool is_plain_name(std::string_view name);

// %.17g: the shortest text that reads back as the same double.
std::string exact_number(double value);

// The tables of an array of tables (`[[name]]` or `name = [{...}, ...]`), each read as
// "<path>[k]" so messages say which one.
template <typename Read>
void for_each_table(const studies::StudyDocument& document, studies::TableReader& parent, std::string_view key,
                    Read read) {
  parent.skip(key);
  const auto* node = parent.node(key);
  if (!node) return;
  const auto* array = node->as_array();
  if (!array) parent.fail(key, "expected an array of tables");
  for (std::size_t k = 0; k < array->size(); ++k) {
    const auto* table = array->get(k)->as_table();
    if (!table) parent.fail(key, "expected an array of tables");
    read(studies::TableReader(document, *table, parent.key_path(key) + "[" + std::to_string(k) + "]"));
  }
}

// Terms, aggregate and reference of one objective table (the caller finishes it).
Objective read_objective_table(const studies::StudyDocument& document, studies::TableReader& table,
                               const studies::Study& study, const EvaluatedScenarios& evaluated,
                               MetricCatalog& metrics);
// An aggregate's keys (aggregate, q, k, event) of a term or constraint table.
studies::AggregateSpec read_aggregate(studies::TableReader& table, const studies::AggregateSpec& fallback,
                                      bool constraint, const std::string& metric);

// Readers of the sections, in the order read_optimize_spec calls them.
std::vector<DesignVariable> read_design(const studies::StudyDocument& document, const Candidate& base,
                                        std::vector<double>& start);
Objective read_objective(const studies::StudyDocument& document, const studies::Study& study,
                         const EvaluatedScenarios& evaluated, MetricCatalog& metrics);
std::vector<Constraint> read_constraints(const studies::StudyDocument& document, const EvaluatedScenarios& evaluated,
                                         MetricCatalog& metrics);

}  // namespace hydroride::optimize::detail
