// Uncertainty propagation against closed forms: the quarter car's RMS body acceleration
// (docs/model.md 10) with a normal spring stiffness, whose mean and variance the delta method
// gives; and the coverage of the event probabilities' Wilson intervals.
#include <catch2/catch.hpp>
#include <cmath>

#include "hydroride/optimize/uq/propagation.hpp"
#include "hydroride/optimize/uq/sample_statistics.hpp"

using namespace hydroride::optimize::uq;

namespace {

// docs/model.md 10: E[zs''^2] = q (k_t c^2 + k^2 (m_s + m_u)) / (2 c m_s^2), the worked example's
// quarter car on the class C road at 20 m/s (q = 1.0106e-3 m^2/s).
constexpr double kQ = 1.0106e-3, kSprung = 250.0, kUnsprung = 35.0, kDamper = 1000.0, kTyre = 160.0e3;
double rms_body_acc(double k) {
  return std::sqrt(kQ * (kTyre * kDamper * kDamper + k * k * (kSprung + kUnsprung)) /
                   (2.0 * kDamper * kSprung * kSprung));
}

}  // namespace

TEST_CASE("The quarter car's RMS acceleration under a normal stiffness: delta method inside the Monte Carlo intervals",
          "[uq]") {
  REQUIRE(rms_body_acc(16.0e3) == Approx(1.372).epsilon(1e-3));  // docs/model.md's worked example
  const double mu = 16.0e3, sigma = 1.6e3;  // 10% scatter of the spring
  // f = sqrt(A + B k^2): f' = B k / f, f'' = A B / f^3. Delta method (second order in the
  // mean): E f = f(mu) + f''(mu) sigma^2 / 2, Var f = f'(mu)^2 sigma^2 + f''(mu)^2 sigma^4 / 2.
  const double a = kQ * kTyre * kDamper / (2.0 * kSprung * kSprung);
  const double b = kQ * (kSprung + kUnsprung) / (2.0 * kDamper * kSprung * kSprung);
  const double f = rms_body_acc(mu), f1 = b * mu / f, f2 = a * b / (f * f * f);
  const double mean = f + 0.5 * f2 * sigma * sigma;
  const double variance = f1 * f1 * sigma * sigma + 0.5 * f2 * f2 * std::pow(sigma, 4);

  OT::Distribution stiffness = OT::Normal(mu, sigma);
  stiffness.setDescription(OT::Description(1, "k_s"));
  const OT::Sample k = propagation_sample(stiffness, 40000, false, 5);
  std::vector<double> y(k.getSize());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = rms_body_acc(k(i, 0));
  const OutputSummary s = summarize_output(y, {0.05, 0.5, 0.95});
  INFO("mean " << s.mean.mean << " [" << s.mean.low << ", " << s.mean.high << "] vs " << mean);
  INFO("variance " << s.variance.value << " [" << s.variance.low << ", " << s.variance.high << "] vs " << variance);
  CHECK(s.mean.low <= mean);
  CHECK(mean <= s.mean.high);
  CHECK(s.variance.low <= variance);
  CHECK(variance <= s.variance.high);
  // The variance interval is tight enough to tell a factor sqrt(2) in the std.
  CHECK(s.variance.high - s.variance.low < 0.1 * variance);
  // f is monotone in k: its quantiles are f at the normal quantiles.
  CHECK(s.quantiles[0].estimate.low <= rms_body_acc(mu - 1.6448536 * sigma));
  CHECK(rms_body_acc(mu - 1.6448536 * sigma) <= s.quantiles[0].estimate.high);
  CHECK(s.quantiles[2].estimate.low <= rms_body_acc(mu + 1.6448536 * sigma));
  CHECK(rms_body_acc(mu + 1.6448536 * sigma) <= s.quantiles[2].estimate.high);
}

TEST_CASE("A known event rate lies inside its Wilson interval in at least 90 of 100 seeded repetitions", "[uq]") {
  // Metric U ~ Uniform(0, 1), event U > 0.9: p = 0.1, n = 200 per repetition.
  OT::Distribution u = OT::Uniform(0.0, 1.0);
  u.setDescription(OT::Description(1, "u"));
  int covered = 0;
  for (int seed = 1; seed <= 100; ++seed) {
    const OT::Sample sample = propagation_sample(u, 200, false, seed);
    std::vector<double> values(sample.getSize());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = sample(i, 0);
    const auto rate = event_rate(values, hydroride::studies::EventOp::greater, 0.9);
    if (rate.low <= 0.1 && 0.1 <= rate.high) ++covered;
  }
  CHECK(covered >= 90);
  CHECK(covered <= 99);  // a 95% interval, not one wide enough to cover anything
}

TEST_CASE("Quantile and variance intervals cover the truth, LHS samples are reproducible", "[uq]") {
  // U ~ Uniform(0, 1): the 95% quantile is 0.95, the variance 1/12; 100 seeded samples of 400.
  OT::Distribution u = OT::Uniform(0.0, 1.0);
  u.setDescription(OT::Description(1, "u"));
  int covered = 0, variance_covered = 0;
  for (int seed = 1; seed <= 100; ++seed) {
    const OT::Sample sample = propagation_sample(u, 400, false, 1000 + seed);
    std::vector<double> values(sample.getSize());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = sample(i, 0);
    const auto q = quantile_interval(values, 0.95);
    if (q.estimate.low <= 0.95 && 0.95 <= q.estimate.high) ++covered;
    const auto v = variance_interval(values);
    if (v.low <= 1.0 / 12.0 && 1.0 / 12.0 <= v.high) ++variance_covered;
  }
  CHECK(covered >= 90);
  CHECK(variance_covered >= 90);
  CHECK(variance_covered <= 99);
  const OT::Sample one = propagation_sample(u, 50, true, 9), two = propagation_sample(u, 50, true, 9);
  for (std::size_t i = 0; i < 50; ++i) CHECK(one(i, 0) == two(i, 0));
}
