// `hydroride metrics`: every metric a run reports, under the keys of core's lists
// (metrics.hpp, frame_loads.hpp, spectral.hpp), with its unit and meaning. The names come
// from those lists; the unit is read from the key's suffix (the project's rule: SI units
// in every name); the meanings are here, and a key of the lists without one is an
// internal fault, so a new metric cannot go unlisted. `--format markdown` prints
// docs/reference/metrics.md, which a test holds equal to this output.
#include <algorithm>
#include <cctype>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "hydroride/frame_loads.hpp"
#include "hydroride/metrics.hpp"
#include "hydroride/spectral.hpp"
#include "markdown_text.hpp"

namespace hydroride::app {

namespace {

// The meaning of each key of kMetricKeys, the twist keys and the body points' keys (as
// "<point>_<suffix>"); the force channels' keys are composed in meaning_of.
const std::map<std::string, std::string>& meanings() {
  static const std::map<std::string, std::string> table = {
      {"rms_heave_acc_mps2", "RMS of the body's vertical acceleration at the centre of gravity"},
      {"rms_pitch_acc_radps2", "RMS of the body's pitch acceleration"},
      {"rms_roll_acc_radps2", "RMS of the body's roll acceleration"},
      {"peak_heave_acc_mps2", "largest absolute vertical acceleration at the centre of gravity"},
      {"peak_pitch_acc_radps2", "largest absolute pitch acceleration"},
      {"peak_roll_acc_radps2", "largest absolute roll acceleration"},
      {"iso2631_wk_rms_mps2", "RMS of the vertical acceleration at the centre of gravity, weighted by ISO 2631-1 Wk"},
      {"vdv_mps175", "vibration dose value (fourth-power integral) of the Wk-weighted vertical acceleration"},
      {"rms_travel_m", "RMS of the strut stroke's deviation from static, of the worst strut"},
      {"max_stroke_use", "largest stroke over the free stroke, s / s_max, over struts and time (1: fully compressed)"},
      {"min_stroke_use", "smallest stroke over the free stroke over struts and time (0: fully extended)"},
      {"bumpstop_hits", "entries into either bump stop, all struts counted"},
      {"rms_dyn_tyre_load_ratio", "RMS of the tyre force's deviation from static over the static force, worst wheel"},
      {"wheel_lift_fraction", "share of the time in which any tyre force is zero (a wheel off the road)"},
      {"energy_dissipated_J", "work done by the dampers of all struts"},
      {"<point>_iso2631_wk_rms_mps2", "RMS of the point's vertical acceleration, weighted by ISO 2631-1 Wk"},
      {"<point>_rms_vertical_acc_mps2", "RMS of the point's vertical acceleration (heave, pitch and roll at the point)"},
      {"<point>_rms_lateral_acc_mps2", "RMS of the point's lateral acceleration from roll at the point's height"},
      {"<point>_rms_longitudinal_acc_mps2", "RMS of the point's longitudinal acceleration from pitch at the point's height"},
      {"twist_rms_N", "RMS of the frame's twist load W = (F_FL + F_RR) - (F_FR + F_RL), strut forces from static"},
      {"twist_peak_N", "largest absolute twist load W"},
      {"twist_moment_rms_Nm", "RMS of the torsion the frame carries between its axles, half the axles' roll moment "
                              "difference"},
      {"twist_moment_peak_Nm", "largest absolute frame torsion"},
      {"road_twist_rms_m", "RMS of the road's own twist under the tyres, q_FL + q_RR - q_FR - q_RL"},
      {"road_twist_peak_m", "largest absolute road twist"},
      {"<point>_vertical_acc_del_mps2", "damage-equivalent range of the point's vertical acceleration (unweighted, "
                                "rainflow-counted) at the truck's reference cycles per hour"},
  };
  return table;
}

const std::map<std::string, std::string>& channel_meanings() {
  static const std::map<std::string, std::string> table = {
      {"strut_FL_force", "the front left strut's force"}, {"strut_FR_force", "the front right strut's force"},
      {"strut_RL_force", "the rear left strut's force"},  {"strut_RR_force", "the rear right strut's force"},
      {"twist", "the frame's twist load W"},
  };
  return table;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The unit a key's suffix names ("-" for a ratio or a count).
std::string unit_of(const std::string& key) {
  static const std::vector<std::pair<std::string, std::string>> suffixes = {
      {"_mps175", "m/s^1.75"},       {"_radps2", "rad/s^2"}, {"_mps2", "m/s^2"},
      {"_per_1000km", "1/(1000 km)"}, {"_per_hour", "1/h"},   {"_Nm", "N m"},
      {"_N", "N"},                    {"_J", "J"},            {"_m", "m"},
  };
  for (const auto& [suffix, unit] : suffixes) {
    if (ends_with(key, suffix)) return unit;
  }
  return "-";
}

std::string meaning_of(const std::string& key) {
  const auto found = meanings().find(key);
  if (found != meanings().end()) return found->second;
  for (const auto& [channel, what] : channel_meanings()) {
    if (key == channel + "_del_N")
      return "damage-equivalent load range of " + what + " (rainflow-counted) at the truck's reference cycles per hour";
    if (key == channel + "_damage_per_hour") return "Miner damage of " + what + " per hour of the drive";
    if (key == channel + "_damage_per_1000km") return "Miner damage of " + what + " per 1000 km of the drive";
  }
  throw std::logic_error("hydroride metrics: the metric " + key + " has no meaning in app/cmd_metrics.cpp");
}

bool spectral(const std::string& suffix_or_key) {
  return std::find(kSpectralMetricKeys.begin(), kSpectralMetricKeys.end(), suffix_or_key) != kSpectralMetricKeys.end();
}

struct MetricRow {
  std::string key, unit, meaning;
  bool spectral = false;
};
struct MetricGroup {
  std::string heading, remark;
  std::vector<MetricRow> rows;
};

template <class Keys>
MetricGroup group(std::string heading, std::string remark, const Keys& keys, const std::string& prefix,
                  bool spectral_points) {
  MetricGroup out{std::move(heading), std::move(remark), {}};
  for (const char* key : keys) {
    const std::string name = key;
    out.rows.push_back({prefix + name, unit_of(name), meaning_of(prefix + name), spectral_points || spectral(name)});
  }
  return out;
}

std::vector<MetricGroup> metric_groups() {
  const std::vector<const char*> point_del = {kBodyPointDelSuffix};
  std::vector<MetricGroup> groups;
  groups.push_back(group("Every run", "in this order, first in metrics.json and evaluations.csv", kMetricKeys, "",
                         false));
  groups.push_back(group("Each body point", "for each [truck.point.<name>] table, after the run's keys",
                         kPointMetricSuffixes, "<point>_", true));
  groups.push_back(group("Frame loads and fatigue",
                         "after the points' keys, unless [truck.fatigue] enabled = false; twist and force "
                         "deviations from static",
                         kFrameMetricKeys, "", false));
  groups.push_back(group("Each body point, with fatigue", "after the frame keys, when the truck has points",
                         point_del, "<point>_", false));
  return groups;
}

std::string metrics_text() {
  std::string out =
      "Metrics of a run, over its window after warm-up: key [unit] meaning. A * marks a key with a spectral form\n"
      "(fidelity = \"spectral\", or the column spectral_<key> beside a simulation).\n\n";
  for (const auto& g : metric_groups()) {
    out += g.heading + " (" + g.remark + ")\n";
    std::size_t width = 0;
    for (const auto& row : g.rows) width = std::max(width, row.key.size());
    for (const auto& row : g.rows) {
      out += "  " + row.key + (row.spectral ? "*" : " ") + std::string(width + 1 - row.key.size(), ' ') + "[" +
             row.unit + "] " + row.meaning + "\n";
    }
    out += "\n";
  }
  return out;
}

std::string metrics_markdown() {
  std::string out =
      "<!-- Generated by `hydroride metrics --format markdown`: do not edit by hand. -->\n"
      "# Metric reference\n\n"
      "Every metric a run reports, over its window after the warm-up (`warmup_s` to `duration_s`), under the key "
      "that `metrics.json`, `evaluations.csv`, objective terms and constraints use. The unit is the key's suffix. "
      "\"spectral\" marks a key the linear model also gives (`fidelity = \"spectral\"`, or the column "
      "`spectral_<key>` of a time-domain study). See [Study files](../study-files.md) for where each is used.\n\n";
  for (const auto& g : metric_groups()) {
    std::string remark = markdown_cell(g.remark);
    remark.front() = static_cast<char>(std::toupper(static_cast<unsigned char>(remark.front())));  // a sentence here
    out += "## " + g.heading + "\n\n" + remark + ".\n\n";
    out += "| key | unit | spectral | meaning |\n|---|---|---|---|\n";
    for (const auto& row : g.rows) {
      out += "| `" + row.key + "` | " + markdown_cell(row.unit) + " | " + (row.spectral ? "yes" : "") + " | " +
             markdown_cell(row.meaning) + " |\n";
    }
    out += "\n";
  }
  out.pop_back();  // one newline at the end, as an editor leaves a file
  return out;
}

}  // namespace

void register_metrics_command(CLI::App& app, cluster::CellExecutor& /*executor: evaluates nothing*/) {
  auto* command =
      app.add_subcommand("metrics", "List every metric a run reports: key, unit, meaning, whether it has a spectral form");
  add_reference_format(command, "metrics.md", metrics_text, metrics_markdown);
}

}  // namespace hydroride::app
