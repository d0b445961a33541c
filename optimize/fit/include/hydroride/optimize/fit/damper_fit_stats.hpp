// The statistics a damper fit reports beyond what Ceres gives: Student's t quantile for
// confidence intervals, and the residual standard deviation that scales Ceres'
// unit-weight covariance (plain, or robust against the outliers a robust loss ignores).
#pragma once

#include <cstddef>
#include <vector>

namespace hydroride::optimize {

// The two-sided quantile t with P(|T| < t) = `probability` for Student's t with
// `dof` >= 1 degrees of freedom (0.95 gives 12.706 at 1 dof, 1.96 at infinity). Exact
// for integer dof: the closed-form CDF (Abramowitz & Stegun 26.7.3-4), bisected.
double student_t_two_sided(double probability, std::size_t dof);

// Residual standard deviation with `parameters` fitted coefficients.
// Plain: sqrt(sum r^2 / (N - p)) (= sqrt(2 cost / (N - p)) for least squares).
// Robust: the residuals within 3 sigma_0 of zero, sigma_0 = 1.4826 median |r| (the MAD
// of a normal sample), give sqrt(sum r^2 / ((n - p) 0.97334)); 0.97334 is the variance
// of a unit normal cut at +-3, so the estimate is unbiased for Gaussian noise while the
// gross outliers do not inflate it.
double residual_sigma(const std::vector<double>& residuals, std::size_t parameters, bool robust);

}  // namespace hydroride::optimize
