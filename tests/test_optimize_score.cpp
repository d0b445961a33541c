// The objective and constraints of a point from its metrics, by hand-computed cases:
// weights, reference normalisation, mean and worst aggregation, the three constraint
// operators, relative bounds, failed points, and the ranking of points.
#include <catch2/catch.hpp>

#include <cmath>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/score.hpp"

namespace {

using namespace hydroride::optimize;
using hydroride::RunStatus;

const std::vector<std::string> kMetrics = {"a", "b", "hits"};
const std::vector<std::string> kScenarios = {"s0", "s1"};

PointResult point(std::vector<std::vector<double>> metrics) {
  PointResult p;
  p.metrics = std::move(metrics);
  return p;
}

OptimizeSpec spec() {
  OptimizeSpec s;
  s.objective.terms = {{"a", 2.0, {0, 1}, Aggregate::mean}, {"b", 1.0, {0, 1}, Aggregate::worst}};
  s.constraints = {{"hits_eq", "hits", ConstraintOp::equal, 0.0, false, {0, 1}},
                   {"a_le", "a", ConstraintOp::less_equal, 0.5, false, {1}},
                   {"b_ge", "b", ConstraintOp::greater_equal, 4.0, false, {0, 1}},
                   {"b_rel", "b", ConstraintOp::less_equal, 1.2, true, {0}}};
  return s;
}

// Reference: a = 1 and 2, b = 4 and 8 on s0 and s1; no hits.
const PointResult kReference = point({{1.0, 4.0, 0.0}, {2.0, 8.0, 0.0}});

}  // namespace

TEST_CASE("the objective is the weighted, reference-normalised, aggregated metrics") {
  const Scorer scorer(spec(), kMetrics, kScenarios, kReference);
  CHECK(scorer.reference_objective() == 3.0);
  CHECK(scorer.failure_objective() == 30.0);
  const Score ref = scorer.score(kReference);
  CHECK(ref.objective == Approx(3.0));
  // a: (0.5/1 + 1/2) / 2 = 0.5, weight 2; b: worst of 2/4 and 6/8 = 0.75.
  const Score s = scorer.score(point({{0.5, 2.0, 0.0}, {1.0, 6.0, 0.0}}));
  CHECK(s.ran);
  CHECK(s.objective == Approx(2.0 * 0.5 + 0.75));
  CHECK(scorer.term_value(0, point({{0.5, 2.0, 0.0}, {1.0, 6.0, 0.0}})) == Approx(0.5));
}

TEST_CASE("constraint values are normalised, worst over their scenarios, and <= 0 holds") {
  const Scorer scorer(spec(), kMetrics, kScenarios, kReference);
  const Score s = scorer.score(point({{0.5, 3.0, 0.0}, {0.4, 6.0, 2.0}}));
  REQUIRE(s.constraints.size() == 4);
  CHECK(s.constraints[0] == Approx(2.0));          // |2 - 0| / 1, the worse scenario
  CHECK(s.constraints[1] == Approx((0.4 - 0.5) / 0.5));  // s1 only
  CHECK(s.constraints[2] == Approx((4.0 - 3.0) / 4.0));  // s0 is the worse
  CHECK(s.constraints[3] == Approx((3.0 / 4.0 - 1.2) / 1.2));  // relative to the reference
  CHECK_FALSE(s.feasible);
  CHECK(s.violation == Approx(2.0 + 0.25));
  const Score ok = scorer.score(point({{0.5, 4.0, 0.0}, {0.4, 6.0, 0.0}}));
  CHECK(ok.feasible);
  CHECK(ok.violation == 0.0);
}

TEST_CASE("a point that did not run is infeasible with the failure objective") {
  const Scorer scorer(spec(), kMetrics, kScenarios, kReference);
  PointResult failed = point({{NAN, NAN, NAN}, {NAN, NAN, NAN}});
  failed.status = RunStatus::diverged;
  failed.reason = "scenario s1: diverged";
  const Score s = scorer.score(failed);
  CHECK_FALSE(s.ran);
  CHECK_FALSE(s.feasible);
  CHECK(s.objective == 30.0);
  CHECK(s.constraints == std::vector<double>(4, 1.0));
  // A NaN metric in a run said to be ok is treated the same, never passed on.
  const Score nan = scorer.score(point({{NAN, 4.0, 0.0}, {1.0, 6.0, 0.0}}));
  CHECK_FALSE(nan.ran);
  CHECK(std::isfinite(nan.objective));
}

TEST_CASE("a zero the objective would divide by is an error naming the metric and scenario") {
  OptimizeSpec s = spec();
  s.objective.terms.push_back({"hits", 1.0, {1}, Aggregate::mean});
  REQUIRE_THROWS_AS(Scorer(s, kMetrics, kScenarios, kReference), hydroride::InputError);
  REQUIRE_THROWS_WITH(Scorer(s, kMetrics, kScenarios, kReference),
                      Catch::Contains("hits = 0 on scenario s1"));
  PointResult failed = kReference;
  failed.status = RunStatus::infeasible;
  failed.reason = "strut rear, load case empty: static stroke below 0";
  REQUIRE_THROWS_WITH(Scorer(spec(), kMetrics, kScenarios, failed), Catch::Contains("static stroke below 0"));
}

TEST_CASE("feasible beats infeasible, then the objective, then the violation") {
  Score feasible_high{2.0, {}, true, true, 0.0};
  Score feasible_low{1.0, {}, true, true, 0.0};
  Score infeasible_low{0.1, {}, true, false, 0.5};
  Score infeasible_less{0.9, {}, true, false, 0.1};
  Score failed{30.0, {}, false, false, 0.0};
  CHECK(better(feasible_low, feasible_high));
  CHECK_FALSE(better(feasible_high, feasible_low));
  CHECK(better(feasible_high, infeasible_low));
  CHECK(better(infeasible_less, infeasible_low));
  CHECK(better(infeasible_low, failed));
  CHECK_FALSE(better(feasible_low, feasible_low));
}

TEST_CASE("set aggregates: a term's quantile and CVaR, weighted, and a constraint's probability of an event") {
  // Four roads; the design's ratios to the reference on them are 0.5, 0.6, 0.9 and 0.8.
  OptimizeSpec s;
  s.scenario_weights = {1.0, 1.0, 1.0, 1.0};
  hydroride::studies::AggregateSpec cvar{Aggregate::cvar};
  cvar.q = 0.5;  // the mean of the worst half: (0.9 + 0.8) / 2
  hydroride::studies::AggregateSpec quantile{Aggregate::quantile};
  quantile.q = 0.75;  // the 3rd smallest of 4: 0.8
  s.objective.terms = {{"a", 1.0, {0, 1, 2, 3}, cvar}, {"a", 2.0, {0, 1, 2, 3}, quantile}};
  hydroride::studies::AggregateSpec probability{Aggregate::probability};
  probability.event_op = hydroride::studies::EventOp::greater;
  probability.event_threshold = 0.0;
  // P(hits > 0) <= 0.25: two of four roads hit, 0.5, normalised (0.5 - 0.25) / 0.25.
  s.constraints = {{"hits_p", "hits", ConstraintOp::less_equal, 0.25, false, {0, 1, 2, 3}, probability}};
  const std::vector<std::string> scenarios = {"r0", "r1", "r2", "r3"};
  const PointResult reference = point({{1.0, 1.0, 0.0}, {2.0, 1.0, 0.0}, {1.0, 1.0, 0.0}, {4.0, 1.0, 0.0}});
  const PointResult design = point({{0.5, 1.0, 0.0}, {1.2, 1.0, 3.0}, {0.9, 1.0, 1.0}, {3.2, 1.0, 0.0}});
  const Scorer scorer(s, kMetrics, scenarios, reference);
  CHECK(scorer.reference_objective() == 3.0);
  CHECK(scorer.term_value(0, design) == Approx(0.85));
  CHECK(scorer.term_value(1, design) == Approx(0.8));
  const Score score = scorer.score(design);
  CHECK(score.objective == Approx(0.85 + 2.0 * 0.8));
  REQUIRE(score.constraints.size() == 1);
  CHECK(score.constraints[0] == Approx(1.0));
  CHECK_FALSE(score.feasible);
  // Weights: road r1 (a hit, ratio 0.6) counts three times; P(hits > 0) = 4/6.
  s.scenario_weights = {1.0, 3.0, 1.0, 1.0};
  const Scorer weighted(s, kMetrics, scenarios, reference);
  CHECK(weighted.score(design).constraints[0] == Approx((4.0 / 6.0 - 0.25) / 0.25));
  // The worst half by weight is r2 (0.9, weight 1), r3 (0.8, weight 1) and one of r1's
  // three (0.6): (0.9 + 0.8 + 0.6) / 3.
  CHECK(weighted.term_value(0, design) == Approx(2.3 / 3.0));
}
