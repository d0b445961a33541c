// The orifice damper's statistical linearisation and the fixed point of the dampers with
// the velocities they produce (spectral.hpp, docs/model.md 13).
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "hydroride/constants.hpp"
#include "hydroride/spectral.hpp"
#include "hydroride/spectral_grid.hpp"

namespace hydroride {

namespace {

constexpr int kGaussIntervals = 2000;  // Simpson intervals per side of v = 0, even
constexpr double kGaussReach = 10.0;   // in sigma: the rest is below e^-50

// exp(-u^2 / 2) at u = k * reach / intervals: the Gaussian's shape on the quadrature's
// nodes does not depend on sigma, so it is tabulated once (4000 exponentials saved per
// damper per iteration).
const std::array<double, kGaussIntervals + 1>& gauss_shape() {
  static const std::array<double, kGaussIntervals + 1> table = [] {
    std::array<double, kGaussIntervals + 1> t{};
    for (int k = 0; k <= kGaussIntervals; ++k) {
      const double u = k * kGaussReach / kGaussIntervals;
      t[k] = std::exp(-0.5 * u * u);
    }
    return t;
  }();
  return table;
}

// c_eq by Simpson's rule on every `stride`-th node of the full quadrature (stride 1: the
// full rule; kGaussIntervals / stride must stay even).
double statistical_damping(const StrutModel& strut, double opening, double sigma_v_mps, int stride) {
  // E[F v] = integral of F(v) v phi(v) dv by Simpson's rule on each side of v = 0 (where
  // the check valves switch).
  const auto& shape = gauss_shape();
  const int intervals = kGaussIntervals / stride;
  const double h = kGaussReach * sigma_v_mps / intervals;
  const double norm = 1.0 / (sigma_v_mps * std::sqrt(2.0 * kPi));
  double sum = 0.0;
  for (const double side : {1.0, -1.0}) {
    for (int k = 0; k <= intervals; ++k) {
      const double v = side * k * h;
      const double simpson = (k == 0 || k == intervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      sum += simpson * strut.damper_force_N(v, opening) * v * (norm * shape[k * stride]);
    }
  }
  const double expectation = sum * h / 3.0;
  return expectation / (sigma_v_mps * sigma_v_mps);
}

}  // namespace

double statistical_damping_Nspm(const StrutModel& strut, double opening, double sigma_v_mps) {
  if (!(sigma_v_mps > 0.0)) throw std::invalid_argument("statistical_damping_Nspm: sigma must be > 0");
  return statistical_damping(strut, opening, sigma_v_mps, 1);
}

namespace {

// Anderson acceleration (type II, Walker and Ni 2011) of the fixed point x = G(x), x the
// logarithms of the statistical dampers: the next x from the last few steps' residuals
// f = G(x) - x, relaxed by kMixing. G's slope is about -1/2 (c_eq grows as sigma_v, which
// falls roughly as c^-1/2), so the relaxed plain step x + f / (1 - (-1/2)) alone nearly
// lands on the root; the history takes out the struts' coupling.
class AndersonStep {
 public:
  explicit AndersonStep(int size) : size_(size) {}

  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& f) {
    if (has_last_) {
      dx_.push_back(x - last_x_);
      df_.push_back(f - last_f_);
      if (static_cast<int>(dx_.size()) > kHistory) {
        dx_.erase(dx_.begin());
        df_.erase(df_.begin());
      }
    }
    last_x_ = x;
    last_f_ = f;
    has_last_ = true;
    Eigen::VectorXd step = kMixing * f;
    if (!dx_.empty()) {
      const int m = static_cast<int>(dx_.size());
      Eigen::MatrixXd dx(size_, m), df(size_, m);
      for (int j = 0; j < m; ++j) {
        dx.col(j) = dx_[j];
        df.col(j) = df_[j];
      }
      const Eigen::VectorXd gamma = df.colPivHouseholderQr().solve(f);
      const Eigen::VectorXd accelerated = step - (dx + kMixing * df) * gamma;
      if (accelerated.allFinite()) step = accelerated;
    }
    // No more than a factor e per step: a poor history must not throw c far off.
    for (int i = 0; i < size_; ++i) step[i] = std::clamp(step[i], -1.0, 1.0);
    return x + step;
  }

 private:
  static constexpr int kHistory = 3;
  static constexpr double kMixing = 2.0 / 3.0;
  int size_;
  bool has_last_ = false;
  Eigen::VectorXd last_x_, last_f_;
  std::vector<Eigen::VectorXd> dx_, df_;
};

}  // namespace

namespace {

// A coarse grid for the first passes: a quarter of a full pass's cost, and a fixed point
// within the full grid's tolerance of the full grid's on the reference truck (at 50
// points per decade it is not: the full grid then takes 3 passes instead of 1). Its c_eq
// take every 10th node of the damper quadrature (a tenth of its force evaluations, a
// difference far below kCoarseTolerance for a smooth law). The full grid's passes, with
// the full quadrature, start there and decide.
constexpr int kCoarsePointsPerDecade = 100;
constexpr double kCoarseTolerance = 1e-4;
constexpr int kCoarseQuadratureStride = 10;
static_assert(kGaussIntervals % (2 * kCoarseQuadratureStride) == 0, "Simpson needs an even count");

// Iterates c (the statistical corners of e.damper_Nspm) on `grid` until no c_eq(sigma_v(c))
// differs from its c by more than `tolerance`, counting passes into e.iterations; c_eq
// by statistical_damping at `stride`.
bool iterate_dampers(const LinearTruck& truck, const SpectralGrid& grid, const std::vector<int>& statistical,
                     double tolerance, int stride, int max_iterations, EquivalentLinearSystem& e) {
  const int n = static_cast<int>(statistical.size());
  AndersonStep anderson(n);
  Eigen::VectorXd x(n), f(n);
  while (e.iterations < max_iterations) {
    ++e.iterations;
    const auto sigma = strut_velocity_rms(truck, e.system, grid);
    double change = 0.0;
    for (int j = 0; j < n; ++j) {
      const int i = statistical[j];
      const double wanted =
          statistical_damping(truck.struts[i], truck.valve_opening[i], std::max(sigma[i], 1e-9), stride);
      change = std::max(change, std::abs(wanted - e.damper_Nspm[i]) / e.damper_Nspm[i]);
      x[j] = std::log(e.damper_Nspm[i]);
      f[j] = std::log(wanted) - x[j];
    }
    e.last_change = change;
    const Eigen::VectorXd next = anderson.next(x, f);
    for (int j = 0; j < n; ++j) e.damper_Nspm[statistical[j]] = std::exp(next[j]);
    e.system = assemble_linear_system(truck, e.damper_Nspm);
    if (change <= tolerance) return true;
  }
  return false;
}

}  // namespace

EquivalentLinearSystem equivalent_linear_system(const LinearTruck& truck, const RoadSpectrum& road,
                                                double speed_mps, double tolerance,
                                                int max_iterations) {
  // One grid for every pass: the road's side of the integrals does not change.
  const SpectralGrid grid = spectral_grid(road, speed_mps, truck.wheelbase_m, kSpectralPointsPerDecade);
  EquivalentLinearSystem e;
  std::vector<int> statistical;
  for (int i = 0; i < kCorners; ++i) {
    switch (truck.damper[i]) {
      case DamperLinearisation::linear: e.damper_Nspm[i] = truck.linear_c_Nspm[i]; break;
      case DamperLinearisation::ideal_active: e.damper_Nspm[i] = 0.0; break;
      case DamperLinearisation::statistical:
        statistical.push_back(i);
        e.damper_Nspm[i] = statistical_damping_Nspm(truck.struts[i], truck.valve_opening[i], 0.1);
        break;
    }
  }
  e.system = assemble_linear_system(truck, e.damper_Nspm);
  if (!statistical.empty()) {
    // Each pass needs only the struts' velocities; every output waits for the last system.
    // The coarse passes only find a start: whether they settle does not matter, the full
    // grid's passes decide.
    const SpectralGrid coarse = spectral_grid(road, speed_mps, truck.wheelbase_m, kCoarsePointsPerDecade);
    iterate_dampers(truck, coarse, statistical, std::max(tolerance, kCoarseTolerance), kCoarseQuadratureStride,
                    max_iterations, e);
    e.converged = iterate_dampers(truck, grid, statistical, tolerance, 1, max_iterations, e);
  }
  e.rms = spectral_rms(truck, e.system, grid);
  return e;
}

}  // namespace hydroride
