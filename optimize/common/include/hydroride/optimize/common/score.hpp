// The objective and constraint values of a point, from its metrics and the reference
// design's. What the optimiser minimises, and how two points are ranked.
//
// Objective: sum_k weight_k * agg_{s in S_k} metric_k(x, s) / metric_k(ref, s), agg the
// term's aggregate over its scenarios with their weights (studies/set_statistics.hpp:
// mean, worst, quantile, CVaR, mean + k std); the reference, whose ratios are all 1,
// scores sum_k weight_k. Constraint values are normalised so that
// <= 0 holds:
//   <=: (m - v) / |v|,  >=: (v - m) / |v|,  ==: |m - v| / |v|   (|v| read as 1 when v = 0)
// with m the metric (or its ratio to the reference's when relative): by default the
// worst over the constraint's scenarios (it must hold on each), else the constraint's
// aggregate of them (for a probability, the weighted share of scenarios where its event
// holds). A point that does not run on every scenario scores the failure objective and
// +1 on every constraint: the optimiser sees it as infeasible.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"

namespace hydroride::optimize {

struct Score {
  double objective = 0.0;
  std::vector<double> constraints;  // one per Constraint, <= 0 when it holds
  bool ran = false;                 // ok on every scenario
  bool feasible = false;            // ran, and every constraint holds
  double violation = 0.0;           // sum of the positive constraint values
};

// Ranking: a feasible point beats an infeasible one; among feasible points the lower
// objective wins; among infeasible ones a point that ran beats one that did not, then
// the smaller violation, then the lower objective. Strict: equal points are not better.
bool better(const Score& a, const Score& b);

class Scorer {
 public:
  // Throws InputError when the reference did not run, or a metric an objective term or
  // a relative constraint divides by is zero for the reference on one of its scenarios.
  Scorer(const OptimizeSpec& spec, const std::vector<std::string>& metric_names,
         const std::vector<std::string>& scenario_names, const PointResult& reference);

  Score score(const PointResult& point) const;
  double reference_objective() const { return reference_objective_; }
  double failure_objective() const { return failure_objective_; }
  // Value of one term (before its weight) for a point that ran.
  double term_value(int term, const PointResult& point) const;
  // The objective as a mean over roads with its 95% interval (studies::mean_interval of
  // the per-scenario objective o_s = sum_k weight_k metric_k(x, s) / metric_k(ref, s),
  // with the scenarios' weights): paired with the reference road by road by
  // construction, its mean the objective to rounding. Only when every term is a mean
  // over the same scenarios (then the objective is exactly that mean); nullopt
  // otherwise, or when the point did not run.
  std::optional<studies::MeanInterval> objective_interval(const PointResult& point) const;

 private:
  struct Term { int metric; double weight; std::vector<int> scenarios; studies::AggregateSpec aggregate; };
  struct Bound {
    int metric;
    ConstraintOp op;
    double value;
    bool relative;
    std::vector<int> scenarios;
    studies::AggregateSpec aggregate;
  };
  // The values of `metric` (ratios to the reference's when `relative`) and the weights
  // of `scenarios`.
  void gather(int metric, bool relative, const std::vector<int>& scenarios, const PointResult& point,
              std::vector<double>& values, std::vector<double>& weights) const;
  std::vector<Term> terms_;
  std::vector<Bound> bounds_;
  std::vector<std::vector<double>> reference_;  // [scenario][metric]
  std::vector<double> weights_;                 // [scenario]
  double reference_objective_ = 0.0;
  double failure_objective_ = 0.0;
};

}  // namespace hydroride::optimize
