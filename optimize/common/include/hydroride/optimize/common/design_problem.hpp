// The design problem as the drivers see it: a point of the design space becomes a
// candidate (physical values or unit-cube coordinates), and the problem names the
// scenarios and metrics every candidate is run on. It runs nothing itself: the batch
// evaluator (batch_evaluator.hpp) does.
//
// Its metric columns follow the study's fidelity (problem_metric_names); the evaluator
// that fills them is the fidelity's (spectral_evaluator.hpp).
//
// Cost: building one copies the study's evaluated scenarios; the mappings are O(dimension).
// Throws InputError for a study controller it does not run (study_candidate).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hydroride/design_space.hpp"
#include "hydroride/metrics.hpp"
#include "hydroride/road.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/scenario.hpp"
#include "hydroride/simulate.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::optimize {

// One candidate on every evaluated scenario (what the batch evaluator answers).
struct PointResult {
  RunStatus status = RunStatus::ok;          // ok only when every scenario ran ok
  std::string reason;                        // the first failure, naming its scenario or load case
  std::vector<std::vector<double>> metrics;  // [scenario][metric]; NaN where a scenario failed
  // Per scenario, how its cell ended and why (the reason without the scenario's name).
  // The evaluators fill them; a row read back from evaluations.csv, which keeps only
  // the first failure, leaves them empty.
  std::vector<RunStatus> scenario_status;
  std::vector<std::string> scenario_reason;

  // Sizes the per-scenario record for `scenarios` cells, every one ok.
  void start_cells(std::size_t scenarios);
  // Marks every cell failed for one reason that is not a scenario's (a static check).
  void fail_all(RunStatus why, const std::string& problem);
  // Marks the cell of `scenario` (named `scenario_name`) failed; the point takes the
  // first failure as its own.
  void fail_cell(std::size_t scenario, const std::string& scenario_name, RunStatus why, const std::string& problem);
};

class DesignProblem {
 public:
  DesignProblem(const studies::Study& study, const OptimizeSpec& spec);

  int dimension() const { return space_.dimension(); }
  const DesignSpace& space() const { return space_; }
  const std::vector<Scenario>& scenarios() const { return scenarios_; }
  const std::vector<std::string>& scenario_names() const { return scenario_names_; }
  const std::vector<std::string>& metric_names() const { return metric_names_; }
  Fidelity fidelity() const { return fidelity_; }
  // Per scenario: the spectrum of its road when it is an ISO 8608 road, else empty.
  const std::vector<std::optional<RoadSpectrum>>& road_spectra() const { return road_spectra_; }
  // Per scenario: the first scenario of the problem that differs from it at most in its
  // road seed (itself, if none does). The linear model's answer has no seed in it.
  const std::vector<int>& seed_free_twin() const { return seed_free_twin_; }
  const Candidate& base() const { return base_; }

  // Unit-cube coordinates to physical values and back (per DesignSpace's scale).
  std::vector<double> values_of_unit(const std::vector<double>& unit) const;
  std::vector<double> unit_of_values(const std::vector<double>& values) const;
  // The base candidate with the variables set to `values` (physical units).
  Candidate candidate(const std::vector<double>& values) const;
  // A controller of the study on the study's truck: the reference, the passive truck.
  Candidate study_candidate(const std::string& controller) const;


 private:
  const studies::Study* study_;
  Candidate base_;
  DesignSpace space_;
  std::vector<Scenario> scenarios_;
  std::vector<std::string> scenario_names_;
  std::vector<std::string> metric_names_;
  Fidelity fidelity_ = Fidelity::time;
  std::vector<std::optional<RoadSpectrum>> road_spectra_;
  std::vector<int> seed_free_twin_;
};

// The metric columns of a point's results: the simulator's metrics (metrics.hpp) and the
// spectral_<metric> columns of the spectral terms, or, for a spectral study, the metrics
// with a spectral form alone (spectral.hpp).
std::vector<std::string> problem_metric_names(const Candidate& base, const OptimizeSpec& spec);

// Why the candidate cannot stand in some load case of its truck (the static stroke of a
// strut outside its free stroke, or a locked gas), or "" when every load case stands.
std::string static_infeasibility(const Candidate& candidate);

}  // namespace hydroride::optimize
