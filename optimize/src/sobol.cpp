// The Sobol sequence from Joe and Kuo's direction numbers, plain or digitally shifted.
#include <algorithm>
#include <bit>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "hydroride/optimize/space_filling.hpp"
#include "sobol_direction_numbers.hpp"

namespace hydroride::optimize {

namespace {

constexpr int kBits = 52;  // fits a double's mantissa: values are exact multiples of 2^-52
constexpr double kScale = 0x1.0p-52;

using Directions = std::array<std::uint64_t, kBits>;

// v_k = m_k 2^(kBits-k) for the initial k <= s, then Bratley and Fox's recurrence as
// Joe and Kuo state it: v_k = v_(k-s) ^ (v_(k-s) >> s) ^ sum_j a_j v_(k-j).
Directions directions(int dimension) {
  Directions v{};
  if (dimension == 0) {
    for (int k = 0; k < kBits; ++k) v[k] = std::uint64_t{1} << (kBits - 1 - k);
    return v;
  }
  const detail::SobolPolynomial& p = detail::kSobolTable[static_cast<std::size_t>(dimension - 1)];
  const int s = p.degree;
  for (int k = 0; k < kBits; ++k) {
    if (k < s) {
      v[k] = std::uint64_t{p.initial[static_cast<std::size_t>(k)]} << (kBits - 1 - k);
      continue;
    }
    v[k] = v[k - s] ^ (v[k - s] >> s);
    for (int j = 1; j < s; ++j) {
      if ((p.coefficients >> (s - 1 - j)) & 1u) v[k] ^= v[k - j];
    }
  }
  return v;
}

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
  for (int d = 0; d < dimension; ++d) {
    const Directions v = directions(d);
    // Point i of Gray-code order is the XOR of v_k over the set bits k of gray(i).
    std::uint64_t x = 0;
    const std::uint64_t gray = first_index ^ (first_index >> 1);
    for (int k = 0; k < kBits; ++k) {
      if ((gray >> k) & 1u) x ^= v[k];
    }
    for (int c = 0; c < count; ++c) {
      points(d, c) = static_cast<double>(x ^ shift[static_cast<std::size_t>(d)]) * kScale;
      // gray(i+1) differs from gray(i) in the lowest zero bit of i.
      const std::uint64_t i = first_index + static_cast<std::uint64_t>(c);
      const int k = std::countr_zero(~i);
      if (k < kBits) x ^= v[k];
    }
  }
  return points;
}

std::size_t dimension_count(int dimension) { return static_cast<std::size_t>(std::max(dimension, 0)); }

}  // namespace

int sobol_max_dimension() { return detail::kSobolTableRows + 1; }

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
