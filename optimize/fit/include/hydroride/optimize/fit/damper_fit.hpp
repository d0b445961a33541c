// Fitting the orifice damper of docs/model.md 3.2 to bench data (docs/model.md 8) with Ceres:
// nonlinear least squares with automatic derivatives, one residual per sample, every
// coefficient bounded to its physical range, an optional robust loss, several starts when
// the flow exponent is free, and standard errors and correlations from ceres::Covariance
// scaled by the residual variance. The geometry (areas, diameters, counts) comes from the
// strut file; the model says which coefficients are free and which keep the file's value.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "hydroride/optimize/fit/bench_data.hpp"
#include "hydroride/optimize/fit/damper_fit_force.hpp"
#include "hydroride/strut.hpp"

namespace hydroride::optimize {

// Which coefficients are free. `orifice`: K_d, K_c, K_e (flow exponent 2 or the file's,
// no laminar, friction or relief change); `full`: all seven.
struct FitModel {
  std::string name = "orifice";
  std::array<bool, kCoefficients> free{};

  static FitModel orifice();
  static FitModel full();
  // "orifice" or "full"; an InputError names --model and the choices otherwise.
  static FitModel named(std::string_view name);
  // Frees or fixes one coefficient by its strut-file key (InputError naming `option`
  // and the known keys when the key is not a fit coefficient). Renames the model
  // "<name>+key" or "<name>-key" so reports say what was fitted.
  void set_free(std::string_view key, bool is_free, std::string_view option);
  std::size_t free_count() const;
};

enum class LossKind { none, huber, cauchy, soft_l1 };

// The robust loss and its scale a (N): residuals well below a count as in least squares,
// larger ones less (Huber: linearly, soft-L1: about linearly, Cauchy: logarithmically).
struct LossSpec {
  LossKind kind = LossKind::none;
  double scale_N = 0.0;
  // "none", "huber:2000", "cauchy:2000", "soft_l1:2000" (scale in N); an InputError
  // names --loss otherwise.
  static LossSpec parse(std::string_view text);
  std::string text() const;
};

struct FitOptions {
  FitModel model = FitModel::orifice();
  LossSpec loss;
  int max_iterations = 200;
  // Start from several initial guesses (discharge coefficients x0.6, x1, x1.5 and, with
  // a free flow exponent, n_e = file, 1.5, 2.5) and keep the lowest cost; false: one start
  // from the strut file's values.
  bool multi_start = true;
};

inline constexpr double kNotAvailable = std::numeric_limits<double>::quiet_NaN();

struct CoefficientEstimate {
  std::string key;
  bool free = false;
  double initial = 0.0;                 // the strut file's value
  double value = 0.0;                   // the estimate, or the file's value when fixed
  double std_error = kNotAvailable;     // NaN when fixed or not determined by the data
  double ci95_low = kNotAvailable;      // value -/+ t(0.975, N - p) std_error
  double ci95_high = kNotAvailable;
  bool at_bound = false;                // the estimate sits on a bound of its range
};

// One run of the solver from one initial guess.
struct SolverStart {
  DamperCoefficients<double> initial{};
  DamperCoefficients<double> solution{};
  double initial_cost = 0.0;            // Ceres' cost: 1/2 sum of rho(r^2), N^2
  double final_cost = 0.0;
  std::string termination;              // CONVERGENCE, NO_CONVERGENCE, ...
  int iterations = 0;
};

struct DamperFit {
  std::string model_name;
  std::string loss;
  std::vector<CoefficientEstimate> coefficients;  // all seven, in DamperCoefficient order
  StrutParams fitted;                             // the input strut with the estimates in

  std::vector<double> model_force_N;              // per sample
  std::vector<double> residual_N;                 // data - model, per sample
  double rmse_N = 0.0;                            // over every sample, outliers included
  double rmse_inliers_N = 0.0;                    // over the samples within 3 s
  double r2 = 0.0;
  double max_residual_N = 0.0;
  // s, the residual standard deviation that scales the unit-weight covariance: from the
  // cost for plain least squares, from the inliers (MAD-trimmed) with a robust loss.
  double residual_sigma_N = 0.0;
  std::size_t samples_used = 0;
  std::size_t samples_rejected = 0;               // bad rows left out by the reader
  std::size_t outliers = 0;                       // |residual| > 3 s

  std::vector<SolverStart> starts;
  std::size_t best_start = 0;
  std::string termination;                        // of the best start
  bool converged = false;
  std::string solver_report;                      // Ceres' brief report of the best start

  // Correlation of the estimates of the free coefficients that have a standard error.
  std::vector<std::string> correlation_keys;
  std::vector<std::vector<double>> correlation;
  std::vector<std::string> warnings;              // what a user must read before trusting it
  std::vector<std::string> notes;                 // what was done on the user's behalf

  // The sign convention the data were read in, and the same fit of the data mirrored
  // (velocity and force negated; check_sign_convention): NaN until checked.
  std::string convention = "compression-positive";
  double r2_mirrored = kNotAvailable;
  double rmse_mirrored_N = kNotAvailable;
  bool mirrored_fits_better = false;

  const CoefficientEstimate& coefficient(std::string_view key) const;
};

// Fits the damper of `strut` (a hydro-pneumatic strut) to `data`. Throws InputError when
// the strut is linear, no coefficient is free, or there are too few samples in motion
// for the free coefficients (the message says how many are needed).
DamperFit fit_damper(const StrutParams& strut, const BenchData& data, const FitOptions& options);

// Fits the mirrored data with the same options and records its R^2 and RMSE in `fit`.
// When the mirror fits markedly better (its unexplained variance 1 - R^2 under half of
// the fit's and R^2 higher by at least 0.01), the data are most likely in the other sign
// convention: a warning says so ("the data fit R^2 0.99 mirrored ...: is the table
// rebound-positive?"). A damper as stiff in rebound as in compression fits both ways
// alike and gets no warning.
void check_sign_convention(const StrutParams& strut, const BenchData& data, const FitOptions& options,
                           DamperFit& fit);

}  // namespace hydroride::optimize
