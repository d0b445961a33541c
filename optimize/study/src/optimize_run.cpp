// The run driver: reference designs, concurrent searches fed by the broker, every
// evaluation through the logged evaluator (recorded and, on resume, replayed), progress,
// and the assembled result.
#include "hydroride/optimize/study/optimize_run.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <thread>

#include <time.h>

#include "hydroride/optimize/common/batch_evaluator.hpp"
#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/common/spectral_evaluator.hpp"
#include "hydroride/optimize/common/validation.hpp"
#include "hydroride/optimize/common/run_context.hpp"
#include "hydroride/optimize/common/run_directory.hpp"

namespace hydroride::optimize {

namespace {

using detail::RunContext;
using detail::SearchPoints;

struct ReferenceDesign {
  std::string phase;
  Candidate candidate;
  std::vector<double> values;  // NaN for designs outside the design space
};

// The reference, the passive truck (unless it is the reference) and the start design.
std::vector<ReferenceDesign> reference_designs(const studies::Study& study, const OptimizeSpec& spec,
                                               const DesignProblem& problem) {
  const std::vector<double> none(spec.variables.size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<ReferenceDesign> designs;
  designs.push_back({"reference", problem.study_candidate(spec.objective.reference), none});
  const ControllerParams* passive = studies::passive_controller(study);
  if (passive && passive->name != spec.objective.reference)
    designs.push_back({"passive", problem.study_candidate(passive->name), none});
  designs.push_back({"start", problem.candidate(spec.start), spec.start});
  return designs;
}

double process_cpu_time_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The failsafe design on the training scenarios, and the best and reference designs on
// the validation scenarios.
// The failsafe runs at the study's fidelity, beside the training figures it is read with.
EndEvaluations evaluate_end(const studies::Study& study, const OptimizeSpec& spec, const DesignProblem& problem,
                            StudyEvaluator& evaluator, cluster::CellExecutor& executor, const OptimizeRun& run,
                            int threads) {
  EndEvaluations end;
  const LoggedEvaluation& best = run.evaluations[run.best];
  const Candidate design = problem.candidate(best.values);
  Candidate failsafe;
  end.has_failsafe = failsafe_candidate(study, spec, design, failsafe);
  if (end.has_failsafe) end.failsafe = evaluator.run({failsafe}).front();
  const ValidationView view = validation_view(study, spec);
  if (view.empty()) return end;
  const DesignProblem validation(view.study, view.spec);
  std::vector<Candidate> batch{design, validation.study_candidate(spec.objective.reference)};
  const ControllerParams* passive = studies::passive_controller(study);
  if (passive) batch.push_back(validation.study_candidate(passive->name));
  if (end.has_failsafe) batch.push_back(failsafe);
  auto results = SimulatorEvaluator(validation, executor, threads).run(batch);
  end.validated = true;
  end.best = results[0];
  end.reference = results[1];
  if (passive) end.passive = results[2];
  if (end.has_failsafe) end.failsafe_validation = results.back();
  if (end.reference.status == RunStatus::ok) {
    const Scorer scorer(view.spec, validation.metric_names(), validation.scenario_names(), end.reference);
    end.best_score = scorer.score(end.best);
    end.reference_score = scorer.score(end.reference);
  }
  return end;
}

// The rows to confirm: the best, then `count - 1` more at evenly spaced places of the
// spectral ranking of the search rows (the worst last), each design once.
std::vector<std::pair<int, int>> confirmation_rows(const OptimizeRun& run, int count) {
  // Designs the linear model answered: one that cannot stand has nothing to confirm.
  std::vector<int> order;
  for (std::size_t i = 0; i < run.evaluations.size(); ++i) {
    if (run.evaluations[i].search >= 0 && run.evaluations[i].score.ran) order.push_back(static_cast<int>(i));
  }
  std::stable_sort(order.begin(), order.end(), [&run](int a, int b) {
    return better(run.evaluations[a].score, run.evaluations[b].score);
  });
  // Distinct designs only: the polish phases revisit points.
  std::vector<int> distinct;
  std::vector<int> rank_of;
  for (std::size_t k = 0; k < order.size(); ++k) {
    bool seen = false;
    for (const int d : distinct) seen = seen || run.evaluations[d].values == run.evaluations[order[k]].values;
    if (seen) continue;
    distinct.push_back(order[k]);
    rank_of.push_back(static_cast<int>(k) + 1);
  }
  std::vector<std::pair<int, int>> rows;
  const int n = static_cast<int>(distinct.size());
  const int take = std::min(count, n);
  for (int j = 0; j < take; ++j) {
    const int at = take == 1 ? 0 : static_cast<int>((static_cast<long>(j) * (n - 1)) / (take - 1));
    if (!rows.empty() && rows.back().first == distinct[at]) continue;
    rows.emplace_back(distinct[at], rank_of[at]);
  }
  return rows;
}

// The confirmed designs and the reference on the validation roads (a study with
// [validation]), scored there against the simulated reference.
void validate_confirmation(const studies::Study& study, const OptimizeSpec& spec, cluster::CellExecutor& executor,
                           int threads, const std::vector<Candidate>& designs, Confirmation& out) {
  const ValidationView view = validation_view(study, spec);
  if (view.empty()) return;
  const DesignProblem validation(view.study, view.spec);
  std::vector<Candidate> batch{validation.study_candidate(spec.objective.reference)};
  batch.insert(batch.end(), designs.begin(), designs.end());
  auto results = SimulatorEvaluator(validation, executor, threads).run(batch);
  out.validated = true;
  out.validation_reference = results.front();
  if (out.validation_reference.status != RunStatus::ok) return;  // the report says so
  const Scorer scorer(view.spec, validation.metric_names(), validation.scenario_names(), out.validation_reference);
  out.validation_reference_objective = scorer.reference_objective();
  for (std::size_t k = 1; k < results.size(); ++k) {
    out.validation_scores.push_back(scorer.score(results[k]));
    out.validation_intervals.push_back(scorer.objective_interval(results[k]));
  }
}

Confirmation confirm(const studies::Study& study, const OptimizeSpec& spec, const DesignProblem& problem,
                     const StudyEvaluator& evaluator, cluster::CellExecutor& executor, int threads,
                     OptimizeRun& run) {
  Confirmation out;
  std::vector<Candidate> batch{problem.study_candidate(spec.objective.reference)};
  for (const auto& [row, rank] : confirmation_rows(run, kDefaultConfirmations)) {
    out.rows.push_back(row);
    out.spectral_ranks.push_back(rank);
    batch.push_back(problem.candidate(run.evaluations[row].values));
  }
  auto results = simulate_timed(evaluator.simulator(), batch, run.speed);
  out.reference = results.front();
  out.ran = true;
  if (out.reference.status != RunStatus::ok) return out;  // the report says so
  const Scorer scorer(spec, problem.metric_names(), problem.scenario_names(), out.reference);
  out.reference_objective = scorer.reference_objective();
  std::vector<double> spectral_order, time_order;
  for (std::size_t k = 1; k < results.size(); ++k) {
    out.scores.push_back(scorer.score(results[k]));
    out.intervals.push_back(scorer.objective_interval(results[k]));
    out.results.push_back(std::move(results[k]));
  }
  validate_confirmation(study, spec, executor, threads, std::vector<Candidate>(batch.begin() + 1, batch.end()), out);
  std::vector<int> by_time(out.scores.size());
  std::iota(by_time.begin(), by_time.end(), 0);
  std::stable_sort(by_time.begin(), by_time.end(),
                   [&out](int a, int b) { return better(out.scores[a], out.scores[b]); });
  out.time_ranks.assign(out.scores.size(), 0);
  for (std::size_t k = 0; k < by_time.size(); ++k) out.time_ranks[by_time[k]] = static_cast<int>(k) + 1;
  for (std::size_t k = 0; k < out.scores.size(); ++k) {
    spectral_order.push_back(out.spectral_ranks[k]);
    time_order.push_back(out.time_ranks[k]);
  }
  out.rank_correlation = spearman_rank_correlation(spectral_order, time_order);
  // The objectives alone, feasibility aside, over the designs that ran both ways.
  std::vector<double> spectral_objective, time_objective;
  for (std::size_t k = 0; k < out.scores.size(); ++k) {
    const Score& spectral = run.evaluations[out.rows[k]].score;
    if (!out.scores[k].ran) continue;
    spectral_objective.push_back(spectral.objective);
    time_objective.push_back(out.scores[k].objective);
    out.same_verdict += spectral.feasible == out.scores[k].feasible;
  }
  out.objective_correlation = spearman_rank_correlation(spectral_objective, time_objective);
  return out;
}

}  // namespace

bool failsafe_candidate(const studies::Study& study, const OptimizeSpec& spec, const Candidate& design,
                        Candidate& failsafe) {
  bool hardware = false;
  for (const auto& v : spec.variables) {
    for (const auto& key : v.keys) hardware = hardware || key.rfind("controller.", 0) != 0;
  }
  const ControllerParams* passive = studies::passive_controller(study);
  if (!hardware || !passive) return false;
  failsafe = {design.truck, *passive};
  return true;
}

std::string study_fingerprint(const studies::StudyDocument& document) {
  return detail::document_fingerprint("optimize", document);
}

OptimizeRun run_optimization(const studies::StudyDocument& document, const studies::Study& study,
                             const OptimizeSpec& spec, const RunOptions& options, cluster::CellExecutor& executor) {
  const double cpu_start_s = process_cpu_time_s();
  const DesignProblem problem(study, spec);
  // The whole run's evaluations, checked against the budget before anything is written.
  const auto plan = plan_searches(spec.settings, problem.unit_of_values(spec.start));
  long budget = 0;
  const bool polish = spec.settings.local != "none";
  for (std::size_t k = 0; k < plan.size(); ++k)
    budget += spec.settings.max_evaluations + (polish ? spec.settings.local_evaluations : 0);
  studies::check_study_run(document.name() + ": optimize, the whole run", static_cast<double>(budget),
                           static_cast<double>(spec.variables.size() +
                                               problem.metric_names().size() * problem.scenarios().size()),
                           problem.scenarios(), options.budget);
  std::vector<std::string> variable_names, constraint_names;
  for (const auto& v : spec.variables) variable_names.push_back(v.name);
  for (const auto& c : spec.constraints) constraint_names.push_back(c.name);
  EvaluationLog log(options.out / "evaluations.csv", variable_names, problem.scenario_names(),
                    problem.metric_names(), constraint_names);
  StudyEvaluator evaluator(problem, executor, options.threads);
  LoggedEvaluator logged(evaluator, log,
                         detail::open_run_directory(options.out, log, study_fingerprint(document), study.name,
                                                    options.resume));
  // Every score is normalised by the reference design's, the first row evaluated.
  std::optional<Scorer> scorer;
  logged.score_with([&](LoggedEvaluation& row) {
    if (!scorer) scorer.emplace(spec, problem.metric_names(), problem.scenario_names(), row.result);
    row.score = scorer->score(row.result);
  });

  RunContext run(logged, spec.settings, options.progress, budget);

  // The reference designs: search -1, one batch, the reference first.
  const auto designs = reference_designs(study, spec, problem);
  std::vector<LoggedEvaluation> reference_rows(designs.size());
  std::vector<Candidate> reference_candidates;
  for (std::size_t k = 0; k < designs.size(); ++k) {
    reference_rows[k].search = -1;
    reference_rows[k].eval = static_cast<int>(k);
    reference_rows[k].phase = designs[k].phase;
    reference_rows[k].values = designs[k].values;
    reference_candidates.push_back(designs[k].candidate);
  }
  logged.evaluate(reference_rows, reference_candidates);
  for (const auto& row : reference_rows) run.record(row);

  // The searches, each in its own thread; this thread serves their evaluations.
  // A batch's rows are recorded in search order, so evaluations.csv is the same file on
  // every run of the study.
  detail::RowBroker broker(
      [&](std::vector<LoggedEvaluation>& rows) {
        std::vector<Candidate> candidates;
        for (const auto& row : rows) candidates.push_back(problem.candidate(row.values));
        logged.evaluate(rows, candidates);
        for (const auto& row : rows) run.record(row);
        return rows;
      },
      static_cast<int>(plan.size()));
  std::vector<SearchReport> reports(plan.size());
  std::vector<std::unique_ptr<SearchPoints>> points;
  for (const auto& spec_k : plan)
    points.push_back(std::make_unique<SearchPoints>(spec_k.id, problem, broker, run, logged.recorded_rows(spec_k.id)));
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    threads.emplace_back([&, k] {
      try {
        reports[k].spec = plan[k];
        reports[k].outcome = run_search(plan[k], spec.settings, static_cast<int>(spec.constraints.size()), *points[k]);
      } catch (...) {
        run.fail(std::current_exception());
      }
      broker.leave();
    });
  }
  broker.serve([&run](int) { run.draw_progress(false); });
  for (auto& t : threads) t.join();
  run.draw_progress(true);
  run.end_progress();
  if (run.error()) std::rethrow_exception(run.error());
  logged.check_replay_complete();

  OptimizeRun result;
  result.session_time_s = logged.session_s();
  result.total_time_s = logged.now_s();
  result.session_evaluations = logged.session_evaluations();
  result.evaluations = run.take_rows();
  result.replayed_evaluations = static_cast<int>(result.evaluations.size()) - result.session_evaluations;
  std::stable_sort(result.evaluations.begin(), result.evaluations.end(),
                   [](const LoggedEvaluation& a, const LoggedEvaluation& b) {
                     return a.search != b.search ? a.search < b.search : a.eval < b.eval;
                   });
  for (std::size_t i = 0; i < result.evaluations.size(); ++i) {
    const auto& row = result.evaluations[i];
    const int index = static_cast<int>(i);
    if (row.search < 0) {
      if (row.phase == "reference") result.reference = index;
      if (row.phase == "passive") result.passive = index;
      if (row.phase == "start") result.start = index;
      continue;
    }
    if (result.best < 0 || better(row.score, result.evaluations[result.best].score)) result.best = index;
    ++reports[row.search].evaluations;
  }
  if (result.passive < 0 && problem.study_candidate(spec.objective.reference).controller.law == ControlLaw::passive)
    result.passive = result.reference;
  result.searches = std::move(reports);
  result.reference_objective = scorer->reference_objective();
  result.failure_objective = scorer->failure_objective();
  result.speed.spectral_candidates = evaluator.spectral_tally().candidates;
  result.speed.spectral_seconds = evaluator.spectral_tally().seconds;
  result.speed.time_candidates = evaluator.time_tally().candidates;
  result.speed.time_seconds = evaluator.time_tally().seconds;
  if (result.best >= 0)
    result.end = evaluate_end(study, spec, problem, evaluator, executor, result, options.threads);
  if (result.best >= 0 && spec.fidelity == Fidelity::spectral)
    result.confirmation = confirm(study, spec, problem, evaluator, executor, options.threads, result);
  result.cpu_time_s = process_cpu_time_s() - cpu_start_s;
  return result;
}

}  // namespace hydroride::optimize
