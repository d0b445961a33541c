// ISO 8608 roads as filtered white noise (docs/model.md 4.1, the paper's eq. 12 in space):
//   dz/dx = -2 pi n00 z + 2 pi n0 sqrt(G_d(n0)) w(x),   w of one-sided PSD 1,
// an Ornstein-Uhlenbeck process of stationary variance pi n0^2 G_d(n0) / (2 n00). It is
// sampled exactly, z_{j+1} = e^{-a dx} z_j + sigma sqrt(1 - e^{-2 a dx}) N_j with
// a = 2 pi n00, and started from N(0, sigma^2), so the statistics hold at any dx.
//
// Left and right: the left track is one such process; the right track mixes it with an
// independent one of the same law, z_R = rho z_L + sqrt(1 - rho^2) z_ind (rho =
// p.noise_track_correlation, 0 by default: the paper's independent tracks).
#include <cmath>
#include <stdexcept>
#include <string>

#include "hydroride/constants.hpp"
#include "hydroride/road.hpp"
#include "road_random.hpp"

namespace hydroride {

double filtered_noise_variance_m2(const Iso8608Params& p) {
  const double n0 = kIso8608N0_cycles_per_m;
  return kPi * n0 * n0 * iso8608_gd_n0_m3(p.road_class, p.level) /
         (2.0 * kFilteredNoiseN00_cycles_per_m);
}

RoadProfile iso8608_filtered_noise(const Iso8608Params& p, double x_start_m, double length_m,
                                   double dx_m, std::uint64_t seed) {
  const std::size_t samples = road_sample_count(length_m, dx_m);
  if (!std::isfinite(x_start_m)) throw std::invalid_argument("road x_start_m must be finite");
  if (p.waviness != 2.0) {
    throw std::invalid_argument("filtered noise: waviness = " + std::to_string(p.waviness) +
                                ": the first-order filter gives w = 2 only");
  }
  const double rho = p.noise_track_correlation;
  if (!(rho >= 0.0 && rho <= 1.0)) {
    throw std::invalid_argument("filtered noise: noise_track_correlation = " + std::to_string(rho) +
                                ": must be in [0, 1]");
  }
  const double sigma_m = std::sqrt(filtered_noise_variance_m2(p));
  const double decay = std::exp(-2.0 * kPi * kFilteredNoiseN00_cycles_per_m * dx_m);
  // sqrt(1 - decay^2) via expm1 stays accurate when dx is tiny and decay is close to 1.
  const double innovation_m =
      sigma_m * std::sqrt(-std::expm1(-4.0 * kPi * kFilteredNoiseN00_cycles_per_m * dx_m));
  const double mix = std::sqrt(1.0 - rho * rho);

  RoadProfile profile;
  profile.x_start_m = x_start_m;
  profile.dx_m = dx_m;
  profile.z_left_m.resize(samples);
  profile.z_right_m.resize(samples);
  road_detail::RoadRandom random(seed);
  // Each normal pair drives the left process and the independent one at the same sample.
  auto start = random.normal_pair();
  double left_m = sigma_m * start.first;
  double own_m = sigma_m * start.second;
  for (std::size_t j = 0;; ++j) {
    profile.z_left_m[j] = left_m;
    profile.z_right_m[j] = rho * left_m + mix * own_m;
    if (j + 1 == samples) break;
    const auto noise = random.normal_pair();
    left_m = decay * left_m + innovation_m * noise.first;
    own_m = decay * own_m + innovation_m * noise.second;
  }
  return profile;
}

}  // namespace hydroride
