// The clipped LQ law's design (docs/model.md 5.3): the linear truck with its gas springs and
// tyres but no dampers, whose four damper forces are the input; the cost on the body's
// accelerations, the strut travels, the tyre load changes and the forces; the gain from
// the continuous algebraic Riccati equation, solved once per lane when it is prepared.
#pragma once

#include <Eigen/Dense>
#include <array>

#include "lane.hpp"

namespace hydroride::detail {

// x' = A x + B u with x = (q, q') (14 states, deviations from static) and u the four
// damper forces on the body (up +, compression +); the cost integrand
// x'Q x + 2 x'N u + u'R u; S = K^-1 K_r the static pose q on road heights w.
struct LqProblem {
  Eigen::MatrixXd a, b, q, n, r, road_pose;
};
LqProblem lq_problem(const LaneConfig& c);

// The stabilising solution P of A'P + P A - (P B + N) R^-1 (B'P + N') + Q = 0, from the
// stable invariant subspace of the Hamiltonian matrix (its eigenvectors); false when that
// subspace is not 14-dimensional or its basis is singular.
bool solve_riccati(const LqProblem& p, Eigen::MatrixXd& riccati);

// The optimal gain K = R^-1 (B'P + N') of u = -K x.
Eigen::MatrixXd lq_gain(const LqProblem& p, const Eigen::MatrixXd& riccati);

// The law's gains on the signals (q, q', w, w') (ControlGains::feedback): u = -K (q - S w,
// q' - S w'), the state measured from the static pose on the road under the tyres. False
// (and zeros) when the Riccati equation has no stabilising solution.
bool lq_feedback_gains(const LaneConfig& c, std::array<std::array<double, kFeedbackSignals>, kCorners>& gains);

}  // namespace hydroride::detail
