// The NSGA-II peer on ZDT1, whose true front f2 = 1 - sqrt(f1) has a hypervolume known
// in closed form: it gets close, repeats for a seed, and hands every population to the
// caller as one batch. Kept near a second in Release; CI also runs it under ASan.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "hydroride/optimize/pareto/hypervolume.hpp"
#include "hydroride/optimize/pareto/nsga2_peer.hpp"

namespace {

using namespace hydroride::optimize;
using Points = std::vector<std::vector<double>>;

// ZDT1 (Zitzler, Deb, Thiele 2000): f1 = x1, g = 1 + 9 mean(x2..xn), f2 = g (1 - sqrt(f1/g)).
std::vector<double> zdt1(const std::vector<double>& x) {
  double sum = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) sum += x[i];
  const double g = 1.0 + 9.0 * sum / static_cast<double>(x.size() - 1);
  return {x[0], g * (1.0 - std::sqrt(x[0] / g))};
}

struct Zdt1Batches {
  std::vector<std::size_t> batch_sizes;
  Points operator()(const Points& batch) {
    batch_sizes.push_back(batch.size());
    Points f;
    for (const auto& x : batch) f.push_back(zdt1(x));
    return f;
  }
};

Nsga2Settings zdt1_settings(std::uint32_t seed) {
  Nsga2Settings s;
  s.population = 100;
  s.generations = 250;
  s.seed = seed;
  return s;
}

// ZDT1's true front dominates the strip (1.1 - (1 - sqrt f1)) over [0, 1] and 1.1 over
// [1, 1.1] within r = (1.1, 1.1): 2/3 + 0.1 + 0.11.
constexpr double kTrueHypervolume = 2.0 / 3.0 + 0.21;

}  // namespace

TEST_CASE("without pagmo2 the peer says so") {
  if (nsga2_available()) return;
  REQUIRE_THROWS_WITH(run_nsga2(Nsga2Settings{}, 3, 2, [](const Points& p) { return p; }),
                      Catch::Contains("has no pagmo2"));
}

TEST_CASE("NSGA-II approaches ZDT1's true front, in population-sized batches") {
  if (!nsga2_available()) return;
  const int dimension = 30;
  Zdt1Batches zdt;
  const Nsga2Result result = run_nsga2(zdt1_settings(3), dimension, 2, std::ref(zdt));

  // One batch per population: the initial one and one of offspring per generation.
  REQUIRE(zdt.batch_sizes.size() == 251);
  for (const std::size_t n : zdt.batch_sizes) CHECK(n == 100);
  REQUIRE(result.evaluations.size() == 100u * 251u);
  for (std::size_t k = 0; k < result.evaluations.size(); ++k) {
    const auto& e = result.evaluations[k];
    if (e.generation != static_cast<int>(k / 100)) FAIL("evaluation " << k << " has generation " << e.generation);
    if (e.unit.size() != 30u || e.objectives != zdt1(e.unit)) FAIL("evaluation " << k << " is not ZDT1's");
    for (const double u : e.unit) {
      if (u < 0.0 || u > 1.0) FAIL("evaluation " << k << " leaves the unit cube");
    }
  }
  REQUIRE(result.final_unit.size() == 100u);
  REQUIRE(result.final_objectives.size() == 100u);
  for (std::size_t k = 0; k < 100; ++k) CHECK(result.final_objectives[k] == zdt1(result.final_unit[k]));

  Points all;
  for (const auto& e : result.evaluations) all.push_back(e.objectives);
  const double hv_final = hypervolume(result.final_objectives, {1.1, 1.1});
  const double hv_all = hypervolume(all, {1.1, 1.1});
  const double hv_initial = hypervolume(Points(all.begin(), all.begin() + 100), {1.1, 1.1});
  INFO("hypervolume: initial " << hv_initial << ", final population " << hv_final << ", every evaluation "
                               << hv_all << ", true front " << kTrueHypervolume);
  // A hundred points on the true front, evenly spaced in f1, reach 0.8714 (a left Riemann
  // sum, 0.005 short of the continuous front); NSGA-II's spread is not that even.
  CHECK(hv_final < kTrueHypervolume);
  CHECK(hv_final > kTrueHypervolume - 0.015);  // seeds 1, 3, 7, 2024 reach 0.869-0.870
  CHECK(hv_all >= hv_final);
  CHECK(hv_initial < kTrueHypervolume - 0.3);  // far from the front at the start
  // The final population lies near the true front: g - 1 is small for every member.
  for (const auto& x : result.final_unit) {
    double sum = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i) sum += x[i];
    CHECK(9.0 * sum / 29.0 < 0.05);
  }
}

TEST_CASE("NSGA-II repeats exactly for a seed and differs for another") {
  if (!nsga2_available()) return;
  Nsga2Settings s = zdt1_settings(11);
  s.population = 40;
  s.generations = 30;
  Zdt1Batches a, b, c;
  const auto first = run_nsga2(s, 10, 2, std::ref(a));
  const auto second = run_nsga2(s, 10, 2, std::ref(b));
  s.seed = 12;
  const auto other = run_nsga2(s, 10, 2, std::ref(c));
  REQUIRE(first.evaluations.size() == second.evaluations.size());
  bool same = true;
  for (std::size_t k = 0; k < first.evaluations.size(); ++k) {
    same = same && first.evaluations[k].unit == second.evaluations[k].unit &&
           first.evaluations[k].objectives == second.evaluations[k].objectives;
  }
  CHECK(same);
  CHECK(first.final_unit == second.final_unit);
  CHECK(first.evaluations.front().unit != other.evaluations.front().unit);
  CHECK(first.final_unit != other.final_unit);
}

TEST_CASE("initial points open the initial population, and zero generations evaluate only it") {
  if (!nsga2_available()) return;
  Nsga2Settings s;
  s.population = 8;
  s.generations = 0;
  s.initial_points = {{0.0, 0.0, 0.0}, {1.0, 0.5, 0.25}};
  Zdt1Batches zdt;
  const auto result = run_nsga2(s, 3, 2, std::ref(zdt));
  REQUIRE(zdt.batch_sizes == std::vector<std::size_t>{8});
  REQUIRE(result.evaluations.size() == 8u);
  CHECK(result.evaluations[0].unit == s.initial_points[0]);
  CHECK(result.evaluations[1].unit == s.initial_points[1]);
  CHECK(result.final_unit.size() == 8u);
}

TEST_CASE("NSGA-II checks its settings and the evaluator's answers") {
  if (!nsga2_available()) return;
  const auto zdt = [](const Points& batch) {
    Points f;
    for (const auto& x : batch) f.push_back(zdt1(x));
    return f;
  };
  Nsga2Settings s;
  s.generations = 2;
  for (int bad : {6, 10, 4, 0, -8}) {
    s.population = bad;
    REQUIRE_THROWS_WITH(run_nsga2(s, 3, 2, zdt), Catch::Contains("population = " + std::to_string(bad)) &&
                                                     Catch::Contains("multiple of 4"));
  }
  s.population = 12;
  REQUIRE_NOTHROW(run_nsga2(s, 3, 2, zdt));
  REQUIRE_THROWS_WITH(run_nsga2(s, 3, 1, zdt), Catch::Contains("objectives = 1"));
  REQUIRE_THROWS_WITH(run_nsga2(s, 0, 2, zdt), Catch::Contains("dimension = 0"));
  Nsga2Settings bad_cross = s;
  bad_cross.crossover_probability = 1.0;
  REQUIRE_THROWS_WITH(run_nsga2(bad_cross, 3, 2, zdt), Catch::Contains("crossover_probability"));
  Nsga2Settings bad_start = s;
  bad_start.initial_points = {{0.5, 1.5, 0.5}};
  REQUIRE_THROWS_WITH(run_nsga2(bad_start, 3, 2, zdt), Catch::Contains("initial_points[0]"));

  REQUIRE_THROWS_WITH(run_nsga2(s, 3, 2, [](const Points& b) { return Points(b.size() - 1, {0.0, 0.0}); }),
                      Catch::Contains("returned 11 objective vectors for 12 points"));
  REQUIRE_THROWS_WITH(run_nsga2(s, 3, 2,
                                [](const Points& b) {
                                  return Points(b.size(), {0.0, std::numeric_limits<double>::quiet_NaN()});
                                }),
                      Catch::Contains("non-finite") && Catch::Contains("penalty"));
  // What the evaluator throws comes out unchanged, from the initial batch or a later one.
  int calls = 0;
  REQUIRE_THROWS_WITH(run_nsga2(s, 3, 2,
                                [&](const Points& b) {
                                  if (++calls == 2) throw std::runtime_error("the simulator broke");
                                  return zdt(b);
                                }),
                      "the simulator broke");
}
