// The study behind the Python module: loading, the two kinds of batch, and one run with
// its time series. Every number comes from the same calls the command line makes
// (the local cell executor for the runs, optimize::Scorer for the scores), so the module
// and the command line agree bit for bit.
#include "study_facade.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/evaluate.hpp"
#include "hydroride/input_error.hpp"

namespace hydroride::python {

namespace {

std::string number_text(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// Per-cell results of every candidate on every scenario, in the flat layout of
// Evaluation. `precheck` (the optimiser's static check of every load case) answers a
// candidate that cannot stand without running it, as `hydroride optimize` does.
struct Cells {
  std::vector<double> metrics;
  std::vector<RunStatus> status;
  std::vector<std::string> reason;
  std::vector<char> static_fail;  // [candidate]: answered by the precheck
};

Cells run_cells(const std::vector<Scenario>& scenarios, const std::vector<Candidate>& candidates,
                const std::vector<std::string>& metric_names, bool precheck, int threads) {
  const std::size_t n = candidates.size(), s_count = scenarios.size(), m_count = metric_names.size();
  Cells cells;
  cells.metrics.assign(n * s_count * m_count, std::numeric_limits<double>::quiet_NaN());
  cells.status.assign(n * s_count, RunStatus::ok);
  cells.reason.assign(n * s_count, "");
  cells.static_fail.assign(n, 0);
  std::vector<std::size_t> runnable;
  std::vector<Candidate> batch;
  for (std::size_t c = 0; c < n; ++c) {
    const std::string problem = precheck ? optimize::static_infeasibility(candidates[c]) : "";
    if (problem.empty()) {
      runnable.push_back(c);
      batch.push_back(candidates[c]);
      continue;
    }
    cells.static_fail[c] = 1;
    for (std::size_t s = 0; s < s_count; ++s) {
      cells.status[c * s_count + s] = RunStatus::infeasible;
      cells.reason[c * s_count + s] = problem;
    }
  }
  cluster::LocalExecutor executor;
  const cluster::RunGrid grid = executor.run(scenarios, batch, threads);
  for (std::size_t s = 0; s < s_count; ++s) {
    for (std::size_t k = 0; k < runnable.size(); ++k) {
      const RunResult& run = grid[s][k];
      const std::size_t cell = runnable[k] * s_count + s;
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

// A candidate's cells as the optimiser's PointResult: ok only when every scenario ran
// ok, the reason of the first failure (its scenario named, unless the candidate failed
// the static check), NaN metrics where a scenario failed.
optimize::PointResult point_result(const Cells& cells, std::size_t candidate,
                                   const std::vector<std::string>& scenario_names, std::size_t metrics) {
  optimize::PointResult point;
  const std::size_t s_count = scenario_names.size();
  for (std::size_t s = 0; s < s_count; ++s) {
    const std::size_t cell = candidate * s_count + s;
    point.metrics.emplace_back(cells.metrics.begin() + cell * metrics, cells.metrics.begin() + (cell + 1) * metrics);
    if (cells.status[cell] == RunStatus::ok || point.status != RunStatus::ok) continue;
    point.status = cells.status[cell];
    point.reason = cells.static_fail[candidate] ? cells.reason[cell] : "scenario " + scenario_names[s] + ": " + cells.reason[cell];
  }
  return point;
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
    const Cells cells = run_cells(problem_->scenarios(), reference, problem_->metric_names(), true, 0);
    const optimize::PointResult point =
        point_result(cells, 0, problem_->scenario_names(), problem_->metric_names().size());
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
  const Cells cells = run_cells(problem_->scenarios(), candidates, problem_->metric_names(), true, threads);
  std::vector<optimize::PointResult> points;
  for (int r = 0; r < rows; ++r)
    points.push_back(point_result(cells, r, problem_->scenario_names(), problem_->metric_names().size()));
  e = evaluation_of(cells, rows, problem_->scenario_names(), problem_->metric_names());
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

Evaluation StudyFacade::evaluate_controllers(const std::vector<std::string>& controllers, int threads) const {
  std::vector<Candidate> candidates;
  std::vector<std::string> names;
  if (controllers.empty()) {
    for (const auto& c : study_.controllers) candidates.push_back({study_.truck, c});
  } else {
    for (const auto& name : controllers) candidates.push_back({study_.truck, find_controller(study_, name, path_)});
  }
  for (const auto& c : candidates) names.push_back(c.controller.name);
  // The command line's `simulate`: no static precheck, each run reports its own status.
  const std::vector<std::string> metrics = metric_names_of(candidates.front());
  Cells cells = run_cells(study_.scenarios, candidates, metrics, false, threads);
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
