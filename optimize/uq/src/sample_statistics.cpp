// Moments, quantiles and their intervals over a sample of one output.
#include "hydroride/optimize/uq/sample_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydroride::optimize::uq {

namespace {

void check_values(const std::vector<double>& values, double confidence) {
  if (values.size() < 2) throw std::invalid_argument("a sample statistic needs at least 2 values");
  for (const double v : values) {
    if (std::isnan(v)) throw std::invalid_argument("a sample statistic of a NaN value");
  }
  if (!(confidence > 0.0 && confidence < 1.0)) throw std::invalid_argument("confidence must lie in (0, 1)");
}

}  // namespace

ValueInterval variance_interval(const std::vector<double>& values, double confidence) {
  check_values(values, confidence);
  const double n = static_cast<double>(values.size());
  double mean = 0.0;
  for (const double v : values) mean += v / n;
  double m2 = 0.0, m4 = 0.0;
  for (const double v : values) {
    const double d = v - mean;
    m2 += d * d / n;
    m4 += d * d * d * d / n;
  }
  const double s2 = m2 * n / (n - 1.0);
  const double z = studies::normal_quantile(0.5 + 0.5 * confidence);
  const double half = z * std::sqrt(std::max(0.0, m4 - s2 * s2) / n);
  return {s2, std::max(0.0, s2 - half), s2 + half};
}

QuantileEstimate quantile_interval(const std::vector<double>& values, double level, double confidence) {
  check_values(values, confidence);
  if (!(level > 0.0 && level < 1.0)) throw std::invalid_argument("a quantile level must lie in (0, 1)");
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const double n = static_cast<double>(sorted.size());
  const double z = studies::normal_quantile(0.5 + 0.5 * confidence);
  const double spread = z * std::sqrt(n * level * (1.0 - level));
  // 1-based ranks of the order statistics, clipped to the sample.
  const auto rank = [&](double r) { return static_cast<std::size_t>(std::clamp(r, 1.0, n)) - 1; };
  QuantileEstimate q;
  q.level = level;
  q.estimate.value = sorted[rank(std::ceil(n * level))];
  q.estimate.low = sorted[rank(std::floor(n * level - spread))];
  q.estimate.high = sorted[rank(std::ceil(n * level + spread) + 1.0)];
  return q;
}

studies::ProportionInterval event_rate(const std::vector<double>& values, studies::EventOp op, double threshold,
                                       double confidence) {
  check_values(values, confidence);
  studies::AggregateSpec event{studies::AggregateKind::probability};
  event.event_op = op;
  event.event_threshold = threshold;
  return studies::event_probability(event, values, {}, confidence);
}

OutputSummary summarize_output(const std::vector<double>& values, const std::vector<double>& quantile_levels,
                               double confidence) {
  check_values(values, confidence);
  OutputSummary summary;
  summary.n = values.size();
  summary.mean = studies::mean_interval(values, {}, confidence);
  summary.variance = variance_interval(values, confidence);
  summary.std = {std::sqrt(summary.variance.value), std::sqrt(summary.variance.low), std::sqrt(summary.variance.high)};
  for (const double level : quantile_levels) summary.quantiles.push_back(quantile_interval(values, level, confidence));
  summary.min = *std::min_element(values.begin(), values.end());
  summary.max = *std::max_element(values.begin(), values.end());
  return summary;
}

}  // namespace hydroride::optimize::uq
