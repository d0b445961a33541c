// Set statistics: every aggregate against values worked out by hand on small tables, the
// confidence intervals against their closed forms, the Wilson interval's coverage on seeded
// binomial draws, the t and normal quantiles against printed tables, and the errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "hydroride/studies/set_statistics.hpp"

using Catch::Contains;
using namespace hydroride::studies;

namespace {

// The hand-computed equal-weight table: sorted 1 1 2 3 4 5 6 9, sum 31.
const std::vector<double> kDigits = {3, 1, 4, 1, 5, 9, 2, 6};

AggregateSpec spec_of(AggregateKind kind, double q = 0.9) {
  AggregateSpec spec;
  spec.kind = kind;
  spec.q = q;
  return spec;
}

AggregateSpec event(EventOp op, double threshold) {
  AggregateSpec spec;
  spec.kind = AggregateKind::probability;
  spec.event_op = op;
  spec.event_threshold = threshold;
  return spec;
}

// The closed form of the Wilson score interval, written out apart from the library.
void wilson_closed_form(double p_hat, double n, double z, double& low, double& high) {
  const double centre = p_hat + z * z / (2.0 * n);
  const double spread = z * std::sqrt(p_hat * (1.0 - p_hat) / n + z * z / (4.0 * n * n));
  low = (centre - spread) / (1.0 + z * z / n);
  high = (centre + spread) / (1.0 + z * z / n);
}

// Student's t density with nu degrees of freedom.
double t_density(double x, double nu) {
  const double log_norm = std::lgamma(0.5 * (nu + 1.0)) - std::lgamma(0.5 * nu) -
                          0.5 * std::log(nu * std::numbers::pi);
  return std::exp(log_norm - 0.5 * (nu + 1.0) * std::log1p(x * x / nu));
}

// int_0^b of the t density by Simpson's rule on `intervals` (even) panels.
double t_mass_from_zero(double b, double nu, int intervals) {
  const double h = b / intervals;
  double sum = t_density(0.0, nu) + t_density(b, nu);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 ? 4.0 : 2.0) * t_density(i * h, nu);
  return sum * h / 3.0;
}

}  // namespace

TEST_CASE("aggregates of an equal-weight table match the hand-computed values") {
  CHECK(aggregate(spec_of(AggregateKind::mean), kDigits) == Approx(3.875).epsilon(1e-14));
  CHECK(aggregate(spec_of(AggregateKind::worst), kDigits) == 9.0);
  // ceil(8 q)-th smallest: q 0.5 -> 4th, 0.75 -> 6th, 0.9 -> 8th, 0.1 -> 1st, 0.3 -> 3rd.
  CHECK(aggregate(spec_of(AggregateKind::quantile, 0.5), kDigits) == 3.0);
  CHECK(aggregate(spec_of(AggregateKind::quantile, 0.75), kDigits) == 5.0);
  CHECK(aggregate(spec_of(AggregateKind::quantile, 0.9), kDigits) == 9.0);
  CHECK(aggregate(spec_of(AggregateKind::quantile, 0.1), kDigits) == 1.0);
  CHECK(aggregate(spec_of(AggregateKind::quantile, 0.3), kDigits) == 2.0);
  // CVaR: the mean of the top (1-q) n members when that is a whole number.
  CHECK(aggregate(spec_of(AggregateKind::cvar, 0.75), kDigits) == Approx(7.5).epsilon(1e-14));
  CHECK(aggregate(spec_of(AggregateKind::cvar, 0.5), kDigits) == Approx(6.0).epsilon(1e-14));
  // (1-q) n = 1.2: all of 9 and 0.2 of 6 -> (9 + 1.2) / 1.2 = 8.5.
  CHECK(aggregate(spec_of(AggregateKind::cvar, 0.85), kDigits) == Approx(8.5).epsilon(1e-12));
  // (1-q) n = 3.2: 9, 6, 5 and 0.2 of 4 -> (20 + 0.8) / 3.2 = 6.5.
  CHECK(aggregate(spec_of(AggregateKind::cvar, 0.6), kDigits) == Approx(6.5).epsilon(1e-12));
}

TEST_CASE("aggregates of a weighted table match the hand-computed values") {
  // Cumulative weight shares along 10 20 30 40: 0.4 0.7 0.9 1.0.
  const std::vector<double> values = {30, 10, 40, 20};
  const std::vector<double> weights = {2, 4, 1, 3};
  // (10*4 + 20*3 + 30*2 + 40*1) / 10.
  CHECK(aggregate(spec_of(AggregateKind::mean), values, weights) == Approx(20.0).epsilon(1e-14));
  CHECK(aggregate(spec_of(AggregateKind::worst), values, weights) == 40.0);
  CHECK(aggregate(spec_of(AggregateKind::quantile, 0.4), values, weights) == 10.0);
  CHECK(aggregate(spec_of(AggregateKind::quantile, 0.5), values, weights) == 20.0);
  CHECK(aggregate(spec_of(AggregateKind::quantile, 0.7), values, weights) == 20.0);
  CHECK(aggregate(spec_of(AggregateKind::quantile, 0.75), values, weights) == 30.0);
  CHECK(aggregate(spec_of(AggregateKind::quantile, 0.95), values, weights) == 40.0);
  // Tail mass 2.5: all of 40 (1), 1.5 of 30's 2 -> (40 + 45) / 2.5 = 34.
  CHECK(aggregate(spec_of(AggregateKind::cvar, 0.75), values, weights) ==
        Approx(34.0).epsilon(1e-13));
  // Tail mass 1.5: 40 (1), 0.5 of 30 -> (40 + 15) / 1.5.
  CHECK(aggregate(spec_of(AggregateKind::cvar, 0.85), values, weights) ==
        Approx(55.0 / 1.5).epsilon(1e-13));
  // Tail mass 4.5: 40, 30 (2), 20 (1.5 of 3) -> (40 + 60 + 30) / 4.5.
  CHECK(aggregate(spec_of(AggregateKind::cvar, 0.55), values, weights) ==
        Approx(130.0 / 4.5).epsilon(1e-13));
}

TEST_CASE("integer weights aggregate like repeated members") {
  const std::vector<double> values = {30, 10, 40, 20};
  const std::vector<double> weights = {2, 4, 1, 3};
  const std::vector<double> repeated = {30, 30, 10, 10, 10, 10, 40, 20, 20, 20};
  for (const AggregateKind kind : {AggregateKind::mean, AggregateKind::worst,
                                   AggregateKind::quantile, AggregateKind::cvar}) {
    for (const double q : {0.05, 0.35, 0.4, 0.65, 0.8, 0.93}) {
      INFO(aggregate_kind_name(kind) << " q " << q);
      CHECK(aggregate(spec_of(kind, q), values, weights) ==
            Approx(aggregate(spec_of(kind, q), repeated)).epsilon(1e-13));
    }
  }
}

TEST_CASE("members of zero weight do not count") {
  const std::vector<double> values = {1.0, 100.0, 2.0};
  const std::vector<double> weights = {1.0, 0.0, 1.0};
  CHECK(aggregate(spec_of(AggregateKind::worst), values, weights) == 2.0);
  CHECK(aggregate(spec_of(AggregateKind::quantile, 0.9), values, weights) == 2.0);
  CHECK(aggregate(spec_of(AggregateKind::cvar, 0.5), values, weights) == 2.0);
  CHECK(aggregate(spec_of(AggregateKind::mean), values, weights) == 1.5);
  CHECK(effective_sample_size(weights, 3) == 2.0);
}

TEST_CASE("CVaR lies between the q-quantile and the worst") {
  std::mt19937_64 rng(20240614);
  std::vector<double> values(37), weights(37);
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = static_cast<double>(rng() % 1000) / 10.0;
    weights[i] = static_cast<double>(rng() % 7) / 3.0;
  }
  for (const double q : {0.01, 0.2, 0.5, 0.77, 0.9, 0.99, 0.999}) {
    const double quantile = aggregate(spec_of(AggregateKind::quantile, q), values, weights);
    const double cvar = aggregate(spec_of(AggregateKind::cvar, q), values, weights);
    const double worst = aggregate(spec_of(AggregateKind::worst), values, weights);
    INFO("q " << q);
    CHECK(quantile <= cvar);
    CHECK(cvar <= worst);
  }
}

TEST_CASE("mean + k std uses the n-1 sample standard deviation") {
  // sum (x - 3.875)^2 = 173 - 8 * 3.875^2 = 52.875 over n - 1 = 7.
  const double sample_std = std::sqrt(52.875 / 7.0);
  CHECK(weighted_std(kDigits) == Approx(sample_std).epsilon(1e-14));
  AggregateSpec spec = spec_of(AggregateKind::mean_plus_k_std);
  spec.k = 2.0;
  CHECK(aggregate(spec, kDigits) == Approx(3.875 + 2.0 * sample_std).epsilon(1e-14));
  spec.k = -0.5;
  CHECK(aggregate(spec, kDigits) == Approx(3.875 - 0.5 * sample_std).epsilon(1e-14));
  CHECK(weighted_std({4.2}) == 0.0);
  // Weighted: values 1, 3 with weights 1, 3: mean 2.5, biased variance 0.75,
  // n_eff = 16 / 10 = 1.6, variance 0.75 * 1.6 / 0.6 = 2.
  CHECK(weighted_std({1.0, 3.0}, {1.0, 3.0}) == Approx(std::sqrt(2.0)).epsilon(1e-14));
  // Equal weights of any size give the unweighted sample std.
  CHECK(weighted_std(kDigits, std::vector<double>(8, 0.3)) == Approx(sample_std).epsilon(1e-13));
}

TEST_CASE("the probability aggregate counts a count-like metric") {
  const std::vector<double> bumpstop_hits = {0, 0, 3, 0, 1, 0, 0, 12, 0, 0};
  CHECK(aggregate(event(EventOp::greater, 0.0), bumpstop_hits) == Approx(0.3).epsilon(1e-15));
  CHECK(aggregate(event(EventOp::greater_equal, 1.0), bumpstop_hits) ==
        Approx(0.3).epsilon(1e-15));
  CHECK(aggregate(event(EventOp::greater, 1.0), bumpstop_hits) == Approx(0.2).epsilon(1e-15));
  CHECK(aggregate(event(EventOp::less, 1.0), bumpstop_hits) == Approx(0.7).epsilon(1e-15));
  CHECK(aggregate(event(EventOp::less_equal, 1.0), bumpstop_hits) == Approx(0.8).epsilon(1e-15));
  // Weighted: the member with 3 hits carries 5 of the 14 units of operating time.
  std::vector<double> weights(10, 1.0);
  weights[2] = 5.0;
  CHECK(aggregate(event(EventOp::greater, 0.0), bumpstop_hits, weights) ==
        Approx(7.0 / 14.0).epsilon(1e-15));
  // With its Wilson interval at n_eff = 14^2 / (9 + 25).
  const ProportionInterval interval =
      event_probability(event(EventOp::greater, 0.0), bumpstop_hits, weights);
  CHECK(interval.p == Approx(0.5).epsilon(1e-15));
  CHECK(interval.n == Approx(196.0 / 34.0).epsilon(1e-14));
  double low = 0, high = 0;
  wilson_closed_form(0.5, 196.0 / 34.0, 1.959963984540054, low, high);
  CHECK(interval.low == Approx(low).epsilon(1e-12));
  CHECK(interval.high == Approx(high).epsilon(1e-12));
  CHECK(event_holds(event(EventOp::greater, 0.0), 1.0));
  CHECK_FALSE(event_holds(event(EventOp::greater, 0.0), 0.0));
  CHECK(event_holds(event(EventOp::less_equal, 0.0), 0.0));
}

TEST_CASE("the Wilson interval of 8 of 20 matches its closed form") {
  const ProportionInterval interval = wilson_interval(8.0 / 20.0, 20.0, 0.95);
  double low = 0, high = 0;
  wilson_closed_form(0.4, 20.0, 1.959963984540054, low, high);
  CHECK(interval.p == 0.4);
  CHECK(interval.n == 20.0);
  CHECK(interval.low == Approx(low).margin(1e-4));
  CHECK(interval.high == Approx(high).margin(1e-4));
  // The same closed form evaluated by hand: (0.218807, 0.613418).
  CHECK(interval.low == Approx(0.218807).margin(1e-6));
  CHECK(interval.high == Approx(0.613418).margin(1e-6));
  // 0 of n: the interval starts at 0 and is not empty.
  const ProportionInterval none = wilson_interval(0.0, 20.0, 0.95);
  CHECK(none.low == 0.0);
  CHECK(none.high == Approx(3.841458820694124 / (20.0 + 3.841458820694124)).epsilon(1e-12));
}

TEST_CASE("the Wilson interval covers a known rate about as often as it claims") {
  // p = 0.1, n = 50: exact coverage of the 95% Wilson interval is 0.9703 (sum of the
  // binomial probabilities of the k whose interval contains 0.1); the Wald interval's is 0.879.
  constexpr double kRate = 0.1;
  constexpr int kTrials = 50, kRepetitions = 1000;
  std::mt19937_64 rng(14);
  int covered = 0;
  for (int repetition = 0; repetition < kRepetitions; ++repetition) {
    int successes = 0;
    for (int trial = 0; trial < kTrials; ++trial)
      successes += static_cast<double>(rng() >> 11) * 0x1.0p-53 < kRate;
    const ProportionInterval interval = wilson_interval(successes / double(kTrials), kTrials);
    covered += interval.low <= kRate && kRate <= interval.high;
  }
  const double coverage = covered / double(kRepetitions);
  INFO("coverage " << coverage);
  CHECK(coverage >= 0.92);
  CHECK(coverage <= 0.99);  // an interval far too wide would cover nearly always
}

TEST_CASE("the t interval of five values matches its closed form") {
  // mean 5, deviations -3 -1 -1 0 5: sum of squares 36, sample std sqrt(36 / 4) = 3.
  const MeanInterval interval = mean_interval({2, 4, 4, 5, 10});
  const double half_width = 2.7764451051977987 * 3.0 / std::sqrt(5.0);
  CHECK(interval.defined);
  CHECK(interval.n == 5);
  CHECK(interval.n_eff == 5.0);
  CHECK(interval.mean == Approx(5.0).epsilon(1e-15));
  CHECK(interval.std == Approx(3.0).epsilon(1e-14));
  CHECK(interval.half_width == Approx(half_width).epsilon(1e-9));
  CHECK(interval.low == Approx(5.0 - half_width).epsilon(1e-9));
  CHECK(interval.high == Approx(5.0 + half_width).epsilon(1e-9));
  // 99%: t_{0.995, 4} = 4.604095.
  CHECK(mean_interval({2, 4, 4, 5, 10}, {}, 0.99).half_width ==
        Approx(4.604095 * 3.0 / std::sqrt(5.0)).epsilon(1e-6));
}

TEST_CASE("one member gives a mean without an interval") {
  const MeanInterval interval = mean_interval({7.5});
  CHECK_FALSE(interval.defined);
  CHECK(interval.mean == 7.5);
  CHECK(interval.low == 7.5);
  CHECK(interval.high == 7.5);
  CHECK(interval.half_width == 0.0);
  CHECK(interval.n == 1);
  // Two members, one of them weightless: still one effective member.
  CHECK_FALSE(mean_interval({7.5, 9.0}, {1.0, 0.0}).defined);
}

TEST_CASE("members that all share one value give that value exactly, with no spread") {
  // A seed-free (spectral) figure repeated over a set's seeds: the weighted sum rounds
  // away from it, which printed as "0.7787 ± 9.9e-17".
  for (const double value : {0.7786553746318818, 0.1, 1.0 / 3.0, 0.06836245230083392}) {
    for (const std::size_t n : {3u, 7u, 8u, 16u}) {
      const std::vector<double> values(n, value);
      const std::vector<double> weights(n, 0.3);
      const MeanInterval i = mean_interval(values, weights);
      INFO(value << " x " << n);
      CHECK(i.constant);
      CHECK(i.mean == value);
      CHECK(i.std == 0.0);
      CHECK(i.low == value);
      CHECK(i.high == value);
      CHECK(i.half_width == 0.0);
      CHECK(weighted_std(values, weights) == 0.0);
      const MeanInterval paired = paired_improvement_interval(values, std::vector<double>(n, 0.9));
      CHECK(paired.constant);
      CHECK(paired.half_width == 0.0);
    }
  }
  const MeanInterval varied = mean_interval({1.0, 1.0, 1.0 + 1e-15});
  CHECK_FALSE(varied.constant);
  CHECK(varied.std > 0.0);
}

TEST_CASE("a weighted mean interval uses n_eff and a fractional t") {
  // Values 1, 3 with weights 1, 3: mean 2.5, std sqrt(2), n_eff 1.6, t with 0.6 dof.
  const MeanInterval interval = mean_interval({1.0, 3.0}, {1.0, 3.0});
  CHECK(interval.defined);
  CHECK(interval.n_eff == Approx(1.6).epsilon(1e-15));
  CHECK(interval.mean == Approx(2.5).epsilon(1e-15));
  CHECK(interval.half_width ==
        Approx(student_t_quantile(0.975, 0.6) * std::sqrt(2.0) / std::sqrt(1.6)).epsilon(1e-12));
}

TEST_CASE("the paired improvement interval is the t interval of the per-member improvements") {
  const std::vector<double> reference = {0.75, 0.9, 0.62, 1.1, 0.8, 0.71};
  const std::vector<double> improvement_pct = {18.0, 22.5, 15.0, 27.0, 20.0, 19.5};
  std::vector<double> design(reference.size());
  for (std::size_t i = 0; i < design.size(); ++i)
    design[i] = reference[i] * (1.0 - improvement_pct[i] / 100.0);
  const MeanInterval paired = paired_improvement_interval(design, reference);
  const MeanInterval direct = mean_interval(improvement_pct);
  CHECK(paired.mean == Approx(direct.mean).epsilon(1e-12));
  CHECK(paired.std == Approx(direct.std).epsilon(1e-10));
  CHECK(paired.half_width == Approx(direct.half_width).epsilon(1e-10));
  CHECK(paired.low == Approx(direct.low).epsilon(1e-12));
  CHECK(paired.high == Approx(direct.high).epsilon(1e-12));
  // By hand: mean 122 / 6, sum of squared deviations 83.8333, sample std sqrt(83.8333 / 5).
  CHECK(paired.mean == Approx(122.0 / 6.0).epsilon(1e-12));
  CHECK(paired.std == Approx(std::sqrt((2564.5 - 122.0 * 122.0 / 6.0) / 5.0)).epsilon(1e-10));
  // Weighted pairs go through the same weighted interval.
  const std::vector<double> weights = {1, 2, 3, 1, 2, 3};
  CHECK(paired_improvement_interval(design, reference, weights).half_width ==
        Approx(mean_interval(improvement_pct, weights).half_width).epsilon(1e-10));
}

TEST_CASE("pairing removes the spread between members") {
  // Roads from very smooth to very rough; the design rides 20% better on every one.
  const std::vector<double> reference = {0.2, 0.45, 0.9, 1.6, 3.2, 6.0, 0.35, 2.4};
  std::vector<double> design(reference.size());
  for (std::size_t i = 0; i < design.size(); ++i) design[i] = 0.8 * reference[i];
  const MeanInterval paired = paired_improvement_interval(design, reference);
  CHECK(paired.mean == Approx(20.0).epsilon(1e-12));
  CHECK(paired.half_width < 1e-9);
  // Unpaired, each set's mean is so uncertain that their intervals overlap widely.
  const MeanInterval design_alone = mean_interval(design);
  const MeanInterval reference_alone = mean_interval(reference);
  CHECK(reference_alone.half_width > 0.5 * reference_alone.mean);
  CHECK(design_alone.high > reference_alone.low);
  // The paired difference sees the members' scale: -0.2 reference, a real spread.
  const MeanInterval difference = paired_difference_interval(design, reference);
  CHECK(difference.mean == Approx(-0.2 * reference_alone.mean).epsilon(1e-12));
  CHECK(difference.std == Approx(0.2 * reference_alone.std).epsilon(1e-12));
}

TEST_CASE("the paired difference interval is the t interval of the differences") {
  const std::vector<double> reference = {10.0, 20.0, 30.0, 40.0, 50.0};
  const std::vector<double> design = {12.0, 24.0, 34.0, 45.0, 60.0};  // differences 2 4 4 5 10
  const MeanInterval interval = paired_difference_interval(design, reference);
  CHECK(interval.mean == Approx(5.0).epsilon(1e-15));
  CHECK(interval.std == Approx(3.0).epsilon(1e-14));
  CHECK(interval.half_width == Approx(2.776445 * 3.0 / std::sqrt(5.0)).epsilon(1e-6));
}

TEST_CASE("t and normal quantiles match the printed tables") {
  CHECK(normal_quantile(0.975) == Approx(1.959964).margin(1e-6));
  CHECK(normal_quantile(0.025) == Approx(-1.959964).margin(1e-6));
  CHECK(normal_quantile(0.95) == Approx(1.644854).margin(1e-6));
  CHECK(normal_quantile(0.5) == Approx(0.0).margin(1e-15));
  CHECK(student_t_quantile(0.975, 4.0) == Approx(2.776445).margin(1e-6));
  CHECK(student_t_quantile(0.025, 4.0) == Approx(-2.776445).margin(1e-6));
  CHECK(student_t_quantile(0.975, 1.0) == Approx(12.7062).margin(1e-4));
  CHECK(student_t_quantile(0.995, 10.0) == Approx(3.169273).margin(1e-6));
  CHECK(student_t_quantile(0.975, 30.0) == Approx(2.042272).margin(1e-6));
  // Closed forms: Cauchy at 1 dof, (2p - 1) / sqrt(2 p (1 - p)) at 2 dof.
  CHECK(student_t_quantile(0.9, 1.0) == Approx(std::tan(std::numbers::pi * 0.4)).epsilon(1e-12));
  CHECK(student_t_quantile(0.975, 2.0) ==
        Approx(0.95 / std::sqrt(2.0 * 0.975 * 0.025)).epsilon(1e-12));
  CHECK(student_t_quantile(0.975, std::numeric_limits<double>::infinity()) ==
        normal_quantile(0.975));
}

TEST_CASE("fractional-dof t quantiles hold the right probability mass") {
  // The mass of the t density between 0 and t_p is p - 1/2, by quadrature of the density.
  for (const double nu : {0.6, 1.5, 3.7}) {
    const double t = student_t_quantile(0.975, nu);
    INFO("nu " << nu << " t " << t);
    CHECK(t_mass_from_zero(t, nu, 400000) == Approx(0.475).epsilon(1e-7));
  }
  // Between the integer neighbours.
  CHECK(student_t_quantile(0.975, 1.5) < student_t_quantile(0.975, 1.0));
  CHECK(student_t_quantile(0.975, 1.5) > student_t_quantile(0.975, 2.0));
}

TEST_CASE("the effective sample size is Kish's") {
  CHECK(effective_sample_size({}, 7) == 7.0);
  CHECK(effective_sample_size({1, 1, 1, 1}, 4) == 4.0);
  CHECK(effective_sample_size({4, 3, 2, 1}, 4) == Approx(100.0 / 30.0).epsilon(1e-15));
  CHECK(effective_sample_size({5, 0, 0}, 3) == 1.0);
  CHECK(effective_sample_size(std::vector<double>(16, 0.25), 16) == Approx(16.0).epsilon(1e-15));
}

TEST_CASE("describe and the names read as the reports print them") {
  CHECK(describe(spec_of(AggregateKind::mean)) == "mean");
  CHECK(describe(spec_of(AggregateKind::worst)) == "worst");
  CHECK(describe(spec_of(AggregateKind::quantile, 0.9)) == "quantile 0.9");
  CHECK(describe(spec_of(AggregateKind::cvar, 0.95)) == "CVaR 0.95");
  AggregateSpec spec = spec_of(AggregateKind::mean_plus_k_std);
  CHECK(describe(spec) == "mean + 1 std");
  spec.k = 1.5;
  CHECK(describe(spec) == "mean + 1.5 std");
  CHECK(describe(event(EventOp::greater, 0.0)) == "P(> 0)");
  CHECK(describe(event(EventOp::less_equal, 0.01)) == "P(<= 0.01)");
  for (const AggregateKind kind :
       {AggregateKind::mean, AggregateKind::worst, AggregateKind::quantile, AggregateKind::cvar,
        AggregateKind::mean_plus_k_std, AggregateKind::probability})
    CHECK(parse_aggregate_kind(aggregate_kind_name(kind)) == kind);
  CHECK(std::string(aggregate_kind_name(AggregateKind::mean_plus_k_std)) == "mean_plus_k_std");
  CHECK_FALSE(parse_aggregate_kind("median").has_value());
  CHECK(parse_event_op(">=") == EventOp::greater_equal);
  CHECK_FALSE(parse_event_op("=>").has_value());
}

TEST_CASE("bad input throws std::invalid_argument naming the problem") {
  const AggregateSpec mean = spec_of(AggregateKind::mean);
  CHECK_THROWS_WITH(aggregate(mean, {}), Contains("no values"));
  CHECK_THROWS_WITH(aggregate(mean, {1, 2, 3}, {1, 1}), Contains("2 weights for 3 values"));
  CHECK_THROWS_WITH(aggregate(mean, {1, 2}, {1, -0.5}), Contains("weight 1 = -0.5"));
  CHECK_THROWS_WITH(aggregate(mean, {1, 2}, {0, 0}), Contains("sum to 0"));
  CHECK_THROWS_WITH(aggregate(mean, {1, std::nan("")}), Contains("value 1 is NaN"));
  CHECK_THROWS_AS(aggregate(mean, {1, 2}, {1, std::nan("")}), std::invalid_argument);
  for (const AggregateKind kind : {AggregateKind::quantile, AggregateKind::cvar})
    for (const double q : {0.0, 1.0, -0.1, 1.5, std::nan("")}) {
      INFO(aggregate_kind_name(kind) << " q " << q);
      CHECK_THROWS_WITH(aggregate(spec_of(kind, q), {1, 2}), Contains("must be in (0, 1)"));
    }
  CHECK_THROWS_AS(weighted_std({}), std::invalid_argument);
  CHECK_THROWS_AS(effective_sample_size({1, 1}, 3), std::invalid_argument);
  CHECK_THROWS_WITH(mean_interval({1, 2}, {}, 1.0), Contains("confidence = 1"));
  CHECK_THROWS_WITH(paired_improvement_interval({1, 2}, {1, 0}), Contains("reference value 1 is 0"));
  CHECK_THROWS_WITH(paired_difference_interval({1, 2}, {1}), Contains("2 design values for 1"));
  CHECK_THROWS_WITH(wilson_interval(1.2, 10), Contains("p = 1.2"));
  CHECK_THROWS_WITH(wilson_interval(0.5, 0), Contains("n = 0"));
  CHECK_THROWS_WITH(student_t_quantile(0.975, 0.0), Contains("dof = 0"));
  CHECK_THROWS_WITH(student_t_quantile(1.0, 4.0), Contains("p = 1"));
  CHECK_THROWS_WITH(normal_quantile(0.0), Contains("p = 0"));
  CHECK_THROWS_AS(event_probability(event(EventOp::greater, 0.0), {}), std::invalid_argument);
}
