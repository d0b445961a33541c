// The Sobol direction-number table (internal): per dimension from the second, the
// degree s of a primitive polynomial over GF(2), its inner coefficients a (bit s-1-k
// of a is the coefficient of x^(s-k), k = 1 .. s-1) and the initial odd numbers
// m_1 .. m_s, m_k < 2^k.
#pragma once

#include <array>

namespace hydroride::optimize::detail {

struct SobolPolynomial {
  int degree;
  unsigned coefficients;
  std::array<unsigned, 9> initial;  // m_1 .. m_degree, the rest 0
};

inline constexpr int kSobolTableRows = 63;  // dimensions 2 .. 64

extern const std::array<SobolPolynomial, kSobolTableRows> kSobolTable;

}  // namespace hydroride::optimize::detail
