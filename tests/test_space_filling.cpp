// Sobol and Latin hypercube designs: the known first points of the Sobol sequence, the
// stratification that defines each design, and seeds that repeat bit for bit and differ
// from each other.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "hydroride/optimize/common/space_filling.hpp"

namespace {

using namespace hydroride::optimize;

std::uint64_t bits_of(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// The stratum j with j/n <= x < (j+1)/n, the edges computed as the design computes them.
int stratum_of(double x, int n) {
  int j = static_cast<int>(std::floor(x * n));
  if (x < static_cast<double>(j) / n) --j;
  if (x >= static_cast<double>(j + 1) / n) ++j;
  return j;
}

// True when each of the n intervals of width 1/n holds exactly one of the values.
bool one_per_stratum(const Eigen::RowVectorXd& values, int n) {
  std::vector<int> hits(static_cast<std::size_t>(n), 0);
  for (const double x : values) {
    const int j = stratum_of(x, n);
    if (j < 0 || j >= n) return false;
    ++hits[static_cast<std::size_t>(j)];
  }
  return std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; });
}

}  // namespace

TEST_CASE("the first Sobol points are the known ones, the origin included") {
  const Eigen::MatrixXd p = sobol_points(3, 8);
  const double d1[] = {0, 0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125};
  const double d2[] = {0, 0.5, 0.25, 0.75, 0.375, 0.875, 0.125, 0.625};
  const double d3[] = {0, 0.5, 0.25, 0.75, 0.625, 0.125, 0.875, 0.375};
  for (int i = 0; i < 8; ++i) {
    INFO("point " << i);
    CHECK(p(0, i) == d1[i]);
    CHECK(p(1, i) == d2[i]);
    CHECK(p(2, i) == d3[i]);
  }
}

TEST_CASE("every 1-D projection of the first 2^k Sobol points is stratified, in the first 64 dimensions") {
  REQUIRE(sobol_max_dimension() >= 64);
  const int dims = 64;
  const Eigen::MatrixXd p = sobol_points(dims, 1 << 12);
  for (int d = 0; d < dims; ++d) {
    for (int k = 0; k <= 12; ++k) {
      INFO("dimension " << d + 1 << ", k = " << k);
      CHECK(one_per_stratum(p.row(d).head(1 << k), 1 << k));
    }
  }
  CHECK((p.array() >= 0.0).all());
  CHECK((p.array() < 1.0).all());
}

TEST_CASE("the first two Sobol dimensions form a (0, m, 2)-net") {
  // Every elementary box of area 2^-m, [i 2^-a, (i+1) 2^-a) x [j 2^-(m-a), ...), holds
  // exactly one of the first 2^m points.
  const int m = 10, n = 1 << m;
  const Eigen::MatrixXd p = sobol_points(2, n);
  for (int a = 0; a <= m; ++a) {
    std::vector<int> hits(static_cast<std::size_t>(n), 0);
    for (int c = 0; c < n; ++c) {
      const int i = static_cast<int>(p(0, c) * (1 << a)), j = static_cast<int>(p(1, c) * (1 << (m - a)));
      ++hits[static_cast<std::size_t>(i * (1 << (m - a)) + j)];
    }
    INFO("a = " << a);
    CHECK(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; }));
  }
}

TEST_CASE("first_index continues the sequence") {
  const Eigen::MatrixXd whole = sobol_points(21, 300);
  const Eigen::MatrixXd tail = sobol_points(21, 163, 137);
  CHECK(tail == whole.rightCols(163));
  CHECK(sobol_points(5, 0).cols() == 0);
  const Eigen::MatrixXd shifted_whole = shifted_sobol_points(21, 300, 9);
  CHECK(shifted_sobol_points(21, 163, 9, 137) == shifted_whole.rightCols(163));
}

TEST_CASE("a digital shift is an XOR of the sequence with one seeded digit string per dimension") {
  const int dims = 25, n = 1 << 10;
  const Eigen::MatrixXd plain = sobol_points(dims, n);
  const Eigen::MatrixXd a = shifted_sobol_points(dims, n, 42);
  const Eigen::MatrixXd again = shifted_sobol_points(dims, n, 42);
  const Eigen::MatrixXd b = shifted_sobol_points(dims, n, 43);
  bool same_bits = true;
  for (int d = 0; d < dims; ++d)
    for (int c = 0; c < n; ++c) same_bits = same_bits && bits_of(a(d, c)) == bits_of(again(d, c));
  CHECK(same_bits);
  CHECK((a.array() != b.array()).all());
  for (int d = 0; d < dims; ++d) {
    INFO("dimension " << d + 1);
    // Point 0 of the plain sequence is 0, so the shifted point 0 is the shift itself.
    const auto shift = static_cast<std::uint64_t>(std::ldexp(a(d, 0), 52));
    bool xor_of_plain = true;
    for (int c = 0; c < n; ++c) {
      const auto plain_digits = static_cast<std::uint64_t>(std::ldexp(plain(d, c), 52));
      const auto shifted_digits = static_cast<std::uint64_t>(std::ldexp(a(d, c), 52));
      xor_of_plain = xor_of_plain && (plain_digits ^ shift) == shifted_digits;
    }
    CHECK(xor_of_plain);
    CHECK(a(d, 0) != 0.0);
    for (int k = 0; k <= 10; ++k) CHECK(one_per_stratum(a.row(d).head(1 << k), 1 << k));
  }
  // The shift digits are the high 52 bits of std::mt19937_64(42)'s draws in dimension
  // order; the standard fixes that engine's output, so the bits are the same everywhere.
  std::mt19937_64 rng(42);
  for (int d = 0; d < dims; ++d) CHECK(static_cast<std::uint64_t>(std::ldexp(a(d, 0), 52)) == rng() >> 12);
}

TEST_CASE("Sobol checks its arguments") {
  REQUIRE_THROWS_WITH(sobol_points(0, 4), Catch::Contains("dimension = 0: must be in 1 .. 3667"));
  REQUIRE_THROWS_WITH(sobol_points(3668, 4), Catch::Contains("dimension = 3668"));
  REQUIRE_THROWS_WITH(sobol_points(2, -1), Catch::Contains("count = -1"));
  REQUIRE_THROWS_WITH(sobol_points(2, 2, std::uint64_t{1} << 52), Catch::Contains("must be <= 2^52"));
}

TEST_CASE("a Latin hypercube has one point per stratum in every dimension") {
  for (int n : {1, 2, 7, 64, 1000}) {
    const Eigen::MatrixXd p = latin_hypercube(21, n, 5);
    REQUIRE(p.rows() == 21);
    REQUIRE(p.cols() == n);
    for (int d = 0; d < 21; ++d) {
      INFO("n = " << n << ", dimension " << d + 1);
      CHECK(one_per_stratum(p.row(d), n));
    }
  }
}

TEST_CASE("Latin hypercube offsets are uniform inside their strata and the dimensions independent") {
  const int n = 20000;
  const Eigen::MatrixXd p = latin_hypercube(3, n, 11);
  for (int d = 0; d < 3; ++d) {
    double mean = 0.0, mean_square = 0.0;
    for (int c = 0; c < n; ++c) {
      const double offset = p(d, c) * n - stratum_of(p(d, c), n);
      mean += offset / n;
      mean_square += offset * offset / n;
    }
    // Uniform on [0, 1): mean 1/2 (standard error 0.002), mean square 1/3.
    CHECK(mean == Approx(0.5).margin(0.01));
    CHECK(mean_square == Approx(1.0 / 3.0).margin(0.01));
  }
  // The strata of two dimensions are independent permutations: correlation near 0
  // (standard error 1/sqrt(n) = 0.007).
  const Eigen::ArrayXd x = p.row(0).array() - 0.5, y = p.row(1).array() - 0.5;
  CHECK((x * y).mean() / std::sqrt((x * x).mean() * (y * y).mean()) == Approx(0.0).margin(0.03));
}

TEST_CASE("a Latin hypercube repeats bit for bit for a seed and differs for another") {
  const Eigen::MatrixXd a = latin_hypercube(21, 50, 123), b = latin_hypercube(21, 50, 123);
  const Eigen::MatrixXd c = latin_hypercube(21, 50, 124);
  bool same_bits = true;
  for (int d = 0; d < 21; ++d)
    for (int k = 0; k < 50; ++k) same_bits = same_bits && bits_of(a(d, k)) == bits_of(b(d, k));
  CHECK(same_bits);
  CHECK((a.array() != c.array()).count() == a.size());
  // Pinned bits: the draws are std::mt19937_64's, which the standard fixes, and own
  // integer arithmetic, so these are the values on every platform.
  CHECK(bits_of(a(0, 0)) == 0x3fc1966110cf17d6u);
  CHECK(bits_of(a(20, 49)) == 0x3feb44a1c265eee6u);
  REQUIRE_THROWS_WITH(latin_hypercube(0, 5, 1), Catch::Contains("dimension = 0"));
  REQUIRE_THROWS_WITH(latin_hypercube(2, 0, 1), Catch::Contains("count = 0"));
}
