// The Pareto method on closed-form problems with known fronts: ZDT1 (convex front
// f2 = 1 - sqrt(f1)) and a convex quadratic pair (front sqrt(f1) + sqrt(f2) = 1), both
// with a hypervolume known exactly; a constraint that cuts the front; the archive holds
// only feasible, non-dominated points; the result does not depend on how the source is
// called beyond its answers.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "hydroride/optimize/pareto/hypervolume.hpp"
#include "hydroride/optimize/pareto/pareto_archive.hpp"
#include "hydroride/optimize/pareto/pareto_method.hpp"

namespace {

using namespace hydroride::optimize;

// ZDT1 on n variables: f1 = x1, g = 1 + 9 mean(x2..xn), f2 = g (1 - sqrt(f1 / g)).
// Optionally the constraint f1 >= min_f1, written g = min_f1 - f1 <= 0.
class Zdt1 final : public BatchObjectiveSource {
 public:
  explicit Zdt1(double min_f1 = -1.0) : min_f1_(min_f1) {}
  std::vector<MultiScore> evaluate(const std::vector<PointRequest>& batch) override {
    ++batches;
    std::vector<MultiScore> out;
    for (const auto& q : batch) {
      const auto& x = q.unit;
      double sum = 0.0;
      for (std::size_t i = 1; i < x.size(); ++i) sum += x[i];
      const double g = 1.0 + 9.0 * sum / static_cast<double>(x.size() - 1);
      MultiScore s;
      s.ran = true;
      s.objectives = {x[0], g * (1.0 - std::sqrt(x[0] / g))};
      if (min_f1_ >= 0.0) s.constraints = {min_f1_ - x[0]};
      s.feasible = s.constraints.empty() || s.constraints[0] <= 0.0;
      out.push_back(s);
    }
    return out;
  }
  int batches = 0;

 private:
  double min_f1_;
};

// |x - a|^2 and |x - b|^2 with |a - b| = 1: the front is the segment from a to b.
class QuadraticPair final : public BatchObjectiveSource {
 public:
  std::vector<MultiScore> evaluate(const std::vector<PointRequest>& batch) override {
    std::vector<MultiScore> out;
    for (const auto& q : batch) {
      double f1 = 0.0, f2 = 0.0;
      for (std::size_t i = 0; i < q.unit.size(); ++i) {
        // a = (0.1, 0.1, 0.5, ...), b = a + (1, 1, 0, ...) / sqrt(2): both inside the cube.
        const double a = i < 2 ? 0.1 : 0.5, b = i < 2 ? a + 1.0 / std::sqrt(2.0) : a;
        f1 += (q.unit[i] - a) * (q.unit[i] - a);
        f2 += (q.unit[i] - b) * (q.unit[i] - b);
      }
      MultiScore s;
      s.ran = s.feasible = true;
      s.objectives = {f1, f2};
      out.push_back(s);
    }
    return out;
  }
};

std::vector<std::vector<double>> front_objectives(const ParetoMethodResult& r) {
  std::vector<std::vector<double>> f;
  for (const int k : r.front) f.push_back(r.points[k].score.objectives);
  return f;
}

ParetoMethodSettings settings_for(int dimension) {
  ParetoMethodSettings s;
  s.dimension = dimension;
  s.screen_points = 64;
  s.weight_divisions = 8;
  s.epsilon_bounds = 48;
  s.subproblem_evaluations = 150;
  s.xtol_rel = 1e-6;
  // One sweep, and the anchors already reach both ends of these fronts: every bound goes
  // to filling in between.
  s.epsilon_reach = 0.0;
  return s;
}

}  // namespace

TEST_CASE("On ZDT1 the front's hypervolume is within 1% of the true front's") {
  Zdt1 problem;
  const auto result = run_pareto_method(settings_for(6), problem);
  // True front: f2 = 1 - sqrt(f1), f1 in [0, 1]; against (1.1, 1.1) the dominated area
  // is 1.1^2 minus the area under the front, 1/3.
  const double truth = 1.21 - 1.0 / 3.0;
  const double hv = hypervolume(front_objectives(result), {1.1, 1.1});
  INFO("front points " << result.front.size() << ", evaluations " << result.points.size() << ", hv " << hv);
  CHECK(hv <= truth + 1e-9);
  CHECK(hv >= 0.99 * truth);
  // The subproblems were batched together, not asked one point at a time.
  CHECK(problem.batches * 4 < static_cast<int>(result.points.size()));
}

TEST_CASE("On a convex quadratic pair the front's hypervolume is within 1% of the true front's") {
  QuadraticPair problem;
  const auto result = run_pareto_method(settings_for(3), problem);
  // Front (1 - sqrt(f1))^2 = f2 for f1 in [0, 1]; against (1, 1): 1 - int (1-sqrt f)^2 = 5/6.
  const double truth = 5.0 / 6.0;
  const double hv = hypervolume(front_objectives(result), {1.0, 1.0});
  INFO("front points " << result.front.size() << ", hv " << hv);
  CHECK(hv <= truth + 1e-9);
  CHECK(hv >= 0.99 * truth);
}

TEST_CASE("A constraint cuts the front, and the front holds only feasible points") {
  Zdt1 problem(0.25);
  const auto result = run_pareto_method(settings_for(4), problem);
  REQUIRE(!result.front.empty());
  for (const int k : result.front) {
    CHECK(result.points[k].score.feasible);
    CHECK(result.points[k].score.objectives[0] >= 0.25);
  }
  // True front f1 in [0.25, 1]: against (1.1, 1.1), 0.85 x 1.1 minus the area under
  // 1 - sqrt(f1) over [0.25, 1] (= 0.75 - (2/3)(1 - 0.125) = 0.166667), and no more
  // than that: the infeasible part of ZDT1's front does not count.
  const double truth = 0.85 * 1.1 - (0.75 - 2.0 / 3.0 * (1.0 - 0.125));
  const double hv = hypervolume(front_objectives(result), {1.1, 1.1});
  CHECK(hv <= truth + 1e-9);
  CHECK(hv >= 0.98 * truth);
}

TEST_CASE("No evaluated feasible point dominates a front point, and every front point is kept") {
  Zdt1 problem(0.1);
  ParetoMethodSettings s = settings_for(3);
  s.epsilon_bounds = 8;
  s.subproblem_evaluations = 40;
  const auto result = run_pareto_method(s, problem);
  const std::set<int> front(result.front.begin(), result.front.end());
  for (std::size_t k = 0; k < result.points.size(); ++k) {
    const auto& p = result.points[k];
    if (!p.score.feasible) {
      CHECK(front.count(static_cast<int>(k)) == 0);
      continue;
    }
    bool dominated = false;
    for (const auto& q : result.points) dominated = dominated || (q.score.feasible && dominates(q.score.objectives, p.score.objectives));
    // A feasible point is on the front exactly when nothing dominates it (or it repeats
    // an earlier point's objectives exactly).
    if (dominated) CHECK(front.count(static_cast<int>(k)) == 0);
  }
  for (const int k : result.front) {
    for (const auto& q : result.points)
      CHECK_FALSE((q.score.feasible && dominates(q.score.objectives, result.points[k].score.objectives)));
  }
}

TEST_CASE("The method is a function of its settings: the same points twice, another seed other points") {
  Zdt1 a, b, c;
  ParetoMethodSettings s = settings_for(3);
  s.epsilon_bounds = 6;
  s.subproblem_evaluations = 30;
  const auto first = run_pareto_method(s, a);
  const auto second = run_pareto_method(s, b);
  REQUIRE(first.points.size() == second.points.size());
  for (std::size_t k = 0; k < first.points.size(); ++k) {
    CHECK(first.points[k].request.search == second.points[k].request.search);
    CHECK(first.points[k].request.unit == second.points[k].request.unit);
  }
  s.seed = 2;
  const auto other = run_pareto_method(s, c);
  CHECK(other.points.front().request.unit != first.points.front().request.unit);
}

TEST_CASE("A Chebyshev subproblem ends where its ray crosses the front of a quadratic pair") {
  // No screen and nothing before: the normaliser is the identity, so the subproblem with
  // reference point z minimises max(f1 - z1, f2 - z2) + 0.01 (f1 + f2). On the segment
  // x = a + t (b - a), f1 = t^2 and f2 = (1 - t)^2, and the maximum is least where both
  // are equal, t = (1 + z1 - z2) / 2, when that lies inside the segment (the augmentation
  // moves it by less than 1e-3), and near the end otherwise. Off the segment both
  // objectives are worse.
  QuadraticPair problem;
  ParetoMethodSettings s;
  s.dimension = 3;
  s.screen_points = 0;
  s.weight_divisions = 0;
  s.epsilon_bounds = 0;
  s.chebyshev_divisions = 4;
  s.chebyshev_reach = 0.1;  // z1 - z2 = 1.2 (w1 - w2): t from -0.1 (clamped to 0) to 1.1 (to 1)
  s.chebyshev_algorithm = "LN_SBPLX";
  s.subproblem_evaluations = 400;
  s.xtol_rel = 1e-8;
  const auto result = run_pareto_method(s, problem);
  REQUIRE(result.subproblems.size() == 5);
  for (const auto& sub : result.subproblems) {
    REQUIRE(sub.kind == "chebyshev");
    const double z1 = sub.parameters[0], z2 = sub.parameters[1];
    CHECK(z1 + z2 == Approx(1.0));
    // Along the segment the scalarisation is a function of t alone, least at its kink
    // t = (1 + z1 - z2) / 2 inside, or next to the end beyond which the kink lies.
    auto along = [&](double u) {
      return std::max(u * u - z1, (1.0 - u) * (1.0 - u) - z2) + 0.01 * (u * u + (1.0 - u) * (1.0 - u));
    };
    double t = 0.0;
    for (int k = 0; k <= 100000; ++k) {
      if (along(k * 1e-5) < along(t)) t = k * 1e-5;
    }
    const double kink = (1.0 + z1 - z2) / 2.0;
    if (kink > 0.0 && kink < 1.0) CHECK(t == Approx(kink).margin(1e-3));
    // The search's best point by the scalarisation, computed here.
    double best = 1e300;
    std::vector<double> at;
    for (const auto& p : result.points) {
      if (p.request.search != sub.search) continue;
      const auto& f = p.score.objectives;
      const double v = std::max(f[0] - z1, f[1] - z2) + 0.01 * (f[0] + f[1]);
      if (v < best) {
        best = v;
        at = f;
      }
    }
    INFO("reference (" << z1 << ", " << z2 << "): t = " << t << ", found (" << at[0] << ", " << at[1] << ")");
    CHECK(at[0] == Approx(t * t).margin(0.01));
    CHECK(at[1] == Approx((1.0 - t) * (1.0 - t)).margin(0.01));
  }
}

TEST_CASE("The end subproblems reach both ends of a quadratic pair's front") {
  // Minimising n1 + 0.01 (n1 + n2), n the objectives over the screen's front: near a.
  QuadraticPair problem;
  ParetoMethodSettings s;
  s.dimension = 3;
  s.screen_points = 16;
  s.weight_divisions = 0;
  s.epsilon_bounds = 0;
  s.end_evaluations = 300;
  s.weighted_algorithm = "LN_SBPLX";
  s.xtol_rel = 1e-8;
  const auto result = run_pareto_method(s, problem);
  REQUIRE(result.subproblems.size() == 2);
  const auto& f = front_objectives(result);
  REQUIRE(!f.empty());
  // The normaliser scales the augmentation, so t is only known to be small: f1 < 1e-3
  // puts it below 0.032, and f2 <= 1 keeps the point on the segment's side of a.
  CHECK(f.front()[0] < 1e-3);
  CHECK(f.front()[1] <= 1.0 + 1e-3);
  CHECK(f.back()[1] < 1e-3);
  CHECK(f.back()[0] <= 1.0 + 1e-3);
}

TEST_CASE("Bad method settings are refused with a reason") {
  Zdt1 problem;
  ParetoMethodSettings s = settings_for(3);
  s.objectives = 1;
  CHECK_THROWS_WITH(run_pareto_method(s, problem), Catch::Contains("2 or 3 objectives"));
  s.objectives = 2;
  s.epsilon_algorithm = "GN_MLSL_LDS";
  CHECK_THROWS_WITH(run_pareto_method(s, problem), Catch::Contains("needs a local optimiser"));
}
