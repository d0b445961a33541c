// Rainflow counting, ASTM E1049-85 5.4.4, on a stack of turning points (see rainflow.hpp).
#include "hydroride/rainflow.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace hydroride::rainflow {

double range_power(double range, double exponent) {
  if (exponent >= 1.0 && exponent <= 8.0 && exponent == std::floor(exponent)) {
    double power = range;
    for (int k = 1; k < static_cast<int>(exponent); ++k) power *= range;
    return power;
  }
  return std::pow(range, exponent);
}

Counter::Counter(std::vector<double> exponents, bool record)
    : stack_(64, 0.0), exponents_(std::move(exponents)), sums_(exponents_.size(), 0.0), record_(record) {
  const double m = exponents_.empty() ? 0.0 : exponents_[0];
  if (m >= 1.0 && m <= 8.0 && m == std::floor(m)) first_power_ = static_cast<int>(m);
  general_ = record_ || exponents_.size() != 1 || first_power_ == 0;
}

void Counter::start(double first_sample) {
  started_ = true;
  last_ = first_sample;
  slope_ = 0.0;
  stack_[0] = first_sample;
  size_ = 1;
}

void Counter::grow() { stack_.resize(2 * stack_.size()); }

void Counter::close_general(double a, double b, double range, double count) {
  for (std::size_t k = 0; k < exponents_.size(); ++k) sums_[k] += count * range_power(range, exponents_[k]);
  // The recorded range as std::abs has it (+0 where the push's test may hold -0).
  if (record_) closed_.push_back({std::abs(a - b), 0.5 * (a + b), count});
}

Counter Counter::ended() const {
  Counter copy = *this;
  // The last sample is the signal's end point unless it is where the residue already
  // ends (no sample moved since the start: the slope is still 0).
  if (started_ && slope_ != 0.0) copy.push(last_);
  return copy;
}

double Counter::damage_sum(std::size_t k) const {
  assert(k < exponents_.size());
  const Counter end = ended();
  double sum = general_ ? end.sums_[k] : end.fast_sum_;
  // Step 6: every range left in the residue is half a cycle.
  for (std::size_t j = 1; j < end.size_; ++j)
    sum += 0.5 * range_power(std::abs(end.stack_[j] - end.stack_[j - 1]), exponents_[k]);
  return sum;
}

std::vector<Cycle> Counter::cycles() const {
  assert(record_);
  const Counter end = ended();
  std::vector<Cycle> out = end.closed_;
  for (std::size_t j = 1; j < end.size_; ++j) {
    const double a = end.stack_[j - 1], b = end.stack_[j];
    out.push_back({std::abs(b - a), 0.5 * (a + b), 0.5});
  }
  return out;
}

std::vector<Cycle> count_cycles(const std::vector<double>& signal) {
  Counter counter({}, true);
  for (const double x : signal) counter.add(x);
  return counter.cycles();
}

std::vector<double> turning_points(const std::vector<double>& signal) {
  std::vector<double> points;
  if (signal.empty()) return points;
  double last = signal.front(), slope = 0.0;
  points.push_back(last);
  for (std::size_t k = 1; k < signal.size(); ++k) {
    const double previous = last;
    if (passes_turn(signal[k], last, slope)) points.push_back(previous);
  }
  if (slope != 0.0) points.push_back(last);
  return points;
}

double damage_sum(const std::vector<Cycle>& cycles, double exponent) {
  double sum = 0.0;
  for (const Cycle& c : cycles) sum += c.count * range_power(c.range, exponent);
  return sum;
}

double damage_equivalent_load(double sum, double exponent, double reference_cycles) {
  return std::pow(sum / reference_cycles, 1.0 / exponent);
}

double miner_damage(double sum, double exponent, double reference_range, double reference_cycles) {
  return sum / (range_power(reference_range, exponent) * reference_cycles);
}

Matrix bin_cycles(const std::vector<Cycle>& cycles, int range_bins, int mean_bins) {
  assert(range_bins > 0 && mean_bins > 0);
  Matrix m;
  m.counts.assign(range_bins, std::vector<double>(mean_bins, 0.0));
  if (cycles.empty()) return m;
  m.mean_min = m.mean_max = cycles.front().mean;
  for (const Cycle& c : cycles) {
    m.range_max = std::max(m.range_max, c.range);
    m.mean_min = std::min(m.mean_min, c.mean);
    m.mean_max = std::max(m.mean_max, c.mean);
  }
  auto bin = [](double value, double lo, double hi, int bins) {
    if (!(hi > lo)) return 0;
    return std::min(bins - 1, static_cast<int>((value - lo) / (hi - lo) * bins));
  };
  for (const Cycle& c : cycles)
    m.counts[bin(c.range, 0.0, m.range_max, range_bins)][bin(c.mean, m.mean_min, m.mean_max, mean_bins)] += c.count;
  return m;
}

}  // namespace hydroride::rainflow
