// Reads the `fidelity` keys of a study and of its terms and constraints, and checks
// that what a spectral evaluation is asked for has a spectral form: an ISO 8608 road, a
// metric of kSpectralMetricKeys, a controller with a linear counterpart.
#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/spec_reading.hpp"
#include "hydroride/spectral.hpp"

namespace hydroride::optimize {

const char* fidelity_name(Fidelity fidelity) { return fidelity == Fidelity::spectral ? "spectral" : "time"; }

namespace detail {

namespace {

using studies::TableReader;

Fidelity parse_fidelity(TableReader& table, Fidelity fallback) {
  return table.choice_or("fidelity", {"time", "spectral"}, fidelity_name(fallback)) == "spectral" ? Fidelity::spectral
                                                                                                   : Fidelity::time;
}

// Fails on `fidelity` unless each scenario has a road spectrum and each controller a
// linear form (has_linear_form(): the switching laws and clipped_lq have none).
void check_spectral(TableReader& table, const EvaluatedScenarios& evaluated, const std::vector<int>& scenarios,
                    const std::vector<const ControllerParams*>& controllers) {
  for (const int s : scenarios) {
    if (!evaluated.spectral[s])
      table.fail("fidelity", "scenario " + evaluated.names[s] + " is not a steady drive on an ISO 8608 road "
                             "(road = \"iso8608\", speed > 0, no manoeuvre, a load case): the linear model needs "
                             "a road spectrum; evaluate it with fidelity = \"time\"");
  }
  for (const ControllerParams* c : controllers) {
    if (c && !has_linear_form(c->law))
      table.fail("fidelity", "controller " + c->name + " (" + control_law_name(c->law) + ") has no linear form");
  }
}

std::string list_of(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  for (const auto& known : names) {
    if (known == name) return true;
  }
  return false;
}

}  // namespace

MetricCatalog metric_catalog(const Candidate& base, Fidelity fidelity) {
  MetricCatalog catalog;
  catalog.fidelity = fidelity;
  catalog.time = metric_names_of(base);
  catalog.spectral = spectral_metric_names(base);
  return catalog;
}

Fidelity read_fidelity(TableReader& table, const EvaluatedScenarios& evaluated,
                       const std::vector<const ControllerParams*>& controllers) {
  const Fidelity fidelity = parse_fidelity(table, Fidelity::time);
  if (fidelity == Fidelity::spectral) {
    std::vector<int> every;
    for (std::size_t s = 0; s < evaluated.names.size(); ++s) every.push_back(static_cast<int>(s));
    check_spectral(table, evaluated, every, controllers);
  }
  return fidelity;
}

std::string read_metric(TableReader& table, MetricCatalog& catalog, const EvaluatedScenarios& evaluated,
                        const std::vector<int>& scenarios, const ControllerParams* reference) {
  const std::string metric = table.string("metric");
  const Fidelity fidelity = parse_fidelity(table, catalog.fidelity);
  if (catalog.fidelity == Fidelity::spectral && fidelity == Fidelity::time)
    table.fail("fidelity", "the study evaluates every point spectrally (fidelity = \"spectral\"), so no term can be "
                           "simulated; set the study's fidelity to \"time\" to mix the two");
  if (fidelity == Fidelity::time) {
    if (!contains(catalog.time, metric)) table.fail("metric", "not a metric (known: " + list_of(catalog.time) + ")");
    return metric;
  }
  if (!contains(catalog.spectral, metric))
    table.fail("metric", (contains(catalog.time, metric) ? "has no spectral form" : "not a metric") +
                             std::string(" under fidelity = \"spectral\" (metrics with one: ") +
                             list_of(catalog.spectral) + ")");
  if (catalog.fidelity == Fidelity::spectral) return metric;  // checked with the study's key
  std::vector<const ControllerParams*> controllers = catalog.controllers;
  controllers.push_back(reference);
  check_spectral(table, evaluated, scenarios, controllers);
  const std::string column = kSpectralColumnPrefix + metric;
  if (!contains(catalog.spectral_columns, column)) catalog.spectral_columns.push_back(column);
  return column;
}

void promote_all_spectral(OptimizeSpec& spec, const std::vector<Objective*>& objectives) {
  if (spec.fidelity == Fidelity::spectral || spec.spectral_columns.empty()) return;
  const std::string prefix = kSpectralColumnPrefix;
  auto spectral = [&prefix](const std::string& metric) { return metric.rfind(prefix, 0) == 0; };
  for (const Objective* o : objectives) {
    for (const auto& t : o->terms) {
      if (!spectral(t.metric)) return;
    }
  }
  for (const auto& c : spec.constraints) {
    if (!spectral(c.metric)) return;
  }
  for (Objective* o : objectives) {
    for (auto& t : o->terms) t.metric = t.metric.substr(prefix.size());
  }
  for (auto& c : spec.constraints) c.metric = c.metric.substr(prefix.size());
  spec.fidelity = Fidelity::spectral;
  spec.spectral_columns.clear();
}

}  // namespace detail

}  // namespace hydroride::optimize
