// Student's t quantile and the residual standard deviations of damper_fit_stats.hpp.
#include "hydroride/optimize/fit/damper_fit_stats.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "hydroride/constants.hpp"

namespace hydroride::optimize {

namespace {

// P(|T| < t) for integer dof (A&S 26.7.3 odd, 26.7.4 even), theta = atan(t / sqrt(dof)).
double two_sided_cdf(double t, std::size_t dof) {
  const double theta = std::atan(t / std::sqrt(static_cast<double>(dof)));
  const double s = std::sin(theta), c = std::cos(theta), c2 = c * c;
  if (dof % 2 == 0) {
    double term = 1.0, sum = 1.0;
    for (std::size_t k = 2; k + 2 <= dof; k += 2) {
      term *= static_cast<double>(k - 1) / static_cast<double>(k) * c2;
      sum += term;
    }
    return s * sum;
  }
  if (dof == 1) return 2.0 * theta / kPi;
  double term = c, sum = c;
  for (std::size_t k = 3; k + 2 <= dof; k += 2) {
    term *= static_cast<double>(k - 1) / static_cast<double>(k) * c2;
    sum += term;
  }
  return 2.0 / kPi * (theta + s * sum);
}

}  // namespace

double student_t_two_sided(double probability, std::size_t dof) {
  assert(dof >= 1 && probability > 0.0 && probability < 1.0);
  // Beyond 10^5 dof the t and normal quantiles agree to 1e-5: cap the series' length.
  dof = std::min<std::size_t>(dof, 100000);
  double lo = 0.0, hi = 1.0;
  while (two_sided_cdf(hi, dof) < probability) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (two_sided_cdf(mid, dof) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double residual_sigma(const std::vector<double>& residuals, std::size_t parameters, bool robust) {
  const std::size_t n = residuals.size();
  assert(n > parameters);
  double sum = 0.0;
  for (const double r : residuals) sum += r * r;
  const double plain = std::sqrt(sum / static_cast<double>(n - parameters));
  if (!robust) return plain;

  std::vector<double> magnitude(n);
  std::transform(residuals.begin(), residuals.end(), magnitude.begin(), [](double r) { return std::abs(r); });
  std::nth_element(magnitude.begin(), magnitude.begin() + n / 2, magnitude.end());
  const double sigma0 = 1.4826 * magnitude[n / 2];
  double inlier_sum = 0.0;
  std::size_t inliers = 0;
  for (const double r : residuals) {
    if (std::abs(r) <= 3.0 * sigma0) {
      inlier_sum += r * r;
      ++inliers;
    }
  }
  // An exact fit (sigma0 = 0), or too few inliers to count, leaves the plain estimate.
  if (!(sigma0 > 0.0) || inliers <= parameters) return plain;
  return std::sqrt(inlier_sum / (static_cast<double>(inliers - parameters) * 0.97334));
}

}  // namespace hydroride::optimize
