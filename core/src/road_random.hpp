// Seeded random numbers for the road generators. They are derived from the bits of
// std::mt19937_64, whose output sequence the standard fixes, instead of the <random>
// distributions, whose algorithms differ between standard libraries: a seed must give
// the same road on every platform.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "hydroride/constants.hpp"

namespace hydroride::road_detail {

class RoadRandom {
 public:
  explicit RoadRandom(std::uint64_t seed) : engine_(seed) {}

  // Uniform on [0, 1): the top 53 bits of one draw.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  // Two independent standard normals (Box-Muller), one pair per two draws.
  struct NormalPair {
    double first, second;
  };
  NormalPair normal_pair() {
    const double u1 = 1.0 - uniform();  // (0, 1], so the logarithm is finite
    const double angle_rad = 2.0 * kPi * uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    return {radius * std::cos(angle_rad), radius * std::sin(angle_rad)};
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace hydroride::road_detail
