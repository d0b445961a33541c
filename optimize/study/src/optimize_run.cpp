// The run driver: reference designs, concurrent searches fed by the broker, the
// evaluation log and its replay on resume, progress, and the assembled result.
#include "hydroride/optimize/study/optimize_run.hpp"

#include <algorithm>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <thread>

#include <time.h>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/design_problem.hpp"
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
  const ControllerParams* passive = nullptr;
  for (const auto& c : study.controllers) {
    if (c.name == "passive") passive = &c;
  }
  for (const auto& c : study.controllers) {
    if (!passive && c.law == ControlLaw::passive) passive = &c;
  }
  if (passive && passive->name != spec.objective.reference)
    designs.push_back({"passive", problem.study_candidate(passive->name), none});
  designs.push_back({"start", problem.candidate(spec.start), spec.start});
  return designs;
}

const ControllerParams* passive_controller(const studies::Study& study) {
  for (const auto& c : study.controllers) {
    if (c.name == "passive") return &c;
  }
  for (const auto& c : study.controllers) {
    if (c.law == ControlLaw::passive) return &c;
  }
  return nullptr;
}

double process_cpu_time_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The failsafe design on the training scenarios, and the best and reference designs on
// the validation scenarios.
EndEvaluations evaluate_end(const studies::Study& study, const OptimizeSpec& spec, const DesignProblem& problem,
                            const OptimizeRun& run, int threads) {
  EndEvaluations end;
  const LoggedEvaluation& best = run.evaluations[run.best];
  const Candidate design = problem.candidate(best.values);
  Candidate failsafe;
  end.has_failsafe = failsafe_candidate(study, spec, design, failsafe);
  if (end.has_failsafe) end.failsafe = problem.evaluate({failsafe}, threads).front();
  const ValidationView view = validation_view(study, spec);
  if (view.empty()) return end;
  const DesignProblem validation(view.study, view.spec);
  std::vector<Candidate> batch{design, validation.study_candidate(spec.objective.reference)};
  const ControllerParams* passive = passive_controller(study);
  if (passive) batch.push_back(validation.study_candidate(passive->name));
  if (end.has_failsafe) batch.push_back(failsafe);
  auto results = validation.evaluate(batch, threads);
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

}  // namespace

bool failsafe_candidate(const studies::Study& study, const OptimizeSpec& spec, const Candidate& design,
                        Candidate& failsafe) {
  bool hardware = false;
  for (const auto& v : spec.variables) {
    for (const auto& key : v.keys) hardware = hardware || key.rfind("controller.", 0) != 0;
  }
  const ControllerParams* passive = passive_controller(study);
  if (!hardware || !passive) return false;
  failsafe = {design.truck, *passive};
  return true;
}

std::string study_fingerprint(const studies::StudyDocument& document) {
  return detail::document_fingerprint("optimize", document);
}

OptimizeRun run_optimization(const studies::StudyDocument& document, const studies::Study& study,
                             const OptimizeSpec& spec, const RunOptions& options) {
  const double cpu_start_s = process_cpu_time_s();
  const DesignProblem problem(study, spec);
  std::vector<std::string> variable_names, constraint_names;
  for (const auto& v : spec.variables) variable_names.push_back(v.name);
  for (const auto& c : spec.constraints) constraint_names.push_back(c.name);
  EvaluationLog log(options.out / "evaluations.csv", variable_names, problem.scenario_names(),
                    problem.metric_names(), constraint_names);
  std::vector<LoggedEvaluation> recorded =
      detail::open_run_directory(options.out, log, study_fingerprint(document), study.name, options.resume);
  double time_offset = 0.0;
  std::map<int, std::deque<LoggedEvaluation>> replay;
  for (auto& row : recorded) {
    time_offset = std::max(time_offset, row.time_s);
    replay[row.search].push_back(std::move(row));
  }

  const auto plan = plan_searches(spec.settings, problem.unit_of_values(spec.start));
  long budget = 0;
  const bool polish = spec.settings.local != "none";
  for (std::size_t k = 0; k < plan.size(); ++k)
    budget += spec.settings.max_evaluations + (polish ? spec.settings.local_evaluations : 0);
  RunContext run(log, spec.settings, time_offset, options.progress, budget);

  // The reference designs: search -1, evaluated together (those not yet recorded).
  const auto designs = reference_designs(study, spec, problem);
  std::vector<LoggedEvaluation> reference_rows(designs.size());
  std::vector<Candidate> missing;
  std::vector<int> missing_index;
  auto& recorded_refs = replay[-1];
  if (recorded_refs.size() > designs.size())
    throw InputError(log.file().string() + ": its reference designs are not this study's");
  for (std::size_t k = 0; k < designs.size(); ++k) {
    LoggedEvaluation& row = reference_rows[k];
    row.search = -1;
    row.eval = static_cast<int>(k);
    row.phase = designs[k].phase;
    row.values = designs[k].values;
    if (k < recorded_refs.size()) {
      if (recorded_refs[k].phase != row.phase)
        throw InputError(log.file().string() + ": its reference designs are not this study's");
      row.result = recorded_refs[k].result;
      row.time_s = recorded_refs[k].time_s;
    } else {
      missing.push_back(designs[k].candidate);
      missing_index.push_back(static_cast<int>(k));
    }
  }
  if (!missing.empty()) {
    auto results = problem.evaluate(missing, options.threads);
    for (std::size_t m = 0; m < missing.size(); ++m) {
      reference_rows[missing_index[m]].result = std::move(results[m]);
      reference_rows[missing_index[m]].time_s = run.now_s();
    }
  }
  const Scorer scorer(spec, problem.metric_names(), problem.scenario_names(), reference_rows.front().result);
  for (std::size_t k = 0; k < reference_rows.size(); ++k) {
    reference_rows[k].score = scorer.score(reference_rows[k].result);
    const bool was_recorded = k < recorded_refs.size();
    run.record(reference_rows[k], was_recorded);
  }

  // The searches, each in its own thread; this thread serves their evaluations.
  // A batch's rows are recorded in search order, so evaluations.csv is the same file on
  // every run of the study.
  detail::RowBroker broker(
      [&](std::vector<LoggedEvaluation>& rows) {
        std::vector<Candidate> candidates;
        for (const auto& row : rows) candidates.push_back(problem.candidate(row.values));
        auto results = problem.evaluate(candidates, options.threads);
        for (std::size_t k = 0; k < rows.size(); ++k) {
          rows[k].result = std::move(results[k]);
          rows[k].time_s = run.now_s();
          rows[k].score = scorer.score(rows[k].result);
          run.record(rows[k], false);
        }
        return rows;
      },
      static_cast<int>(plan.size()));
  std::vector<SearchReport> reports(plan.size());
  std::vector<std::unique_ptr<SearchPoints>> points;
  for (const auto& spec_k : plan)
    points.push_back(std::make_unique<SearchPoints>(spec_k.id, problem, scorer, broker, run,
                                                    std::move(replay[spec_k.id])));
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
  for (std::size_t k = 0; k < plan.size(); ++k) {
    if (points[k]->unreplayed() > 0)
      throw InputError(log.file().string() + ": search " + std::to_string(plan[k].id) + " finished with " +
                       std::to_string(points[k]->unreplayed()) +
                       " recorded evaluations left over: the run does not replay identically");
  }

  OptimizeRun result;
  result.session_time_s = run.session_s();
  result.total_time_s = run.now_s();
  result.session_evaluations = run.session_evaluations();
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
  result.reference_objective = scorer.reference_objective();
  result.failure_objective = scorer.failure_objective();
  if (result.best >= 0) result.end = evaluate_end(study, spec, problem, result, options.threads);
  result.cpu_time_s = process_cpu_time_s() - cpu_start_s;
  return result;
}

}  // namespace hydroride::optimize
