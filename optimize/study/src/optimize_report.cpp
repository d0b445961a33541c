// best.json and summary.md of a design study.
#include "hydroride/optimize/study/optimize_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/score.hpp"
#include "hydroride/optimize/common/validation.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/version.hpp"
#include "hydroride/studies/report.hpp"
#include "hydroride/optimize/common/report_writing.hpp"

namespace hydroride::optimize {

namespace {

using Json = nlohmann::ordered_json;

using detail::fmt;
using studies::write_file_atomically;

struct Names {
  std::vector<std::string> scenarios, descriptions, metrics, groups;
  std::vector<double> weights;
};

Names names_of(const studies::Study& study, const OptimizeSpec& spec) {
  Names names;
  for (const int s : spec.scenarios) {
    names.scenarios.push_back(study.scenarios[s].name);
    names.descriptions.push_back(study.scenario_descriptions[s]);
    names.groups.push_back(study.scenario_info[s].group);
    names.weights.push_back(study.scenario_info[s].weight);
  }
  names.metrics = problem_metric_names(base_candidate(study, spec), spec);
  return names;
}

// "0.1234 ± 0.0056" (the 95% half-width), or the mean alone for one member, and for a
// seed-free figure (a spectral one: `seed_free`) that every member shares, which has no
// spread to show.
std::string with_interval(const studies::MeanInterval& i, bool seed_free, const char* format = "%.4g") {
  if (!i.defined || (seed_free && i.constant)) return fmt(i.mean, format);
  return fmt(i.mean, format) + " ± " + fmt(i.half_width, "%.2g");
}

std::string pct_interval(const MetricStatistics& row, bool seed_free = false) {
  if (!row.has_improvement) return "-";
  const auto& i = row.improvement_pct;
  if (!i.defined || (seed_free && i.constant)) return fmt(i.mean, "%+.1f") + "%";
  return fmt(i.mean, "%+.1f") + "% [" + fmt(i.low, "%+.1f") + ", " + fmt(i.high, "%+.1f") + "]";
}

Json interval_json(const studies::MeanInterval& i) {
  Json out = Json::object();
  out["mean"] = i.mean;
  out["std"] = i.std;
  out["ci95"] = i.defined ? Json::array({i.low, i.high}) : Json(nullptr);
  out["n"] = i.n;
  return out;
}

// Per group and metric: the design's and the baseline's means and the paired
// improvement, each with its interval.
Json statistics_json(const Names& names, const PointResult& design, const PointResult& baseline) {
  Json out = Json::object();
  if (design.status != RunStatus::ok || baseline.status != RunStatus::ok) return out;
  for (const auto& group : scenario_groups(names.groups)) {
    Json metrics = Json::object();
    for (const auto& row : metric_statistics(design, baseline, names.metrics, group.members, names.weights)) {
      Json m = Json::object();
      m["value"] = interval_json(row.value);
      m["baseline"] = interval_json(row.baseline);
      if (row.has_improvement) m["improvement_pct"] = interval_json(row.improvement_pct);
      metrics[row.metric] = std::move(m);
    }
    out[group.name] = std::move(metrics);
  }
  return out;
}

Json metrics_json(const Names& names, const PointResult& point) {
  Json metrics = Json::object();
  for (std::size_t s = 0; s < names.scenarios.size(); ++s) {
    Json scenario = Json::object();
    for (std::size_t m = 0; m < names.metrics.size(); ++m) {
      const double value = point.metrics.empty() ? NAN : point.metrics[s][m];
      scenario[names.metrics[m]] = std::isfinite(value) ? Json(value) : Json(nullptr);
    }
    metrics[names.scenarios[s]] = std::move(scenario);
  }
  return metrics;
}

// The groups (sets, lone scenarios) that `scenarios` cover, a whole set by its name with
// its member count.
std::string group_list(const Names& names, const std::vector<int>& scenarios) {
  std::string out;
  for (const auto& group : scenario_groups(names.groups)) {
    int covered = 0;
    for (const int s : scenarios) covered += std::count(group.members.begin(), group.members.end(), s) > 0;
    if (covered == 0) continue;
    std::string item = group.name;
    if (group.members.size() > 1)
      item += " (" + std::to_string(covered) + (covered < static_cast<int>(group.members.size())
                                                    ? " of " + std::to_string(group.members.size())
                                                    : std::string()) + ")";
    out += (out.empty() ? "" : ", ") + item;
  }
  return out;
}

// The warnings of a validation that falls short, per group and objective metric.
std::vector<std::string> overfitting_warnings(const OptimizeSpec& spec, const Names& training, const Names& validation,
                                              const PointResult& best, const PointResult& base,
                                              const EndEvaluations& end) {
  std::vector<std::string> warnings;
  const PointResult& vbase = end.passive.metrics.empty() ? end.reference : end.passive;
  if (!end.validated || end.best.status != RunStatus::ok || vbase.status != RunStatus::ok) return warnings;
  for (const auto& tg : scenario_groups(training.groups)) {
    for (const auto& vg : scenario_groups(validation.groups)) {
      if (vg.name != tg.name) continue;
      const auto t = metric_statistics(best, base, training.metrics, tg.members, training.weights);
      const auto v = metric_statistics(end.best, vbase, validation.metrics, vg.members, validation.weights);
      std::vector<std::string> done;
      for (const auto& term : spec.objective.terms) {
        if (std::find(done.begin(), done.end(), term.metric) != done.end()) continue;
        done.push_back(term.metric);
        for (std::size_t m = 0; m < t.size(); ++m) {
          if (t[m].metric != term.metric || !t[m].has_improvement || !v[m].has_improvement) continue;
          const auto w = overfitting_warning(term.metric + " on " + tg.name, t[m].improvement_pct, v[m].improvement_pct);
          if (!w.empty()) warnings.push_back(w);
        }
      }
    }
  }
  return warnings;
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
    if (const ControllerParams* passive = studies::passive_controller(study)) return passive->name;
  }
  return spec.controller;
}

std::string validation_violations(const OptimizeSpec& spec, const Score& score) {
  if (!score.ran) return "it did not run on them";
  std::string violated;
  for (std::size_t c = 0; c < spec.constraints.size() && c < score.constraints.size(); ++c) {
    if (score.constraints[c] > 0.0) violated += (violated.empty() ? "" : ", ") + spec.constraints[c].name;
  }
  return "violates " + violated;
}

// One table per group of scenarios: a lone scenario's values, a set's means with their
// intervals and paired improvements (`seed_free`: spectral figures, a value all members
// share printed alone).
void scenario_sections(std::ostringstream& md, const studies::Study& study, const OptimizeSpec& spec,
                       const Names& names, const std::string& base_name, const PointResult& base,
                       const PointResult& best, const PointResult* start, const PointResult* failsafe,
                       bool seed_free) {
  for (const auto& group : scenario_groups(names.groups)) {
    const bool set = group.members.size() > 1;
    const int first = group.members.front();
    md << "\n### " << group.name << "\n\n";
    if (set) {
      md << group.members.size() << " scenarios, first " << names.scenarios[first] << ": " << names.descriptions[first]
         << "\n\n";
    } else {
      md << names.descriptions[first] << "\n\n";
    }
    md << "| metric | " << base_name << " | " << (start ? "start | " : "") << "best | " << (failsafe ? "failsafe | " : "")
       << (start ? "start vs " + base_name + " | " : "") << "best vs " << base_name << " | "
       << (failsafe ? "failsafe vs " + base_name + " | " : "") << "paper |\n|---|---:|"
       << (start ? "---:|" : "") << "---:|" << (failsafe ? "---:|" : "") << (start ? "---:|" : "") << "---:|"
       << (failsafe ? "---:|" : "") << "---|\n";
    const bool ran = base.status == RunStatus::ok && best.status == RunStatus::ok;
    const bool start_ran = start && start->status == RunStatus::ok && base.status == RunStatus::ok;
    const bool failsafe_ran = failsafe && failsafe->status == RunStatus::ok && base.status == RunStatus::ok;
    const std::vector<MetricStatistics> none;
    const auto b = ran ? metric_statistics(best, base, names.metrics, group.members, names.weights) : none;
    const auto st = start_ran ? metric_statistics(*start, base, names.metrics, group.members, names.weights) : none;
    const auto fs = failsafe_ran ? metric_statistics(*failsafe, base, names.metrics, group.members, names.weights) : none;
    for (std::size_t m = 0; m < names.metrics.size(); ++m) {
      const std::string& metric = names.metrics[m];
      std::string paper;
      for (const auto& p : study.paper_results) {
        if (p.scenario == group.name && p.metric == metric && p.controller == spec.controller &&
            p.baseline == base_name)
          paper = fmt(p.improvement_pct, "%+.2f") + "%";
      }
      auto value = [seed_free](const std::vector<MetricStatistics>& rows, std::size_t k, bool baseline) {
        return rows.empty() ? std::string("-") : with_interval(baseline ? rows[k].baseline : rows[k].value, seed_free);
      };
      auto pct = [seed_free](const std::vector<MetricStatistics>& rows, std::size_t k) {
        return rows.empty() ? std::string("-") : pct_interval(rows[k], seed_free);
      };
      const auto& any = !b.empty() ? b : !st.empty() ? st : fs;
      md << "| `" << metric << "` | " << value(any, m, true) << " | " << (start ? value(st, m, false) + " | " : "")
         << value(b, m, false) << " | " << (failsafe ? value(fs, m, false) + " | " : "")
         << (start ? pct(st, m) + " | " : "") << pct(b, m) << " | " << (failsafe ? pct(fs, m) + " | " : "") << paper
         << " |\n";
    }
  }
}

std::string objective_cell(const Score& score) {
  if (!score.ran) return "did not run";
  return fmt(score.objective, "%.5g") + (score.feasible ? "" : " (infeasible)");
}

// A simulated objective with its 95% interval over the roads in brackets, where it has one.
std::string objective_cell(const Score& score, const std::optional<studies::MeanInterval>& interval) {
  if (!score.ran || !interval || !interval->defined) return objective_cell(score);
  return fmt(score.objective, "%.5g") + " [" + fmt(interval->low, "%.4g") + ", " + fmt(interval->high, "%.4g") + "]" +
         (score.feasible ? "" : " (infeasible)");
}

// The spectral study's confirmation: each kept design's spectral and simulated objective
// and rank, and how far the ranking held.
// The constraints a score breaks, by name ("-" for none).
std::string broken(const OptimizeSpec& spec, const Score& score) {
  if (!score.ran) return "-";
  std::string names;
  for (std::size_t c = 0; c < spec.constraints.size() && c < score.constraints.size(); ++c) {
    if (score.constraints[c] > 0.0) names += (names.empty() ? "" : ", ") + spec.constraints[c].name;
  }
  return names.empty() ? "-" : names;
}

void confirmation_section(std::ostringstream& md, const OptimizeSpec& spec, const OptimizeRun& run) {
  const Confirmation& c = run.confirmation;
  md << "\n## Time-domain confirmation\n\nThe search ran on the linear model (fidelity = \"spectral\": statistically "
        "linearised orifice dampers, skyhook-type laws as their ideal linear counterparts, the RMS metrics from the "
        "roads' spectra). ";
  if (c.reference.status != RunStatus::ok) {
    md << "The reference did not run in the time domain (" << c.reference.reason
       << "), so the kept designs cannot be scored there.\n";
    return;
  }
  md << "The best design and " << c.rows.size() - 1 << " others spread over the spectral ranking of the "
     << "search's distinct designs are simulated on the same scenarios and scored against the simulated reference "
     << "(objective " << fmt(c.reference_objective, "%.5g") << ").";
  const bool intervals = std::any_of(c.intervals.begin(), c.intervals.end(), [](const auto& i) { return i && i->defined; });
  if (intervals)
    md << " In brackets the simulated objective's 95% interval over the roads (Student's t of the per-road "
          "objective, each road's metrics over the reference's on that road: paired).";
  // The validation column: only when the reference ran there too.
  const bool validation = c.validated && c.validation_reference.status == RunStatus::ok;
  if (validation)
    md << " The validation column is the same designs simulated on the validation roads, against the reference "
          "there (objective " << fmt(c.validation_reference_objective, "%.5g") << ").";
  else if (c.validated)
    md << " The reference did not run on the validation roads (" << c.validation_reference.reason
       << "), so the designs are not scored there.";
  md << "\n\n| spectral rank | spectral objective | simulated objective | simulated rank | "
     << (validation ? "validation objective | " : "") << "breaks (spectral) | breaks (simulated) |\n|---:|---:|---:|---:|"
     << (validation ? "---:|" : "") << "---|---|\n";
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    const LoggedEvaluation& row = run.evaluations[c.rows[k]];
    md << "| " << c.spectral_ranks[k] << " | " << objective_cell(row.score) << " | "
       << objective_cell(c.scores[k], c.intervals[k]) << " | " << c.time_ranks[k] << " | ";
    if (validation) md << objective_cell(c.validation_scores[k], c.validation_intervals[k]) << " | ";
    md << broken(spec, row.score) << " | " << broken(spec, c.scores[k]) << " |\n";
  }
  md << "\nRank correlation (Spearman) of the two rankings (feasible designs first, as the search ranks them): "
     << fmt(c.rank_correlation, "%.3f") << "; of the objectives alone: " << fmt(c.objective_correlation, "%.3f")
     << ". " << c.same_verdict << " of " << c.rows.size()
     << " designs get the same feasibility verdict both ways. The spectral best is "
     << (c.time_ranks.front() == 1 ? "also the best" : "number " + std::to_string(c.time_ranks.front()))
     << " of the " << c.rows.size() << " when simulated.\n";
}

Json confirmation_json(const Names& names, const OptimizeRun& run) {
  const Confirmation& c = run.confirmation;
  Json out = Json::object();
  out["reference_status"] = run_status_name(c.reference.status);
  out["reference_objective"] = c.reference_objective;
  out["rank_correlation"] = std::isfinite(c.rank_correlation) ? Json(c.rank_correlation) : Json(nullptr);
  out["objective_rank_correlation"] =
      std::isfinite(c.objective_correlation) ? Json(c.objective_correlation) : Json(nullptr);
  out["same_feasibility_verdict"] = c.same_verdict;
  if (c.validated) {
    out["validation_reference_status"] = run_status_name(c.validation_reference.status);
    out["validation_reference_objective"] = c.validation_reference_objective;
  }
  Json designs = Json::array();
  for (std::size_t k = 0; k < c.scores.size(); ++k) {
    const LoggedEvaluation& row = run.evaluations[c.rows[k]];
    Json d = Json::object();
    d["search"] = row.search;
    d["eval"] = row.eval;
    d["spectral_rank"] = c.spectral_ranks[k];
    d["spectral_objective"] = row.score.objective;
    d["spectral_feasible"] = row.score.feasible;
    d["time_rank"] = c.time_ranks[k];
    d["time_objective"] = c.scores[k].objective;
    const auto& interval = c.intervals[k];
    d["time_objective_ci95"] =
        interval && interval->defined ? Json::array({interval->low, interval->high}) : Json(nullptr);
    d["time_feasible"] = c.scores[k].feasible;
    d["time_status"] = run_status_name(c.results[k].status);
    d["time_metrics"] = metrics_json(names, c.results[k]);
    if (c.validated && c.validation_reference.status == RunStatus::ok) {
      const auto& v = c.validation_intervals[k];
      d["validation_objective"] = c.validation_scores[k].ran ? Json(c.validation_scores[k].objective) : Json(nullptr);
      d["validation_objective_ci95"] = v && v->defined ? Json::array({v->low, v->high}) : Json(nullptr);
      d["validation_feasible"] = c.validation_scores[k].feasible;
    }
    designs.push_back(std::move(d));
  }
  out["designs"] = std::move(designs);
  return out;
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
  const int base_row = run.passive >= 0 ? run.passive : run.reference;
  const PointResult& base = run.evaluations[base_row].result;
  root["baseline"] = controller_of(study, spec, run, base_row);
  root["training"] = statistics_json(names, best.result, base);
  if (run.end.has_failsafe) {
    Json failsafe = Json::object();
    failsafe["status"] = run_status_name(run.end.failsafe.status);
    failsafe["reason"] = run.end.failsafe.reason;
    failsafe["training"] = statistics_json(names, run.end.failsafe, base);
    failsafe["metrics"] = metrics_json(names, run.end.failsafe);
    root["failsafe_valve_at_passive_opening"] = std::move(failsafe);
  }
  root["fidelity"] = fidelity_name(spec.fidelity);
  if (run.confirmation.ran) root["time_domain_confirmation"] = confirmation_json(names, run);
  if (run.end.validated) {
    const ValidationView view = validation_view(study, spec);
    const Names vnames = names_of(view.study, view.spec);
    const PointResult& vbase = run.passive >= 0 ? run.end.passive : run.end.reference;
    Json validation = Json::object();
    validation["objective"] = run.end.best_score.objective;
    validation["reference_objective"] = run.end.reference_score.objective;
    validation["feasible"] = run.end.best_score.feasible;
    validation["status"] = run_status_name(run.end.best.status);
    validation["reason"] = run.end.best.reason;
    Json vconstraints = Json::object();
    for (std::size_t c = 0; c < spec.constraints.size() && c < run.end.best_score.constraints.size(); ++c)
      vconstraints[spec.constraints[c].name] = run.end.best_score.constraints[c];
    validation["constraints"] = std::move(vconstraints);
    validation["statistics"] = statistics_json(vnames, run.end.best, vbase);
    if (run.end.has_failsafe)
      validation["failsafe_statistics"] = statistics_json(vnames, run.end.failsafe_validation, vbase);
    validation["warnings"] = overfitting_warnings(spec, names, vnames, best.result, base, run.end);
    validation["metrics"] = metrics_json(vnames, run.end.best);
    validation["baseline_metrics"] = metrics_json(vnames, vbase);
    root["validation"] = std::move(validation);
  }
  studies::write_stamped_json(file, root);
}

// The summary's sections, in the order they stand in it.
void design_section(std::ostringstream& md, const OptimizeSpec& spec, const LoggedEvaluation& best) {
  md << "## Design\n\n| variable | keys | lower | upper | scale | start | best |\n|---|---|---:|---:|---|---:|---:|\n";
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    const auto& v = spec.variables[i];
    std::string keys;
    for (const auto& k : v.keys) keys += (keys.empty() ? "`" : ", `") + k + "`";
    md << "| " << v.name << " | " << keys << " | " << fmt(v.lower) << " | " << fmt(v.upper) << " | "
       << (v.scale == Scale::log ? "log" : "linear") << " | " << fmt(spec.start[i], "%.5g") << " | "
       << fmt(best.values[i], "%.5g") << " |\n";
  }
}

void objective_section(std::ostringstream& md, const OptimizeSpec& spec, const Names& names, const OptimizeRun& run,
                       const LoggedEvaluation* start, const LoggedEvaluation& best) {
  md << "\n## Objective\n\nEach term is its metric over the reference's (1 for the reference), "
        "aggregated over its scenarios.\n\n| metric | weight | aggregate | scenarios | start | best |\n"
        "|---|---:|---|---|---:|---:|\n";
  const Scorer scorer(spec, names.metrics, names.scenarios, run.evaluations[run.reference].result);
  auto term = [&scorer](int k, const LoggedEvaluation* row) {
    return row && row->result.status == RunStatus::ok ? fmt(scorer.term_value(k, row->result)) : std::string("-");
  };
  for (std::size_t k = 0; k < spec.objective.terms.size(); ++k) {
    const auto& t = spec.objective.terms[k];
    const std::string scenarios = group_list(names, t.scenarios);
    md << "| `" << t.metric << "` | " << fmt(t.weight) << " | " << studies::describe(t.aggregate) << " | " << scenarios
       << " | " << term(static_cast<int>(k), start) << " | " << term(static_cast<int>(k), &best) << " |\n";
  }
}

void constraints_section(std::ostringstream& md, const OptimizeSpec& spec, const Names& names, const OptimizeRun& run,
                         const LoggedEvaluation* start, const LoggedEvaluation& best) {
  if (spec.constraints.empty()) return;
  md << "\n## Constraints\n\nNormalised values: <= 0 holds.\n\n| constraint | bound | scenarios | reference | start | best |\n"
        "|---|---|---|---:|---:|---:|\n";
  for (std::size_t c = 0; c < spec.constraints.size(); ++c) {
    const auto& k = spec.constraints[c];
    const std::string scenarios = group_list(names, k.scenarios);
    auto cell = [&](const LoggedEvaluation& row) {
      return fmt(row.score.constraints[c]) + (row.score.constraints[c] <= 0.0 ? " ok" : " **violated**");
    };
    const std::string aggregate =
        k.aggregate.kind == Aggregate::worst ? std::string() : studies::describe(k.aggregate) + " of ";
    md << "| " << k.name << " | `" << aggregate << k.metric << " " << constraint_op_text(k.op) << " "
       << fmt(k.value, "%.6g") << (k.relative ? " x reference" : "") << "` | " << scenarios << " | " << cell(run.evaluations[run.reference])
       << " | " << (start ? cell(*start) : "-") << " | " << cell(best) << " |\n";
  }
}

// The validation roads: the objective on them, warnings of overfitting, training against
// validation per group, and their scenario tables; or why there are none.
void validation_section(std::ostringstream& md, const studies::Study& study, const OptimizeSpec& spec,
                        const Names& names, const OptimizeRun& run, const LoggedEvaluation& best,
                        const PointResult& base, const std::string& base_name, bool spectral) {
  if (run.end.validated) {
    const ValidationView view = validation_view(study, spec);
    const Names vnames = names_of(view.study, view.spec);
    const PointResult& vbase = run.passive >= 0 ? run.end.passive : run.end.reference;
    md << "\n## Validation (roads the searches never saw)\n\n";
    md << view.study.scenarios.size() << " scenarios. Objective on them: best **" << fmt(run.end.best_score.objective, "%.5g")
       << "** against the reference's " << fmt(run.end.reference_score.objective, "%.5g") << " (training: "
       << fmt(best.score.objective, "%.5g") << " against " << fmt(run.reference_objective, "%.5g") << "); "
       << (run.end.best_score.feasible ? "every constraint holds on them."
                                        : "**not feasible on them**: " + validation_violations(spec, run.end.best_score))
       << "\n";
    const auto warnings = overfitting_warnings(spec, names, vnames, best.result, base, run.end);
    for (const auto& w : warnings) md << "\n> **Warning:** " << w << ".\n";
    if (warnings.empty())
      md << "\nNo objective metric falls short of its training improvement beyond the validation interval.\n";
    for (const auto& w : study.warnings) md << "\n> **Warning:** " << w << ".\n";
    md << "\n### Training against validation\n\n| group | metric | training | validation |\n|---|---|---:|---:|\n";
    std::vector<std::string> headline;
    for (const auto& t : spec.objective.terms) {
      if (std::find(headline.begin(), headline.end(), t.metric) == headline.end()) headline.push_back(t.metric);
    }
    for (const auto& tg : scenario_groups(names.groups)) {
      for (const auto& vg : scenario_groups(vnames.groups)) {
        if (vg.name != tg.name) continue;
        const auto t = metric_statistics(best.result, base, names.metrics, tg.members, names.weights);
        const auto v = metric_statistics(run.end.best, vbase, vnames.metrics, vg.members, vnames.weights);
        for (std::size_t m = 0; m < t.size(); ++m) {
          if (std::find(headline.begin(), headline.end(), t[m].metric) == headline.end()) continue;
          md << "| " << tg.name << " (" << tg.members.size() << " / " << vg.members.size() << ") | `" << t[m].metric
             << "` | " << pct_interval(t[m], spectral) << " | " << pct_interval(v[m]) << " |\n";
        }
      }
    }
    scenario_sections(md, view.study, view.spec, vnames, base_name, vbase, run.end.best, nullptr,
                      run.end.has_failsafe ? &run.end.failsafe_validation : nullptr, false);
  } else {
    md << "\n## Validation\n\nThe study has no `[validation]` table: every figure above is about the roads "
          "the search was tuned on, and may not hold on others.\n";
  }
}

void searches_section(std::ostringstream& md, const OptimizeRun& run) {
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
}

std::string summary_markdown(const studies::Study& study, const OptimizeSpec& spec, const OptimizeRun& run) {
  const Names names = names_of(study, spec);
  std::ostringstream md;
  md << "# " << study.name << ": design of `" << spec.controller << "`\n\n";
  if (spec.fidelity == Fidelity::spectral)
    md << "Fidelity: **spectral** (every point answered by the linear model, no simulation; the training figures "
          "below are spectral RMS values, the validation and the confirmation simulated).\n\n";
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

  design_section(md, spec, best);
  objective_section(md, spec, names, run, start, best);
  constraints_section(md, spec, names, run, start, best);

  if (run.confirmation.ran) confirmation_section(md, spec, run);

  const PointResult& base = run.evaluations[base_row].result;
  const PointResult* failsafe = run.end.has_failsafe ? &run.end.failsafe : nullptr;
  md << "\n## Scenarios (training)\n\nImprovements are 100 (1 - value / " << base_name
     << "); positive is better. A set's figures are means over its members with the half-width of their 95% "
        "interval (Student's t); its improvements are paired, road by road, with their 95% interval in brackets. "
        "The paper's figures are for its own truck (docs/model.md 9).";
  const bool spectral = spec.fidelity == Fidelity::spectral;
  if (spectral)
    md << " The figures here are spectral, so seed-free: the members of a set that differ only in their road seed "
          "share one value, printed exactly and without an interval (it has no spread).";
  if (failsafe)
    md << " *Failsafe* is the best design's hardware with the valve held at the passive opening: the truck "
          "when the controller fails.";
  md << "\n";
  scenario_sections(md, study, spec, names, base_name, base, best.result, start ? &start->result : nullptr, failsafe,
                    spectral);

  validation_section(md, study, spec, names, run, best, base, base_name, spectral);
  md << "\n## Cost\n\n" << rows << " evaluations, each a design on all " << names.scenarios.size()
     << " training scenarios; " << fmt(run.total_time_s, "%.1f") << " s in all (last session "
     << fmt(run.session_time_s, "%.1f") << " s); CPU time of the last session " << fmt(run.cpu_time_s, "%.1f")
     << " s (this process, every thread).\n";
  if (spec.fidelity == Fidelity::spectral || !spec.spectral_columns.empty()) md << "\n" << speed_line(run.speed) << "\n";

  searches_section(md, run);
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
