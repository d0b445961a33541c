// The Pareto driver: reference and marker designs, the method and the peer on the
// simulator, every evaluation through the logged evaluator (recorded and, on resume,
// replayed).
#include "hydroride/optimize/pareto/pareto_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "hydroride/optimize/common/batch_evaluator.hpp"
#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/common/spectral_evaluator.hpp"
#include "hydroride/optimize/pareto/front_spread.hpp"
#include "hydroride/optimize/pareto/hypervolume.hpp"
#include "hydroride/optimize/pareto/nsga2_peer.hpp"
#include "hydroride/optimize/pareto/pareto_archive.hpp"
#include "hydroride/optimize/common/progress_line.hpp"
#include "hydroride/optimize/common/score.hpp"
#include "hydroride/optimize/common/validation.hpp"
#include "hydroride/optimize/common/run_directory.hpp"
#include "hydroride/optimize/common/spec_reading.hpp"

namespace hydroride::optimize {

namespace {

// Every objective of a point, each from its own Scorer (they share the constraints).
class ObjectiveScorer {
 public:
  ObjectiveScorer(const ParetoSpec& spec, const DesignProblem& problem, const PointResult& reference)
      : spec_(spec) {
    for (const auto& o : spec.objectives) {
      OptimizeSpec one = spec.design;
      one.objective = o.objective;
      scorers_.emplace_back(one, problem.metric_names(), problem.scenario_names(), reference);
    }
  }

  // The score of the first objective carries the constraints and feasibility.
  MultiScore score(const PointResult& result, Score& first) const {
    MultiScore m;
    first = scorers_.front().score(result);
    m.ran = first.ran;
    m.feasible = first.feasible;
    m.constraints = first.constraints;
    for (std::size_t k = 0; k < scorers_.size(); ++k) {
      const ParetoObjective& o = spec_.objectives[k];
      if (!m.ran) {
        m.objectives.push_back(std::numeric_limits<double>::quiet_NaN());
      } else if (o.combine == Combine::sum) {
        m.objectives.push_back(k == 0 ? first.objective : scorers_[k].score(result).objective);
      } else {
        double sum = 0.0, weights = 0.0;
        for (std::size_t t = 0; t < o.objective.terms.size(); ++t) {
          const double r = scorers_[k].term_value(static_cast<int>(t), result);
          sum += o.objective.terms[t].weight * r * r;
          weights += o.objective.terms[t].weight;
        }
        m.objectives.push_back(std::sqrt(sum / weights));
      }
    }
    return m;
  }

  // Each objective's interval over the roads: a "sum" objective is its Scorer's, whose
  // objective it is; a "rms" one has none.
  ObjectiveIntervals intervals(const PointResult& result) const {
    ObjectiveIntervals out;
    for (std::size_t k = 0; k < scorers_.size(); ++k) {
      if (spec_.objectives[k].combine == Combine::sum) out.push_back(scorers_[k].objective_interval(result));
      else out.push_back(std::nullopt);
    }
    return out;
  }

 private:
  const ParetoSpec& spec_;
  std::vector<Scorer> scorers_;
};

// The points of the method and the peer, through the logged evaluator (recorded rows
// replayed in order, the others run as one batch and logged); every row is kept.
class LoggedObjectives final : public BatchObjectiveSource {
 public:
  LoggedObjectives(const DesignProblem& problem, LoggedEvaluator& logged, std::vector<LoggedEvaluation>& rows,
                   bool progress)
      : problem_(problem), logged_(logged), rows_(rows), progress_(progress) {}

  std::vector<MultiScore> evaluate(const std::vector<PointRequest>& batch) override {
    std::vector<LoggedEvaluation> fresh_rows(batch.size());
    std::vector<Candidate> candidates;
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const PointRequest& q = batch[k];
      LoggedEvaluation& row = fresh_rows[k];
      row.search = q.search;
      row.eval = q.eval;
      row.phase = q.phase;
      row.algorithm = q.algorithm;
      row.values = problem_.values_of_unit(q.unit);
      candidates.push_back(problem_.candidate(row.values));
    }
    logged_.evaluate(fresh_rows, candidates);
    std::vector<MultiScore> scores;
    for (auto& row : fresh_rows) {
      scores.push_back({row.objectives, row.score.constraints, row.score.ran, row.score.feasible});
      rows_.push_back(std::move(row));
    }
    draw_progress(false);
    return scores;
  }

  void draw_progress(bool force) {
    const double session_s = logged_.session_s();
    const int session_evaluations = logged_.session_evaluations();
    const double rate = session_s > 0.0 ? session_evaluations / session_s : 0.0;
    char text[160];
    std::snprintf(text, sizeof text, "pareto: %zu evaluations (%d this run), %.1f/s", rows_.size(),
                  session_evaluations, rate);
    progress_.update(text, force);
  }
  void end_progress() { progress_.finish(); }

 private:
  const DesignProblem& problem_;
  LoggedEvaluator& logged_;
  std::vector<LoggedEvaluation>& rows_;
  ProgressLine progress_;
};

// The front of the rows `from`, its hypervolume and spread.
FrontQuality quality_of(const std::vector<LoggedEvaluation>& rows, const std::vector<int>& from,
                        const std::vector<double>& reference_point) {
  std::vector<int> feasible;
  std::vector<std::vector<double>> objectives;
  for (const int k : from) {
    if (!rows[k].score.feasible) continue;
    feasible.push_back(k);
    objectives.push_back(rows[k].objectives);
  }
  FrontQuality q;
  std::vector<std::vector<double>> front_objectives;
  for (const std::size_t j : non_dominated(objectives)) q.points.push_back(feasible[j]);
  std::stable_sort(q.points.begin(), q.points.end(),
                   [&](int a, int b) { return rows[a].objectives < rows[b].objectives; });
  for (const int k : q.points) {
    front_objectives.push_back(rows[k].objectives);
    bool inside = true;
    for (std::size_t i = 0; i < reference_point.size(); ++i) inside = inside && rows[k].objectives[i] < reference_point[i];
    if (!inside) ++q.beyond_reference;
  }
  q.hypervolume = hypervolume(front_objectives, reference_point);
  if (front_objectives.size() >= 2) {
    const auto spacing = nearest_neighbour_spacing(front_objectives);
    q.spread = spacing.mean;
    q.widest_gap = spacing.max;
  }
  return q;
}

// The reference first, then the other markers.
// The front points and the markers on the validation scenarios, one batch.
ParetoValidation validate_front(const studies::Study& study, const ParetoSpec& spec, const DesignProblem& problem,
                                const ParetoRun& run, cluster::CellExecutor& executor, int threads) {
  ParetoValidation out;
  const ValidationView view = validation_view(study, spec.design);
  if (view.empty()) return out;
  ParetoSpec vspec = spec;
  vspec.design = view.spec;
  for (auto& o : vspec.objectives) {
    for (auto& t : o.objective.terms)
      t.scenarios = detail::validation_of(t.scenarios, spec.design.scenarios, study, spec.design.validation);
  }
  const DesignProblem validation(view.study, vspec.design);
  std::vector<Candidate> batch;
  for (const auto& m : run.markers) batch.push_back(validation.study_candidate(m.name));
  for (const int k : run.front.points) batch.push_back(problem.candidate(run.evaluations[k].values));
  // The peer's front after ours: judged on the same roads, its results not kept.
  for (const int k : run.peer.front.points) batch.push_back(problem.candidate(run.evaluations[k].values));
  auto results = SimulatorEvaluator(validation, executor, threads).run(batch);
  const ObjectiveScorer scorer(vspec, validation, results.front());
  const std::size_t ours_end = run.markers.size() + run.front.points.size();
  for (std::size_t k = 0; k < results.size(); ++k) {
    Score first;
    const MultiScore score = scorer.score(results[k], first);
    if (k >= ours_end) {
      out.peer_scores.push_back(score);
      continue;
    }
    const bool marker = k < run.markers.size();
    if (!marker) out.point_intervals.push_back(scorer.intervals(results[k]));
    (marker ? out.markers : out.points).push_back(std::move(results[k]));
    (marker ? out.marker_scores : out.point_scores).push_back(score);
  }
  out.ran = true;
  out.metric_names = validation.metric_names();
  out.scenario_names = validation.scenario_names();
  for (const auto& info : view.study.scenario_info) {
    out.groups.push_back(info.group);
    out.weights.push_back(info.weight);
  }
  return out;
}

// The front simulated: is it still a front, and do its orders hold per objective?
FrontConfirmation confirm_front(const ParetoSpec& spec, const DesignProblem& problem, const StudyEvaluator& evaluator,
                                ParetoRun& run) {
  FrontConfirmation out;
  std::vector<Candidate> batch{problem.study_candidate(spec.reference)};
  for (const int k : run.front.points) batch.push_back(problem.candidate(run.evaluations[k].values));
  auto results = simulate_timed(evaluator.simulator(), batch, run.speed);
  out.ran = true;
  out.reference = results.front();
  if (out.reference.status != RunStatus::ok) return out;
  const ObjectiveScorer scorer(spec, problem, out.reference);
  for (std::size_t k = 1; k < results.size(); ++k) {
    Score first;
    out.scores.push_back(scorer.score(results[k], first));
    out.intervals.push_back(scorer.intervals(results[k]));
    out.points.push_back(std::move(results[k]));
  }
  for (std::size_t a = 0; a < out.scores.size(); ++a) {
    if (!out.scores[a].feasible) continue;
    ++out.feasible;
    bool dominated = false;
    for (std::size_t b = 0; b < out.scores.size() && !dominated; ++b)
      dominated = b != a && out.scores[b].feasible && dominates(out.scores[b].objectives, out.scores[a].objectives);
    out.still_front += dominated ? 0 : 1;
  }
  for (std::size_t i = 0; i < spec.objectives.size(); ++i) {
    std::vector<double> spectral, simulated;
    for (std::size_t k = 0; k < out.scores.size(); ++k) {
      if (!out.scores[k].ran) continue;
      spectral.push_back(run.evaluations[run.front.points[k]].objectives[i]);
      simulated.push_back(out.scores[k].objectives[i]);
    }
    out.rank_correlation.push_back(spearman_rank_correlation(spectral, simulated));
  }
  return out;
}

// One front's side of the comparison: its training objectives and, validated, its
// validation objectives and feasibility.
FrontSide side_of(const ParetoRun& run, const std::vector<int>& points, const std::vector<MultiScore>& validation) {
  FrontSide side;
  for (const int k : points) side.training.push_back(run.evaluations[k].objectives);
  side.validated = run.validation.ran;
  for (const auto& score : validation) {
    side.validation.push_back(score.objectives);
    side.validation_feasible.push_back(score.feasible);
  }
  return side;
}

FrontComparison compare_with_peer(const ParetoSpec& spec, const ParetoRun& run) {
  return compare_fronts(side_of(run, run.front.points, run.validation.point_scores),
                        side_of(run, run.peer.front.points, run.validation.peer_scores), spec.reference_point);
}

std::vector<std::string> marker_designs(const ParetoSpec& spec) {
  std::vector<std::string> names{spec.reference};
  for (const auto& m : spec.markers) {
    if (m != spec.reference) names.push_back(m);
  }
  return names;
}

}  // namespace

ParetoRun run_pareto(const studies::StudyDocument& document, const studies::Study& study, const ParetoSpec& spec,
                     const RunOptions& options, cluster::CellExecutor& executor) {
  const DesignProblem problem(study, spec.design);
  // The method's evaluations, and the peer's `budget` times as many, checked against the
  // run's budget before anything is written.
  const double planned = planned_evaluations(spec.method) * (1.0 + (spec.peer.enabled ? spec.peer.budget : 0.0));
  studies::check_study_run(document.name() + ": pareto, the whole run", planned,
                           static_cast<double>(spec.design.variables.size() +
                                               problem.metric_names().size() * problem.scenarios().size()),
                           problem.scenarios(), options.budget);
  std::vector<std::string> variable_names, objective_columns, constraint_names;
  for (const auto& v : spec.design.variables) variable_names.push_back(v.name);
  for (const auto& o : spec.objectives) objective_columns.push_back("obj_" + o.name);
  for (const auto& c : spec.design.constraints) constraint_names.push_back(c.name);
  EvaluationLog log(options.out / "evaluations.csv", variable_names, objective_columns, problem.scenario_names(),
                    problem.metric_names(), constraint_names);
  StudyEvaluator evaluator(problem, executor, options.threads);
  LoggedEvaluator logged(evaluator, log,
                         detail::open_run_directory(options.out, log, detail::document_fingerprint("pareto", document),
                                                    study.name, options.resume));
  // Every objective is normalised by the reference design's, the first row evaluated.
  std::optional<ObjectiveScorer> scorer;
  logged.score_with([&](LoggedEvaluation& row) {
    if (!scorer) scorer.emplace(spec, problem, row.result);
    row.objectives = scorer->score(row.result, row.score).objectives;
  });

  // The reference and marker designs: search -1, one batch, the reference first.
  const auto names = marker_designs(spec);
  std::vector<LoggedEvaluation> rows(names.size());
  std::vector<Candidate> marker_candidates;
  for (std::size_t k = 0; k < names.size(); ++k) {
    LoggedEvaluation& row = rows[k];
    row.search = -1;
    row.eval = static_cast<int>(k);
    row.phase = k == 0 ? "reference" : "marker";
    row.algorithm = names[k];
    row.values.assign(spec.design.variables.size(), std::numeric_limits<double>::quiet_NaN());
    marker_candidates.push_back(problem.study_candidate(names[k]));
  }
  logged.evaluate(rows, marker_candidates);

  LoggedObjectives source(problem, logged, rows, options.progress);
  const ParetoMethodResult method = run_pareto_method(spec.method, source);
  const int peer_search = static_cast<int>(method.subproblems.size()) + 1;
  int method_rows = 0;
  for (const auto& row : rows) method_rows += (row.search >= 0) ? 1 : 0;

  ParetoRun run;
  run.method_evaluations = method_rows;
  run.subproblems = method.subproblems;
  if (spec.peer.enabled) {
    Nsga2Settings settings;
    settings.population = spec.peer.population;
    // At least `budget` times the method's evaluations: population x (generations + 1).
    const int budget = static_cast<int>(std::ceil(spec.peer.budget * method_rows));
    settings.generations = std::max(1, (budget + settings.population - 1) / settings.population - 1);
    settings.seed = static_cast<std::uint32_t>(spec.peer.seed);
    // Deb's usual choice: one variable mutated per child on average.
    settings.mutation_probability = 1.0 / spec.method.dimension;
    int next_eval = 0;
    const BatchObjectives peer_objectives = [&](const std::vector<std::vector<double>>& units) {
      std::vector<PointRequest> batch;
      for (const auto& u : units) batch.push_back({peer_search, next_eval++, "peer", spec.peer.algorithm, u});
      const auto scores = source.evaluate(batch);
      // NSGA-II here has no constraints: a point that breaks one is put behind the
      // reference point by its violation, one that did not run far behind it.
      std::vector<std::vector<double>> out;
      for (const auto& s : scores) {
        std::vector<double> f = s.objectives;
        double violation = 0.0;
        for (const double g : s.constraints) violation += std::max(0.0, g);
        for (std::size_t i = 0; i < f.size(); ++i) {
          if (!s.ran) f[i] = 10.0 * std::abs(spec.reference_point[i]) + 10.0;
          else if (!s.feasible) f[i] = std::max(f[i], spec.reference_point[i]) + violation;
        }
        out.push_back(std::move(f));
      }
      return out;
    };
    run_nsga2(settings, spec.method.dimension, spec.method.objectives, peer_objectives);
    run.peer.ran = true;
    run.peer.algorithm = spec.peer.algorithm;
    run.peer.population = settings.population;
    run.peer.generations = settings.generations;
  }
  source.draw_progress(true);
  source.end_progress();
  logged.check_replay_complete();

  std::stable_sort(rows.begin(), rows.end(), [](const LoggedEvaluation& a, const LoggedEvaluation& b) {
    return a.search != b.search ? a.search < b.search : a.eval < b.eval;
  });
  std::vector<int> method_points, peer_points;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].search >= 0 && rows[k].search < peer_search) method_points.push_back(static_cast<int>(k));
    if (rows[k].search == peer_search) peer_points.push_back(static_cast<int>(k));
    if (rows[k].search == -1) {
      MarkerReport marker;
      marker.name = rows[k].algorithm;
      marker.row = static_cast<int>(k);
      run.markers.push_back(marker);
    }
  }
  run.evaluations = std::move(rows);
  run.front = quality_of(run.evaluations, method_points, spec.reference_point);
  if (run.peer.ran) {
    run.peer.evaluations = static_cast<int>(peer_points.size());
    run.peer.front = quality_of(run.evaluations, peer_points, spec.reference_point);
  }
  for (auto& marker : run.markers) {
    const auto& design = run.evaluations[marker.row];
    if (!design.score.ran) continue;
    for (const int k : run.front.points) {
      if (dominates(run.evaluations[k].objectives, design.objectives)) {
        marker.dominated_by = k;
        break;
      }
    }
  }
  run.session_time_s = logged.session_s();
  run.total_time_s = logged.now_s();
  run.session_evaluations = logged.session_evaluations();
  run.metric_names = problem.metric_names();
  run.speed.spectral_candidates = evaluator.spectral_tally().candidates;
  run.speed.spectral_seconds = evaluator.spectral_tally().seconds;
  run.speed.time_candidates = evaluator.time_tally().candidates;
  run.speed.time_seconds = evaluator.time_tally().seconds;
  run.validation = validate_front(study, spec, problem, run, executor, options.threads);
  if (run.peer.ran) run.comparison = compare_with_peer(spec, run);
  if (spec.design.fidelity == Fidelity::spectral) run.confirmation = confirm_front(spec, problem, evaluator, run);
  return run;
}

}  // namespace hydroride::optimize
