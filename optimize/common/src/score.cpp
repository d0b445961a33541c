// Objective and constraint values of a point (see score.hpp for the formulas).
#include "hydroride/optimize/common/score.hpp"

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
    : reference_(reference.metrics), weights_(spec.scenario_weights) {
  weights_.resize(scenario_names.size(), 1.0);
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
    Bound bound{index_of(metric_names, c.metric), c.op, c.value, c.relative, c.scenarios, c.aggregate};
    if (bound.relative) {
      for (const int s : bound.scenarios) check_divisor(bound.metric, s, "constraint " + c.name);
    }
    bounds_.push_back(std::move(bound));
  }
  failure_objective_ = spec.settings.failure_objective > 0.0 ? spec.settings.failure_objective
                                                             : 10.0 * reference_objective_;
}

void Scorer::gather(int metric, bool relative, const std::vector<int>& scenarios, const PointResult& point,
                    std::vector<double>& values, std::vector<double>& weights) const {
  values.clear();
  weights.clear();
  for (const int s : scenarios) {
    double m = point.metrics[s][metric];
    if (relative) m /= reference_[s][metric];
    values.push_back(m);
    weights.push_back(weights_[s]);
  }
}

std::optional<studies::MeanInterval> Scorer::objective_interval(const PointResult& point) const {
  if (point.status != RunStatus::ok || terms_.empty()) return std::nullopt;
  for (const Term& term : terms_) {
    if (term.aggregate.kind != Aggregate::mean || term.scenarios != terms_.front().scenarios) return std::nullopt;
  }
  std::vector<double> per_road, weights;
  for (const int s : terms_.front().scenarios) {
    double objective = 0.0;
    for (const Term& term : terms_) objective += term.weight * (point.metrics[s][term.metric] / reference_[s][term.metric]);
    if (!std::isfinite(objective)) return std::nullopt;
    per_road.push_back(objective);
    weights.push_back(weights_[s]);
  }
  return studies::mean_interval(per_road, weights);
}

double Scorer::term_value(int k, const PointResult& point) const {
  const Term& term = terms_[k];
  if (term.aggregate.kind == Aggregate::mean || term.aggregate.kind == Aggregate::worst) {
    // The weighted mean as sum_s ratio_s w_s / W: with unit weights the same bits as
    // the plain mean of the ratios.
    double total = 0.0;
    for (const int s : term.scenarios) total += weights_[s];
    double mean = 0.0, worst = -INFINITY;
    for (const int s : term.scenarios) {
      const double ratio = point.metrics[s][term.metric] / reference_[s][term.metric];
      mean += ratio * weights_[s] / total;
      if (weights_[s] > 0.0) worst = std::max(worst, ratio);
    }
    return term.aggregate.kind == Aggregate::worst ? worst : mean;
  }
  std::vector<double> values, weights;
  gather(term.metric, true, term.scenarios, point, values, weights);
  for (const double v : values) {
    if (!std::isfinite(v)) return NAN;  // caught by score() as a failed run
  }
  return studies::aggregate(term.aggregate, values, weights);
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
  std::vector<double> values, weights;
  for (std::size_t b = 0; b < bounds_.size(); ++b) {
    const Bound& bound = bounds_[b];
    if (bound.aggregate.kind == Aggregate::worst) {
      for (const int s : bound.scenarios) {
        double m = point.metrics[s][bound.metric];
        if (bound.relative) m /= reference_[s][bound.metric];
        if (weights_[s] > 0.0) constraints[b] = std::max(constraints[b], constraint_value(bound.op, m, bound.value));
      }
      continue;
    }
    gather(bound.metric, bound.relative, bound.scenarios, point, values, weights);
    bool finite = true;
    for (const double v : values) finite = finite && std::isfinite(v);
    constraints[b] = finite ? constraint_value(bound.op, studies::aggregate(bound.aggregate, values, weights),
                                               bound.value)
                            : NAN;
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
