// sensitivity.json, summary.md and the CSV tables of a sensitivity run.
#include "hydroride/optimize/uq/sensitivity_report.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <nlohmann/json.hpp>

#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/number_text.hpp"
#include "hydroride/studies/version.hpp"

namespace hydroride::optimize::uq {

namespace {

using nlohmann::json;

std::string fixed(double value, int digits = 3) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string general(double value) { return studies::number_text("%.4g", value); }

// Every digit a double needs to be read back the same.
std::string exact(double value) { return studies::number_text("%.17g", value); }

json index_json(const IndexEstimate& e) {
  return {{"value", e.value}, {"low", e.low}, {"high", e.high}, {"resolved", e.resolved}};
}

json to_json(const SensitivityRun& run) {
  json j;
  j["study"] = run.study;
  j["scenarios"] = run.scenarios;
  j["outputs"] = run.outputs;
  for (const auto& in : run.inputs) j["inputs"].push_back({{"name", in.name}, {"law", in.law}, {"keys", in.keys}});
  j["convergence_rule"] = "an index is resolved when its interval is at most half as wide as the index, or at "
                          "most 0.05 wide; the sample is large enough when every index is resolved";
  if (run.morris) {
    const auto& m = *run.morris;
    json out;
    out["trajectories"] = run.spec.morris_settings.trajectories;
    out["levels"] = run.spec.morris_settings.levels;
    out["seed"] = run.spec.morris_settings.seed;
    out["evaluations"] = m.evaluations;
    for (const auto& o : m.outputs) {
      json effects;
      for (std::size_t i = 0; i < m.inputs.size(); ++i)
        effects[m.inputs[i]] = {{"mu", o.effects[i].mu}, {"mu_star", o.effects[i].mu_star}, {"sigma", o.effects[i].sigma}};
      out["outputs"][o.name] = effects;
    }
    j["morris"] = out;
  }
  if (run.sobol) {
    const auto& s = *run.sobol;
    json out;
    out["base_samples"] = run.spec.sobol_settings.base_samples;
    out["estimator"] = sobol_estimator_name(run.spec.sobol_settings.estimator);
    out["bootstrap"] = run.spec.sobol_settings.bootstrap;
    out["confidence"] = run.spec.sobol_settings.confidence;
    out["sampling"] = run.spec.sobol_settings.latin_hypercube ? "lhs" : "monte_carlo";
    out["seed"] = run.spec.sobol_settings.seed;
    out["evaluations"] = s.evaluations;
    for (const auto& o : s.outputs) {
      json indices;
      for (std::size_t i = 0; i < s.inputs.size(); ++i)
        indices[s.inputs[i]] = {{"first", index_json(o.first[i])}, {"total", index_json(o.total[i])}};
      out["outputs"][o.name] = {{"variance", o.variance}, {"constant", o.constant}, {"converged", o.converged},
                                {"indices", indices}};
    }
    j["sobol"] = out;
  }
  return j;
}

// Input positions by decreasing key.
template <typename Key>
std::vector<std::size_t> ranked(std::size_t n, Key key) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) > key(b); });
  return order;
}

std::string interval(const IndexEstimate& e) {
  return fixed(e.value) + " [" + fixed(e.low) + ", " + fixed(e.high) + "]";
}

std::string summary_markdown(const SensitivityRun& run) {
  std::string md = "# Sensitivity: " + run.study + "\n\n";
  md += "Outputs: each metric aggregated over " + std::to_string(run.scenarios.size()) + " scenario(s)";
  md += run.scenarios.size() <= 8 ? " (" : "";
  for (std::size_t i = 0; i < run.scenarios.size() && run.scenarios.size() <= 8; ++i)
    md += (i ? ", " : "") + run.scenarios[i];
  md += run.scenarios.size() <= 8 ? ").\n\n" : ".\n\n";
  md += "| input | law | keys |\n|---|---|---|\n";
  for (const auto& in : run.inputs) md += "| " + in.name + " | " + in.law + " | " + in.keys + " |\n";
  if (run.sobol) {
    const auto& s = *run.sobol;
    md += "\n## Sobol indices\n\n";
    md += std::to_string(run.spec.sobol_settings.base_samples) + " base samples (" +
          std::to_string(s.evaluations) + " model runs per scenario), " +
          sobol_estimator_name(run.spec.sobol_settings.estimator) + " estimator, " +
          std::to_string(run.spec.sobol_settings.bootstrap) + " bootstrap resamples, 95% intervals. " +
          "An index is resolved when its interval is at most half as wide as the index, or at most 0.05 wide.\n";
    for (const auto& o : s.outputs) {
      md += "\n### " + o.name + "\n\n";
      if (o.constant) {
        md += "Constant over the design (variance 0): no index is defined.\n";
        continue;
      }
      md += std::string(o.converged ? "The sample was large enough: every index is resolved."
                                    : "**The sample was not large enough**: some indices are not resolved "
                                      "(raise sobol_samples).") + "\n\n";
      md += "| rank | input | total S_T [95%] | first-order S_1 [95%] | resolved |\n|---|---|---|---|---|\n";
      const auto order = ranked(s.inputs.size(), [&](std::size_t i) { return o.total[i].value; });
      double sum_first = 0.0;
      for (std::size_t r = 0; r < order.size(); ++r) {
        const std::size_t i = order[r];
        sum_first += o.first[i].value;
        md += "| " + std::to_string(r + 1) + " | " + s.inputs[i] + " | " + interval(o.total[i]) + " | " +
              interval(o.first[i]) + " | " + (o.total[i].resolved && o.first[i].resolved ? "yes" : "no") + " |\n";
      }
      md += "\nSum of first-order indices " + fixed(sum_first) +
            " (1 - sum: the share of the variance in interactions).\n";
    }
  }
  if (run.morris) {
    const auto& m = *run.morris;
    md += "\n## Morris elementary effects\n\n" + std::to_string(run.spec.morris_settings.trajectories) +
          " trajectories, " + std::to_string(run.spec.morris_settings.levels) + " levels (" +
          std::to_string(m.evaluations) + " model runs per scenario). mu* and sigma are in the output's unit per "
          "whole range of the input (in probability); sigma large against mu*: nonlinear or interacting.\n";
    for (const auto& o : m.outputs) {
      md += "\n### " + o.name + "\n\n| rank | input | mu* | mu | sigma |\n|---|---|---|---|---|\n";
      const auto order = ranked(m.inputs.size(), [&](std::size_t i) { return o.effects[i].mu_star; });
      for (std::size_t r = 0; r < order.size(); ++r) {
        const auto& e = o.effects[order[r]];
        md += "| " + std::to_string(r + 1) + " | " + m.inputs[order[r]] + " | " + general(e.mu_star) + " | " +
              general(e.mu) + " | " + general(e.sigma) + " |\n";
      }
    }
  }
  md += "\nRuns this session: " + std::to_string(run.session_evaluations) + " samples (" +
        std::to_string(run.replayed) + " replayed from evaluations.csv), " + fixed(run.session_time_s, 1) + " s.\n";
  return md;
}

}  // namespace

void write_sensitivity_outputs(const std::filesystem::path& dir, const SensitivityRun& run) {
  json root = to_json(run);
  studies::write_stamped_json(dir / "sensitivity.json", root);
  studies::write_file_atomically(dir / "summary.md", summary_markdown(run));
  if (run.sobol) {
    studies::AtomicFile file(dir / "sobol_indices.csv");
    auto& out = file.stream();
    out << "output,input,first,first_low,first_high,total,total_low,total_high,resolved\n";
    for (const auto& o : run.sobol->outputs) {
      for (std::size_t i = 0; i < run.sobol->inputs.size(); ++i) {
        out << o.name << "," << run.sobol->inputs[i] << "," << exact(o.first[i].value) << "," << exact(o.first[i].low)
            << "," << exact(o.first[i].high) << "," << exact(o.total[i].value) << "," << exact(o.total[i].low) << ","
            << exact(o.total[i].high) << "," << (o.first[i].resolved && o.total[i].resolved ? 1 : 0) << "\n";
      }
    }
    file.commit();
  }
  if (run.morris) {
    studies::AtomicFile file(dir / "morris_effects.csv");
    auto& out = file.stream();
    out << "output,input,mu_per_range,mu_star_per_range,sigma_per_range\n";
    for (const auto& o : run.morris->outputs) {
      for (std::size_t i = 0; i < run.morris->inputs.size(); ++i)
        out << o.name << "," << run.morris->inputs[i] << "," << exact(o.effects[i].mu) << ","
            << exact(o.effects[i].mu_star) << "," << exact(o.effects[i].sigma) << "\n";
    }
    file.commit();
  }
}

}  // namespace hydroride::optimize::uq
