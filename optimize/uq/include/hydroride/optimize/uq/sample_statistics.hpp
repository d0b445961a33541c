// What a Monte Carlo (or LHS) sample of one output says about its distribution: mean and
// standard deviation with intervals, quantiles with distribution-free intervals, the
// probability of an event with its Wilson interval, and the paired difference of two
// designs run on the same samples (common random numbers).
//
// Intervals at `confidence` (two-sided):
// - mean: Student's t (studies::mean_interval);
// - variance: s^2 +- z sqrt((m4 - s^4) / n), the large-sample law of the sample variance
//   for any distribution with a fourth moment (m4 the fourth central sample moment); the
//   std's interval is its square root (low clipped at 0);
// - quantile q: the order statistics x_(l), x_(u) with l, u = n q -+ z sqrt(n q (1 - q))
//   (rounded outwards, clipped to the sample), the normal approximation of the binomial
//   count of values below the true quantile; the estimate is the ceil(n q)-th smallest;
// - probability: Wilson's score interval (studies::wilson_interval);
// - paired difference: Student's t on d_i = a_i - b_i (studies::paired_difference_interval).
// Pure functions; O(n log n). Throw std::invalid_argument for fewer than 2 values, NaN
// values, mismatched sizes or levels outside (0, 1).
#pragma once

#include <vector>

#include "hydroride/studies/set_statistics.hpp"

namespace hydroride::optimize::uq {

struct ValueInterval {
  double value = 0, low = 0, high = 0;
};

struct QuantileEstimate {
  double level = 0;
  ValueInterval estimate;
};

struct OutputSummary {
  std::size_t n = 0;
  studies::MeanInterval mean;
  ValueInterval variance, std;
  std::vector<QuantileEstimate> quantiles;
  double min = 0, max = 0;
};

OutputSummary summarize_output(const std::vector<double>& values, const std::vector<double>& quantile_levels,
                               double confidence = 0.95);
ValueInterval variance_interval(const std::vector<double>& values, double confidence = 0.95);
QuantileEstimate quantile_interval(const std::vector<double>& values, double level, double confidence = 0.95);
// The share of values where `value <op> threshold` holds, with its Wilson interval.
studies::ProportionInterval event_rate(const std::vector<double>& values, studies::EventOp op, double threshold,
                                       double confidence = 0.95);

}  // namespace hydroride::optimize::uq
