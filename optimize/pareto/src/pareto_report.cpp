// front.csv, front.json and summary.md of a Pareto study.
#include "hydroride/optimize/pareto/pareto_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/validation.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/version.hpp"
#include "hydroride/optimize/common/spec_reading.hpp"
#include "hydroride/optimize/common/report_writing.hpp"

namespace hydroride::optimize {

namespace {

using Json = nlohmann::ordered_json;

using detail::fmt;
using studies::write_file_atomically;

// JSON has no NaN: a missing number is null.
Json number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json objectives_of(const ParetoSpec& spec, const LoggedEvaluation& row) {
  Json out = Json::object();
  for (std::size_t i = 0; i < spec.objectives.size(); ++i) out[spec.objectives[i].name] = number(row.objectives[i]);
  return out;
}

Json design_of(const ParetoSpec& spec, const LoggedEvaluation& row) {
  Json out = Json::object();
  for (std::size_t v = 0; v < spec.design.variables.size(); ++v) out[spec.design.variables[v].name] = number(row.values[v]);
  return out;
}

Json quality_json(const FrontQuality& q) {
  return {{"hypervolume", q.hypervolume},
          {"front_points", q.points.size()},
          {"spread", number(q.spread)},
          {"widest_gap", number(q.widest_gap)},
          {"points_beyond_reference", q.beyond_reference}};
}

Json named(const ParetoSpec& spec, const std::vector<double>& values) {
  Json out = Json::object();
  for (std::size_t i = 0; i < spec.objectives.size() && i < values.size(); ++i)
    out[spec.objectives[i].name] = number(values[i]);
  return out;
}

Json constraints_of(const ParetoSpec& spec, const MultiScore& score) {
  Json out = Json::object();
  for (std::size_t c = 0; c < spec.design.constraints.size() && c < score.constraints.size(); ++c)
    out[spec.design.constraints[c].name] = number(score.constraints[c]);
  return out;
}

// The metrics the objectives are made of, once each.
std::vector<std::string> objective_metrics(const ParetoSpec& spec) {
  std::vector<std::string> metrics;
  for (const auto& o : spec.objectives) {
    for (const auto& t : o.objective.terms) {
      if (std::find(metrics.begin(), metrics.end(), t.metric) == metrics.end()) metrics.push_back(t.metric);
    }
  }
  return metrics;
}

// A front point's paired improvement over the reference, per objective metric, over all
// the scenarios of a run (training or validation).
Json improvements_json(const std::vector<std::string>& wanted, const std::vector<std::string>& metric_names,
                       const PointResult& point, const PointResult& reference, const std::vector<double>& weights) {
  Json out = Json::object();
  if (point.status != RunStatus::ok || reference.status != RunStatus::ok) return out;
  std::vector<int> all(weights.size());
  for (std::size_t s = 0; s < all.size(); ++s) all[s] = static_cast<int>(s);
  for (const auto& row : metric_statistics(point, reference, metric_names, all, weights)) {
    if (std::find(wanted.begin(), wanted.end(), row.metric) == wanted.end() || !row.has_improvement) continue;
    const auto& i = row.improvement_pct;
    out[row.metric] = {{"mean_pct", i.mean},
                       {"std_pct", i.std},
                       {"ci95_pct", i.defined ? Json::array({i.low, i.high}) : Json(nullptr)},
                       {"n", i.n}};
  }
  return out;
}

std::string tuple(const std::vector<double>& values) {
  std::string text = "(";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + fmt(values[i]);
  return text + ")";
}

// The same with each objective's 95% interval in brackets where it has one:
// "(0.912 [0.88, 0.944], 1.03)".
std::string tuple(const std::vector<double>& values, const ObjectiveIntervals& intervals) {
  std::string text = "(";
  for (std::size_t i = 0; i < values.size(); ++i) {
    text += (i ? ", " : "") + fmt(values[i]);
    const auto& interval = i < intervals.size() ? intervals[i] : std::nullopt;
    if (interval && interval->defined) text += " [" + fmt(interval->low) + ", " + fmt(interval->high) + "]";
  }
  return text + ")";
}

bool any_interval(const std::vector<ObjectiveIntervals>& points) {
  for (const auto& point : points) {
    for (const auto& interval : point) {
      if (interval && interval->defined) return true;
    }
  }
  return false;
}

// Per objective name: [low, high], or null where the objective has no interval.
Json intervals_json(const ParetoSpec& spec, const ObjectiveIntervals& intervals) {
  Json out = Json::object();
  for (std::size_t i = 0; i < spec.objectives.size(); ++i) {
    const auto& interval = i < intervals.size() ? intervals[i] : std::nullopt;
    out[spec.objectives[i].name] =
        interval && interval->defined ? Json::array({interval->low, interval->high}) : Json(nullptr);
  }
  return out;
}

std::string join(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    line += fields[i];
  }
  return line;
}

// The stages the method ran, for the summary's row: "screen + weighted sums + ...".
std::string method_label(const ParetoMethodSettings& m) {
  std::vector<std::string> stages;
  if (m.screen_points > 0) stages.push_back("screen");
  if (m.weight_divisions > 0) stages.push_back("weighted sums");
  if (m.epsilon_bounds > 0) stages.push_back("epsilon constraints");
  if (m.chebyshev_divisions > 0) stages.push_back("Chebyshev");
  if (m.end_evaluations > 0) stages.push_back("ends");
  std::string label;
  for (const auto& s : stages) label += (label.empty() ? "" : " + ") + s;
  return label;
}

// Plain warnings: front points that break a constraint on the validation roads, and
// objective metrics whose validation improvement falls short of training's beyond its
// interval.
std::vector<std::string> validation_warnings(const ParetoSpec& spec, const ParetoRun& run) {
  std::vector<std::string> warnings;
  const auto& v = run.validation;
  if (!v.ran) return warnings;
  const auto wanted = objective_metrics(spec);
  const auto& reference_row = run.evaluations[run.markers.front().row];
  std::vector<int> training_all(spec.design.scenario_weights.size()), validation_all(v.weights.size());
  for (std::size_t s = 0; s < training_all.size(); ++s) training_all[s] = static_cast<int>(s);
  for (std::size_t s = 0; s < validation_all.size(); ++s) validation_all[s] = static_cast<int>(s);
  int infeasible = 0;
  for (std::size_t p = 0; p < run.front.points.size(); ++p) {
    const auto& row = run.evaluations[run.front.points[p]];
    if (!v.point_scores[p].feasible) ++infeasible;
    if (row.result.status != RunStatus::ok || v.points[p].status != RunStatus::ok ||
        reference_row.result.status != RunStatus::ok || v.markers.front().status != RunStatus::ok)
      continue;
    const auto t = metric_statistics(row.result, reference_row.result, run.metric_names, training_all,
                                     spec.design.scenario_weights);
    const auto w = metric_statistics(v.points[p], v.markers.front(), v.metric_names, validation_all, v.weights);
    for (std::size_t m = 0; m < t.size(); ++m) {
      if (std::find(wanted.begin(), wanted.end(), t[m].metric) == wanted.end()) continue;
      if (!t[m].has_improvement || !w[m].has_improvement) continue;
      const auto text = overfitting_warning("front point " + std::to_string(p + 1) + ", " + t[m].metric,
                                            t[m].improvement_pct, w[m].improvement_pct);
      if (!text.empty()) warnings.push_back(text);
    }
  }
  if (infeasible > 0)
    warnings.push_back(std::to_string(infeasible) + " of " + std::to_string(run.front.points.size()) +
                       " front points break a constraint on the validation roads");
  return warnings;
}

// The peer's front points as ours are written: design, objectives, where NSGA-II found
// them, and their validation objectives, feasibility and constraints.
Json peer_points_json(const ParetoSpec& spec, const ParetoRun& run) {
  Json points = Json::array();
  for (std::size_t p = 0; p < run.peer.front.points.size(); ++p) {
    const auto& row = run.evaluations[run.peer.front.points[p]];
    Json point = {{"design", design_of(spec, row)}, {"objectives", objectives_of(spec, row)}, {"eval", row.eval}};
    if (run.validation.ran) {
      const auto& score = run.validation.peer_scores[p];
      point["validation"] = {{"objectives", named(spec, score.objectives)},
                             {"feasible", score.feasible},
                             {"constraints", constraints_of(spec, score)}};
    }
    points.push_back(std::move(point));
  }
  return points;
}

Json judgement_json(const FrontJudgement& j) {
  Json out = {{"front_points", j.points},
              {"hypervolume", j.hypervolume},
              {"widest_gap", number(j.widest_gap)},
              {"dominated_by_other", j.dominated_by_other}};
  if (j.validated)
    out["validation"] = {{"feasible_points", j.validation_feasible},
                         {"front_points", j.validation_points},
                         {"hypervolume", j.validation_hypervolume},
                         {"widest_gap", number(j.validation_widest_gap)},
                         {"dominated_by_other", j.validation_dominated_by_other}};
  return out;
}

Json comparison_json(const FrontComparison& c) {
  return {{"ours", judgement_json(c.ours)}, {"peer", judgement_json(c.peer)}};
}

}  // namespace

void write_front_csv(const std::filesystem::path& file, const ParetoSpec& spec, const ParetoRun& run) {
  studies::AtomicFile file_out(file);
  std::ostream& out = file_out.stream();
  std::vector<std::string> header;
  for (const auto& v : spec.design.variables) header.push_back(v.name);
  for (const auto& o : spec.objectives) header.push_back("obj_" + o.name);
  for (const char* column : {"search", "eval", "phase"}) header.push_back(column);
  out << join(header) << "\n";
  for (const int k : run.front.points) {
    const LoggedEvaluation& row = run.evaluations[k];
    std::vector<std::string> fields;
    for (const double v : row.values) fields.push_back(detail::exact_number(v));
    for (const double f : row.objectives) fields.push_back(detail::exact_number(f));
    fields.push_back(std::to_string(row.search));
    fields.push_back(std::to_string(row.eval));
    fields.push_back(row.phase);
    out << join(fields) << "\n";
  }
  file_out.commit();
}

void write_front_json(const std::filesystem::path& file, const studies::Study& study, const ParetoSpec& spec,
                      const ParetoRun& run) {
  Json json;
  json["study"] = study.name;
  json["controller"] = spec.design.controller;
  Json objectives = Json::array();
  for (const auto& o : spec.objectives)
    objectives.push_back({{"name", o.name},
                          {"label", o.label},
                          {"combine", o.combine == Combine::rms ? "rms" : "sum"},
                          {"reference", o.objective.reference}});
  json["objectives"] = objectives;
  json["reference_point"] = spec.reference_point;
  json["hypervolume"] = run.front.hypervolume;
  json["evaluations"] = run.method_evaluations;
  json["front_points"] = run.front.points.size();
  json["spread"] = number(run.front.spread);
  json["widest_gap"] = number(run.front.widest_gap);
  json["points_beyond_reference"] = run.front.beyond_reference;
  const auto wanted = objective_metrics(spec);
  const auto& reference_row = run.evaluations[run.markers.front().row];
  Json points = Json::array();
  for (std::size_t p = 0; p < run.front.points.size(); ++p) {
    const auto& row = run.evaluations[run.front.points[p]];
    Json point = {{"design", design_of(spec, row)},
                  {"objectives", objectives_of(spec, row)},
                  {"search", row.search},
                  {"eval", row.eval},
                  {"phase", row.phase}};
    point["training_improvement_over_reference"] =
        improvements_json(wanted, run.metric_names, row.result, reference_row.result, spec.design.scenario_weights);
    if (run.validation.ran) {
      const auto& v = run.validation;
      point["validation"] = {
          {"objectives", named(spec, v.point_scores[p].objectives)},
          {"feasible", v.point_scores[p].feasible},
          {"constraints", constraints_of(spec, v.point_scores[p])},
          {"improvement_over_reference", improvements_json(wanted, v.metric_names, v.points[p], v.markers.front(),
                                                           v.weights)}};
    }
    points.push_back(std::move(point));
  }
  json["points"] = points;
  Json markers = Json::array();
  for (const auto& m : run.markers) {
    const auto& row = run.evaluations[m.row];
    Json marker = {{"name", m.name},
                   {"objectives", objectives_of(spec, row)},
                   {"feasible", row.score.feasible},
                   {"dominated_by_front", m.dominated_by >= 0}};
    if (m.dominated_by >= 0) marker["dominated_by"] = objectives_of(spec, run.evaluations[m.dominated_by]);
    if (!row.result.reason.empty()) marker["reason"] = row.result.reason;
    if (run.validation.ran) {
      const std::size_t k = static_cast<std::size_t>(&m - run.markers.data());
      marker["validation"] = {{"objectives", named(spec, run.validation.marker_scores[k].objectives)},
                              {"feasible", run.validation.marker_scores[k].feasible}};
    }
    markers.push_back(marker);
  }
  json["markers"] = markers;
  Json subproblems = Json::array();
  for (const auto& s : run.subproblems) {
    Json parameters = Json::array();
    for (const double p : s.parameters) parameters.push_back(number(p));
    subproblems.push_back({{"search", s.search},
                           {"kind", s.kind},
                           {s.kind == "weighted" || s.kind == "end" ? "weights"
                            : s.kind == "chebyshev"                ? "reference_normalised"
                                                                   : "bounds_normalised",
                            parameters},
                           {"algorithm", s.algorithm},
                           {"result", s.result},
                           {"evaluations", s.evaluations}});
  }
  json["subproblems"] = subproblems;
  if (run.validation.ran) {
    json["validation_scenarios"] = run.validation.scenario_names;
    json["validation_warnings"] = validation_warnings(spec, run);
  }
  json["fidelity"] = fidelity_name(spec.design.fidelity);
  if (run.confirmation.ran) {
    const auto& c = run.confirmation;
    Json confirmation = {{"reference_status", run_status_name(c.reference.status)},
                         {"feasible", c.feasible},
                         {"still_front", c.still_front}};
    Json correlation = Json::object();
    for (std::size_t i = 0; i < c.rank_correlation.size(); ++i)
      correlation[spec.objectives[i].name] = number(c.rank_correlation[i]);
    confirmation["rank_correlation"] = correlation;
    Json simulated = Json::array();
    for (std::size_t p = 0; p < c.scores.size(); ++p) {
      Json point = {{"objectives", named(spec, c.scores[p].objectives)},
                    {"objectives_ci95", intervals_json(spec, c.intervals[p])},
                    {"feasible", c.scores[p].feasible},
                    {"status", run_status_name(c.points[p].status)}};
      // The validation roads' side, beside the training one as optimize's best.json has it.
      if (run.validation.ran) {
        const auto& v = run.validation;
        point["validation_objectives"] = named(spec, v.point_scores[p].objectives);
        point["validation_objectives_ci95"] = intervals_json(spec, v.point_intervals[p]);
        point["validation_feasible"] = v.point_scores[p].feasible;
      }
      simulated.push_back(std::move(point));
    }
    confirmation["points"] = simulated;
    json["time_domain_confirmation"] = confirmation;
  }
  if (run.peer.ran) {
    Json peer = {{"algorithm", run.peer.algorithm},
                 {"population", run.peer.population},
                 {"generations", run.peer.generations},
                 {"evaluations", run.peer.evaluations}};
    peer.update(quality_json(run.peer.front));
    peer["points"] = peer_points_json(spec, run);
    json["peer"] = peer;
    json["comparison"] = comparison_json(run.comparison);
  }
  studies::stamp_version(json);
  write_file_atomically(file, json.dump(2) + "\n");
}

std::string pareto_summary_markdown(const studies::Study& study, const ParetoSpec& spec, const ParetoRun& run) {
  std::ostringstream md;
  md << "# Pareto front: " << study.name << " (" << spec.design.controller << ")\n\n";
  md << "Objectives (minimised):\n";
  for (const auto& o : spec.objectives) md << "- `" << o.label << "`\n";
  md << "\nReference point " << tuple(spec.reference_point) << ".\n\n";
  md << "| | evaluations | front points | hypervolume | spread |\n|---|---:|---:|---:|---:|\n";
  md << "| " << method_label(spec.method) << " | " << run.method_evaluations << " | "
     << run.front.points.size() << " | " << fmt(run.front.hypervolume, "%.5g") << " | " << fmt(run.front.spread)
     << " |\n";
  if (run.peer.ran)
    md << "| " << run.peer.algorithm << " (pagmo2, population " << run.peer.population << ", "
       << run.peer.generations << " generations) | " << run.peer.evaluations << " | " << run.peer.front.points.size()
       << " | " << fmt(run.peer.front.hypervolume, "%.5g") << " | " << fmt(run.peer.front.spread) << " |\n";
  if (run.comparison.ran) md << comparison_markdown(method_label(spec.method), run);
  if (run.front.beyond_reference > 0)
    md << "\n" << run.front.beyond_reference
       << " front points lie beyond the reference point and add nothing to the hypervolume.\n";
  if (run.validation.ran) {
    const auto& v = run.validation;
    md << "\n## Validation\n\nEvery front point again on " << v.scenario_names.size()
       << " scenarios the search never saw (the same objectives and constraints):\n\n"
          "| point | training objectives | validation objectives | feasible on validation |\n|---:|---|---|---|\n";
    for (std::size_t p = 0; p < run.front.points.size(); ++p) {
      const auto& row = run.evaluations[run.front.points[p]];
      md << "| " << p + 1 << " | " << tuple(row.objectives) << " | " << tuple(v.point_scores[p].objectives) << " | "
         << (v.point_scores[p].feasible ? "yes" : "**no**") << " |\n";
    }
    for (std::size_t k = 0; k < run.markers.size(); ++k)
      md << "| " << run.markers[k].name << " | " << tuple(run.evaluations[run.markers[k].row].objectives) << " | "
         << tuple(v.marker_scores[k].objectives) << " | " << (v.marker_scores[k].feasible ? "yes" : "**no**")
         << " |\n";
    const auto warnings = validation_warnings(spec, run);
    for (const auto& w : warnings) md << "\n> **Warning:** " << w << ".\n";
    if (warnings.empty())
      md << "\nEvery front point holds its constraints on the validation roads, and no objective metric falls "
            "short of its training improvement beyond the validation interval.\n";
    md << "\nThe improvement of each point over the reference, per metric, with its 95% interval paired road by "
          "road, is in front.json.\n";
  } else {
    md << "\nThe study has no `[validation]` table: the front is about the roads it was searched on.\n";
  }
  if (run.confirmation.ran) {
    const auto& c = run.confirmation;
    md << "\n## Time-domain confirmation\n\nThe front was searched on the linear model (fidelity = \"spectral\": "
          "statistically linearised orifice dampers, skyhook-type laws as their ideal linear counterparts). ";
    if (c.reference.status != RunStatus::ok) {
      md << "The reference did not run in the time domain (" << c.reference.reason << ").\n";
    } else {
      const auto& v = run.validation;
      md << "Every front point simulated on the same scenarios, against the simulated reference.";
      if (any_interval(c.intervals) || (v.ran && any_interval(v.point_intervals)))
        md << " In brackets a simulated objective's 95% interval over the roads (Student's t of the per-road "
              "objective, each road's metrics over the reference's on that road: paired); a \"rms\" objective, "
              "or one not a mean over the same scenarios in every term, has none.";
      if (v.ran)
        md << " The validation column is the same points simulated on the validation roads, against the reference "
              "there (the Validation section's run).";
      md << "\n\n| point | spectral objectives | simulated objectives | " << (v.ran ? "validation objectives | " : "")
         << "feasible simulated |\n|---:|---|---|" << (v.ran ? "---|" : "") << "---|\n";
      for (std::size_t p = 0; p < c.scores.size(); ++p) {
        md << "| " << p + 1 << " | " << tuple(run.evaluations[run.front.points[p]].objectives) << " | "
           << tuple(c.scores[p].objectives, c.intervals[p]) << " | ";
        if (v.ran) md << tuple(v.point_scores[p].objectives, v.point_intervals[p]) << " | ";
        md << (c.scores[p].feasible ? "yes" : "**no**") << " |\n";
      }
      md << "\n" << c.feasible << " of " << c.scores.size() << " points keep their constraints when simulated, and "
         << c.still_front << " of them stay mutually non-dominated. Rank correlation (Spearman) of the spectral and "
         << "simulated objectives over the front:";
      for (std::size_t i = 0; i < c.rank_correlation.size(); ++i)
        md << (i ? "," : "") << " " << spec.objectives[i].name << " " << fmt(c.rank_correlation[i], "%.3f");
      md << ".\n";
    }
  }
  if (spec.design.fidelity == Fidelity::spectral || !spec.design.spectral_columns.empty())
    md << "\n" << speed_line(run.speed) << "\n";
  for (const auto& w : study.warnings) md << "\n> **Warning:** " << w << ".\n";
  md << "\n| design | objectives | feasible | dominated by the front |\n|---|---|---|---|\n";
  for (const auto& m : run.markers) {
    const auto& row = run.evaluations[m.row];
    md << "| " << m.name << " | " << tuple(row.objectives) << " | " << (row.score.feasible ? "yes" : "no") << " | "
       << (m.dominated_by >= 0 ? "yes, by " + tuple(run.evaluations[m.dominated_by].objectives)
                               : std::string("**no**"))
       << " |\n";
  }
  md << cost_markdown(method_label(spec.method), run);
  return md.str();
}

void write_pareto_outputs(const std::filesystem::path& dir, const studies::Study& study, const ParetoSpec& spec,
                          const ParetoRun& run) {
  write_front_csv(dir / "front.csv", spec, run);
  write_front_json(dir / "front.json", study, spec, run);
  write_file_atomically(dir / "summary.md", pareto_summary_markdown(study, spec, run));
}

}  // namespace hydroride::optimize
