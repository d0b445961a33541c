// The damper fit (damper_fit.hpp): the checks on what is asked of the data, the Ceres
// problem and its starts, and the statistics of the best solution.
#include "hydroride/optimize/fit/damper_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <glog/logging.h>

#include "damper_fit_problem.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/fit/damper_fit_stats.hpp"

namespace hydroride::optimize {

namespace detail {

namespace {

ceres::LossFunction* make_loss(const LossSpec& loss) {
  switch (loss.kind) {
    case LossKind::huber: return new ceres::HuberLoss(loss.scale_N);
    case LossKind::cauchy: return new ceres::CauchyLoss(loss.scale_N);
    case LossKind::soft_l1: return new ceres::SoftLOneLoss(loss.scale_N);
    case LossKind::none: break;
  }
  return nullptr;
}

}  // namespace

FitProblem::FitProblem(const DamperGeometry& geometry, const BenchData& data, const LossSpec& loss,
                       const std::array<bool, kCoefficients>& free,
                       const DamperCoefficients<double>& initial)
    : free_(free) {
  set(initial);
  // One loss object for every residual: the problem owns it and deletes it once.
  ceres::LossFunction* robust = make_loss(loss);
  for (std::size_t i = 0; i < data.size(); ++i) {
    auto* cost = new ceres::AutoDiffCostFunction<BenchResidual, 1, 1, 1, 1, 1, 1, 1, 1>(
        new BenchResidual(geometry, data.velocity_mps[i], data.opening[i], data.force_N[i]));
    problem_.AddResidualBlock(cost, robust, block(0), block(1), block(2), block(3), block(4), block(5),
                              block(6));
  }
  for (std::size_t k = 0; k < kCoefficients; ++k) {
    const CoefficientInfo& info = coefficient_info(k);
    if (!free_[k]) {
      // A fixed coefficient keeps the file's value even outside the fit's range, so it
      // gets no bounds (Ceres rejects a constant block that violates its bounds).
      problem_.SetParameterBlockConstant(block(k));
      continue;
    }
    problem_.SetParameterLowerBound(block(k), 0, info.lower / info.solver_scale);
    problem_.SetParameterUpperBound(block(k), 0, info.upper / info.solver_scale);
  }
}

void FitProblem::set(const DamperCoefficients<double>& coefficients) {
  for (std::size_t k = 0; k < kCoefficients; ++k)
    solver_values_[k] = coefficients[k] / coefficient_info(k).solver_scale;
}

DamperCoefficients<double> FitProblem::get() const {
  DamperCoefficients<double> c{};
  for (std::size_t k = 0; k < kCoefficients; ++k) c[k] = solver_values_[k] * coefficient_info(k).solver_scale;
  return c;
}

}  // namespace detail

namespace {

std::string number_text(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string free_keys(const FitModel& model) {
  std::string out;
  for (std::size_t k = 0; k < kCoefficients; ++k) {
    if (model.free[k]) out += (out.empty() ? "" : ", ") + std::string(coefficient_info(k).key);
  }
  return out;
}

// The initial guesses. The relief starts just below the largest measured pressure drop,
// so the samples on the relief plateau are capped from the first iteration: started
// above them, the relief would have no gradient and never move.
std::vector<DamperCoefficients<double>> make_starts(const DamperCoefficients<double>& file,
                                                    const FitModel& model, const BenchData& data,
                                                    const DamperGeometry& geometry, bool multi_start) {
  DamperCoefficients<double> base = file;
  if (model.free[kReliefPressure]) {
    double largest_N = 0.0;
    for (const double f : data.force_N) largest_N = std::max(largest_N, std::abs(f));
    base[kReliefPressure] = std::min(file[kReliefPressure], 0.9 * largest_N / geometry.annulus_area_m2);
  }
  for (std::size_t k = 0; k < kCoefficients; ++k) {
    if (model.free[k]) base[k] = std::clamp(base[k], coefficient_info(k).lower, coefficient_info(k).upper);
  }
  if (!multi_start) return {base};

  // The force is monotone in each discharge coefficient but not convex in them, and the
  // flow exponent trades off against all three: a small grid of starts covers both.
  std::vector<double> exponents{base[kFlowExponent]};
  if (model.free[kFlowExponent]) {
    for (const double n : {1.5, 2.5}) {
      if (std::abs(n - base[kFlowExponent]) > 0.1) exponents.push_back(n);
    }
  }
  std::vector<DamperCoefficients<double>> starts;
  for (const double n : exponents) {
    for (const double factor : {1.0, 0.6, 1.5}) {
      DamperCoefficients<double> start = base;
      start[kFlowExponent] = n;
      for (const std::size_t k : {kOrificeDischarge, kCheckDischarge, kValveDischarge}) {
        if (model.free[k])
          start[k] = std::clamp(base[k] * factor, coefficient_info(k).lower, coefficient_info(k).upper);
      }
      starts.push_back(start);
    }
  }
  return starts;
}

ceres::Solver::Options solver_options(int max_iterations) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;  // a few columns, a few hundred rows
  options.max_num_iterations = max_iterations;
  // Tight: noise-free bench data must give the coefficients to far better than 0.1 %.
  options.function_tolerance = 1e-15;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-13;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;  // deterministic, and the problem is too small to share
  // SILENT covers the per-iteration report, not glog's own lines (a start that stops on
  // invalid steps logs an ERROR to stderr): the fit reports each start's termination
  // itself, and an error is one line, so glog keeps only what ends the process.
  FLAGS_minloglevel = google::GLOG_FATAL;
  return options;
}

// Holds back the coefficients that the strut or the data give no handle on, with a note
// saying why, instead of leaving them to a rank-deficiency warning.
void hold_unobservable(const StrutParams& strut, const BenchData& data, FitModel& model,
                       std::vector<std::string>& notes) {
  const auto hold = [&](std::size_t k, const std::string& why) {
    if (!model.free[k]) return;
    model.free[k] = false;
    notes.push_back(std::string(coefficient_info(k).key) + " held at the strut file's value " +
                    number_text(coefficients_of(strut)[k]) + ": " + why);
  };
  if (strut.orifice_count == 0) hold(kOrificeDischarge, "the strut has no damping orifices");
  if (strut.check_valve_count == 0) hold(kCheckDischarge, "the strut has no check valves");
  const bool compression = std::any_of(data.velocity_mps.begin(), data.velocity_mps.end(),
                                       [](double v) { return v > 0.0; });
  if (!compression)
    hold(kCheckDischarge, "no sample is in compression (v > 0), where the check valves open");
}

}  // namespace

const CoefficientEstimate& DamperFit::coefficient(std::string_view key) const {
  for (const auto& c : coefficients) {
    if (c.key == key) return c;
  }
  throw std::out_of_range("no fit coefficient " + std::string(key));
}

namespace {

// The estimate of every coefficient: the file's value, the fitted one and, for a free one,
// its standard error and 95% interval (`t95`: Student's t for the fit's degrees of
// freedom), with a note for one that ends on a bound of its range.
void add_estimates(DamperFit& fit, const FitModel& model, const DamperCoefficients<double>& file,
                   const DamperCoefficients<double>& solution, const detail::Uncertainty& uncertainty, double t95) {
  for (std::size_t k = 0; k < kCoefficients; ++k) {
    const CoefficientInfo& info = coefficient_info(k);
    CoefficientEstimate estimate;
    estimate.key = std::string(info.key);
    estimate.free = model.free[k];
    estimate.initial = file[k];
    estimate.value = solution[k];
    if (estimate.free) {
      estimate.std_error = uncertainty.std_error[k];
      estimate.ci95_low = estimate.value - t95 * estimate.std_error;
      estimate.ci95_high = estimate.value + t95 * estimate.std_error;
      const double tolerance = 1e-8 * info.solver_scale;
      estimate.at_bound = estimate.value <= info.lower + tolerance || estimate.value >= info.upper - tolerance;
      if (estimate.at_bound)
        fit.notes.push_back(estimate.key + " = " + number_text(estimate.value) +
                            " sits on a bound of its range [" + number_text(info.lower) + ", " +
                            number_text(info.upper) + "]: its standard error assumes an unconstrained minimum");
    }
    fit.coefficients.push_back(estimate);
  }
}

}  // namespace

DamperFit fit_damper(const StrutParams& strut, const BenchData& data, const FitOptions& options) {
  if (strut.type != StrutType::hydropneumatic)
    throw InputError("the damper fit needs a hydropneumatic strut: a type = \"linear\" strut has no orifices");
  DamperFit fit;
  fit.notes = data.notes;
  FitModel model = options.model;
  hold_unobservable(strut, data, model, fit.notes);
  const std::size_t p = model.free_count();
  if (p == 0) throw InputError("--model " + model.name + ": no coefficient is left free to fit");
  const auto moving = static_cast<std::size_t>(std::count_if(
      data.velocity_mps.begin(), data.velocity_mps.end(), [](double v) { return v != 0.0; }));
  if (moving < p + 1) {
    throw InputError(data.source + ": " + std::to_string(moving) +
                     " samples with the damper in motion, but the " + model.name + " model's " +
                     std::to_string(p) + " free coefficients (" + free_keys(model) + ") need at least " +
                     std::to_string(p + 1));
  }

  const DamperGeometry geometry = DamperGeometry::of(strut);
  const DamperCoefficients<double> file = coefficients_of(strut);
  const auto starts = make_starts(file, model, data, geometry, options.multi_start);
  detail::FitProblem problem(geometry, data, options.loss, model.free, starts.front());
  const ceres::Solver::Options solver = solver_options(options.max_iterations);
  std::string best_report;
  bool have_best = false;
  for (std::size_t s = 0; s < starts.size(); ++s) {
    problem.set(starts[s]);
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem.problem(), &summary);
    SolverStart run;
    run.initial = starts[s];
    run.solution = problem.get();
    run.initial_cost = summary.initial_cost;
    run.final_cost = summary.final_cost;
    run.termination = ceres::TerminationTypeToString(summary.termination_type);
    run.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
    const bool usable = summary.termination_type != ceres::FAILURE && std::isfinite(summary.final_cost);
    if (usable && (!have_best || run.final_cost < fit.starts[fit.best_start].final_cost)) {
      have_best = true;
      fit.best_start = s;
      best_report = summary.BriefReport();
    }
    fit.starts.push_back(run);
  }
  const SolverStart& best = fit.starts[fit.best_start];
  problem.set(best.solution);
  fit.model_name = model.name;
  fit.loss = options.loss.text();
  fit.termination = best.termination;
  fit.converged = best.termination == "CONVERGENCE";
  fit.solver_report = best_report;
  if (!fit.converged)
    fit.warnings.push_back("the solver stopped without converging (" + best.termination + " after " +
                           std::to_string(best.iterations) + " iterations): the estimates are not a minimum");

  // Residuals and goodness of fit over every sample used, outliers included.
  const std::size_t n = data.size();
  fit.samples_used = n;
  fit.samples_rejected = data.rejected_rows;
  double sum_sq = 0.0, mean = 0.0, total_sq = 0.0;
  for (const double f : data.force_N) mean += f / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double model_N = damper_force_N(geometry, best.solution, data.velocity_mps[i], data.opening[i]);
    const double r = data.force_N[i] - model_N;
    fit.model_force_N.push_back(model_N);
    fit.residual_N.push_back(r);
    sum_sq += r * r;
    total_sq += (data.force_N[i] - mean) * (data.force_N[i] - mean);
    fit.max_residual_N = std::max(fit.max_residual_N, std::abs(r));
  }
  // A residual that overflows (a force of 1e308 N) leaves no fit to report: rmse inf and
  // R^2 NaN are no result, whatever the solver's termination said.
  if (!have_best || !std::isfinite(sum_sq) || !std::isfinite(total_sq)) {
    std::size_t worst = 0;
    for (std::size_t i = 1; i < n; ++i) {
      if (!(std::abs(data.force_N[i]) <= std::abs(data.force_N[worst]))) worst = i;
    }
    throw InputError(data.source + ": the fit's residuals are not finite (the largest force, " +
                     number_text(data.force_N[worst]) + " N at sample " + std::to_string(worst + 1) +
                     ", is out of any damper's range): no fit");
  }
  fit.rmse_N = std::sqrt(sum_sq / static_cast<double>(n));
  fit.r2 = total_sq > 0.0 ? 1.0 - sum_sq / total_sq : 0.0;
  fit.residual_sigma_N = residual_sigma(fit.residual_N, p, options.loss.kind != LossKind::none);
  double inlier_sq = 0.0;
  for (const double r : fit.residual_N) {
    const bool outlier = std::abs(r) > 3.0 * fit.residual_sigma_N;
    fit.outliers += outlier ? 1 : 0;
    inlier_sq += outlier ? 0.0 : r * r;
  }
  fit.rmse_inliers_N = fit.outliers < n ? std::sqrt(inlier_sq / static_cast<double>(n - fit.outliers)) : 0.0;

  const detail::Uncertainty uncertainty = detail::estimate_uncertainty(problem, fit.residual_sigma_N);
  fit.warnings.insert(fit.warnings.end(), uncertainty.warnings.begin(), uncertainty.warnings.end());
  for (const std::size_t k : uncertainty.correlated) fit.correlation_keys.emplace_back(coefficient_info(k).key);
  fit.correlation = uncertainty.correlation;

  add_estimates(fit, model, file, best.solution, uncertainty, student_t_two_sided(0.95, n - p));
  fit.fitted = with_coefficients(strut, best.solution);
  return fit;
}

}  // namespace hydroride::optimize
