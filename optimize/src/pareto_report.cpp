// front.csv, front.json and summary.md of a Pareto study.
#include "hydroride/optimize/pareto_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "spec_reading.hpp"
#include "report_writing.hpp"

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

std::string tuple(const std::vector<double>& values) {
  std::string text = "(";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + fmt(values[i]);
  return text + ")";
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
  Json points = Json::array();
  for (const int k : run.front.points) {
    const auto& row = run.evaluations[k];
    points.push_back({{"design", design_of(spec, row)},
                      {"objectives", objectives_of(spec, row)},
                      {"search", row.search},
                      {"eval", row.eval},
                      {"phase", row.phase}});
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
  if (run.peer.ran) {
    Json peer = {{"algorithm", run.peer.algorithm},
                 {"population", run.peer.population},
                 {"generations", run.peer.generations},
                 {"evaluations", run.peer.evaluations}};
    peer.update(quality_json(run.peer.front));
    json["peer"] = peer;
  }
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
  if (run.front.beyond_reference > 0)
    md << "\n" << run.front.beyond_reference
       << " front points lie beyond the reference point and add nothing to the hypervolume.\n";
  md << "\n| design | objectives | feasible | dominated by the front |\n|---|---|---|---|\n";
  for (const auto& m : run.markers) {
    const auto& row = run.evaluations[m.row];
    md << "| " << m.name << " | " << tuple(row.objectives) << " | " << (row.score.feasible ? "yes" : "no") << " | "
       << (m.dominated_by >= 0 ? "yes, by " + tuple(run.evaluations[m.dominated_by].objectives)
                               : std::string("**no**"))
       << " |\n";
  }
  return md.str();
}

void write_pareto_outputs(const std::filesystem::path& dir, const studies::Study& study, const ParetoSpec& spec,
                          const ParetoRun& run) {
  write_front_csv(dir / "front.csv", spec, run);
  write_front_json(dir / "front.json", study, spec, run);
  write_file_atomically(dir / "summary.md", pareto_summary_markdown(study, spec, run));
}

}  // namespace hydroride::optimize
