// The design problem as the optimiser sees it: a point of the design space becomes a
// candidate, and a batch of candidates becomes one PointResult each, every candidate
// run on every evaluated scenario. Evaluation is split into (scenario, block of
// candidates) cells run by the cell executor (hydroride/cluster/cell_executor.hpp: this
// process's threads, or the ranks of an MPI job): the core's numbers do not depend on
// the batch, the thread count or the rank, so neither do these.
#pragma once

#include <string>
#include <vector>

#include "hydroride/design_space.hpp"
#include "hydroride/metrics.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/scenario.hpp"
#include "hydroride/simulate.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::optimize {

// One candidate on every evaluated scenario.
struct PointResult {
  RunStatus status = RunStatus::ok;          // ok only when every scenario ran ok
  std::string reason;                        // the first failure, naming its scenario or load case
  std::vector<std::vector<double>> metrics;  // [scenario][metric]; NaN where a scenario failed
};

class DesignProblem {
 public:
  DesignProblem(const studies::Study& study, const OptimizeSpec& spec);

  int dimension() const { return space_.dimension(); }
  const DesignSpace& space() const { return space_; }
  const std::vector<Scenario>& scenarios() const { return scenarios_; }
  const std::vector<std::string>& scenario_names() const { return scenario_names_; }
  const std::vector<std::string>& metric_names() const { return metric_names_; }
  const Candidate& base() const { return base_; }

  // Unit-cube coordinates to physical values and back (per DesignSpace's scale).
  std::vector<double> values_of_unit(const std::vector<double>& unit) const;
  std::vector<double> unit_of_values(const std::vector<double>& values) const;
  // The base candidate with the variables set to `values` (physical units).
  Candidate candidate(const std::vector<double>& values) const;
  // A controller of the study on the study's truck: the reference, the passive truck.
  Candidate study_candidate(const std::string& controller) const;

  // Every candidate on every scenario, with `threads` workers (<= 0: all cores). A
  // candidate whose static stroke leaves the free stroke in any load case of the truck
  // is answered infeasible without simulating.
  std::vector<PointResult> evaluate(const std::vector<Candidate>& candidates, int threads) const;

 private:
  const studies::Study* study_;
  Candidate base_;
  DesignSpace space_;
  std::vector<Scenario> scenarios_;
  std::vector<std::string> scenario_names_;
  std::vector<std::string> metric_names_;
};

// Why the candidate cannot stand in some load case of its truck (the static stroke of a
// strut outside its free stroke, or a locked gas), or "" when every load case stands.
std::string static_infeasibility(const Candidate& candidate);

}  // namespace hydroride::optimize
