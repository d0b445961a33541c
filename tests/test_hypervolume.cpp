// The hypervolume against closed forms (hand-made staircases, a 3-D union by
// inclusion-exclusion, the ZDT1 and DTLZ2 true fronts) and against two independent
// brute-force unions of boxes on random sets: inclusion-exclusion over every subset,
// and a sum over the cells of the coordinate grid.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "hydroride/optimize/pareto/hypervolume.hpp"

namespace {

using namespace hydroride::optimize;
using Points = std::vector<std::vector<double>>;

double box_volume(const std::vector<double>& corner, const std::vector<double>& r) {
  double v = 1.0;
  for (std::size_t i = 0; i < r.size(); ++i) v *= std::max(0.0, r[i] - corner[i]);
  return v;
}

// Union of boxes by inclusion-exclusion: the intersection of boxes [p, r] is the box of
// the component-wise maximum. Exponential: a dozen points at most.
double inclusion_exclusion(const Points& p, const std::vector<double>& r) {
  const std::size_t n = p.size();
  double total = 0.0;
  for (unsigned long subset = 1; subset < (1ul << n); ++subset) {
    std::vector<double> corner(r.size(), -std::numeric_limits<double>::infinity());
    int members = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!(subset >> k & 1ul)) continue;
      ++members;
      for (std::size_t i = 0; i < r.size(); ++i) corner[i] = std::max(corner[i], p[k][i]);
    }
    total += (members % 2 == 1 ? 1.0 : -1.0) * box_volume(corner, r);
  }
  return total;
}

// Union of boxes on the grid of every coordinate: a cell is covered when some point is
// <= its lower corner in every objective.
double grid_union(const Points& p, const std::vector<double>& r) {
  const std::size_t m = r.size();
  std::vector<std::vector<double>> axis(m);
  for (std::size_t i = 0; i < m; ++i) {
    axis[i].push_back(r[i]);
    for (const auto& q : p) {
      if (q[i] < r[i]) axis[i].push_back(q[i]);
    }
    std::sort(axis[i].begin(), axis[i].end());
    axis[i].erase(std::unique(axis[i].begin(), axis[i].end()), axis[i].end());
  }
  std::vector<std::size_t> cell(m, 0);
  double total = 0.0;
  while (true) {
    bool inside = true;
    for (std::size_t i = 0; i < m; ++i) inside = inside && cell[i] + 1 < axis[i].size();
    if (inside) {
      bool covered = false;
      for (const auto& q : p) {
        bool below = true;
        for (std::size_t i = 0; i < m; ++i) below = below && q[i] <= axis[i][cell[i]];
        covered = covered || below;
      }
      if (covered) {
        double v = 1.0;
        for (std::size_t i = 0; i < m; ++i) v *= axis[i][cell[i] + 1] - axis[i][cell[i]];
        total += v;
      }
    }
    std::size_t i = 0;
    while (i < m && ++cell[i] >= axis[i].size()) cell[i++] = 0;
    if (i == m) break;
  }
  return total;
}

// Random points on a coarse grid (ties in every objective) or continuous, some outside
// the reference box.
Points random_points(std::mt19937_64& rng, std::size_t n, std::size_t m, bool coarse) {
  std::uniform_real_distribution<double> u(0.0, 1.1);  // test data only: no bit-identity needed
  Points p(n, std::vector<double>(m));
  for (auto& q : p)
    for (auto& v : q) v = coarse ? static_cast<double>(rng() % 6) / 5.0 : u(rng);
  return p;
}

// DTLZ2's true front: the unit sphere in the positive octant, on a K x K angle grid.
Points sphere_front(int k) {
  Points p;
  for (int a = 0; a < k; ++a) {
    for (int b = 0; b < k; ++b) {
      const double theta = std::numbers::pi / 2 * a / (k - 1), phi = std::numbers::pi / 2 * b / (k - 1);
      p.push_back({std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), std::sin(theta)});
    }
  }
  return p;
}

}  // namespace

TEST_CASE("2-D staircases by hand") {
  // Strips (4-1)(4-3) + (4-2)(3-2) + (4-3)(2-1) = 3 + 2 + 1.
  CHECK(hypervolume({{1, 3}, {2, 2}, {3, 1}}, {4, 4}) == Approx(6.0).epsilon(1e-15));
  CHECK(hypervolume({{1, 1}}, {4, 3}) == Approx(6.0).epsilon(1e-15));
  CHECK(hypervolume({}, {1, 1}) == 0.0);
  // On the reference's edge or beyond: nothing.
  CHECK(hypervolume({{1, 0}, {0, 1}, {2, -5}}, {1, 1}) == 0.0);
  CHECK(hypervolume({{0.5, 1}, {0.5, 0.5}}, {1, 1}) == Approx(0.25).epsilon(1e-15));
  // One objective: a length.
  CHECK(hypervolume({{0.25}, {0.5}}, {1.0}) == Approx(0.75).epsilon(1e-15));
}

TEST_CASE("3-D union of three boxes by inclusion-exclusion, by hand") {
  // Boxes to r = (3,3,3): a=(0,1,2) 3*2*1=6, b=(1,2,0) 2*1*3=6, c=(2,0,1) 1*3*2=6;
  // pairwise maxima (1,2,2), (2,1,2), (2,2,1) have volume 2 each; all three (2,2,2): 1.
  // Union = 18 - 6 + 1 = 13.
  const Points p = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}};
  CHECK(hypervolume(p, {3, 3, 3}) == Approx(13.0).epsilon(1e-15));
  // Nested boxes: the inner one adds nothing; a box cut by the reference counts its part.
  CHECK(hypervolume({{1, 1, 1}, {2, 2, 2}}, {3, 3, 3}) == Approx(8.0).epsilon(1e-15));
  CHECK(hypervolume({{0, 0, 2.5}, {1, 1, 3}}, {3, 3, 3}) == Approx(4.5).epsilon(1e-15));
  // Flat in z: the 2-D area times the depth.
  CHECK(hypervolume({{1, 3, 0}, {2, 2, 0}, {3, 1, 0}}, {4, 4, 2}) == Approx(12.0).epsilon(1e-15));
}

TEST_CASE("random sets equal both brute-force unions to 1e-12, in 2, 3 and 4 objectives") {
  std::mt19937_64 rng(2718);
  for (std::size_t m : {2u, 3u, 4u}) {
    for (int trial = 0; trial < 150; ++trial) {
      const std::size_t n = 1 + rng() % 10;
      const Points p = random_points(rng, n, m, trial % 3 == 0);
      const std::vector<double> r(m, 1.0);
      INFO("m = " << m << ", n = " << n << ", trial " << trial);
      const double hv = hypervolume(p, r);
      CHECK(hv == Approx(grid_union(p, r)).margin(1e-12));
      CHECK(hv == Approx(inclusion_exclusion(p, r)).margin(1e-12));
    }
  }
  // Larger 3-D sets against the grid alone.
  for (int trial = 0; trial < 10; ++trial) {
    const Points p = random_points(rng, 40, 3, trial % 2 == 0);
    CHECK(hypervolume(p, {1, 1, 1}) == Approx(grid_union(p, {1, 1, 1})).margin(1e-12));
  }
}

TEST_CASE("ZDT1's front: a sampled staircase is a Riemann sum of the exact 2/3") {
  // f2 = 1 - sqrt(f1) on [0, 1]; the dominated part of [0,1]^2 is under sqrt: 2/3.
  // N points at f1 = i h dominate, on [i h, (i+1) h), the height sqrt(i h): the left
  // Riemann sum, which tends to 2/3 from below with an error near h/2.
  for (int n : {11, 101, 1001}) {
    const double h = 1.0 / (n - 1);
    Points front;
    double riemann = 0.0, riemann_wide = 0.11;  // wide: (1, 0) also covers [1, 1.1) x [0, 1.1)
    for (int i = 0; i < n; ++i) {
      const double f1 = i * h;
      front.push_back({f1, 1.0 - std::sqrt(f1)});
      if (i < n - 1) {
        riemann += h * std::sqrt(f1);
        riemann_wide += h * (0.1 + std::sqrt(f1));
      }
    }
    INFO("n = " << n);
    const double hv = hypervolume(front, {1, 1});
    CHECK(hv == Approx(riemann).epsilon(1e-12));
    CHECK(hv < 2.0 / 3.0);
    CHECK(2.0 / 3.0 - hv < h);
    CHECK(2.0 / 3.0 - hv > h / 4);
    // Reference (1.1, 1.1): 2/3 + 0.1 * 1 (the band above the front) + 0.1 * 1.1 = 2/3 + 0.21.
    const double hv_wide = hypervolume(front, {1.1, 1.1});
    CHECK(hv_wide == Approx(riemann_wide).epsilon(1e-12));
    CHECK(2.0 / 3.0 + 0.21 - hv_wide < h);
    CHECK(2.0 / 3.0 + 0.21 - hv_wide > 0.0);
  }
}

TEST_CASE("DTLZ2's sphere front: the sample's volume approaches 1 - pi/6 from below") {
  // Inside [0,1]^3 the front dominates exactly the points outside the unit ball:
  // 1 - pi/6. With r = (2,2,2), a coordinate above 1 clips to 1 and is dominated, so
  // the undominated part is still the ball's octant: 8 - pi/6.
  const double exact = 1.0 - std::numbers::pi / 6.0;
  double previous_gap = 1.0;
  for (int k : {10, 20, 40}) {
    const Points front = sphere_front(k);
    const double hv = hypervolume(front, {1, 1, 1});
    const double gap = exact - hv;
    INFO("k = " << k << ", hv = " << hv << ", gap = " << gap);
    CHECK(gap > 0.0);
    CHECK(gap < previous_gap / 1.5);  // converges as the grid is refined
    previous_gap = gap;
    CHECK(hypervolume(front, {2, 2, 2}) == Approx(8.0 - std::numbers::pi / 6.0 - gap).epsilon(1e-12));
  }
  CHECK(previous_gap < 0.03);
}

TEST_CASE("order, duplicates, dominated points and outsiders change nothing") {
  std::mt19937_64 rng(99);
  for (std::size_t m : {2u, 3u}) {
    Points p = random_points(rng, 300, m, false);
    const std::vector<double> r(m, 1.0);
    const double hv = hypervolume(p, r);
    std::shuffle(p.begin(), p.end(), rng);
    CHECK(hypervolume(p, r) == Approx(hv).epsilon(1e-13));
    Points more = p;
    for (std::size_t k = 0; k < 50; ++k) {
      more.push_back(p[k]);  // duplicate
      std::vector<double> worse = p[k];
      for (auto& v : worse) v += 0.01 * static_cast<double>(1 + rng() % 10);
      more.push_back(worse);  // dominated by p[k]
      std::vector<double> outside = p[k];
      outside[k % m] = 1.0 + 0.1 * static_cast<double>(rng() % 3);
      more.push_back(outside);
    }
    CHECK(hypervolume(more, r) == Approx(hv).epsilon(1e-13));
  }
}

TEST_CASE("a few thousand 3-D points are exact and quick") {
  const Points front = sphere_front(60);  // 3600 points
  const double hv = hypervolume(front, {1, 1, 1});
  CHECK(hv > 0.46);
  CHECK(hv < 1.0 - std::numbers::pi / 6.0);
}

TEST_CASE("exclusive contributions") {
  // Each step of the staircase alone covers one unit square.
  const auto c = hypervolume_contributions({{1, 3}, {2, 2}, {3, 1}, {3, 3}, {5, 0}}, {4, 4});
  REQUIRE(c.size() == 5);
  CHECK(c[0] == Approx(1.0).epsilon(1e-14));
  CHECK(c[1] == Approx(1.0).epsilon(1e-14));
  CHECK(c[2] == Approx(1.0).epsilon(1e-14));
  CHECK(c[3] == Approx(0.0).margin(1e-14));  // dominated
  CHECK(c[4] == 0.0);                        // outside the reference box
  const auto twins = hypervolume_contributions({{1, 1, 1}, {1, 1, 1}}, {2, 2, 2});
  CHECK(twins[0] == Approx(0.0).margin(1e-15));
  CHECK(twins[1] == Approx(0.0).margin(1e-15));
  // 3-D, from the inclusion-exclusion case: a alone is 13 - union(b, c) = 13 - (6+6-2) = 3.
  const auto c3 = hypervolume_contributions({{0, 1, 2}, {1, 2, 0}, {2, 0, 1}}, {3, 3, 3});
  for (const double v : c3) CHECK(v == Approx(3.0).epsilon(1e-14));
}

TEST_CASE("hypervolume validates its input") {
  REQUIRE_THROWS_WITH(hypervolume({{1, 2, 3}}, {4, 4}), Catch::Contains("point 0 has 3 objectives"));
  REQUIRE_THROWS_WITH(hypervolume({{1, std::nan("")}}, {4, 4}), Catch::Contains("non-finite"));
  REQUIRE_THROWS_WITH(hypervolume({}, {}), Catch::Contains("no objectives"));
  REQUIRE_THROWS_WITH(hypervolume({}, {1, std::numeric_limits<double>::infinity()}),
                      Catch::Contains("reference[1]"));
}
