// Seeded Latin hypercube designs with draws that are the same on every platform.
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hydroride/optimize/common/space_filling.hpp"

namespace hydroride::optimize {

namespace {

// Uniform in 0 .. n-1 without modulo bias: reject the lowest 2^64 mod n raw values.
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
  while (true) {
    const std::uint64_t r = rng();
    if (r >= threshold) return r % n;
  }
}

// Uniform in [0, 1) on the grid of 2^-53.
double uniform_unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

Eigen::MatrixXd latin_hypercube(int dimension, int count, std::uint64_t seed) {
  if (dimension < 1) {
    throw std::invalid_argument("latin_hypercube: dimension = " + std::to_string(dimension) + ": must be >= 1");
  }
  if (count < 1) {
    throw std::invalid_argument("latin_hypercube: count = " + std::to_string(count) + ": must be >= 1");
  }
  std::mt19937_64 rng(seed);
  Eigen::MatrixXd points(dimension, count);
  std::vector<int> stratum(static_cast<std::size_t>(count));
  const double n = static_cast<double>(count);
  for (int d = 0; d < dimension; ++d) {
    std::iota(stratum.begin(), stratum.end(), 0);
    for (int i = count - 1; i > 0; --i) {
      const auto j = uniform_below(rng, static_cast<std::uint64_t>(i) + 1);
      std::swap(stratum[static_cast<std::size_t>(i)], stratum[j]);
    }
    for (int k = 0; k < count; ++k) {
      const double s = stratum[static_cast<std::size_t>(k)];
      const double upper = (s + 1.0) / n;
      double x = (s + uniform_unit(rng)) / n;
      // s + u can round up to s + 1 when u is within an ulp of 1.
      while (x >= upper) x = std::nextafter(x, 0.0);
      points(d, k) = x;
    }
  }
  return points;
}

}  // namespace hydroride::optimize
