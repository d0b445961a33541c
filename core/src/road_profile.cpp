// The road grid and the deterministic profiles and operations on it: the long-slope
// bump, resampling a measured profile, tyre enveloping and the blend-in ramp.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hydroride/constants.hpp"
#include "hydroride/enum_names.hpp"
#include "hydroride/road.hpp"

namespace hydroride {

namespace {

// Far beyond any road a truck drives at centimetre spacing; stops a unit slip (a length
// in mm) from asking for gigabytes.
constexpr double kMaxSamples = 1e9;

[[noreturn]] void invalid(const std::string& what) { throw std::invalid_argument(what); }


double grid_x_m(const RoadProfile& profile, std::size_t k) {
  return profile.x_start_m + static_cast<double>(k) * profile.dx_m;
}

// Trapezoid-rule average over [k - h, k + h] of one track, indices clamped to the grid
// (the profile holds its end values outside). A running sum keeps it O(n).
std::vector<double> trapezoid_average(const std::vector<double>& z, std::size_t h) {
  const auto n = static_cast<std::ptrdiff_t>(z.size());
  const auto half = static_cast<std::ptrdiff_t>(h);
  auto value = [&](std::ptrdiff_t i) {
    return z[static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(i, 0, n - 1))];
  };
  double window_sum = 0.0;
  for (std::ptrdiff_t i = -half; i <= half; ++i) window_sum += value(i);
  std::vector<double> out(z.size());
  const double scale = 1.0 / (2.0 * static_cast<double>(h));
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const double ends = 0.5 * (value(k - half) + value(k + half));
    out[static_cast<std::size_t>(k)] = (window_sum - ends) * scale;
    window_sum += value(k + half + 1) - value(k - half);
  }
  return out;
}

}  // namespace

std::size_t road_sample_count(double length_m, double dx_m) {
  if (!(std::isfinite(dx_m) && dx_m > 0.0)) {
    invalid("road dx_m = " + std::to_string(dx_m) + ": must be > 0");
  }
  if (!(std::isfinite(length_m) && length_m >= 0.0)) {
    invalid("road length_m = " + std::to_string(length_m) + ": must be >= 0");
  }
  const double steps = std::ceil(length_m / dx_m - 1e-9);
  if (steps + 1.0 > kMaxSamples) {
    invalid("road length_m / dx_m = " + std::to_string(steps) + ": more than 1e9 samples");
  }
  return static_cast<std::size_t>(std::max(steps, 0.0)) + 1;
}

RoadProfile zero_road_grid(double x_start_m, double length_m, double dx_m) {
  if (!std::isfinite(x_start_m)) invalid("road x_start_m must be finite");
  RoadProfile profile;
  profile.x_start_m = x_start_m;
  profile.dx_m = dx_m;
  const std::size_t n = road_sample_count(length_m, dx_m);
  profile.z_left_m.assign(n, 0.0);
  profile.z_right_m.assign(n, 0.0);
  return profile;
}

constexpr EnumNames<RoadLevel, 3> kRoadLevelNames{{"lower", "mean", "upper"}};

const char* road_level_name(RoadLevel level) { return kRoadLevelNames.name(level); }

std::optional<RoadLevel> road_level_named(std::string_view name) { return kRoadLevelNames.parse(name); }

RoadProfile long_slope(double height_m, double wavelength_m, double bump_start_m, double x_start_m,
                       double length_m, double dx_m) {
  if (!std::isfinite(height_m)) invalid("long slope height_m must be finite");
  if (!(std::isfinite(wavelength_m) && wavelength_m > 0.0)) {
    invalid("long slope wavelength_m = " + std::to_string(wavelength_m) + ": must be > 0");
  }
  if (!std::isfinite(bump_start_m)) invalid("long slope bump_start_m must be finite");
  RoadProfile profile = zero_road_grid(x_start_m, length_m, dx_m);
  for (std::size_t k = 0; k < profile.z_left_m.size(); ++k) {
    const double s_m = grid_x_m(profile, k) - bump_start_m;
    if (s_m < 0.0 || s_m > wavelength_m) continue;
    const double z_m = 0.5 * height_m * (1.0 - std::cos(2.0 * kPi * s_m / wavelength_m));
    profile.z_left_m[k] = z_m;
    profile.z_right_m[k] = z_m;
  }
  return profile;
}

RoadProfile resample_profile(const std::vector<double>& x_m, const std::vector<double>& z_left_m,
                             const std::vector<double>& z_right_m, double dx_m) {
  const std::size_t n = x_m.size();
  if (z_left_m.size() != n || z_right_m.size() != n) {
    invalid("resample_profile: x, z_left and z_right differ in length");
  }
  if (n < 2) invalid("resample_profile: a profile needs at least 2 points");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x_m[i]) || !std::isfinite(z_left_m[i]) || !std::isfinite(z_right_m[i])) {
      invalid("resample_profile: point " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(x_m[i] > x_m[i - 1])) {
      invalid("resample_profile: x is not strictly increasing at point " + std::to_string(i));
    }
  }
  RoadProfile profile = zero_road_grid(x_m.front(), x_m.back() - x_m.front(), dx_m);
  std::size_t i = 0;  // data interval [x_i, x_{i+1}] holding the grid point
  for (std::size_t k = 0; k < profile.z_left_m.size(); ++k) {
    const double x = grid_x_m(profile, k);
    while (i + 2 < n && x_m[i + 1] <= x) ++i;
    const double f = std::clamp((x - x_m[i]) / (x_m[i + 1] - x_m[i]), 0.0, 1.0);
    profile.z_left_m[k] = z_left_m[i] + f * (z_left_m[i + 1] - z_left_m[i]);
    profile.z_right_m[k] = z_right_m[i] + f * (z_right_m[i + 1] - z_right_m[i]);
  }
  return profile;
}

void apply_tyre_envelope(RoadProfile& profile, double contact_length_m) {
  if (!(std::isfinite(contact_length_m) && contact_length_m >= 0.0)) {
    invalid("tyre contact_length_m = " + std::to_string(contact_length_m) + ": must be >= 0");
  }
  const double half_steps = std::round(contact_length_m / (2.0 * profile.dx_m));
  if (half_steps < 1.0 || profile.z_left_m.size() < 2) return;
  const auto h = static_cast<std::size_t>(half_steps);
  profile.z_left_m = trapezoid_average(profile.z_left_m, h);
  profile.z_right_m = trapezoid_average(profile.z_right_m, h);
}

void blend_in(RoadProfile& profile, double blend_length_m) {
  if (!(std::isfinite(blend_length_m) && blend_length_m >= 0.0)) {
    invalid("road blend_length_m = " + std::to_string(blend_length_m) + ": must be >= 0");
  }
  if (blend_length_m == 0.0) return;
  for (std::size_t k = 0; k < profile.z_left_m.size(); ++k) {
    const double s_m = static_cast<double>(k) * profile.dx_m;
    if (s_m >= blend_length_m) break;
    const double weight = 0.5 * (1.0 - std::cos(kPi * s_m / blend_length_m));
    profile.z_left_m[k] *= weight;
    profile.z_right_m[k] *= weight;
  }
}

}  // namespace hydroride
