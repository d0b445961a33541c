// uncertainty.json, summary.md and samples.csv of an uncertainty run.
#include "hydroride/optimize/uq/uncertainty_report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/number_text.hpp"
#include "hydroride/studies/version.hpp"

namespace hydroride::optimize::uq {

namespace {

using nlohmann::json;

std::string general(double value) { return studies::number_text("%.4g", value); }

// Every digit a double needs to be read back the same; empty for a sample not drawn.
std::string exact(double value) { return std::isnan(value) ? "" : studies::number_text("%.17g", value); }

std::string with_interval(double value, double low, double high) {
  return general(value) + " [" + general(low) + ", " + general(high) + "]";
}

std::string percent(double p) {
  char text[48];
  std::snprintf(text, sizeof text, "%.1f%%", 100.0 * p);
  return text;
}

json interval_json(double value, double low, double high) { return {{"value", value}, {"low", low}, {"high", high}}; }

json to_json(const UncertaintyRun& run) {
  json j;
  j["study"] = run.study;
  j["scenarios"] = run.scenarios;
  j["samples"] = run.spec.samples;
  j["sampling"] = run.spec.latin_hypercube ? "lhs" : "monte_carlo";
  j["seed"] = run.spec.seed;
  j["confidence"] = 0.95;
  for (const auto& in : run.inputs) j["inputs"].push_back({{"name", in.name}, {"law", in.law}, {"keys", in.keys}});
  j["outputs"] = run.outputs;
  j["events"] = run.events;
  for (const auto& d : run.designs) {
    json dj;
    dj["label"] = d.label;
    dj["failed_samples"] = d.failed;
    dj["failure_probability"] = interval_json(d.failure.p, d.failure.low, d.failure.high);
    if (d.failed > 0) dj["first_failure"] = d.first_failure;
    for (std::size_t o = 0; o < run.outputs.size(); ++o) {
      const auto& s = d.summaries[o];
      json oj;
      oj["n"] = s.n;
      oj["mean"] = interval_json(s.mean.mean, s.mean.low, s.mean.high);
      oj["std"] = interval_json(s.std.value, s.std.low, s.std.high);
      for (const auto& q : s.quantiles)
        oj["quantiles"][general(q.level)] = interval_json(q.estimate.value, q.estimate.low, q.estimate.high);
      oj["min"] = s.min;
      oj["max"] = s.max;
      dj["outputs"][run.outputs[o]] = oj;
    }
    for (std::size_t e = 0; e < run.events.size(); ++e) {
      const auto& r = d.event_rates[e];
      dj["events"][run.events[e]] = {{"probability", r.p}, {"low", r.low}, {"high", r.high}, {"n", r.n},
                                     {"interval", "wilson"}};
    }
    j["designs"].push_back(dj);
  }
  if (run.designs.size() == 2) {
    json c;
    c["what"] = run.designs[0].label + " - " + run.designs[1].label + " on the same samples (paired, Student t)";
    for (std::size_t o = 0; o < run.outputs.size(); ++o) {
      const auto& m = run.output_differences[o];
      c["outputs"][run.outputs[o]] = {{"mean", m.mean}, {"low", m.low}, {"high", m.high}, {"n", m.n}};
    }
    for (std::size_t e = 0; e < run.events.size(); ++e) {
      const auto& m = run.event_differences[e];
      c["events"][run.events[e]] = {{"mean", m.mean}, {"low", m.low}, {"high", m.high}, {"n", m.n}};
    }
    j["comparison"] = c;
  }
  return j;
}

std::string verdict(const studies::MeanInterval& m) {
  if (m.high < 0.0) return "lower (sure at 95%)";
  if (m.low > 0.0) return "higher (sure at 95%)";
  return "no difference shown";
}

std::string summary_markdown(const UncertaintyRun& run) {
  std::string md = "# Uncertainty: " + run.study + "\n\n";
  md += std::to_string(run.spec.samples) + " samples (" + (run.spec.latin_hypercube ? "Latin hypercube" : "Monte Carlo") +
        ", seed " + std::to_string(run.spec.seed) + "), each run on " + std::to_string(run.scenarios.size()) +
        " scenario(s); outputs are the metrics aggregated over them. 95% intervals: mean (Student t), std "
        "(large-sample law of the variance), quantiles (order statistics), probabilities (Wilson).\n\n";
  md += "| input | law | keys |\n|---|---|---|\n";
  for (const auto& in : run.inputs) md += "| " + in.name + " | " + in.law + " | " + in.keys + " |\n";
  for (const auto& d : run.designs) {
    md += "\n## " + d.label + "\n\n";
    if (d.failed > 0)
      md += std::to_string(d.failed) + " sample(s) did not run (P = " + with_interval(d.failure.p, d.failure.low, d.failure.high) +
            "; first, " + d.first_failure + "); the statistics are over the others.\n\n";
    md += "| output | mean [95%] | std [95%] | 5% | 50% | 95% [95%] |\n|---|---|---|---|---|---|\n";
    for (std::size_t o = 0; o < run.outputs.size(); ++o) {
      const auto& s = d.summaries[o];
      const auto& q95 = s.quantiles[2].estimate;
      md += "| " + run.outputs[o] + " | " + with_interval(s.mean.mean, s.mean.low, s.mean.high) + " | " +
            with_interval(s.std.value, s.std.low, s.std.high) + " | " + general(s.quantiles[0].estimate.value) +
            " | " + general(s.quantiles[1].estimate.value) + " | " + with_interval(q95.value, q95.low, q95.high) + " |\n";
    }
    if (!run.events.empty()) {
      md += "\n| event | probability [95% Wilson] |\n|---|---|\n";
      for (std::size_t e = 0; e < run.events.size(); ++e) {
        const auto& r = d.event_rates[e];
        md += "| " + run.events[e] + " | " + percent(r.p) + " [" + percent(r.low) + ", " + percent(r.high) + "] |\n";
      }
    }
  }
  if (run.designs.size() == 2) {
    md += "\n## " + run.designs[0].label + " against " + run.designs[1].label + " on the same samples\n\n";
    md += "Paired differences (" + run.designs[0].label + " - " + run.designs[1].label +
          "), common random numbers: the spread of the inputs cancels out of the comparison.\n\n";
    md += "| output | mean difference [95%] | " + run.designs[0].label + " is |\n|---|---|---|\n";
    for (std::size_t o = 0; o < run.outputs.size(); ++o) {
      const auto& m = run.output_differences[o];
      md += "| " + run.outputs[o] + " | " + with_interval(m.mean, m.low, m.high) + " | " + verdict(m) + " |\n";
    }
    for (std::size_t e = 0; e < run.events.size(); ++e) {
      const auto& m = run.event_differences[e];
      md += "| P(" + run.events[e] + ") | " + with_interval(m.mean, m.low, m.high) + " | " + verdict(m) + " |\n";
    }
  }
  md += "\nRuns this session: " + std::to_string(run.session_evaluations) + " samples (" + std::to_string(run.replayed) +
        " replayed from evaluations.csv).\n";
  return md;
}

}  // namespace

void write_uncertainty_outputs(const std::filesystem::path& dir, const UncertaintyRun& run) {
  json root = to_json(run);
  studies::write_stamped_json(dir / "uncertainty.json", root);
  studies::write_file_atomically(dir / "summary.md", summary_markdown(run));
  studies::AtomicFile file(dir / "samples.csv");
  auto& out = file.stream();
  out << "sample";
  for (const auto& in : run.inputs) out << "," << in.name;
  for (const auto& d : run.designs) {
    for (const auto& o : run.outputs) out << "," << d.label << "." << o;
    for (std::size_t e = 0; e < run.events.size(); ++e) out << "," << d.label << ".event" << e;
  }
  out << "\n";
  for (std::size_t i = 0; i < run.sample.size(); ++i) {
    out << i;
    for (const double v : run.sample[i]) out << "," << exact(v);
    for (const auto& d : run.designs) {
      for (const auto& values : d.outputs) out << "," << exact(values[i]);
      for (const auto& values : d.events) out << "," << exact(values[i]);
    }
    out << "\n";
  }
  file.commit();
}

}  // namespace hydroride::optimize::uq
