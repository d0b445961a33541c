// Seeded space-filling designs of the unit cube: the initial designs of a front study
// and of the NSGA-II peer.
//
// Contract:
// - A design is an Eigen::MatrixXd of dimension rows and count columns, one column per
//   point (the project's batch layout), every value in [0, 1).
// - The numbers are bit-identical on every platform and compiler: the generators are
//   std::mt19937_64 (whose output the C++ standard fixes) and integer arithmetic, with
//   no std::*_distribution and no std::shuffle (their algorithms are unspecified).
//
// Sobol: Boost.Random's sobol_engine, Joe and Kuo's direction numbers
// (new-joe-kuo-6.21201), dimensions 1 to sobol_max_dimension() (Boost's table: 3667),
// 52-bit integers (so every value is an exact double), in
// Gray-code order (Antonov-Saleev), which visits the same set of points as the natural
// order in every prefix of length 2^k. Point i is the i-th of the sequence counted from
// 0: the first point of the unshifted sequence is the origin and is NOT skipped, so a
// prefix of 2^k points keeps the net property (each 1-D projection has one point in
// each interval [j 2^-k, (j+1) 2^-k)). first_index continues a sequence where an
// earlier call stopped (a resumed study).
// shifted_sobol_points XORs every coordinate of dimension d with one 52-bit random digit
// string s_d (a random digital shift): the first draw of std::mt19937_64(seed) is s_1,
// the second s_2, and so on, each taking the high 52 bits. A digital shift keeps every
// net property of the sequence, moves the origin away from the corner, and makes the
// seed matter.
//
// Latin hypercube: count strata of width 1/count per dimension, exactly one point in
// each, at a uniform position inside its stratum. From std::mt19937_64(seed), dimension
// by dimension: a Fisher-Yates permutation of the strata (for i = count-1 down to 1,
// j uniform in 0..i by rejection sampling, swap), then count uniform offsets in [0, 1)
// (the high 53 bits of one draw each); point k of the dimension is
// (stratum_k + offset_k) / count, kept below the stratum's upper edge.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace hydroride::optimize {

int sobol_max_dimension();

// Throws std::invalid_argument for a dimension outside 1 .. sobol_max_dimension(), a
// negative count, or first_index + count beyond 2^52.
Eigen::MatrixXd sobol_points(int dimension, int count, std::uint64_t first_index = 0);
Eigen::MatrixXd shifted_sobol_points(int dimension, int count, std::uint64_t seed,
                                     std::uint64_t first_index = 0);

// Throws std::invalid_argument for a dimension < 1 or a count < 1.
Eigen::MatrixXd latin_hypercube(int dimension, int count, std::uint64_t seed);

}  // namespace hydroride::optimize
