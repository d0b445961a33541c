// The clipped LQ law's gain (lq_gain.hpp, docs/model.md 5.3).
#include "lq_gain.hpp"

#include <Eigen/Eigenvalues>
#include <complex>

#include "linear_mechanics.hpp"

namespace hydroride::detail {

namespace {

constexpr int kStates = 2 * kDof;
// The cost's outputs: z'', theta'', phi'', the four travels and the four tyre load changes.
constexpr int kOutputs = 3 + 2 * kCorners;

}  // namespace

LqProblem lq_problem(const LaneConfig& c) {
  LinearTruck truck;
  fill_linear_mechanics(c, truck);
  const LinearSystem sys = assemble_linear_system(truck, {});  // no dampers: they are the input
  const Eigen::MatrixXd inv_mass = sys.mass.inverse();
  Eigen::MatrixXd grad(kDof, kCorners);
  for (int i = 0; i < kCorners; ++i) grad.col(i) = strut_deflection_gradient(truck, i);
  LqProblem p;
  p.a = Eigen::MatrixXd::Zero(kStates, kStates);
  p.a.topRightCorner(kDof, kDof).setIdentity();
  p.a.bottomLeftCorner(kDof, kDof) = -inv_mass * sys.stiffness;
  p.a.bottomRightCorner(kDof, kDof) = -inv_mass * sys.damping;
  // A damper force F_i on the body acts on q through -g_i (linear_model.cpp).
  p.b = Eigen::MatrixXd::Zero(kStates, kCorners);
  p.b.bottomRows(kDof) = -inv_mass * grad;

  // y = C x + D u, weighted by 1 / scale^2; the tyre load change -k_t zu - c_t zu' (the
  // road's part is the disturbance).
  const ControllerParams& w = c.control;
  Eigen::MatrixXd cy = Eigen::MatrixXd::Zero(kOutputs, kStates), dy = Eigen::MatrixXd::Zero(kOutputs, kCorners);
  Eigen::VectorXd weight(kOutputs);
  cy.topRows(3) = p.a.bottomRows(kDof).topRows(3);
  dy.topRows(3) = p.b.bottomRows(kDof).topRows(3);
  const double acc_scale[3] = {w.lq_heave_acc_mps2, w.lq_pitch_acc_radps2, w.lq_roll_acc_radps2};
  for (int k = 0; k < 3; ++k) weight[k] = 1.0 / (acc_scale[k] * acc_scale[k]);
  for (int i = 0; i < kCorners; ++i) {
    cy.row(3 + i).head(kDof) = grad.col(i).transpose();
    weight[3 + i] = 1.0 / (w.lq_travel_m * w.lq_travel_m);
    cy(3 + kCorners + i, 3 + i) = -c.tyre_k[i];
    cy(3 + kCorners + i, kDof + 3 + i) = -c.tyre_c[i];
    weight[3 + kCorners + i] = 1.0 / (w.lq_tyre_load_N * w.lq_tyre_load_N);
  }
  const Eigen::MatrixXd wc = weight.asDiagonal() * cy;
  p.q = cy.transpose() * wc;
  p.n = wc.transpose() * dy;
  p.r = dy.transpose() * weight.asDiagonal() * dy +
        Eigen::MatrixXd::Identity(kCorners, kCorners) / (w.lq_force_N * w.lq_force_N);
  p.road_pose = sys.stiffness.fullPivLu().solve(Eigen::MatrixXd(sys.road_stiffness));
  return p;
}

bool solve_riccati(const LqProblem& p, Eigen::MatrixXd& riccati) {
  // The cross term folded in: A - B R^-1 N', Q - N R^-1 N'.
  const Eigen::LLT<Eigen::MatrixXd> r(p.r);
  const Eigen::MatrixXd a = p.a - p.b * r.solve(p.n.transpose());
  const Eigen::MatrixXd q = p.q - p.n * r.solve(p.n.transpose());
  Eigen::MatrixXd h(2 * kStates, 2 * kStates);
  h << a, -p.b * r.solve(p.b.transpose()), -q, -a.transpose();
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(h);
  if (eigen.info() != Eigen::Success) return false;
  Eigen::MatrixXcd basis(2 * kStates, kStates);
  int found = 0;
  for (int k = 0; k < 2 * kStates; ++k) {
    if (eigen.eigenvalues()[k].real() >= 0.0) continue;
    if (found == kStates) return false;
    basis.col(found++) = eigen.eigenvectors().col(k);
  }
  if (found != kStates) return false;
  // P = U2 U1^-1, real and symmetric up to round-off.
  const Eigen::PartialPivLU<Eigen::MatrixXcd> u1(basis.topRows(kStates).transpose());
  const Eigen::MatrixXd solution = u1.solve(basis.bottomRows(kStates).transpose()).transpose().real();
  if (!solution.allFinite()) return false;
  riccati = 0.5 * (solution + solution.transpose());
  // A badly conditioned problem (scales decades apart) can give a basis whose P misses
  // the equation: such a gain is no optimum, and the design is refused rather than run.
  const Eigen::MatrixXd cross = riccati * p.b + p.n;
  const Eigen::MatrixXd lyapunov = p.a.transpose() * riccati;
  const Eigen::MatrixXd residual = lyapunov + lyapunov.transpose() - cross * r.solve(cross.transpose()) + p.q;
  return residual.norm() <= 1e-6 * (lyapunov.norm() + p.q.norm());
}

Eigen::MatrixXd lq_gain(const LqProblem& p, const Eigen::MatrixXd& riccati) {
  return p.r.llt().solve(p.b.transpose() * riccati + p.n.transpose());
}

namespace {

// The mirror image about the truck's centre plane: roll changes sign, left and right
// corners swap (states and inputs).
Eigen::MatrixXd state_mirror() {
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(kStates, kStates);
  for (int half = 0; half < 2; ++half) {
    const int o = half * kDof;
    t(o, o) = t(o + 1, o + 1) = 1.0;
    t(o + 2, o + 2) = -1.0;
    for (int i = 0; i < kCorners; ++i) t(o + 3 + i, o + 3 + (i ^ 1)) = 1.0;
  }
  return t;
}
Eigen::MatrixXd input_mirror() {
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(kCorners, kCorners);
  for (int i = 0; i < kCorners; ++i) t(i, i ^ 1) = 1.0;
  return t;
}
bool close(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() <= 1e-12 * a.norm();
}

bool is_mirror_symmetric(const LqProblem& p) {
  const Eigen::MatrixXd t = state_mirror(), m = input_mirror();
  return close(p.a, t * p.a * t) && close(p.b, t * p.b * m) && close(p.q, t * p.q * t) &&
         close(p.n, t * p.n * m) && close(p.r, m * p.r * m);
}

// The signal that signal k becomes in the mirror image, and its sign.
int mirrored_signal(int k, double& sign) {
  sign = 1.0;
  if (k >= 2 * kDof) return 2 * kDof + (((k - 2 * kDof) / kCorners) * kCorners) + (((k - 2 * kDof) % kCorners) ^ 1);
  const int o = k - k % kDof, j = k % kDof;
  if (j == 2) sign = -1.0;
  return j < 3 ? k : o + 3 + ((j - 3) ^ 1);
}

// A truck that is its own mirror image (to round-off) gets gains that are exactly each
// other's mirror image, left and right, so its two struts of an axle see the same force
// on a symmetric road (state_feedback_force_N()); the eigenvectors' round-off would
// otherwise roll it.
void mirror_symmetrise(std::array<std::array<double, kFeedbackSignals>, kCorners>& gains) {
  for (int left = 0; left < kCorners; left += 2) {
    const std::array<double, kFeedbackSignals> l = gains[left], r = gains[left + 1];
    for (int k = 0; k < kFeedbackSignals; ++k) {
      double sign;
      const int j = mirrored_signal(k, sign);
      gains[left][k] = 0.5 * (l[k] + sign * r[j]);
      gains[left + 1][j] = sign * gains[left][k];
    }
  }
}

}  // namespace

bool lq_feedback_gains(const LaneConfig& c, std::array<std::array<double, kFeedbackSignals>, kCorners>& gains) {
  gains = {};
  const LqProblem p = lq_problem(c);
  Eigen::MatrixXd riccati;
  if (!solve_riccati(p, riccati)) return false;
  const Eigen::MatrixXd k = lq_gain(p, riccati);
  const Eigen::MatrixXd kq = k.leftCols(kDof), kv = k.rightCols(kDof);
  const Eigen::MatrixXd road_q = kq * p.road_pose, road_v = kv * p.road_pose;
  for (int i = 0; i < kCorners; ++i) {
    for (int j = 0; j < kDof; ++j) {
      gains[i][j] = -kq(i, j);
      gains[i][kDof + j] = -kv(i, j);
    }
    for (int j = 0; j < kCorners; ++j) {
      gains[i][2 * kDof + j] = road_q(i, j);
      gains[i][2 * kDof + kCorners + j] = road_v(i, j);
    }
  }
  if (is_mirror_symmetric(p)) mirror_symmetrise(gains);
  return true;
}

}  // namespace hydroride::detail
