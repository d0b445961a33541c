// Sobol indices and Morris screening against functions whose indices are known exactly:
// Ishigami (a = 7, b = 0.1 on [-pi, pi]^3), Sobol's G-function, and a function with a
// known ordering of elementary effects. The model is called through the batch evaluator,
// once per design.
#include <catch2/catch.hpp>
#include <cmath>

#include "hydroride/optimize/uq/batch_function.hpp"
#include "hydroride/optimize/uq/morris.hpp"
#include "hydroride/optimize/uq/sobol_analysis.hpp"

using namespace hydroride::optimize::uq;

namespace {

// "x1", "x2", ... (built by append: GCC 12 warns falsely on "x" + std::to_string(i)).
std::string input_name(int i) {
  std::string name = "x";
  name += std::to_string(i + 1);
  return name;
}

OT::Distribution independent(const OT::Distribution& marginal, int dimension) {
  OT::Collection<OT::Distribution> marginals(dimension, marginal);
  OT::ComposedDistribution joint(marginals);
  OT::Description names(dimension);
  for (int i = 0; i < dimension; ++i) names[i] = input_name(i);
  joint.setDescription(names);
  return joint;
}

// A model of one output from a per-row formula, counting its batch calls.
template <typename Formula>
OT::Function model_of(int dimension, Formula formula, int& batch_calls) {
  std::vector<std::string> inputs;
  for (int i = 0; i < dimension; ++i) inputs.push_back(input_name(i));
  return batch_function(
      [formula, &batch_calls](const OT::Sample& x) {
        ++batch_calls;
        OT::Sample y(x.getSize(), 1);
        for (OT::UnsignedInteger i = 0; i < x.getSize(); ++i) y(i, 0) = formula(x[i]);
        return y;
      },
      inputs, {"y"});
}

void require_inside(const IndexEstimate& estimate, double truth, double max_width) {
  INFO("estimate " << estimate.value << " in [" << estimate.low << ", " << estimate.high << "], truth " << truth);
  CHECK(estimate.low <= truth);
  CHECK(truth <= estimate.high);
  CHECK(estimate.high - estimate.low < max_width);  // narrow enough to miss a factor sqrt(2)
}

}  // namespace

TEST_CASE("Sobol indices of the Ishigami function lie within their bootstrap intervals", "[uq]") {
  const double a = 7.0, b = 0.1, pi = std::acos(-1.0);
  // Exact: V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2, V1 = (1 + b pi^4/5)^2 / 2, V2 = a^2/8,
  // V13 = b^2 pi^8 (1/18 - 1/50).
  const double v1 = 0.5 * std::pow(1.0 + b * std::pow(pi, 4) / 5.0, 2), v2 = a * a / 8.0;
  const double v13 = b * b * std::pow(pi, 8) * (1.0 / 18.0 - 1.0 / 50.0);
  const double v = v1 + v2 + v13;
  REQUIRE(v1 / v == Approx(0.314).margin(5e-4));  // the values
  REQUIRE((v1 + v13) / v == Approx(0.558).margin(5e-4));
  REQUIRE(v13 / v == Approx(0.244).margin(5e-4));
  const double first[] = {v1 / v, v2 / v, 0.0}, total[] = {(v1 + v13) / v, v2 / v, v13 / v};

  int calls = 0;
  const OT::Function ishigami = model_of(
      3, [&](const OT::Point& x) { return std::sin(x[0]) + a * std::pow(std::sin(x[1]), 2) + b * std::pow(x[2], 4) * std::sin(x[0]); },
      calls);
  for (const SobolEstimator estimator : {SobolEstimator::saltelli, SobolEstimator::jansen, SobolEstimator::martinez}) {
    SobolSettings settings;
    settings.base_samples = 10000;
    settings.bootstrap = 100;
    settings.estimator = estimator;
    settings.seed = 7;
    calls = 0;
    const SobolResult result =
        sobol_analysis(independent(OT::Uniform(-pi, pi), 3), ishigami, settings);
    INFO(sobol_estimator_name(estimator));
    CHECK(calls == 1);  // the whole design in one batch
    CHECK(result.evaluations == 10000 * 5);
    for (int i = 0; i < 3; ++i) {
      require_inside(result.outputs[0].first[i], first[i], 0.1);
      require_inside(result.outputs[0].total[i], total[i], 0.1);
    }
  }
}

TEST_CASE("Sobol indices of the G-function lie within their intervals, and convergence needs the sample", "[uq]") {
  const std::vector<double> a = {0.0, 1.0, 4.5, 9.0, 99.0, 99.0};
  const int d = static_cast<int>(a.size());
  std::vector<double> partial(d);
  double product = 1.0;
  for (int i = 0; i < d; ++i) {
    partial[i] = 1.0 / (3.0 * (1.0 + a[i]) * (1.0 + a[i]));
    product *= 1.0 + partial[i];
  }
  const double v = product - 1.0;
  int calls = 0;
  const OT::Function g = model_of(
      d,
      [&](const OT::Point& x) {
        double y = 1.0;
        for (int i = 0; i < d; ++i) y *= (std::abs(4.0 * x[i] - 2.0) + a[i]) / (1.0 + a[i]);
        return y;
      },
      calls);
  SobolSettings settings;
  settings.base_samples = 20000;
  settings.bootstrap = 100;
  settings.estimator = SobolEstimator::martinez;
  settings.seed = 3;
  const SobolResult result = sobol_analysis(independent(OT::Uniform(0.0, 1.0), d), g, settings);
  for (int i = 0; i < d; ++i) {
    require_inside(result.outputs[0].first[i], partial[i] / v, 0.1);
    require_inside(result.outputs[0].total[i], partial[i] * product / (1.0 + partial[i]) / v, 0.1);
  }
  CHECK(result.outputs[0].converged);

  // At N = 16 the intervals are as wide as the indices: the check says so.
  settings.base_samples = 16;
  const SobolResult small = sobol_analysis(independent(OT::Uniform(0.0, 1.0), d), g, settings);
  CHECK_FALSE(small.outputs[0].converged);
}

TEST_CASE("Sobol indices are the same for a seed, and the estimator refuses a tiny sample", "[uq]") {
  int calls = 0;
  const OT::Function f = model_of(2, [](const OT::Point& x) { return x[0] + 2.0 * x[1] * x[1]; }, calls);
  SobolSettings settings;
  settings.base_samples = 200;
  settings.bootstrap = 50;
  const auto one = sobol_analysis(independent(OT::Uniform(0.0, 1.0), 2), f, settings);
  const auto two = sobol_analysis(independent(OT::Uniform(0.0, 1.0), 2), f, settings);
  for (int i = 0; i < 2; ++i) {
    CHECK(one.outputs[0].first[i].value == two.outputs[0].first[i].value);
    CHECK(one.outputs[0].total[i].low == two.outputs[0].total[i].low);
  }
  settings.base_samples = kMinSobolSamples - 1;
  CHECK_THROWS_WITH(sobol_analysis(independent(OT::Uniform(0.0, 1.0), 2), f, settings),
                    Catch::Contains("at least 16 base samples"));
}

TEST_CASE("Morris ranks inputs by a known ordering of their effects", "[uq]") {
  // y = 8 x1 + 4 x2^2 + 2 x3 + 0.5 x4 + 0 x5 on [0, 1]^5: the linear effects are exactly
  // their coefficients (sigma 0), x2's lie between 8/3 and 16/3 with 4 levels (sigma > 0).
  int calls = 0;
  const OT::Function f = model_of(
      5, [](const OT::Point& x) { return 8.0 * x[0] + 4.0 * x[1] * x[1] + 2.0 * x[2] + 0.5 * x[3]; }, calls);
  MorrisSettings settings;
  settings.trajectories = 30;
  settings.levels = 4;
  settings.seed = 11;
  const MorrisResult result = morris_analysis(independent(OT::Uniform(0.0, 1.0), 5), f, settings);
  CHECK(calls == 1);
  CHECK(result.evaluations == 30 * 6);
  const auto& e = result.outputs[0].effects;
  CHECK(e[0].mu_star == Approx(8.0).epsilon(1e-12));
  CHECK(e[2].mu_star == Approx(2.0).epsilon(1e-12));
  CHECK(e[3].mu_star == Approx(0.5).epsilon(1e-12));
  CHECK(e[4].mu_star == 0.0);
  CHECK(e[0].sigma == Approx(0.0).margin(1e-9));
  CHECK(e[1].sigma > 0.5);
  CHECK(e[1].mu_star > 8.0 / 3.0 - 1e-12);
  CHECK(e[1].mu_star < 16.0 / 3.0 + 1e-12);
  // The ranking by mu*: x1, x2, x3, x4, x5.
  for (int i = 0; i + 1 < 5; ++i) CHECK(e[i].mu_star > e[i + 1].mu_star);
}

TEST_CASE("Morris maps an unbounded input through its quantiles, not to infinity", "[uq]") {
  // y = x with x ~ Normal(0, 1): EE = (q(0.005 + 0.99 u') - q(0.005 + 0.99 u)) / (u' - u),
  // finite; with 2 levels the one step spans the central 99%.
  int calls = 0;
  const OT::Function f = model_of(1, [](const OT::Point& x) { return x[0]; }, calls);
  MorrisSettings settings;
  settings.trajectories = 4;
  settings.levels = 2;
  OT::Distribution normal = OT::Normal(0.0, 1.0);
  normal.setDescription(OT::Description(1, "x1"));
  const MorrisResult result = morris_analysis(normal, f, settings);
  CHECK(result.outputs[0].effects[0].mu_star == Approx(2.0 * 2.5758293035489).epsilon(1e-9));
}
