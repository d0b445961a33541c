// Standard errors and correlations of a damper fit (damper_fit_problem.hpp).
//
// Ceres' covariance is inverse(J'J) of the problem as posed, i.e. it assumes residuals of
// unit variance; ours are in newtons, so it is scaled here by s^2, the residual variance.
// A rank-deficient J has no inverse: before asking Ceres, the null space of J (its
// columns scaled to unit length, so units do not decide) names the coefficients the data
// cannot tell apart; they are held fixed and reported, and the rest get their errors.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "damper_fit_problem.hpp"

namespace hydroride::optimize::detail {

namespace {

// sqrt(Ceres' default min_reciprocal_condition_number): the singular value ratio below
// which Ceres' DENSE_SVD covariance calls J rank deficient.
constexpr double kNullSingularRatio = 1e-7;
// A component this large in a null vector means that coefficient takes part in it.
constexpr double kNullComponent = 0.1;
// Estimates correlated beyond this are as good as indistinguishable.
constexpr double kIndistinguishable = 0.999;

Eigen::MatrixXd jacobian(FitProblem& fit, const std::vector<std::size_t>& coefficients) {
  ceres::Problem::EvaluateOptions options;
  for (const std::size_t k : coefficients) options.parameter_blocks.push_back(fit.block(k));
  options.apply_loss_function = true;  // the Jacobian the robust fit actually weighs
  ceres::CRSMatrix crs;
  fit.problem().Evaluate(options, nullptr, nullptr, nullptr, &crs);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int row = 0; row < crs.num_rows; ++row) {
    for (int at = crs.rows[row]; at < crs.rows[row + 1]; ++at) dense(row, crs.cols[at]) = crs.values[at];
  }
  return dense;
}

// Groups of coefficients (indices) that the data determine only in combination, or, as
// groups of one, not at all.
std::vector<std::set<std::size_t>> undetermined_groups(FitProblem& fit,
                                                       const std::vector<std::size_t>& coefficients) {
  Eigen::MatrixXd J = jacobian(fit, coefficients);
  std::vector<std::set<std::size_t>> groups;
  std::vector<std::size_t> live;
  std::vector<Eigen::Index> live_columns;
  for (Eigen::Index c = 0; c < J.cols(); ++c) {
    const double norm = J.col(c).norm();
    if (norm == 0.0) {
      groups.push_back({coefficients[static_cast<std::size_t>(c)]});
      continue;
    }
    J.col(c) /= norm;
    live.push_back(coefficients[static_cast<std::size_t>(c)]);
    live_columns.push_back(c);
  }
  if (live.size() >= 2) {
    Eigen::MatrixXd scaled(J.rows(), static_cast<Eigen::Index>(live.size()));
    for (std::size_t i = 0; i < live.size(); ++i) scaled.col(static_cast<Eigen::Index>(i)) = J.col(live_columns[i]);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeThinV);
    const auto& sigma = svd.singularValues();
    for (Eigen::Index i = 0; i < sigma.size(); ++i) {
      if (!(sigma(i) < kNullSingularRatio * sigma(0))) continue;
      std::set<std::size_t> members;
      for (Eigen::Index j = 0; j < svd.matrixV().rows(); ++j) {
        if (std::abs(svd.matrixV()(j, i)) >= kNullComponent) members.insert(live[static_cast<std::size_t>(j)]);
      }
      // Null vectors that share a coefficient describe one tangle: merge them.
      for (auto it = groups.begin(); it != groups.end();) {
        const bool overlaps = std::any_of(it->begin(), it->end(), [&](std::size_t k) { return members.count(k) > 0; });
        if (overlaps) {
          members.insert(it->begin(), it->end());
          it = groups.erase(it);
        } else {
          ++it;
        }
      }
      groups.push_back(members);
    }
  }
  return groups;
}

std::string names(const std::set<std::size_t>& group) {
  std::string keys, symbols;
  std::size_t i = 0;
  for (const std::size_t k : group) {
    if (i > 0) {
      keys += i + 1 == group.size() ? " and " : ", ";
      symbols += ", ";
    }
    keys += coefficient_info(k).key;
    symbols += coefficient_info(k).symbol;
    ++i;
  }
  return keys + " (" + symbols + ")";
}

std::string undetermined_warning(const std::set<std::size_t>& group) {
  if (group.size() == 1) {
    return names(group) +
           " is not determined by the data: the fit does not change with it (e.g. a relief no sample "
           "reaches); it has no standard error. Fix it (--fix) or add samples that depend on it";
  }
  return "the data cannot tell apart " + names(group) +
         ": only a combination of them is determined, so they have no standard errors. Fix all but "
         "one (--fix) or add samples that separate them (more valve openings, both stroke directions)";
}

}  // namespace

Uncertainty estimate_uncertainty(FitProblem& fit, double sigma_N) {
  Uncertainty out;
  out.std_error.fill(kNotAvailable);
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < kCoefficients; ++k) {
    if (fit.is_free(k)) kept.push_back(k);
  }
  // Holding one tangle fixed can reveal none other, but check again to be sure.
  for (std::size_t pass = 0; pass < kCoefficients && !kept.empty(); ++pass) {
    const auto groups = undetermined_groups(fit, kept);
    if (groups.empty()) break;
    for (const auto& group : groups) {
      out.warnings.push_back(undetermined_warning(group));
      for (const std::size_t k : group) {
        fit.problem().SetParameterBlockConstant(fit.block(k));
        kept.erase(std::find(kept.begin(), kept.end(), k));
      }
    }
  }
  if (kept.empty()) return out;

  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  options.null_space_rank = 0;  // a singular J'J fails Compute() instead of being pseudo-inverted
  options.apply_loss_function = true;
  ceres::Covariance covariance(options);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    for (std::size_t j = i; j < kept.size(); ++j) pairs.emplace_back(fit.block(kept[i]), fit.block(kept[j]));
  }
  if (!covariance.Compute(pairs, &fit.problem())) {
    out.warnings.push_back("ceres::Covariance found J'J too ill-conditioned to invert: no standard errors");
    return out;
  }
  const std::size_t m = kept.size();
  Eigen::MatrixXd unit(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i; j < m; ++j) {
      double value = 0.0;
      covariance.GetCovarianceBlock(fit.block(kept[i]), fit.block(kept[j]), &value);
      unit(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = value;
      unit(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) = value;
    }
  }
  for (std::size_t i = 0; i < m; ++i) {
    // Solver units to SI: each coefficient is the solver's value times its scale.
    const double variance = unit(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
    out.std_error[kept[i]] = sigma_N * std::sqrt(std::max(variance, 0.0)) * coefficient_info(kept[i]).solver_scale;
  }
  out.correlated = kept;
  out.correlation.assign(m, std::vector<double>(m, 0.0));
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(j);
      out.correlation[i][j] = unit(a, b) / std::sqrt(unit(a, a) * unit(b, b));
    }
  }
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i + 1; j < m; ++j) {
      if (!(std::abs(out.correlation[i][j]) > kIndistinguishable)) continue;
      char rho[32];
      std::snprintf(rho, sizeof rho, "%.5f", out.correlation[i][j]);
      out.warnings.push_back(std::string(coefficient_info(kept[i]).key) + " and " +
                             std::string(coefficient_info(kept[j]).key) +
                             " are hard to tell apart in these data (correlation " + rho +
                             "): their estimates trade off against each other and their standard errors are large");
    }
  }
  return out;
}

}  // namespace hydroride::optimize::detail
