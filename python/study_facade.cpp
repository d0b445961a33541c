// The study behind the Python module: loading, the two kinds of batch, and one run with
// its time series. Every number comes from the same calls the command line makes: a
// design batch through the study's evaluator (optimize::StudyEvaluator, which follows the
// study's fidelity exactly as `hydroride optimize` does) and optimize::Scorer, a
// controller batch through the local cell executor as `hydroride simulate`; so the
// module and the command line agree bit for bit.
#include "study_facade.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/spectral_evaluator.hpp"
#include "number_text.hpp"

namespace hydroride::python {

namespace {

// Per-cell results of every candidate on every scenario, in the flat layout of
// Evaluation.
struct Cells {
  std::vector<double> metrics;
  std::vector<RunStatus> status;
  std::vector<std::string> reason;
};

// The study's controllers as `hydroride simulate` runs them: no static precheck, each run
// reports its own status.
Cells run_cells(const std::vector<Scenario>& scenarios, const std::vector<Candidate>& candidates,
                const std::vector<std::string>& metric_names, int threads) {
  const std::size_t n = candidates.size(), s_count = scenarios.size(), m_count = metric_names.size();
  Cells cells;
  cells.metrics.assign(n * s_count * m_count, std::numeric_limits<double>::quiet_NaN());
  cells.status.assign(n * s_count, RunStatus::ok);
  cells.reason.assign(n * s_count, "");
  cluster::LocalExecutor executor;
  const cluster::RunGrid grid = executor.run(scenarios, candidates, threads);
  for (std::size_t s = 0; s < s_count; ++s) {
    for (std::size_t c = 0; c < n; ++c) {
      const RunResult& run = grid[s][c];
      const std::size_t cell = c * s_count + s;
      cells.status[cell] = run.status;
      cells.reason[cell] = run.reason;
      if (run.status != RunStatus::ok) continue;
      for (std::size_t m = 0; m < m_count; ++m) {
        for (const auto& [name, value] : run.metrics) {
          if (name == metric_names[m]) cells.metrics[cell * m_count + m] = value;
        }
      }
    }
  }
  return cells;
}

// A design batch's points in the flat layout: cell (c, s) as the evaluator recorded it.
Cells cells_of(const std::vector<optimize::PointResult>& points, std::size_t scenarios) {
  Cells cells;
  for (const auto& point : points) {
    for (std::size_t s = 0; s < scenarios; ++s) {
      cells.metrics.insert(cells.metrics.end(), point.metrics[s].begin(), point.metrics[s].end());
      cells.status.push_back(point.scenario_status[s]);
      cells.reason.push_back(point.scenario_reason[s]);
    }
  }
  return cells;
}

// The designs through the study's evaluator, on this process's threads.
std::vector<optimize::PointResult> run_designs(const optimize::DesignProblem& problem,
                                               const std::vector<Candidate>& candidates, int threads) {
  cluster::LocalExecutor executor;
  optimize::StudyEvaluator evaluator(problem, executor, threads);
  return evaluator.run(candidates);
}

// The study's controller of that name; InputError listing the study's when there is none.
const ControllerParams& find_controller(const studies::Study& study, const std::string& name,
                                        const std::string& path) {
  std::string names;
  for (const auto& c : study.controllers) {
    if (c.name == name) return c;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  throw InputError("controller '" + name + "': not a controller of " + path + " (it runs: " + names + ")");
}

Evaluation evaluation_of(Cells cells, int candidates, std::vector<std::string> scenario_names,
                         std::vector<std::string> metric_names) {
  Evaluation e;
  e.candidates = candidates;
  e.scenario_names = std::move(scenario_names);
  e.metric_names = std::move(metric_names);
  e.metrics = std::move(cells.metrics);
  for (const RunStatus status : cells.status) e.status.push_back(run_status_name(status));
  e.reason = std::move(cells.reason);
  return e;
}

}  // namespace

StudyFacade::StudyFacade(const std::string& path, const std::vector<std::string>& overrides) : path_(path) {
  if (path.empty()) throw InputError("study path: empty (expected a study file, e.g. studies/paper.toml)");
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(path + ": a directory, not a study file");
  const studies::StudyDocument document = studies::study_document(path, overrides);
  study_ = studies::load_study(document);
  if (study_.controllers.empty())
    throw InputError(path + ": the study defines no [controller.<name>] table");
  if (study_.scenarios.empty()) throw InputError(path + ": the study defines no [scenario.<name>] table");
  if (document.root().contains("optimize")) {
    spec_ = std::make_unique<optimize::OptimizeSpec>(optimize::read_optimize_spec(document, study_));
    problem_ = std::make_unique<optimize::DesignProblem>(study_, *spec_);
    if (document.root().contains("uncertain")) samples_ = std::make_unique<StudySamples>(document, study_, *spec_);
  }
}

std::vector<std::string> StudyFacade::scenario_names() const {
  std::vector<std::string> names;
  for (const auto& s : study_.scenarios) names.push_back(s.name);
  return names;
}

std::vector<std::string> StudyFacade::controller_names() const {
  std::vector<std::string> names;
  for (const auto& c : study_.controllers) names.push_back(c.name);
  return names;
}

std::string StudyFacade::designed_controller() const { return spec_ ? spec_->controller : ""; }

std::vector<VariableInfo> StudyFacade::variables() const {
  std::vector<VariableInfo> out;
  if (!spec_) return out;
  for (std::size_t i = 0; i < spec_->variables.size(); ++i) {
    const DesignVariable& v = spec_->variables[i];
    out.push_back({v.name, v.keys, v.lower, v.upper, spec_->start[i], v.scale == Scale::log ? "log" : "linear"});
  }
  return out;
}

std::vector<std::string> StudyFacade::design_scenario_names() const {
  return problem_ ? problem_->scenario_names() : std::vector<std::string>{};
}

std::vector<std::string> StudyFacade::constraint_names() const {
  std::vector<std::string> names;
  if (spec_) {
    for (const auto& c : spec_->constraints) names.push_back(c.name);
  }
  return names;
}

std::string StudyFacade::reference_controller() const { return spec_ ? spec_->objective.reference : ""; }

void StudyFacade::check_design_values(const std::vector<double>& values, int rows, int columns) const {
  if (!spec_)
    throw InputError(path_ + ": the study has no [optimize] table, so no design variables: "
                     "evaluate() with no X runs its controllers");
  const int d = problem_->dimension();
  if (columns != d)
    throw InputError("X has " + std::to_string(columns) + " columns: expected " + std::to_string(d) +
                     " (one per design variable of " + path_ + ")");
  for (int r = 0; r < rows; ++r) {
    for (int i = 0; i < d; ++i) {
      const double x = values[static_cast<std::size_t>(r) * d + i];
      const DesignVariable& v = spec_->variables[i];
      if (!(std::isfinite(x) && x >= v.lower && x <= v.upper))
        throw InputError("X[" + std::to_string(r) + ", " + std::to_string(i) + "] (" + v.name + ") = " +
                         number_text(x) + ": expected a finite value within [" + number_text(v.lower) + ", " +
                         number_text(v.upper) + "]");
    }
  }
}

const optimize::Scorer& StudyFacade::scorer() const {
  std::call_once(scorer_once_, [this] {
    const std::vector<Candidate> reference{problem_->study_candidate(spec_->objective.reference)};
    const optimize::PointResult point = run_designs(*problem_, reference, 0).front();
    scorer_ = std::make_unique<optimize::Scorer>(*spec_, problem_->metric_names(), problem_->scenario_names(), point);
  });
  return *scorer_;
}

Evaluation StudyFacade::evaluate_designs(const std::vector<double>& values, int rows, int columns, int threads,
                                         const studies::RunBudget& budget) const {
  const std::string what = "evaluate: X of " + std::to_string(rows) + " rows";
  studies::check_work(what, studies::estimate_work(problem_->scenarios(), rows), budget);
  // A candidate per row, and a metric per row, scenario and metric (and its status).
  const double bytes = static_cast<double>(rows) * (sizeof(Candidate) + problem_->scenarios().size() *
                                                        (problem_->metric_names().size() * sizeof(double) + 64));
  studies::check_within_budget(what + " (candidates and cells in memory)", bytes, budget.max_table_bytes(), "bytes",
                               budget);
  check_design_values(values, rows, columns);
  const optimize::Scorer& score = scorer();
  Evaluation e;
  if (rows == 0) {
    e.scenario_names = problem_->scenario_names();
    e.metric_names = problem_->metric_names();
    e.scored = true;
    e.constraint_names = constraint_names();
    return e;
  }
  std::vector<Candidate> candidates;
  for (int r = 0; r < rows; ++r) {
    const std::vector<double> row(values.begin() + static_cast<std::ptrdiff_t>(r) * columns,
                                  values.begin() + static_cast<std::ptrdiff_t>(r + 1) * columns);
    candidates.push_back(problem_->candidate(row));
  }
  const std::vector<optimize::PointResult> points = run_designs(*problem_, candidates, threads);
  e = evaluation_of(cells_of(points, problem_->scenarios().size()), rows, problem_->scenario_names(),
                    problem_->metric_names());
  e.scored = true;
  e.constraint_names = constraint_names();
  for (const auto& point : points) {
    const optimize::Score s = score.score(point);
    e.objective.push_back(s.objective);
    e.constraints.insert(e.constraints.end(), s.constraints.begin(), s.constraints.end());
    e.feasible.push_back(s.feasible);
    e.ran.push_back(s.ran);
    e.violation.push_back(s.violation);
  }
  return e;
}

std::vector<std::string> StudyFacade::sample_input_names() const {
  return samples_ ? samples_->input_names() : std::vector<std::string>{};
}

Evaluation StudyFacade::evaluate_samples(const std::vector<double>& values, int rows, int columns, int threads,
                                         const studies::RunBudget& budget) const {
  if (!samples_)
    throw InputError(path_ + ": the study has no [optimize] and [uncertain.<name>] tables, so no samples to "
                     "evaluate (a sensitivity or uncertainty study has them)");
  const StudySamples::Answers answers = samples_->evaluate(values, rows, columns, threads, budget);
  const optimize::DesignProblem& problem = samples_->problem();
  Evaluation e = evaluation_of(cells_of(answers.points, problem.scenarios().size()), rows, problem.scenario_names(),
                               problem.metric_names());
  e.output_names = samples_->output_names();
  e.outputs = answers.outputs;
  return e;
}

Evaluation StudyFacade::evaluate_controllers(const std::vector<std::string>& controllers, int threads) const {
  std::vector<Candidate> candidates;
  std::vector<std::string> names;
  if (controllers.empty()) {
    for (const auto& c : study_.controllers) candidates.push_back({study_.truck, c});
  } else {
    for (const auto& name : controllers) candidates.push_back({study_.truck, find_controller(study_, name, path_)});
  }
  for (const auto& c : candidates) names.push_back(c.controller.name);
  const std::vector<std::string> metrics = metric_names_of(candidates.front());
  Cells cells = run_cells(study_.scenarios, candidates, metrics, threads);
  Evaluation e = evaluation_of(std::move(cells), static_cast<int>(candidates.size()), scenario_names(), metrics);
  e.candidate_names = names;
  return e;
}

StudyFacade::Run StudyFacade::simulate(const std::vector<double>* design, const std::string& scenario,
                                       const std::string& controller) const {
  const Scenario* chosen = scenario.empty() ? &study_.scenarios.front() : nullptr;
  std::string known;
  for (const auto& s : study_.scenarios) {
    if (s.name == scenario) chosen = &s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  if (!chosen) throw InputError("scenario '" + scenario + "': not a scenario of " + path_ + " (it has: " + known + ")");

  Candidate candidate;
  if (design) {
    check_design_values(*design, 1, static_cast<int>(design->size()));
    if (!controller.empty() && controller != spec_->controller)
      throw InputError("controller '" + controller + "': a design sets the designed controller '" +
                       spec_->controller + "' of " + path_);
    candidate = problem_->candidate(*design);
  } else {
    const std::string name = !controller.empty() ? controller
                             : spec_             ? spec_->controller
                                                 : study_.controllers.front().name;
    candidate = {study_.truck, find_controller(study_, name, path_)};
  }
  Run run;
  run.result = hydroride::simulate(*chosen, candidate, &run.series);
  return run;
}

}  // namespace hydroride::python
