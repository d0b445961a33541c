#include "hydroride/studies/report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hydroride/input_error.hpp"

namespace hydroride::studies {

namespace {

std::ofstream open_output(const std::filesystem::path& file) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot write the file");
  return out;
}

std::string number(double value, const char* format = "%.6g") {
  if (!std::isfinite(value)) return "";
  char text[40];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

int controller_index(const Study& study, const std::string& name) {
  for (std::size_t c = 0; c < study.controllers.size(); ++c) {
    if (study.controllers[c].name == name) return static_cast<int>(c);
  }
  return -1;
}

// The baseline of the improvements: the controller named "passive", else the first one
// with the passive law; -1 when the study runs none.
int passive_index(const Study& study) {
  const int named = controller_index(study, "passive");
  if (named >= 0) return named;
  for (std::size_t c = 0; c < study.controllers.size(); ++c) {
    if (study.controllers[c].law == ControlLaw::passive) return static_cast<int>(c);
  }
  return -1;
}

// Metrics for which "lower is better" does not hold, so an improvement in percent would
// mislead: closeness to topping out, dissipated energy, and hit counts (often 0 / 0).
bool has_improvement(const std::string& key) {
  return key != "min_stroke_use" && key != "energy_dissipated_J" && key != "bumpstop_hits" &&
         key.rfind("road_twist_", 0) != 0;  // the road's own: the same for every controller
}

std::optional<double> metric_of(const RunResult& result, const std::string& key) {
  if (result.status != RunStatus::ok) return std::nullopt;
  for (const auto& [name, value] : result.metrics) {
    if (name == key) return value;
  }
  return std::nullopt;
}

std::optional<double> paper_figure(const Study& study, const std::string& scenario,
                                   const std::string& controller, const std::string& baseline,
                                   const std::string& metric) {
  for (const auto& p : study.paper_results) {
    if (p.scenario == scenario && p.controller == controller && p.baseline == baseline &&
        p.metric == metric)
      return p.improvement_pct;
  }
  return std::nullopt;
}

// The metric keys of a scenario's results, in the order of the first ok result.
std::vector<std::string> metric_keys(const std::vector<RunResult>& row) {
  for (const auto& result : row) {
    if (result.status == RunStatus::ok) {
      std::vector<std::string> keys;
      for (const auto& [name, value] : result.metrics) keys.push_back(name);
      return keys;
    }
  }
  return {};
}

}  // namespace

double improvement_pct(double value, double reference) {
  if (reference == 0.0) return value == 0.0 ? 0.0 : -INFINITY;
  return 100.0 * (1.0 - value / reference);
}

void write_metrics_json(const std::filesystem::path& file, const Study& study,
                        const ResultGrid& results) {
  nlohmann::ordered_json root = nlohmann::ordered_json::object();
  for (std::size_t s = 0; s < study.scenarios.size(); ++s) {
    nlohmann::ordered_json scenario = nlohmann::ordered_json::object();
    for (std::size_t c = 0; c < study.controllers.size(); ++c) {
      const RunResult& result = results[s][c];
      nlohmann::ordered_json entry = nlohmann::ordered_json::object();
      for (const auto& [name, value] : result.metrics) entry[name] = value;
      entry["status"] = run_status_name(result.status);
      entry["reason"] = result.reason;
      scenario[study.controllers[c].name] = std::move(entry);
    }
    root[study.scenarios[s].name] = std::move(scenario);
  }
  open_output(file) << root.dump(2) << "\n";
}

void write_comparison_csv(const std::filesystem::path& file, const Study& study,
                          const ResultGrid& results) {
  auto out = open_output(file);
  out << "scenario,metric,controller,status,value,improvement_over_passive_pct,"
         "paper_improvement_over_passive_pct\n";
  const int passive = passive_index(study);
  for (std::size_t s = 0; s < study.scenarios.size(); ++s) {
    const std::string& scenario = study.scenarios[s].name;
    for (const auto& key : metric_keys(results[s])) {
      for (std::size_t c = 0; c < study.controllers.size(); ++c) {
        const RunResult& result = results[s][c];
        const auto value = metric_of(result, key);
        std::optional<double> reference;
        if (passive >= 0 && has_improvement(key)) reference = metric_of(results[s][passive], key);
        const auto paper = paper_figure(study, scenario, study.controllers[c].name, "passive", key);
        out << scenario << "," << key << "," << study.controllers[c].name << ","
            << run_status_name(result.status) << "," << (value ? number(*value, "%.10g") : "")
            << "," << (value && reference ? number(improvement_pct(*value, *reference), "%.4f") : "")
            << "," << (paper ? number(*paper, "%.2f") : "") << "\n";
      }
    }
  }
}

std::string comparison_markdown(const Study& study, const ResultGrid& results) {
  std::ostringstream md;
  const int passive = passive_index(study);
  for (std::size_t s = 0; s < study.scenarios.size(); ++s) {
    const std::string& scenario = study.scenarios[s].name;
    md << "### " << scenario << "\n\n" << study.scenario_descriptions[s] << "\n\n";
    md << "| metric |";
    for (const auto& c : study.controllers) md << " " << c.name << " |";
    md << " paper |\n|---|";
    for (std::size_t c = 0; c < study.controllers.size(); ++c) md << "---:|";
    md << "---|\n";
    for (const auto& key : metric_keys(results[s])) {
      md << "| `" << key << "` |";
      std::optional<double> reference;
      if (passive >= 0 && has_improvement(key)) reference = metric_of(results[s][passive], key);
      for (std::size_t c = 0; c < study.controllers.size(); ++c) {
        const auto value = metric_of(results[s][c], key);
        md << " " << (value ? number(*value, "%.4g") : run_status_name(results[s][c].status));
        if (value && reference && static_cast<int>(c) != passive && *reference != 0.0)
          md << " (" << number(improvement_pct(*value, *reference), "%+.1f") << "%)";
        md << " |";
      }
      // The paper's figure, and ours for the same controller and baseline.
      std::string paper_text;
      for (const auto& p : study.paper_results) {
        if (p.scenario != scenario || p.metric != key) continue;
        paper_text += (paper_text.empty() ? "" : "; ") + p.controller + " vs " + p.baseline + " " +
                      number(p.improvement_pct, "%+.2f") + "%";
        const int c = controller_index(study, p.controller), b = controller_index(study, p.baseline);
        if (c >= 0 && b >= 0) {
          const auto ours = metric_of(results[s][c], key), base = metric_of(results[s][b], key);
          if (ours && base && *base != 0.0)
            paper_text += " (ours " + number(improvement_pct(*ours, *base), "%+.1f") + "%)";
        }
      }
      md << " " << paper_text << " |\n";
    }
    for (std::size_t c = 0; c < study.controllers.size(); ++c) {
      const RunResult& result = results[s][c];
      if (result.status != RunStatus::ok)
        md << "\n" << study.controllers[c].name << ": " << run_status_name(result.status) << ", "
           << result.reason << "\n";
    }
    md << "\nImprovements in brackets are over `"
       << (passive >= 0 ? study.controllers[passive].name : std::string("passive"))
       << "`: 100 (1 - value / baseline); positive is better.\n\n";
  }
  return md.str();
}

void write_comparison_markdown(const std::filesystem::path& file, const Study& study,
                               const ResultGrid& results) {
  open_output(file) << "# " << study.name << ": controller comparison\n\n"
                    << comparison_markdown(study, results);
}

void write_timeseries_csv(const std::filesystem::path& file, const TimeSeries& series, int every) {
  auto out = open_output(file);
  for (std::size_t k = 0; k < series.columns.size(); ++k)
    out << (k ? "," : "") << series.columns[k];
  out << "\n";
  for (std::size_t r = 0; r < series.rows.size(); r += static_cast<std::size_t>(every)) {
    const auto& row = series.rows[r];
    for (std::size_t k = 0; k < row.size(); ++k) out << (k ? "," : "") << number(row[k], "%.9g");
    out << "\n";
  }
}

}  // namespace hydroride::studies
