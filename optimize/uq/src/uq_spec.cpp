// Reads [uncertain.*], [sensitivity] and [uncertainty]: every value checked where it
// enters, every error one line naming the file, the key and the value.
#include "hydroride/optimize/uq/uq_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "hydroride/design_space.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/studies/number_text.hpp"
#include "hydroride/studies/table_reader.hpp"

namespace hydroride::optimize::uq {

namespace {

using studies::StudyDocument;
using studies::TableReader;

std::string number_text(double value) { return studies::number_text("%.6g", value); }

std::vector<std::string> strings(TableReader& table, std::string_view key) {
  const auto* node = table.node(key);
  table.skip(key);
  const auto* array = node ? node->as_array() : nullptr;
  if (!array) table.fail(key, "expected an array of strings");
  std::vector<std::string> result;
  for (const auto& item : *array) {
    const auto* text = item.as_string();
    if (!text) table.fail(key, "expected an array of strings");
    result.push_back(text->get());
  }
  return result;
}

bool plain_name(std::string_view name) {
  if (name.empty()) return false;
  for (const char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

// The distribution of [uncertain.<name>], its parameters checked.
OT::Distribution read_distribution(TableReader& table, std::string& law) {
  const std::string kind =
      table.choice_or("distribution", {"uniform", "normal", "lognormal", "triangular", "truncated_normal"}, "");
  if (kind.empty()) table.fail_table("needs distribution = \"uniform\", \"normal\", \"lognormal\", \"triangular\" or \"truncated_normal\"");
  const auto bounds = [&](double& lower, double& upper) {
    lower = table.number("lower");
    upper = table.number("upper");
    if (!(lower < upper)) table.fail("upper", "must exceed lower = " + number_text(lower));
  };
  if (kind == "uniform") {
    double lower, upper;
    bounds(lower, upper);
    law = "uniform(" + number_text(lower) + ", " + number_text(upper) + ")";
    return OT::Uniform(lower, upper);
  }
  if (kind == "normal") {
    const double mean = table.number("mean"), std = table.positive("std");
    law = "normal(mean " + number_text(mean) + ", std " + number_text(std) + ")";
    return OT::Normal(mean, std);
  }
  if (kind == "lognormal") {
    const double mean_log = table.number("mean_log"), std_log = table.positive("std_log");
    law = "lognormal(mean_log " + number_text(mean_log) + ", std_log " + number_text(std_log) + ")";
    return OT::LogNormal(mean_log, std_log);
  }
  if (kind == "triangular") {
    double lower, upper;
    bounds(lower, upper);
    const double mode = table.number("mode");
    if (!(mode >= lower && mode <= upper))
      table.fail("mode", "must lie in [lower, upper] = [" + number_text(lower) + ", " + number_text(upper) + "]");
    law = "triangular(" + number_text(lower) + ", " + number_text(mode) + ", " + number_text(upper) + ")";
    return OT::Triangular(lower, mode, upper);
  }
  const double mean = table.number("mean"), std = table.positive("std");
  double lower, upper;
  bounds(lower, upper);
  law = "truncated_normal(mean " + number_text(mean) + ", std " + number_text(std) + ", [" + number_text(lower) +
        ", " + number_text(upper) + "])";
  return OT::TruncatedNormal(mean, std, lower, upper);
}

UncertainParameter read_parameter(TableReader table, const std::string& name, const Candidate& base,
                                  const OptimizeSpec& spec) {
  UncertainParameter p;
  p.name = name;
  if (table.has("key") && table.has("keys")) table.fail("keys", "give key or keys, not both");
  if (!table.has("key") && !table.has("keys")) table.fail_table("needs key = \"...\" or keys = [...]");
  const std::string keys_key = table.has("key") ? "key" : "keys";
  p.keys = table.has("key") ? std::vector<std::string>{table.string("key")} : strings(table, "keys");
  if (p.keys.empty()) table.fail(keys_key, "must name at least one key");
  p.factor = table.boolean_or("factor", false);
  const bool scenario_key = p.keys.front() == kPayloadKey || p.keys.front() == kGasTemperatureKey;
  if (scenario_key) {
    if (p.keys.size() != 1) table.fail(keys_key, "a scenario key stands alone");
    if (p.factor) table.fail("factor", "a scenario key is set, not scaled");
    p.target = p.keys.front() == kPayloadKey ? UncertainTarget::payload_fraction : UncertainTarget::gas_temperature;
  }
  std::set<std::string> seen;
  for (const auto& key : p.keys) {
    if (!scenario_key && !is_design_key(base, key))
      table.fail(keys_key, "'" + key + "' is not a numeric key of the truck, its struts or controller '" +
                               base.controller.name + "', nor " + kPayloadKey + " or " + kGasTemperatureKey +
                               " (keys look like strut.front.precharge_Pa)");
    if (!seen.insert(key).second) table.fail(keys_key, "'" + key + "' is listed twice");
    for (const auto& v : spec.variables) {
      for (const auto& k : v.keys) {
        if (k == key && !p.factor)
          table.fail(keys_key, "'" + key + "' is also the design variable " + v.name +
                                   " (an uncertainty on a designed value needs factor = true)");
      }
    }
  }
  p.distribution = read_distribution(table, p.law);
  p.distribution.setDescription(OT::Description(1, name));
  if (p.target == UncertainTarget::payload_fraction && p.distribution.getRange().getLowerBound()[0] < 0.0)
    table.fail("distribution", "the payload fraction must be >= 0: choose a law bounded below at 0 or more");
  if (p.target == UncertainTarget::gas_temperature && p.distribution.getRange().getLowerBound()[0] <= 0.0)
    table.fail("distribution", "a gas temperature must be > 0 K: choose a law bounded below above 0");
  table.finish();
  return p;
}

studies::AggregateSpec read_aggregate(TableReader& table, studies::AggregateKind fallback) {
  studies::AggregateSpec spec;
  const std::string text = table.choice_or("aggregate", {"mean", "worst", "quantile", "cvar", "mean_plus_k_std"},
                                           studies::aggregate_kind_name(fallback));
  spec.kind = *studies::parse_aggregate_kind(text);
  spec.q = table.in_range_or("q", 1e-9, 1.0 - 1e-9, 0.9);
  spec.k = table.number_or("k", 1.0);
  return spec;
}

int metric_index(TableReader& table, std::string_view key, const std::string& metric,
                 const std::vector<std::string>& metrics) {
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    if (metrics[i] == metric) return static_cast<int>(i);
  }
  // A spectral study's candidates report only the metrics with a spectral form.
  const bool spectral = std::find(metrics.begin(), metrics.end(), "max_stroke_use") == metrics.end();
  if (spectral) {
    std::string list;
    for (const auto& m : metrics) list += (list.empty() ? "" : ", ") + m;
    table.fail(key, "'" + metric + "' has no spectral form or is not a metric (the study's fidelity is \"spectral\"; "
                    "metrics with one: " + list + ")");
  }
  table.fail(key, "'" + metric + "' is not a metric of the candidate (metrics look like rms_heave_acc_mps2, "
                  "max_stroke_use, bumpstop_hits; `hydroride simulate` lists them)");
}

std::vector<OutputSpec> read_outputs(TableReader& table, const std::vector<std::string>& metrics) {
  if (!table.has("metrics")) table.fail_table("needs metrics = [\"rms_heave_acc_mps2\", ...]");
  const auto names = strings(table, "metrics");
  if (names.empty()) table.fail("metrics", "must name at least one metric");
  const studies::AggregateSpec aggregate = read_aggregate(table, studies::AggregateKind::mean);
  std::vector<OutputSpec> outputs;
  std::set<std::string> seen;
  for (const auto& name : names) {
    if (!seen.insert(name).second) table.fail("metrics", "'" + name + "' is listed twice");
    outputs.push_back({name, metric_index(table, "metrics", name, metrics), aggregate});
  }
  return outputs;
}

std::uint64_t read_seed(TableReader& table) {
  return static_cast<std::uint64_t>(table.integer_or("seed", 1, 0, 2147483647));
}

}  // namespace

std::string output_name(const OutputSpec& output) {
  if (output.aggregate.kind == studies::AggregateKind::mean) return output.metric;
  return output.metric + "." + studies::aggregate_kind_name(output.aggregate.kind);
}

std::vector<UncertainParameter> read_uncertain(const StudyDocument& document, const Candidate& base,
                                               const OptimizeSpec& spec) {
  TableReader root = TableReader::root(document);
  std::vector<UncertainParameter> result;
  auto section = root.optional_table("uncertain");
  if (!section) return result;
  for (const auto& name : section->keys()) {  // keys() is sorted: a stable input order
    if (!plain_name(name)) section->fail(name, "an uncertain parameter's name must be [A-Za-z0-9_]+");
    result.push_back(read_parameter(section->table(name), name, base, spec));
  }
  int payload = 0, temperature = 0;
  for (const auto& p : result) {
    payload += p.target == UncertainTarget::payload_fraction;
    temperature += p.target == UncertainTarget::gas_temperature;
  }
  if (payload > 1 || temperature > 1)
    section->fail_table(std::string("names ") + (payload > 1 ? kPayloadKey : kGasTemperatureKey) + " twice");
  return result;
}

SensitivitySpec read_sensitivity_spec(const StudyDocument& document, const std::vector<std::string>& metrics,
                                      bool has_uncertain, bool has_design) {
  TableReader root = TableReader::root(document);
  auto table = root.optional_table("sensitivity");
  if (!table) throw InputError(document.name() + ": the study has no [sensitivity] table");
  SensitivitySpec spec;
  if (table->has("methods")) {
    const auto methods = strings(*table, "methods");
    spec.morris = spec.sobol = false;
    for (const auto& m : methods) {
      if (m == "morris") spec.morris = true;
      else if (m == "sobol") spec.sobol = true;
      else table->fail("methods", "'" + m + "' is not a method (\"morris\", \"sobol\")");
    }
    if (!spec.morris && !spec.sobol) table->fail("methods", "must name \"morris\", \"sobol\" or both");
  }
  spec.design = table->boolean_or("design", true);
  if (!(spec.design && has_design) && !has_uncertain)
    table->fail_table("has no input: set design = true with [design.*] variables, or add [uncertain.*] tables");
  spec.outputs = read_outputs(*table, metrics);
  const std::uint64_t seed = read_seed(*table);
  spec.sobol_settings.seed = spec.morris_settings.seed = seed;
  const auto samples = table->integer_or("sobol_samples", 1000, 0, 100000000);
  if (samples < kMinSobolSamples)
    table->fail("sobol_samples", "too small for the Sobol estimators: must be >= " + std::to_string(kMinSobolSamples));
  spec.sobol_settings.base_samples = static_cast<int>(samples);
  spec.sobol_settings.estimator = table->enum_or("estimator", kSobolEstimatorNames, SobolEstimator::saltelli);
  const auto bootstrap = table->integer_or("bootstrap", 200, 0, 100000);
  if (bootstrap < kMinSobolBootstrap)
    table->fail("bootstrap", "too few resamples for a 95% interval: must be >= " + std::to_string(kMinSobolBootstrap));
  spec.sobol_settings.bootstrap = static_cast<int>(bootstrap);
  spec.sobol_settings.latin_hypercube = table->choice_or("sampling", {"monte_carlo", "lhs"}, "monte_carlo") == "lhs";
  const auto trajectories = table->integer_or("morris_trajectories", 20, 0, 1000000);
  if (trajectories < 2) table->fail("morris_trajectories", "too few for sigma: must be >= 2");
  spec.morris_settings.trajectories = static_cast<int>(trajectories);
  const auto levels = table->integer_or("morris_levels", 4, 0, 1000);
  if (levels < 2 || levels % 2 != 0) table->fail("morris_levels", "must be even and >= 2");
  spec.morris_settings.levels = static_cast<int>(levels);
  spec.batch = static_cast<int>(table->integer_or("batch", 4096, 1, 100000000));
  table->finish();
  return spec;
}

UncertaintySpec read_uncertainty_spec(const StudyDocument& document, const std::vector<std::string>& metrics) {
  TableReader root = TableReader::root(document);
  auto table = root.optional_table("uncertainty");
  if (!table) throw InputError(document.name() + ": the study has no [uncertainty] table");
  UncertaintySpec spec;
  const auto samples = table->integer_or("samples", 1000, 0, 100000000);
  if (samples < kMinUncertaintySamples)
    table->fail("samples", "too small for the intervals: must be >= " + std::to_string(kMinUncertaintySamples));
  spec.samples = static_cast<int>(samples);
  spec.latin_hypercube = table->choice_or("sampling", {"monte_carlo", "lhs"}, "lhs") == "lhs";
  spec.seed = read_seed(*table);
  spec.outputs = read_outputs(*table, metrics);
  table->skip("events");
  if (const auto* node = table->node("events")) {
    const auto* array = node->as_array();
    if (!array) table->fail("events", "expected an array of tables");
    for (std::size_t k = 0; k < array->size(); ++k) {
      const auto* item = array->get(k)->as_table();
      if (!item) table->fail("events", "expected an array of tables");
      TableReader event(document, *item, table->key_path("events") + "[" + std::to_string(k) + "]");
      EventSpec e;
      e.value.metric = event.string("metric");
      e.value.metric_index = metric_index(event, "metric", e.value.metric, metrics);
      e.value.aggregate = read_aggregate(event, studies::AggregateKind::worst);
      const std::string text = event.string("event");
      std::istringstream in(text);
      std::string op;
      double threshold = 0.0;
      in >> op >> threshold;
      std::string rest;
      const auto parsed = studies::parse_event_op(op);
      if (!parsed || in.fail() || (in >> rest) || !std::isfinite(threshold))
        event.fail("event", "expected \"<op> <value>\" with op >, >=, < or <= (\"> 0\")");
      e.op = *parsed;
      e.threshold = threshold;
      e.name = output_name(e.value) + " " + op + " " + number_text(threshold);
      event.finish();
      spec.events.push_back(std::move(e));
    }
  }
  spec.batch = static_cast<int>(table->integer_or("batch", 4096, 1, 100000000));
  table->finish();
  return spec;
}

}  // namespace hydroride::optimize::uq
