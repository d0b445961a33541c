// The Ceres problem behind a damper fit (internal to hydroride::optimize): one residual
// block per bench sample over seven one-value parameter blocks, one per coefficient, so
// each can be bounded, held constant or left out of the covariance on its own. The
// solver sees each coefficient divided by its solver scale (damper_fit_force.hpp).
#pragma once

#include <ceres/ceres.h>

#include <array>
#include <string>
#include <vector>

#include "hydroride/optimize/fit/bench_data.hpp"
#include "hydroride/optimize/fit/damper_fit.hpp"
#include "hydroride/optimize/fit/damper_fit_force.hpp"

namespace hydroride::optimize::detail {

// r = F_model(v, x_e; coefficients) - F_measured (N), the force from damper_force_N.
class BenchResidual {
 public:
  BenchResidual(const DamperGeometry& geometry, double velocity_mps, double opening, double force_N)
      : geometry_(geometry), velocity_mps_(velocity_mps), opening_(opening), force_N_(force_N) {}

  template <typename T>
  bool operator()(const T* kd, const T* kc, const T* ke, const T* ne, const T* lam, const T* fric,
                  const T* relief, T* residual) const {
    const T* scaled[kCoefficients] = {kd, kc, ke, ne, lam, fric, relief};
    DamperCoefficients<T> c;
    for (std::size_t k = 0; k < kCoefficients; ++k) c[k] = scaled[k][0] * coefficient_info(k).solver_scale;
    residual[0] = damper_force_N(geometry_, c, velocity_mps_, opening_) - force_N_;
    return true;
  }

 private:
  const DamperGeometry geometry_;
  const double velocity_mps_;
  const double opening_;
  const double force_N_;
};

class FitProblem {
 public:
  FitProblem(const DamperGeometry& geometry, const BenchData& data, const LossSpec& loss,
             const std::array<bool, kCoefficients>& free, const DamperCoefficients<double>& initial);
  FitProblem(const FitProblem&) = delete;
  FitProblem& operator=(const FitProblem&) = delete;

  ceres::Problem& problem() { return problem_; }
  double* block(std::size_t k) { return &solver_values_[k]; }
  bool is_free(std::size_t k) const { return free_[k]; }
  // Coefficients in SI units, to and from the solver's scaled values.
  void set(const DamperCoefficients<double>& coefficients);
  DamperCoefficients<double> get() const;

 private:
  std::array<double, kCoefficients> solver_values_{};
  std::array<bool, kCoefficients> free_{};
  ceres::Problem problem_;
};

// Standard errors (SI units, NaN where not available), the correlation of the free
// coefficients that have one, and warnings naming what the data cannot determine.
struct Uncertainty {
  DamperCoefficients<double> std_error{};
  std::vector<std::size_t> correlated;             // coefficient indices of `correlation`
  std::vector<std::vector<double>> correlation;
  std::vector<std::string> warnings;
};

// From the problem at its solution: the Jacobian's null space names coefficients the data
// cannot tell apart (they are then held fixed), ceres::Covariance gives the unit-weight
// covariance of the rest, scaled by sigma_N^2. Leaves those coefficients constant.
Uncertainty estimate_uncertainty(FitProblem& fit, double sigma_N);

}  // namespace hydroride::optimize::detail
