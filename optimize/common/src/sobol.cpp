// The Sobol sequence, plain or digitally shifted, from Boost.Random's sobol_engine (Joe
// and Kuo's new-joe-kuo-6.21201 direction numbers, Gray-code order).
//
// Boost's engine starts at point 1 of the sequence: it never returns the origin, which
// is point 0 here (space_filling.hpp says why it is kept). So point i here is Boost's
// (i-1)-th draw, and the origin is written in by hand. With 52 bits the integers are
// those of the table this file used to carry, bit for bit (checked for 5000 points in
// dimensions 1 to 64 when the table was retired), so every design is unchanged.
#include <algorithm>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/random/sobol.hpp>

#include "hydroride/optimize/common/space_filling.hpp"

namespace hydroride::optimize {

namespace {

constexpr int kBits = 52;  // fits a double's mantissa: values are exact multiples of 2^-52
constexpr double kScale = 0x1.0p-52;
using SobolEngine = boost::random::sobol_engine<std::uint64_t, kBits>;

// shift: one digit string per dimension, XORed into every coordinate (0: the plain sequence).
Eigen::MatrixXd generate(int dimension, int count, std::uint64_t first_index,
                         const std::vector<std::uint64_t>& shift) {
  if (dimension < 1 || dimension > sobol_max_dimension()) {
    throw std::invalid_argument("sobol: dimension = " + std::to_string(dimension) + ": must be in 1 .. " +
                                std::to_string(sobol_max_dimension()));
  }
  if (count < 0) throw std::invalid_argument("sobol: count = " + std::to_string(count) + ": must be >= 0");
  constexpr std::uint64_t limit = std::uint64_t{1} << kBits;
  if (first_index > limit || static_cast<std::uint64_t>(count) > limit - first_index) {
    throw std::invalid_argument("sobol: first_index + count = " + std::to_string(first_index) + " + " +
                                std::to_string(count) + ": must be <= 2^52");
  }
  Eigen::MatrixXd points(dimension, count);
  if (count == 0) return points;
  SobolEngine engine(static_cast<std::size_t>(dimension));
  int c = 0;
  if (first_index == 0) {
    for (int d = 0; d < dimension; ++d) points(d, 0) = static_cast<double>(shift[static_cast<std::size_t>(d)]) * kScale;
    c = 1;
  } else {
    engine.seed(first_index - 1);  // Boost's draw k is point k + 1
  }
  // The engine hands out a point's coordinates one after another, dimension by dimension.
  for (; c < count; ++c) {
    for (int d = 0; d < dimension; ++d) {
      points(d, c) = static_cast<double>(engine() ^ shift[static_cast<std::size_t>(d)]) * kScale;
    }
  }
  return points;
}

std::size_t dimension_count(int dimension) { return static_cast<std::size_t>(std::max(dimension, 0)); }

}  // namespace

int sobol_max_dimension() { return static_cast<int>(boost::random::default_sobol_table::max_dimension); }

Eigen::MatrixXd sobol_points(int dimension, int count, std::uint64_t first_index) {
  return generate(dimension, count, first_index, std::vector<std::uint64_t>(dimension_count(dimension), 0));
}

Eigen::MatrixXd shifted_sobol_points(int dimension, int count, std::uint64_t seed, std::uint64_t first_index) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint64_t> shift(dimension_count(dimension));
  for (auto& s : shift) s = rng() >> (64 - kBits);
  return generate(dimension, count, first_index, shift);
}

}  // namespace hydroride::optimize
