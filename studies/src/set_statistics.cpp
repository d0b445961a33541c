// Aggregates and confidence intervals over the members of a scenario set (see the header).
#include "hydroride/studies/set_statistics.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <boost/math/distributions/non_central_t.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/special_functions/beta.hpp>

namespace hydroride::studies {

namespace {

[[noreturn]] void fail(const char* function, const std::string& what) {
  throw std::invalid_argument(std::string(function) + ": " + what);
}

std::string number_text(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Checks one set of members and returns its weights, 1 for each member when none are given.
std::vector<double> checked_weights(const char* function, const std::vector<double>& values,
                                    const std::vector<double>& weights) {
  if (values.empty()) fail(function, "no values (an empty scenario set)");
  if (!weights.empty() && weights.size() != values.size())
    fail(function, std::to_string(weights.size()) + " weights for " +
                       std::to_string(values.size()) + " values");
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::isnan(values[i])) fail(function, "value " + std::to_string(i) + " is NaN");
  if (weights.empty()) return std::vector<double>(values.size(), 1.0);
  double largest = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (!(weights[i] >= 0.0) || !std::isfinite(weights[i]))
      fail(function, "weight " + std::to_string(i) + " = " + number_text(weights[i]) +
                         ": must be finite and >= 0");
    largest = std::max(largest, weights[i]);
  }
  if (!(largest > 0.0)) fail(function, "the weights sum to 0: must be > 0");
  // Only the shares matter: scaled by a power of two (exact) so that the largest is in
  // [0.5, 1), the sums and the squares of the Kish size neither overflow (1e308 twice)
  // nor underflow (6e-170 squared), and the shares do not depend on the weights' scale.
  int exponent = 0;
  std::frexp(largest, &exponent);
  std::vector<double> scaled(weights.size());
  for (std::size_t i = 0; i < weights.size(); ++i) scaled[i] = std::ldexp(weights[i], -exponent);
  return scaled;
}

void check_level(const char* function, const char* name, double level) {
  if (!(level > 0.0 && level < 1.0))
    fail(function, std::string(name) + " = " + number_text(level) + ": must be in (0, 1)");
}

double weighted_mean(const std::vector<double>& values, const std::vector<double>& weights) {
  double sum = 0.0, total = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    sum += weights[i] * values[i];
    total += weights[i];
  }
  return sum / total;
}

// True when every member has the same value: its mean is that value, exactly, and its
// spread exactly 0 (a weighted sum divided by its weights rounds away from it by an ulp,
// which would print as an interval of rounding noise around a seed-free figure).
bool all_equal(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [&](double v) { return v == values.front(); });
}

double kish(const std::vector<double>& weights) {
  double sum = 0.0, sum_squares = 0.0;
  for (const double w : weights) {
    sum += w;
    sum_squares += w * w;
  }
  return sum * sum / sum_squares;
}

double std_of(const std::vector<double>& values, const std::vector<double>& weights,
              double mean) {
  const double n_eff = kish(weights);
  if (!(n_eff > 1.0)) return 0.0;
  double sum_squares = 0.0, total = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double deviation = values[i] - mean;
    sum_squares += weights[i] * deviation * deviation;
    total += weights[i];
  }
  return std::sqrt(sum_squares / total * (n_eff / (n_eff - 1.0)));
}

// Member indices in increasing value; ties in index order, so the order (and every sum
// taken along it) does not depend on the sort algorithm.
std::vector<std::size_t> ascending_order(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return values[a] < values[b] || (values[a] == values[b] && a < b);
  });
  return order;
}

// Cumulative weights summed along a sorted order can miss an exact level by a rounding
// (weights 0.1, 0.2, ... summing to 0.3 + 1 ulp); a share this close to q counts as reaching it.
constexpr double kShareTolerance = 1e-12;

double quantile_of(const std::vector<double>& values, const std::vector<double>& weights,
                   double q) {
  const std::vector<std::size_t> order = ascending_order(values);
  double total = 0.0;
  for (const std::size_t i : order) total += weights[i];
  double cumulative = 0.0;
  for (const std::size_t i : order) {
    if (weights[i] == 0.0) continue;
    cumulative += weights[i];
    if (cumulative / total >= q - kShareTolerance) return values[i];
  }
  return values[order.back()];  // not reached: the last positive weight brings the share to 1
}

double worst_of(const std::vector<double>& values, const std::vector<double>& weights) {
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < values.size(); ++i)
    if (weights[i] > 0.0) worst = std::max(worst, values[i]);
  return worst;
}

// (1/(1-q)) int_q^1 Q(u) du for the discrete distribution: along increasing values, member i
// covers the cumulative-weight interval [c_{i-1}, c_i]; its part above q * total is its share
// of the tail. Dividing by the tail mass actually summed makes the result a convex
// combination of tail values, so it lies between the q-quantile and the worst whatever the
// rounding.
double cvar_of(const std::vector<double>& values, const std::vector<double>& weights, double q) {
  const std::vector<std::size_t> order = ascending_order(values);
  double total = 0.0;
  for (const std::size_t i : order) total += weights[i];
  const double level = q * total;
  double cumulative = 0.0, tail_sum = 0.0, tail_mass = 0.0;
  for (const std::size_t i : order) {
    const double previous = cumulative;
    cumulative += weights[i];
    if (cumulative <= level) continue;
    const double above = cumulative - std::max(previous, level);
    tail_sum += above * values[i];
    tail_mass += above;
  }
  // q * total can round up to total for q within an ulp of 1; the tail is then the worst.
  if (!(tail_mass > 0.0)) return worst_of(values, weights);
  return tail_sum / tail_mass;
}

double probability_of(const AggregateSpec& spec, const std::vector<double>& values,
                      const std::vector<double>& weights) {
  double hits = 0.0, total = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (event_holds(spec, values[i])) hits += weights[i];
    total += weights[i];
  }
  return hits / total;
}

void check_chance(const AggregateSpec& spec) {
  check_level("aggregate (chance)", "coverage", spec.coverage);
  check_level("aggregate (chance)", "confidence", spec.confidence);
}

// The smallest value whose share of members at or below it is shown >= coverage.
double clopper_pearson_limit(const AggregateSpec& spec, const std::vector<double>& values,
                             const std::vector<double>& weights) {
  const std::vector<std::size_t> order = ascending_order(values);
  double total = 0.0;
  for (const std::size_t i : order) total += weights[i];
  const double n = kish(weights);
  double cumulative = 0.0;
  for (const std::size_t i : order) {
    if (weights[i] == 0.0) continue;
    cumulative += weights[i];
    const double share = std::min(1.0, cumulative / total + kShareTolerance);
    if (clopper_pearson_lower(share * n, n, spec.confidence) >= spec.coverage) return values[i];
  }
  return std::numeric_limits<double>::infinity();
}

double normal_limit(const AggregateSpec& spec, const std::vector<double>& values,
                    const std::vector<double>& weights) {
  if (all_equal(values)) return values.front();
  const double n = kish(weights);
  if (!(n > 1.0)) fail("aggregate (chance)", "a normal tolerance limit needs more than one member");
  const double mean = weighted_mean(values, weights);
  return mean + normal_tolerance_factor(n, spec.coverage, spec.confidence) * std_of(values, weights, mean);
}

void check_pair(const char* function, const std::vector<double>& design,
                const std::vector<double>& reference) {
  if (design.size() != reference.size())
    fail(function, std::to_string(design.size()) + " design values for " +
                       std::to_string(reference.size()) + " reference values");
}

// Beyond double range (dof near 0) the quantile is reported as infinite, not thrown.
using QuantilePolicy = boost::math::policies::policy<
    boost::math::policies::overflow_error<boost::math::policies::ignore_error>>;

}  // namespace

const char* aggregate_kind_name(AggregateKind kind) {
  switch (kind) {
    case AggregateKind::mean: return "mean";
    case AggregateKind::worst: return "worst";
    case AggregateKind::quantile: return "quantile";
    case AggregateKind::cvar: return "cvar";
    case AggregateKind::mean_plus_k_std: return "mean_plus_k_std";
    case AggregateKind::probability: return "probability";
    case AggregateKind::chance: return "chance";
  }
  return "unknown";
}

std::optional<AggregateKind> parse_aggregate_kind(std::string_view name) {
  for (const AggregateKind kind :
       {AggregateKind::mean, AggregateKind::worst, AggregateKind::quantile, AggregateKind::cvar,
        AggregateKind::mean_plus_k_std, AggregateKind::probability, AggregateKind::chance})
    if (name == aggregate_kind_name(kind)) return kind;
  return std::nullopt;
}

const char* chance_bound_name(ChanceBound bound) {
  return bound == ChanceBound::normal ? "normal" : "clopper_pearson";
}

std::optional<ChanceBound> parse_chance_bound(std::string_view name) {
  for (const ChanceBound bound : {ChanceBound::normal, ChanceBound::clopper_pearson})
    if (name == chance_bound_name(bound)) return bound;
  return std::nullopt;
}

const char* event_op_symbol(EventOp op) {
  switch (op) {
    case EventOp::greater: return ">";
    case EventOp::greater_equal: return ">=";
    case EventOp::less: return "<";
    case EventOp::less_equal: return "<=";
  }
  return "?";
}

std::optional<EventOp> parse_event_op(std::string_view symbol) {
  for (const EventOp op : {EventOp::greater, EventOp::greater_equal, EventOp::less,
                           EventOp::less_equal})
    if (symbol == event_op_symbol(op)) return op;
  return std::nullopt;
}

std::string describe(const AggregateSpec& spec) {
  switch (spec.kind) {
    case AggregateKind::mean: return "mean";
    case AggregateKind::worst: return "worst";
    case AggregateKind::quantile: return "quantile " + number_text(spec.q);
    case AggregateKind::cvar: return "CVaR " + number_text(spec.q);
    case AggregateKind::mean_plus_k_std:
      return spec.k < 0.0 ? "mean - " + number_text(-spec.k) + " std"
                          : "mean + " + number_text(spec.k) + " std";
    case AggregateKind::probability:
      return std::string("P(") + event_op_symbol(spec.event_op) + " " +
             number_text(spec.event_threshold) + ")";
    case AggregateKind::chance:
      return std::string(spec.lower_tail ? "lower " : "") + "chance " + number_text(spec.coverage) + " at " + number_text(spec.confidence) + " (" +
             chance_bound_name(spec.bound) + ")";
  }
  return "unknown";
}

bool event_holds(const AggregateSpec& spec, double value) {
  switch (spec.event_op) {
    case EventOp::greater: return value > spec.event_threshold;
    case EventOp::greater_equal: return value >= spec.event_threshold;
    case EventOp::less: return value < spec.event_threshold;
    case EventOp::less_equal: return value <= spec.event_threshold;
  }
  return false;
}

double aggregate(const AggregateSpec& spec, const std::vector<double>& values,
                 const std::vector<double>& weights) {
  const std::vector<double> w = checked_weights("aggregate", values, weights);
  switch (spec.kind) {
    case AggregateKind::mean: return weighted_mean(values, w);
    case AggregateKind::worst: return worst_of(values, w);
    case AggregateKind::quantile:
      check_level("aggregate (quantile)", "q", spec.q);
      return quantile_of(values, w, spec.q);
    case AggregateKind::cvar:
      check_level("aggregate (cvar)", "q", spec.q);
      return cvar_of(values, w, spec.q);
    case AggregateKind::mean_plus_k_std: {
      if (!std::isfinite(spec.k))
        fail("aggregate (mean_plus_k_std)", "k = " + number_text(spec.k) + ": must be finite");
      const double mean = weighted_mean(values, w);
      return mean + spec.k * std_of(values, w, mean);
    }
    case AggregateKind::probability:
      if (std::isnan(spec.event_threshold))
        fail("aggregate (probability)", "the event threshold is NaN");
      return probability_of(spec, values, w);
    case AggregateKind::chance: {
      check_chance(spec);
      // The lower tail is the upper one of the negated values.
      const double sign = spec.lower_tail ? -1.0 : 1.0;
      std::vector<double> signed_values = values;
      for (double& v : signed_values) v *= sign;
      return sign * (spec.bound == ChanceBound::normal ? normal_limit(spec, signed_values, w)
                                                       : clopper_pearson_limit(spec, signed_values, w));
    }
  }
  fail("aggregate", "unknown aggregate kind");
}

double effective_sample_size(const std::vector<double>& weights, std::size_t n) {
  if (weights.empty()) return static_cast<double>(n);
  return kish(checked_weights("effective_sample_size", std::vector<double>(n, 0.0), weights));
}

double weighted_std(const std::vector<double>& values, const std::vector<double>& weights) {
  const std::vector<double> w = checked_weights("weighted_std", values, weights);
  if (all_equal(values)) return 0.0;
  return std_of(values, w, weighted_mean(values, w));
}

MeanInterval mean_interval(const std::vector<double>& values, const std::vector<double>& weights,
                           double confidence) {
  const std::vector<double> w = checked_weights("mean_interval", values, weights);
  check_level("mean_interval", "confidence", confidence);
  MeanInterval interval;
  interval.n = values.size();
  interval.n_eff = kish(w);
  interval.constant = all_equal(values);
  interval.mean = interval.constant ? values.front() : weighted_mean(values, w);
  interval.std = interval.constant ? 0.0 : std_of(values, w, interval.mean);
  interval.low = interval.high = interval.mean;
  interval.defined = interval.n_eff > 1.0;
  // A zero spread gives a zero width even where t is infinite (n_eff just above 1).
  if (interval.defined && interval.std > 0.0) {
    const double t = student_t_quantile(0.5 + 0.5 * confidence, interval.n_eff - 1.0);
    interval.half_width = t * interval.std / std::sqrt(interval.n_eff);
    interval.low = interval.mean - interval.half_width;
    interval.high = interval.mean + interval.half_width;
  }
  return interval;
}

MeanInterval paired_improvement_interval(const std::vector<double>& design,
                                         const std::vector<double>& reference,
                                         const std::vector<double>& weights, double confidence) {
  check_pair("paired_improvement_interval", design, reference);
  std::vector<double> improvement_pct(design.size());
  for (std::size_t i = 0; i < design.size(); ++i) {
    if (reference[i] == 0.0)
      fail("paired_improvement_interval", "reference value " + std::to_string(i) +
                                              " is 0: an improvement in percent needs != 0");
    improvement_pct[i] = 100.0 * (1.0 - design[i] / reference[i]);
  }
  return mean_interval(improvement_pct, weights, confidence);
}

MeanInterval paired_difference_interval(const std::vector<double>& design,
                                        const std::vector<double>& reference,
                                        const std::vector<double>& weights, double confidence) {
  check_pair("paired_difference_interval", design, reference);
  std::vector<double> difference(design.size());
  for (std::size_t i = 0; i < design.size(); ++i) difference[i] = design[i] - reference[i];
  return mean_interval(difference, weights, confidence);
}

ProportionInterval wilson_interval(double p, double n, double confidence) {
  if (!(p >= 0.0 && p <= 1.0))
    fail("wilson_interval", "p = " + number_text(p) + ": must be in [0, 1]");
  if (!(n > 0.0) || !std::isfinite(n))
    fail("wilson_interval", "n = " + number_text(n) + ": must be finite and > 0");
  check_level("wilson_interval", "confidence", confidence);
  const double z = normal_quantile(0.5 + 0.5 * confidence);
  const double z2_n = z * z / n;
  const double denominator = 1.0 + z2_n;
  const double centre = (p + 0.5 * z2_n) / denominator;
  const double half_width =
      z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / denominator;
  // Exact arithmetic keeps the bounds inside [0, 1]; the clip only removes rounding.
  return ProportionInterval{p, std::max(0.0, centre - half_width),
                            std::min(1.0, centre + half_width), n};
}

ProportionInterval event_probability(const AggregateSpec& spec, const std::vector<double>& values,
                                     const std::vector<double>& weights, double confidence) {
  AggregateSpec probability = spec;
  probability.kind = AggregateKind::probability;
  const double p = aggregate(probability, values, weights);
  return wilson_interval(p, effective_sample_size(weights, values.size()), confidence);
}

double clopper_pearson_lower(double successes, double n, double confidence) {
  if (!(n > 0.0) || !std::isfinite(n))
    fail("clopper_pearson_lower", "n = " + number_text(n) + ": must be finite and > 0");
  if (!(successes >= 0.0 && successes <= n))
    fail("clopper_pearson_lower", "successes = " + number_text(successes) + ": must be in [0, n]");
  check_level("clopper_pearson_lower", "confidence", confidence);
  if (successes == 0.0) return 0.0;
  // The lower end is the (1 - confidence)-quantile of Beta(successes, n - successes + 1).
  return boost::math::ibeta_inv(successes, n - successes + 1.0, 1.0 - confidence);
}

double normal_tolerance_factor(double n, double coverage, double confidence) {
  if (!(n > 1.0) || !std::isfinite(n))
    fail("normal_tolerance_factor", "n = " + number_text(n) + ": must be finite and > 1");
  check_level("normal_tolerance_factor", "coverage", coverage);
  check_level("normal_tolerance_factor", "confidence", confidence);
  const double root_n = std::sqrt(n);
  const boost::math::non_central_t_distribution<double> t(n - 1.0, normal_quantile(coverage) * root_n);
  return boost::math::quantile(t, confidence) / root_n;
}

int chance_members_needed(double coverage, double confidence) {
  check_level("chance_members_needed", "coverage", coverage);
  check_level("chance_members_needed", "confidence", confidence);
  int n = static_cast<int>(std::ceil(std::log(1.0 - confidence) / std::log(coverage)));
  // The logarithms' rounding can land the ceiling one off either way; the bound decides.
  while (n > 1 && clopper_pearson_lower(n - 1, n - 1, confidence) >= coverage) --n;
  while (clopper_pearson_lower(n, n, confidence) < coverage) ++n;
  return std::max(n, 1);
}

double student_t_quantile(double p, double dof) {
  check_level("student_t_quantile", "p", p);
  if (!(dof > 0.0))
    fail("student_t_quantile", "dof = " + number_text(dof) + ": must be > 0");
  if (std::isinf(dof)) return normal_quantile(p);
  return boost::math::quantile(boost::math::students_t_distribution<double, QuantilePolicy>(dof),
                               p);
}

double normal_quantile(double p) {
  check_level("normal_quantile", "p", p);
  return boost::math::quantile(boost::math::normal_distribution<double>(0.0, 1.0), p);
}

}  // namespace hydroride::studies
