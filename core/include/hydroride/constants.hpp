// Physical constants shared by every model (SI units).
#pragma once

namespace hydroride {

inline constexpr double kGravity_mps2 = 9.80665;
inline constexpr double kGasConstant_J_per_molK = 8.314462618;
inline constexpr double kAtmosphere_Pa = 101325.0;
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace hydroride
