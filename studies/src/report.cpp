#include "hydroride/studies/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/set_statistics.hpp"
#include "hydroride/studies/atomic_file.hpp"

namespace hydroride::studies {

namespace {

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

// The scenarios of the study in groups (a set's members, or a lone scenario), in order.
struct Group {
  std::string name;
  std::vector<int> members;
};

std::vector<Group> groups_of(const Study& study) {
  std::vector<Group> groups;
  for (std::size_t s = 0; s < study.scenarios.size(); ++s) {
    const std::string& name = study.scenario_info.empty() ? study.scenarios[s].name : study.scenario_info[s].group;
    Group* group = nullptr;
    for (auto& g : groups) {
      if (g.name == name) group = &g;
    }
    if (!group) group = &groups.emplace_back(Group{name, {}});
    group->members.push_back(static_cast<int>(s));
  }
  return groups;
}

double weight_of(const Study& study, int s) {
  return study.scenario_info.empty() ? 1.0 : study.scenario_info[s].weight;
}

// A controller's figures for one metric over a set: its mean and the paired improvement
// over the baseline, with their intervals, over the members where both ran.
struct SetFigure {
  MeanInterval value, improvement;
  bool has_value = false, has_improvement = false;
  int failed = 0;  // members where the controller did not run
};

SetFigure set_figure(const Study& study, const ResultGrid& results, const Group& group, int controller,
                     int baseline, const std::string& key) {
  SetFigure f;
  std::vector<double> values, weights, paired, paired_base, paired_weights;
  bool divisible = baseline >= 0 && has_improvement(key);
  for (const int s : group.members) {
    const auto value = metric_of(results[s][controller], key);
    if (!value) {
      ++f.failed;
      continue;
    }
    values.push_back(*value);
    weights.push_back(weight_of(study, s));
    if (baseline < 0) continue;
    const auto base = metric_of(results[s][baseline], key);
    if (!base) continue;
    divisible = divisible && *base != 0.0;
    paired.push_back(*value);
    paired_base.push_back(*base);
    paired_weights.push_back(weight_of(study, s));
  }
  if (!values.empty()) {
    f.value = mean_interval(values, weights);
    f.has_value = true;
  }
  if (divisible && !paired.empty() && controller != baseline) {
    f.improvement = paired_improvement_interval(paired, paired_base, paired_weights);
    f.has_improvement = true;
  }
  return f;
}

// The head of a comparison table, of a set or of one scenario: a metric a row, a column
// per controller and one for the paper's figures.
void table_head(std::ostringstream& md, const Study& study) {
  md << "| metric |";
  for (const auto& c : study.controllers) md << " " << c.name << " |";
  md << " paper |\n|---|";
  for (std::size_t c = 0; c < study.controllers.size(); ++c) md << "---:|";
  md << "---|\n";
}

// The set's table: each controller's mean (95% half-width) and paired improvement.
void set_table(std::ostringstream& md, const Study& study, const ResultGrid& results, const Group& group,
               int passive) {
  const int first = group.members.front();
  md << group.members.size() << " scenarios (their per-road values are in metrics.json), first "
     << study.scenarios[first].name << ": " << study.scenario_descriptions[first] << "\n\n";
  table_head(md, study);
  for (const auto& key : metric_keys(results[first])) {
    md << "| `" << key << "` |";
    for (std::size_t c = 0; c < study.controllers.size(); ++c) {
      const SetFigure f = set_figure(study, results, group, static_cast<int>(c), passive, key);
      if (!f.has_value) {
        md << " not run |";
        continue;
      }
      md << " " << number(f.value.mean, "%.4g");
      if (f.value.defined) md << " ± " << number(f.value.half_width, "%.2g");
      if (f.has_improvement)
        md << " (" << number(f.improvement.mean, "%+.1f") << "% [" << number(f.improvement.low, "%+.1f") << ", "
           << number(f.improvement.high, "%+.1f") << "])";
      if (f.failed > 0) md << ", " << f.failed << " not run";
      md << " |";
    }
    std::string paper_text;
    for (const auto& p : study.paper_results) {
      if (p.scenario != group.name || p.metric != key) continue;
      paper_text += (paper_text.empty() ? "" : "; ") + p.controller + " vs " + p.baseline + " " +
                    number(p.improvement_pct, "%+.2f") + "%";
      const int c = controller_index(study, p.controller), b = controller_index(study, p.baseline);
      if (c >= 0 && b >= 0) {
        const SetFigure f = set_figure(study, results, group, c, b, key);
        if (f.has_improvement)
          paper_text += " (ours " + number(f.improvement.mean, "%+.1f") + "% [" + number(f.improvement.low, "%+.1f") +
                        ", " + number(f.improvement.high, "%+.1f") + "])";
      }
    }
    md << " " << paper_text << " |\n";
  }
  md << "\nA cell is the mean over the set ± the half-width of its 95% interval (Student's t); in brackets the "
        "improvement over `"
     << (passive >= 0 ? study.controllers[passive].name : std::string("passive"))
     << "`, 100 (1 - value / baseline), paired road by road, with its 95% interval. Positive is better.\n\n";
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
  write_file_atomically(file, root.dump(2) + "\n");
}

void write_comparison_csv(const std::filesystem::path& file, const Study& study,
                          const ResultGrid& results) {
  AtomicFile file_out(file);
  std::ostream& out = file_out.stream();
  // One row per group (a lone scenario, or a set's members together) and controller:
  // the mean, its 95% interval over the members, and the paired improvement's.
  out << "scenario,metric,controller,status,value,improvement_over_passive_pct,paper_improvement_over_passive_pct,"
         "scenarios,value_ci95_low,value_ci95_high,improvement_ci95_low_pct,improvement_ci95_high_pct\n";
  const int passive = passive_index(study);
  for (const auto& group : groups_of(study)) {
    for (const auto& key : metric_keys(results[group.members.front()])) {
      for (std::size_t c = 0; c < study.controllers.size(); ++c) {
        const SetFigure f = set_figure(study, results, group, static_cast<int>(c), passive, key);
        const auto paper = paper_figure(study, group.name, study.controllers[c].name, "passive", key);
        const bool interval = f.has_value && f.value.defined;
        const bool improvement_interval = f.has_improvement && f.improvement.defined;
        // A lone scenario's status is its run's; a set's says whether all, some or none ran.
        const std::string status = group.members.size() == 1 ? run_status_name(results[group.members[0]][c].status)
                                   : f.failed == 0          ? "ok"
                                   : f.has_value            ? "partly_run"
                                                            : "not_run";
        out << group.name << "," << key << "," << study.controllers[c].name << "," << status << ","
            << (f.has_value ? number(f.value.mean, "%.10g") : "") << ","
            << (f.has_improvement ? number(f.improvement.mean, "%.4f") : "") << ","
            << (paper ? number(*paper, "%.2f") : "") << "," << group.members.size() << ","
            << (interval ? number(f.value.low, "%.10g") : "") << ","
            << (interval ? number(f.value.high, "%.10g") : "") << ","
            << (improvement_interval ? number(f.improvement.low, "%.4f") : "") << ","
            << (improvement_interval ? number(f.improvement.high, "%.4f") : "") << "\n";
      }
    }
  }
  file_out.commit();
}

std::string comparison_summary(const Study& study, const ResultGrid& results) {
  static const char* const kHeadline[] = {"rms_heave_acc_mps2", "rms_pitch_acc_radps2", "rms_roll_acc_radps2"};
  constexpr int kColumn = 30;  // "0.3512 +15.2% [+14.0, +16.3]" and two spaces
  std::size_t name_width = 10;  // "controller"
  for (const auto& c : study.controllers) name_width = std::max(name_width, c.name.size());
  auto padded = [](std::string text, std::size_t width) {
    if (text.size() < width) text.append(width - text.size(), ' ');
    return text;
  };
  const int passive = passive_index(study);
  std::ostringstream out;
  for (const auto& group : groups_of(study)) {
    const bool set = group.members.size() > 1;
    out << group.name << " (" << (set ? std::to_string(group.members.size()) + " roads, their mean"
                                      : study.scenario_descriptions[group.members.front()]);
    if (passive >= 0) out << "; improvement over " << study.controllers[passive].name << (set ? " with its 95% interval" : "");
    std::string header(2, ' ');
    header += padded("controller", name_width + 2);
    for (const char* key : kHeadline) header += padded(key, kColumn);
    while (!header.empty() && header.back() == ' ') header.pop_back();
    out << "):\n" << header << "\n";
    for (std::size_t c = 0; c < study.controllers.size(); ++c) {
      std::string line(2, ' ');
      line += padded(study.controllers[c].name, name_width + 2);
      for (const char* key : kHeadline) {
        const SetFigure f = set_figure(study, results, group, static_cast<int>(c), passive, key);
        std::ostringstream cell;
        cell << (f.has_value ? number(f.value.mean, "%.4g") : "not run");
        if (f.has_improvement) {
          cell << " " << number(f.improvement.mean, "%+.1f") << "%";
          if (f.improvement.defined)
            cell << " [" << number(f.improvement.low, "%+.1f") << ", " << number(f.improvement.high, "%+.1f") << "]";
        }
        line += padded(cell.str(), kColumn);
      }
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out << line << "\n";
    }
  }
  return out.str();
}

std::string comparison_markdown(const Study& study, const ResultGrid& results) {
  std::ostringstream md;
  const int passive = passive_index(study);
  for (const auto& group : groups_of(study)) {
    if (group.members.size() > 1) {
      md << "### " << group.name << "\n\n";
      set_table(md, study, results, group, passive);
      continue;
    }
    const int s = group.members.front();
    const std::string& scenario = study.scenarios[s].name;
    md << "### " << scenario << "\n\n" << study.scenario_descriptions[s] << "\n\n";
    table_head(md, study);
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
  write_file_atomically(file, "# " + study.name + ": controller comparison\n\n" + comparison_markdown(study, results));
}

void write_timeseries_csv(const std::filesystem::path& file, const TimeSeries& series, int every) {
  AtomicFile file_out(file);
  std::ostream& out = file_out.stream();
  for (std::size_t k = 0; k < series.columns.size(); ++k)
    out << (k ? "," : "") << series.columns[k];
  out << "\n";
  for (std::size_t r = 0; r < series.rows.size(); r += static_cast<std::size_t>(every)) {
    const auto& row = series.rows[r];
    for (std::size_t k = 0; k < row.size(); ++k) out << (k ? "," : "") << number(row[k], "%.9g");
    out << "\n";
  }
  file_out.commit();
}

}  // namespace hydroride::studies
