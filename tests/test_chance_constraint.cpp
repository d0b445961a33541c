// The chance aggregate (docs/model.md 16, chance constraints): the Clopper-Pearson bound against the
// binomial case worked by hand, the order statistic it picks, the normal tolerance factor
// against the printed tables, and the study keys that state a chance constraint.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/studies/set_statistics.hpp"
#include "hydroride/studies/study.hpp"
#include "cli_fixtures.hpp"
#include "study_parts.hpp"

using Catch::Contains;
using hydroride::InputError;
using namespace hydroride::studies;

namespace {

AggregateSpec chance(double coverage, double confidence, ChanceBound bound) {
  AggregateSpec spec;
  spec.kind = AggregateKind::chance;
  spec.coverage = coverage;
  spec.confidence = confidence;
  spec.bound = bound;
  return spec;
}

// The binomial tail P(X >= k) of n trials at p, summed term by term.
double binomial_tail(int k, int n, double p) {
  double sum = 0.0;
  for (int j = k; j <= n; ++j) {
    double choose = 1.0;
    for (int i = 0; i < j; ++i) choose = choose * (n - i) / (i + 1);
    sum += choose * std::pow(p, j) * std::pow(1.0 - p, n - j);
  }
  return sum;
}

}  // namespace

TEST_CASE("the Clopper-Pearson lower bound solves the binomial tail worked by hand") {
  // 10 of 10 roads keep the bound: P(X >= 10) = p^10 = 0.1 gives p = 0.1^(1/10).
  CHECK(clopper_pearson_lower(10, 10, 0.9) == Approx(std::pow(0.1, 0.1)).epsilon(1e-12));
  CHECK(clopper_pearson_lower(10, 10, 0.9) == Approx(0.7943282347).epsilon(1e-9));
  // 9 of 10: p^10 + 10 p^9 (1 - p) = 0.1, solved by bisection on paper: p = 0.66315.
  const double p9 = clopper_pearson_lower(9, 10, 0.9);
  CHECK(p9 == Approx(0.6631522767).epsilon(1e-9));
  CHECK(binomial_tail(9, 10, p9) == Approx(0.1).epsilon(1e-10));
  CHECK(clopper_pearson_lower(8, 10, 0.9) == Approx(0.5503961113).epsilon(1e-9));
  CHECK(clopper_pearson_lower(0, 10, 0.9) == 0.0);
  // The roads it takes to show 95% with 90% confidence: 0.95^44 = 0.105 > 0.1 >= 0.95^45.
  CHECK(chance_members_needed(0.95, 0.9) == 45);
  CHECK(chance_members_needed(0.9, 0.9) == 22);
}

TEST_CASE("the Clopper-Pearson chance limit is the order statistic the bound allows") {
  const std::vector<double> values = {7, 3, 10, 1, 9, 5, 2, 8, 6, 4};
  // 10 of 10 show 0.794, 9 of 10 0.663, 8 of 10 0.550 (the case above).
  CHECK(aggregate(chance(0.75, 0.9, ChanceBound::clopper_pearson), values) == 10.0);
  CHECK(aggregate(chance(0.6, 0.9, ChanceBound::clopper_pearson), values) == 9.0);
  CHECK(aggregate(chance(0.5, 0.9, ChanceBound::clopper_pearson), values) == 8.0);
  CHECK(std::isinf(aggregate(chance(0.8, 0.9, ChanceBound::clopper_pearson), values)));
  // Integer weights count as repeated roads: 1 1 2 2 ... 10 10 has 20 members.
  const std::vector<double> weights(values.size(), 2.0);
  CHECK(aggregate(chance(0.75, 0.9, ChanceBound::clopper_pearson), values, weights) ==
        aggregate(chance(0.75, 0.9, ChanceBound::clopper_pearson), values));
}

TEST_CASE("the normal tolerance factor matches the printed tables") {
  // One-sided factors for 95% coverage with 95% confidence (Natrella, table A-7).
  CHECK(normal_tolerance_factor(10, 0.95, 0.95) == Approx(2.911).margin(1e-3));
  CHECK(normal_tolerance_factor(20, 0.95, 0.95) == Approx(2.396).margin(1e-3));
  // Many members: the coverage quantile itself, 1.6449.
  CHECK(normal_tolerance_factor(1e6, 0.95, 0.9) == Approx(1.6449).margin(3e-3));
  // The chance aggregate is mean + k std with the n - 1 std: 1..10 has mean 5.5, std 3.0277.
  const std::vector<double> values = {7, 3, 10, 1, 9, 5, 2, 8, 6, 4};
  const double k = normal_tolerance_factor(10, 0.95, 0.95);
  CHECK(aggregate(chance(0.95, 0.95, ChanceBound::normal), values) ==
        Approx(5.5 + k * std::sqrt(55.0 / 6.0)).epsilon(1e-12));
  CHECK(aggregate(chance(0.95, 0.95, ChanceBound::normal), {3, 3, 3}) == 3.0);
  // The lower tail: mean - k std, and the order statistic from the bottom.
  AggregateSpec lower = chance(0.95, 0.95, ChanceBound::normal);
  lower.lower_tail = true;
  CHECK(aggregate(lower, values) == Approx(5.5 - k * std::sqrt(55.0 / 6.0)).epsilon(1e-12));
  lower = chance(0.6, 0.9, ChanceBound::clopper_pearson);
  lower.lower_tail = true;
  CHECK(aggregate(lower, values) == 2.0);
  CHECK(describe(chance(0.95, 0.9, ChanceBound::normal)) == "chance 0.95 at 0.9 (normal)");
}

namespace {

const std::string kStudy =
    fixtures::study_of_controllers({"passive", "compensated_skyhook"}) +
    fixtures::class_c_road("short_c", 50, 2.0, 0.5) +
    fixtures::class_c_road("short_c_empty", 50, 2.0, 0.5, "load_case = \"empty\"\n") +
    R"([design.c_sky]
key = "controller.compensated_skyhook.c_sky_front_Nspm"
lower = 1.0e5
upper = 3.0e6
[objective]
terms = [{ metric = "rms_heave_acc_mps2" }]
[[constraint]]
metric = "rms_dyn_tyre_load_ratio"
op = "<="
value = 1.1
relative = true
aggregate = "chance"
coverage = 0.9
confidence = 0.8
[optimize]
controller = "compensated_skyhook"
algorithms = ["GN_DIRECT_L"]
max_evaluations = 10
)";

hydroride::optimize::OptimizeSpec read(const std::string& text) {
  StudyDocument layered = StudyDocument::from_string(text, "study.toml");
  layered.merge_under(StudyDocument::embedded_reference_truck());
  return hydroride::optimize::read_optimize_spec(layered, load_study(layered));
}

std::string with(const std::string& replace, const std::string& by) { return fixtures::replaced(kStudy, replace, by); }

}  // namespace

TEST_CASE("a chance constraint reads from its keys, and bad ones name the key") {
  const auto spec = read(kStudy);
  REQUIRE(spec.constraints.size() == 1);
  const auto& a = spec.constraints[0].aggregate;
  CHECK(a.kind == AggregateKind::chance);
  CHECK(a.coverage == 0.9);
  CHECK(a.confidence == 0.8);
  CHECK(a.bound == ChanceBound::normal);
  CHECK_FALSE(a.lower_tail);
  CHECK(read(with("op = \"<=\"", "op = \">=\"")).constraints[0].aggregate.lower_tail);
  const std::pair<std::string, std::string> cases[] = {
      {with("op = \"<=\"", "op = \"==\""), "constraint[0].op = \"==\": a chance constraint bounds the share"},
      {with("coverage = 0.9", "coverage = 1.0"), "constraint[0].coverage = 1: a share of roads must lie in (0, 1)"},
      {with("confidence = 0.8", "confidence = 0.8\nbound = \"wilson\""),
       "constraint[0].bound = \"wilson\": expected normal or clopper_pearson"},
      {with("confidence = 0.8", "confidence = 0.8\nbound = \"clopper_pearson\""),
       "2 scenarios cannot show a coverage of 0.9 with confidence 0.8 by Clopper-Pearson (it takes 16"},
      {with("aggregate = \"chance\"\n", ""), "constraint[0].coverage = 0.9: only a chance aggregate takes a coverage"},
      {with("terms = [{ metric = \"rms_heave_acc_mps2\" }]",
            "terms = [{ metric = \"rms_heave_acc_mps2\", aggregate = \"chance\" }]"),
       "a chance bounds a constraint"},
  };
  for (const auto& [text, expected] : cases) {
    INFO(expected);
    REQUIRE_THROWS_AS(read(text), InputError);
    REQUIRE_THROWS_WITH(read(text), Contains(expected));
  }
}
