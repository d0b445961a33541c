// best.json and summary.md of a design study.
#include "hydroride/optimize/optimize_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/score.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/report.hpp"
#include "report_writing.hpp"

namespace hydroride::optimize {

namespace {

using Json = nlohmann::ordered_json;

using detail::fmt;
using studies::write_file_atomically;

struct Names {
  std::vector<std::string> scenarios, descriptions, metrics;
};

Names names_of(const studies::Study& study, const OptimizeSpec& spec) {
  Names names;
  for (const int s : spec.scenarios) {
    names.scenarios.push_back(study.scenarios[s].name);
    names.descriptions.push_back(study.scenario_descriptions[s]);
  }
  names.metrics = metric_names_of(base_candidate(study, spec));
  return names;
}

// 100 (1 - value / base), or NaN where it means nothing.
double improvement(const std::string& metric, double value, double base) {
  if (!lower_is_better(metric) || !std::isfinite(value) || !std::isfinite(base) || base == 0.0) return NAN;
  return studies::improvement_pct(value, base);
}

Json improvements(const Names& names, const PointResult& point, const PointResult& base) {
  Json out = Json::object();
  for (std::size_t s = 0; s < names.scenarios.size(); ++s) {
    Json scenario = Json::object();
    for (std::size_t m = 0; m < names.metrics.size(); ++m) {
      const double pct = improvement(names.metrics[m], point.metrics[s][m], base.metrics[s][m]);
      if (std::isfinite(pct)) scenario[names.metrics[m]] = pct;
    }
    out[names.scenarios[s]] = std::move(scenario);
  }
  return out;
}

const std::string& controller_of(const studies::Study& study, const OptimizeSpec& spec, const OptimizeRun& run,
                                 int row) {
  static const std::string none;
  if (row < 0) return none;
  const std::string& phase = run.evaluations[row].phase;
  if (phase == "reference") return spec.objective.reference;
  if (phase == "passive") {
    for (const auto& c : study.controllers) {
      if (c.name == "passive") return c.name;
    }
    for (const auto& c : study.controllers) {
      if (c.law == ControlLaw::passive) return c.name;
    }
  }
  return spec.controller;
}

}  // namespace

std::string infeasibility(const OptimizeSpec& spec, const LoggedEvaluation& row) {
  if (!row.score.ran) return row.result.reason.empty() ? "it did not run" : row.result.reason;
  std::string violated;
  for (std::size_t c = 0; c < spec.constraints.size(); ++c) {
    if (row.score.constraints[c] > 0.0) violated += (violated.empty() ? "" : ", ") + spec.constraints[c].name;
  }
  return "violates " + violated;
}

bool lower_is_better(const std::string& metric) {
  return metric != "min_stroke_use" && metric != "energy_dissipated_J" && metric != "bumpstop_hits";
}

void write_best_json(const std::filesystem::path& file, const studies::Study& study, const OptimizeSpec& spec,
                     const OptimizeRun& run) {
  if (run.best < 0) throw InputError("the run evaluated no design, so there is no best one to write");
  const Names names = names_of(study, spec);
  const LoggedEvaluation& best = run.evaluations[run.best];
  Json root = Json::object();
  Json design = Json::object(), variables = Json::object();
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    for (const auto& key : spec.variables[i].keys) design[key] = best.values[i];
    variables[spec.variables[i].name] = best.values[i];
  }
  root["design"] = std::move(design);
  root["variables"] = std::move(variables);
  root["study"] = study.name;
  root["controller"] = spec.controller;
  root["objective"] = best.score.objective;
  root["reference"] = spec.objective.reference;
  root["reference_objective"] = run.reference_objective;
  root["feasible"] = best.score.feasible;
  root["status"] = run_status_name(best.result.status);
  root["reason"] = best.result.reason;
  Json constraints = Json::object();
  for (std::size_t c = 0; c < spec.constraints.size(); ++c)
    constraints[spec.constraints[c].name] = best.score.constraints[c];
  root["constraints"] = std::move(constraints);
  const SearchSpec& found = run.searches[best.search].spec;
  root["found_by"] = {{"search", best.search}, {"eval", best.eval}, {"phase", best.phase},
                      {"algorithm", best.algorithm}, {"seed", found.seed}};
  Json metrics = Json::object();
  for (std::size_t s = 0; s < names.scenarios.size(); ++s) {
    Json scenario = Json::object();
    for (std::size_t m = 0; m < names.metrics.size(); ++m) {
      const double value = best.result.metrics[s][m];
      scenario[names.metrics[m]] = std::isfinite(value) ? Json(value) : Json(nullptr);
    }
    metrics[names.scenarios[s]] = std::move(scenario);
  }
  root["metrics"] = std::move(metrics);
  if (run.reference >= 0)
    root["improvement_over_reference_pct"] = improvements(names, best.result, run.evaluations[run.reference].result);
  if (run.passive >= 0 && run.passive != run.reference)
    root["improvement_over_passive_pct"] = improvements(names, best.result, run.evaluations[run.passive].result);
  write_file_atomically(file, root.dump(2) + "\n");
}

std::string summary_markdown(const studies::Study& study, const OptimizeSpec& spec, const OptimizeRun& run) {
  const Names names = names_of(study, spec);
  std::ostringstream md;
  md << "# " << study.name << ": design of `" << spec.controller << "`\n\n";
  if (run.best < 0) {
    md << "No design was evaluated.\n";
    return md.str();
  }
  const LoggedEvaluation& best = run.evaluations[run.best];
  const LoggedEvaluation* start = run.start >= 0 ? &run.evaluations[run.start] : nullptr;
  const int base_row = run.passive >= 0 ? run.passive : run.reference;
  const std::string base_name = controller_of(study, spec, run, base_row);
  md << "Best design: objective **" << fmt(best.score.objective, "%.5g") << "** (reference `"
     << spec.objective.reference << "` = " << fmt(run.reference_objective, "%.5g");
  if (start) md << ", start design = " << fmt(start->score.objective, "%.5g");
  md << "; lower is better), " << (best.score.feasible ? "**feasible**" : "**not feasible**: " + infeasibility(spec, best))
     << ". Found by search " << best.search << " (`" << best.algorithm << "`, seed "
     << run.searches[best.search].spec.seed << "), evaluation " << best.eval << ", " << best.phase
     << " phase.\n\n";
  const int rows = static_cast<int>(run.evaluations.size());
  md << rows << " evaluations in " << run.searches.size() << " searches and the reference designs ("
     << run.session_evaluations << " evaluated in the last session, " << run.replayed_evaluations
     << " replayed from evaluations.csv); " << fmt(run.total_time_s, "%.1f") << " s in all (last session "
     << fmt(run.session_time_s, "%.1f") << " s).\n\n";

  md << "## Design\n\n| variable | keys | lower | upper | scale | start | best |\n|---|---|---:|---:|---|---:|---:|\n";
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    const auto& v = spec.variables[i];
    std::string keys;
    for (const auto& k : v.keys) keys += (keys.empty() ? "`" : ", `") + k + "`";
    md << "| " << v.name << " | " << keys << " | " << fmt(v.lower) << " | " << fmt(v.upper) << " | "
       << (v.scale == Scale::log ? "log" : "linear") << " | " << fmt(spec.start[i], "%.5g") << " | "
       << fmt(best.values[i], "%.5g") << " |\n";
  }

  md << "\n## Objective\n\nEach term is its metric over the reference's (1 for the reference), "
        "aggregated over its scenarios.\n\n| metric | weight | aggregate | scenarios | start | best |\n"
        "|---|---:|---|---|---:|---:|\n";
  const Scorer scorer(spec, names.metrics, names.scenarios, run.evaluations[run.reference].result);
  auto term = [&scorer](int k, const LoggedEvaluation* row) {
    return row && row->result.status == RunStatus::ok ? fmt(scorer.term_value(k, row->result)) : std::string("-");
  };
  for (std::size_t k = 0; k < spec.objective.terms.size(); ++k) {
    const auto& t = spec.objective.terms[k];
    std::string scenarios;
    for (const int s : t.scenarios) scenarios += (scenarios.empty() ? "" : ", ") + names.scenarios[s];
    md << "| `" << t.metric << "` | " << fmt(t.weight) << " | " << aggregate_name(t.aggregate) << " | " << scenarios
       << " | " << term(static_cast<int>(k), start) << " | " << term(static_cast<int>(k), &best) << " |\n";
  }

  if (!spec.constraints.empty()) {
    md << "\n## Constraints\n\nNormalised values: <= 0 holds.\n\n| constraint | bound | scenarios | reference | start | best |\n"
          "|---|---|---|---:|---:|---:|\n";
    for (std::size_t c = 0; c < spec.constraints.size(); ++c) {
      const auto& k = spec.constraints[c];
      std::string scenarios;
      for (const int s : k.scenarios) scenarios += (scenarios.empty() ? "" : ", ") + names.scenarios[s];
      auto cell = [&](const LoggedEvaluation& row) {
        return fmt(row.score.constraints[c]) + (row.score.constraints[c] <= 0.0 ? " ok" : " **violated**");
      };
      md << "| " << k.name << " | `" << k.metric << " " << constraint_op_text(k.op) << " " << fmt(k.value, "%.6g")
         << (k.relative ? " x reference" : "") << "` | " << scenarios << " | " << cell(run.evaluations[run.reference])
         << " | " << (start ? cell(*start) : "-") << " | " << cell(best) << " |\n";
    }
  }

  md << "\n## Scenarios\n\nImprovements are 100 (1 - value / " << base_name
     << "); positive is better. The paper's figures are for its own truck (MODEL.md 9).\n";
  for (std::size_t s = 0; s < names.scenarios.size(); ++s) {
    md << "\n### " << names.scenarios[s] << "\n\n" << names.descriptions[s] << "\n\n| metric | " << base_name
       << " | start | best | start vs " << base_name << " | best vs " << base_name << " | paper |\n"
       << "|---|---:|---:|---:|---:|---:|---|\n";
    const PointResult& base = run.evaluations[base_row].result;
    for (std::size_t m = 0; m < names.metrics.size(); ++m) {
      const std::string& metric = names.metrics[m];
      const double b = base.metrics[s][m], v = best.result.metrics[s][m];
      const double st = start ? start->result.metrics[s][m] : NAN;
      std::string paper;
      for (const auto& p : study.paper_results) {
        if (p.scenario == names.scenarios[s] && p.metric == metric && p.controller == spec.controller &&
            p.baseline == base_name)
          paper = fmt(p.improvement_pct, "%+.2f") + "%";
      }
      auto pct = [&](double value) {
        const double i = improvement(metric, value, b);
        return std::isfinite(i) ? fmt(i, "%+.1f") + "%" : std::string("-");
      };
      md << "| `" << metric << "` | " << fmt(b) << " | " << fmt(st) << " | " << fmt(v) << " | " << pct(st) << " | "
         << pct(v) << " | " << paper << " |\n";
    }
  }

  md << "\n## Searches\n\n| search | algorithm | seed | evaluations | best objective | feasible | NLopt result |\n"
        "|---:|---|---:|---:|---:|---|---|\n";
  for (const auto& r : run.searches) {
    const auto& o = r.outcome;
    std::string algorithms = "`" + o.global_algorithm + "`";
    if (!o.local_algorithm.empty()) algorithms += " then `" + o.local_algorithm + "`";
    std::string result = o.global_result;
    if (!o.local_result.empty()) result += " / " + o.local_result;
    md << "| " << r.spec.id << " | " << algorithms << " | " << r.spec.seed << " | " << r.evaluations << " | "
       << (o.has_best ? fmt(o.best_score.objective, "%.5g") : "-") << " | "
       << (o.has_best && o.best_score.feasible ? "yes" : "no") << " | " << result << " |\n";
  }
  md << "\n![convergence](convergence.svg)\n";
  return md.str();
}

void write_summary_markdown(const std::filesystem::path& file, const studies::Study& study,
                            const OptimizeSpec& spec, const OptimizeRun& run) {
  write_file_atomically(file, summary_markdown(study, spec, run));
}

void write_optimize_outputs(const std::filesystem::path& dir, const studies::Study& study,
                            const OptimizeSpec& spec, const OptimizeRun& run) {
  write_best_json(dir / "best.json", study, spec, run);
  write_summary_markdown(dir / "summary.md", study, spec, run);
  write_convergence_svg(dir / "convergence.svg", run);
}

}  // namespace hydroride::optimize
