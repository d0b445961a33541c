// Statistics over the members of a scenario set: the aggregates that turn one metric's
// values over the set into one number (objective terms, constraints), and the confidence
// intervals the reports put next to means, improvements and event probabilities.
//
// Pure functions on plain vectors: a member i has a value values[i] and a weight
// weights[i] >= 0 (its share of operating time; empty weights mean all 1). Metrics are
// minimised, so "worst" is the largest value and quantiles / CVaR look at the upper tail.
//
// Every function throws std::invalid_argument on input a caller should never pass (empty
// sets, mismatched sizes, negative or non-finite weights, zero total weight, NaN values,
// levels outside (0, 1)): the study reader validates user input, with the key in the
// message, before it gets here.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hydroride::studies {

// How the values of one metric over the members of a scenario set become one number.
enum class AggregateKind { mean, worst, quantile, cvar, mean_plus_k_std, probability, chance };
enum class EventOp { greater, greater_equal, less, less_equal };
// How a chance aggregate bounds the share of members: normal (a tolerance limit from the
// members' mean and spread) or clopper_pearson (an order statistic, distribution-free).
enum class ChanceBound { normal, clopper_pearson };

struct AggregateSpec {
  AggregateKind kind = AggregateKind::mean;
  double q = 0.9;  // quantile level, and CVaR's level (mean of the worst 1-q share); in (0, 1)
  double k = 1.0;  // mean + k std
  EventOp event_op = EventOp::greater;  // probability: P(metric <op> threshold)
  double event_threshold = 0.0;
  double coverage = 0.95;    // chance: the share of all roads the value must bound
  double confidence = 0.9;   // chance: the one-sided confidence that it does
  ChanceBound bound = ChanceBound::normal;
  bool lower_tail = false;   // chance: a lower limit instead (for a ">=" bound)
};

// "mean", "worst", "quantile", "cvar", "mean_plus_k_std", "probability".
const char* aggregate_kind_name(AggregateKind kind);
// The inverse of aggregate_kind_name; nullopt for any other text.
std::optional<AggregateKind> parse_aggregate_kind(std::string_view name);
// ">", ">=", "<", "<=".
const char* event_op_symbol(EventOp op);
// The inverse of event_op_symbol; nullopt for any other text.
std::optional<EventOp> parse_event_op(std::string_view symbol);

// "normal", "clopper_pearson"; the inverse gives nullopt for any other text.
const char* chance_bound_name(ChanceBound bound);
std::optional<ChanceBound> parse_chance_bound(std::string_view name);

// For reports: "mean", "worst", "quantile 0.9", "CVaR 0.9", "mean + 1 std", "P(> 0)",
// "chance 0.95 at 0.9 (normal)".
std::string describe(const AggregateSpec& spec);
// Whether `value` satisfies spec's event (value <op> event_threshold).
bool event_holds(const AggregateSpec& spec, double value);

// The aggregate of `values` (weights as above; their sum must be > 0):
// - mean: the weighted mean;
// - worst: the largest value among members of weight > 0;
// - quantile q: the smallest x whose cumulative weight share is >= q (the weighted inverse
//   empirical CDF; for equal weights the ceil(n q)-th smallest);
// - cvar q: (1/(1-q)) times the integral from q to 1 of that quantile function, exact for
//   the discrete distribution (the member straddling level q counts with the fraction of
//   its weight above q); between the q-quantile and the worst; for equal weights with
//   (1-q) n = m, the mean of the m largest;
// - mean_plus_k_std: mean + k * weighted_std;
// - probability: the weighted share of members for which event_holds;
// - chance: an upper limit that at least `coverage` of all roads (the members' population)
//   stay below, with one-sided `confidence`, so "chance <= v" is the chance constraint
//   P(metric <= v) >= coverage at that confidence:
//   - normal: mean + k std with the normal tolerance factor of n_eff members,
//     k = t'^{-1}(confidence; n_eff - 1, z_coverage sqrt(n_eff)) / sqrt(n_eff) (noncentral t);
//   - clopper_pearson: the smallest member value x whose weighted share s of members <= x
//     has a Clopper-Pearson lower bound (s n_eff successes of n_eff) >= coverage; +infinity
//     when even the largest has not (chance_members_needed says how many it takes);
//   with lower_tail, the same for the lower tail: a limit at least `coverage` of all roads
//   stay above (mean - k std; the largest value with the share at or above it shown;
//   -infinity when none is), for "chance >= v".
double aggregate(const AggregateSpec& spec, const std::vector<double>& values,
                 const std::vector<double>& weights = {});

// Kish's effective sample size (sum w)^2 / sum w^2 of n members (n for empty weights).
double effective_sample_size(const std::vector<double>& weights, std::size_t n);
// Weighted sample standard deviation
//   sqrt( sum w (x - mean)^2 / sum w * n_eff / (n_eff - 1) ),
// the usual n-1 sample std for equal weights; 0 for a single member (n_eff <= 1).
double weighted_std(const std::vector<double>& values, const std::vector<double>& weights = {});

// A mean with its two-sided confidence interval, mean +- t * std / sqrt(n_eff), t from
// Student's t with n_eff - 1 (possibly fractional) degrees of freedom. With one member
// (n_eff <= 1) the interval is [mean, mean] and `defined` is false. When every member has
// the same value (`constant`: a seed-free spectral figure over a set whose members differ
// only in their road seed, or a count that never moves) the mean is that value exactly,
// std 0 and the interval [mean, mean], with no rounding noise. weighted_std is then 0 too.
struct MeanInterval {
  double mean = 0, std = 0, low = 0, high = 0, half_width = 0;
  double n_eff = 0;
  std::size_t n = 0;
  bool defined = false;
  bool constant = false;
};
MeanInterval mean_interval(const std::vector<double>& values,
                           const std::vector<double>& weights = {}, double confidence = 0.95);
// Paired improvement of `design` over `reference` on the same members, in percent:
// d_i = 100 (1 - design_i / reference_i), then mean_interval of the d_i. reference_i != 0.
MeanInterval paired_improvement_interval(const std::vector<double>& design,
                                         const std::vector<double>& reference,
                                         const std::vector<double>& weights = {},
                                         double confidence = 0.95);
// Paired difference d_i = design_i - reference_i, then mean_interval of the d_i.
MeanInterval paired_difference_interval(const std::vector<double>& design,
                                        const std::vector<double>& reference,
                                        const std::vector<double>& weights = {},
                                        double confidence = 0.95);

// A proportion p of n trials (for weighted members: the weighted share and n_eff) with its
// Wilson score interval, clipped to [0, 1].
struct ProportionInterval {
  double p = 0, low = 0, high = 0;
  double n = 0;
};
ProportionInterval wilson_interval(double p, double n, double confidence = 0.95);
// The probability of spec's event over the members, with its Wilson interval at n_eff.
ProportionInterval event_probability(const AggregateSpec& spec, const std::vector<double>& values,
                                     const std::vector<double>& weights = {},
                                     double confidence = 0.95);

// The one-sided lower confidence bound on a binomial proportion from `successes` of `n`
// trials (Clopper-Pearson, exact): the p at which P(X >= successes | n, p) = 1 - confidence;
// 0 for no successes. For successes = n it is (1 - confidence)^(1/n).
double clopper_pearson_lower(double successes, double n, double confidence);
// The one-sided normal tolerance factor k: mean + k std bounds `coverage` of the
// population with `confidence`, from n > 1 members.
double normal_tolerance_factor(double n, double coverage, double confidence);
// The fewest equally weighted members whose all keeping a bound shows `coverage` with
// `confidence` by Clopper-Pearson: ceil(ln(1 - confidence) / ln(coverage)).
int chance_members_needed(double coverage, double confidence);

// The p-quantile of Student's t with dof > 0 degrees of freedom (may be fractional;
// infinite dof gives the normal quantile), and of the standard normal; p in (0, 1).
double student_t_quantile(double p, double dof);
double normal_quantile(double p);

}  // namespace hydroride::studies
