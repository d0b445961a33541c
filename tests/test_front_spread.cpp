// Deb's Delta and the nearest-neighbour spacing on fronts whose gaps are known.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "hydroride/optimize/pareto/front_spread.hpp"

using namespace hydroride::optimize;

TEST_CASE("Delta is 0 for an even front and follows eq. 1 for uneven ones") {
  // Evenly spaced on f2 = 1 - f1, given out of order.
  CHECK(delta_spread({{1, 0}, {0, 1}, {0.5, 0.5}, {0.25, 0.75}, {0.75, 0.25}}) == Approx(0.0).margin(1e-15));
  // Gaps 1 and 3 along f1: mean 2, deviations 1 + 1, so Delta = 2 / (2 * 2) = 0.5.
  CHECK(delta_spread({{0, 4}, {1, 4}, {4, 4}}) == Approx(0.5).epsilon(1e-15));
  // Same with the true extremes at distance 3 before and 4 after: (3 + 4 + 2) / (3 + 4 + 4).
  CHECK(delta_spread({{0, 4}, {1, 4}, {4, 4}}, {0, 7}, {4, 0}) == Approx(9.0 / 11.0).epsilon(1e-15));
  // A diagonal gap counts its Euclidean length: gaps sqrt(2) and 3 sqrt(2), so 0.5 again.
  CHECK(delta_spread({{0, 4}, {1, 3}, {4, 0}}) == Approx(0.5).epsilon(1e-15));
  REQUIRE_THROWS_WITH(delta_spread({{0, 1}}), Catch::Contains("needs at least 2"));
  REQUIRE_THROWS_WITH(delta_spread({{0, 1, 2}, {1, 0, 2}}), Catch::Contains("expected 2"));
  REQUIRE_THROWS_WITH(delta_spread({{1, 1}, {1, 1}}), Catch::Contains("coincides"));
}

TEST_CASE("nearest-neighbour spacing in normalised objective space") {
  // Five evenly spaced points: in the front's own range, [0, 4] on f1 and [0, 8] on f2,
  // every step (1, -2) scales to (0.25, -0.25).
  const std::vector<std::vector<double>> even = {{0, 8}, {1, 6}, {2, 4}, {3, 2}, {4, 0}};
  const auto s = nearest_neighbour_spacing(even);
  CHECK(s.mean == Approx(0.25 * std::sqrt(2.0)).epsilon(1e-14));
  CHECK(s.max == Approx(0.25 * std::sqrt(2.0)).epsilon(1e-14));
  // A hole: the last point moves out to (7, 0), normalised by the same fixed range.
  const std::vector<std::vector<double>> holed = {{0, 8}, {1, 6}, {2, 4}, {3, 2}, {7, 0}};
  const auto h = nearest_neighbour_spacing(holed, {0, 0}, {4, 8});
  // Nearest of (7,0) is (3,2): (1, -0.25) -> sqrt(1 + 1/16); the others one step.
  CHECK(h.max == Approx(std::sqrt(1.0 + 1.0 / 16.0)).epsilon(1e-14));
  CHECK(h.mean == Approx((4 * 0.25 * std::sqrt(2.0) + std::sqrt(1.0 + 1.0 / 16.0)) / 5).epsilon(1e-14));
  // 3-D, an objective of zero range is left out.
  const auto flat = nearest_neighbour_spacing({{0, 0, 5}, {1, 0, 5}, {3, 0, 5}});
  CHECK(flat.mean == Approx((1.0 / 3 + 1.0 / 3 + 2.0 / 3) / 3).epsilon(1e-14));
  CHECK(flat.max == Approx(2.0 / 3).epsilon(1e-14));
  REQUIRE_THROWS_WITH(nearest_neighbour_spacing({{0, 0}}), Catch::Contains("needs at least 2"));
  REQUIRE_THROWS_WITH(nearest_neighbour_spacing(even, {0, 0}, {4}), Catch::Contains("upper has 1"));
  REQUIRE_THROWS_WITH(nearest_neighbour_spacing(even, {0, 9}, {4, 8}), Catch::Contains("upper < lower"));
}
