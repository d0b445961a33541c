// The rank correlation and the speed line of a spectral study's confirmation.
#include "hydroride/optimize/common/confirmation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

namespace hydroride::optimize {

namespace {

std::vector<double> mean_ranks(const std::vector<double>& x) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&x](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> rank(x.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]]) ++j;
    const double mean = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = mean;
    i = j + 1;
  }
  return rank;
}

}  // namespace

double spearman_rank_correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (a.size() != b.size() || a.size() < 2) return nan;
  // Pearson's correlation of the ranks: exact with ties, unlike 1 - 6 sum d^2 / (n (n^2 - 1)).
  const auto ra = mean_ranks(a), rb = mean_ranks(b);
  const double n = static_cast<double>(a.size());
  const double mean = (n + 1.0) / 2.0;
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  if (saa == 0.0 || sbb == 0.0) return nan;
  return sab / std::sqrt(saa * sbb);
}

std::vector<PointResult> simulate_timed(const SimulatorEvaluator& simulator, const std::vector<Candidate>& candidates,
                                        FidelitySpeed& speed) {
  const auto start = std::chrono::steady_clock::now();
  auto results = simulator.run(candidates);
  speed.time_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  speed.time_candidates += static_cast<long>(candidates.size());
  return results;
}

std::string speed_line(const FidelitySpeed& speed) {
  char text[400];
  const double spectral = speed.spectral_seconds > 0.0 ? speed.spectral_candidates / speed.spectral_seconds : NAN;
  const double time = speed.time_seconds > 0.0 ? speed.time_candidates / speed.time_seconds : NAN;
  if (speed.spectral_candidates == 0) {
    std::snprintf(text, sizeof text,
                  "Speed of this session: every spectral evaluation was replayed from evaluations.csv; %ld time-domain "
                  "evaluations at %.3g/s.",
                  speed.time_candidates, time);
  } else {
    std::snprintf(text, sizeof text,
                  "Speed of this session: %ld spectral evaluations at %.3g/s against %ld time-domain evaluations at "
                  "%.3g/s (the confirmation), %.3g times faster.",
                  speed.spectral_candidates, spectral, speed.time_candidates, time, spectral / time);
  }
  return text;
}

}  // namespace hydroride::optimize
