// Objective and constraint values of a point (see score.hpp for the formulas).
#include "hydroride/optimize/score.hpp"

#include <algorithm>
#include <cmath>

#include "hydroride/input_error.hpp"

namespace hydroride::optimize {

namespace {

int index_of(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  throw InputError("no metric '" + name + "' in the evaluated results");
}

double constraint_value(ConstraintOp op, double m, double v) {
  const double scale = v != 0.0 ? std::abs(v) : 1.0;
  switch (op) {
    case ConstraintOp::less_equal: return (m - v) / scale;
    case ConstraintOp::greater_equal: return (v - m) / scale;
    case ConstraintOp::equal: return std::abs(m - v) / scale;
  }
  return 0.0;
}

}  // namespace

bool better(const Score& a, const Score& b) {
  if (a.feasible != b.feasible) return a.feasible;
  if (a.feasible) return a.objective < b.objective;
  if (a.ran != b.ran) return a.ran;
  if (a.violation != b.violation) return a.violation < b.violation;
  return a.objective < b.objective;
}

Scorer::Scorer(const OptimizeSpec& spec, const std::vector<std::string>& metric_names,
               const std::vector<std::string>& scenario_names, const PointResult& reference)
    : reference_(reference.metrics) {
  const std::string& ref = spec.objective.reference;
  if (reference.status != RunStatus::ok)
    throw InputError("objective.reference = \"" + ref + "\": the reference design does not run (" +
                     reference.reason + ")");
  auto check_divisor = [&](int metric, int scenario, const std::string& what) {
    const double value = reference_[scenario][metric];
    if (!(std::isfinite(value) && value != 0.0))
      throw InputError(what + ": the reference '" + ref + "' has " + metric_names[metric] + " = 0 on scenario " +
                       scenario_names[scenario] + ", so it cannot be normalised; leave that scenario out of its "
                       "scenarios list");
  };
  for (std::size_t k = 0; k < spec.objective.terms.size(); ++k) {
    const auto& t = spec.objective.terms[k];
    Term term{index_of(metric_names, t.metric), t.weight, t.scenarios, t.aggregate};
    for (const int s : term.scenarios) check_divisor(term.metric, s, "objective.terms[" + std::to_string(k) + "]");
    reference_objective_ += term.weight;
    terms_.push_back(std::move(term));
  }
  for (const auto& c : spec.constraints) {
    Bound bound{index_of(metric_names, c.metric), c.op, c.value, c.relative, c.scenarios};
    if (bound.relative) {
      for (const int s : bound.scenarios) check_divisor(bound.metric, s, "constraint " + c.name);
    }
    bounds_.push_back(std::move(bound));
  }
  failure_objective_ = spec.settings.failure_objective > 0.0 ? spec.settings.failure_objective
                                                             : 10.0 * reference_objective_;
}

double Scorer::term_value(int k, const PointResult& point) const {
  const Term& term = terms_[k];
  double mean = 0.0, worst = -INFINITY;
  for (const int s : term.scenarios) {
    const double ratio = point.metrics[s][term.metric] / reference_[s][term.metric];
    mean += ratio / static_cast<double>(term.scenarios.size());
    worst = std::max(worst, ratio);
  }
  return term.aggregate == Aggregate::worst ? worst : mean;
}

Score Scorer::score(const PointResult& point) const {
  Score score;
  score.constraints.assign(bounds_.size(), 1.0);
  score.objective = failure_objective_;
  if (point.status != RunStatus::ok) {
    score.violation = static_cast<double>(bounds_.size());
    return score;
  }
  double objective = 0.0;
  for (std::size_t k = 0; k < terms_.size(); ++k) objective += terms_[k].weight * term_value(static_cast<int>(k), point);
  std::vector<double> constraints(bounds_.size(), -INFINITY);
  for (std::size_t b = 0; b < bounds_.size(); ++b) {
    const Bound& bound = bounds_[b];
    for (const int s : bound.scenarios) {
      double m = point.metrics[s][bound.metric];
      if (bound.relative) m /= reference_[s][bound.metric];
      constraints[b] = std::max(constraints[b], constraint_value(bound.op, m, bound.value));
    }
  }
  // A metric that is not finite is a failed run the simulator did not catch: the point
  // stays infeasible rather than hand NLopt a NaN.
  bool finite = std::isfinite(objective);
  for (const double g : constraints) finite = finite && std::isfinite(g);
  if (!finite) {
    score.violation = static_cast<double>(bounds_.size());
    return score;
  }
  score.objective = objective;
  score.constraints = std::move(constraints);
  score.ran = true;
  for (const double g : score.constraints) score.violation += std::max(0.0, g);
  score.feasible = score.violation == 0.0;
  return score;
}

}  // namespace hydroride::optimize
