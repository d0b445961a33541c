// The linear truck's response q(f) to each of the road's two tracks (spectral.hpp): per
// unit road height under the left wheels (FL now, RL delayed by the rear phasor) and
// under the right ones. Every output of the spectral analysis is a linear function of q,
// so these two vectors per frequency are all the RMS integrals need.
//
// Two ways, one answer: by modal superposition, q(s) = sum_k v_k (u_k^T b(s)) / (s -
// lambda_k) with the state matrix's eigenvectors v_k, u_k (rows of V^-1) found once per
// system, 14 complex divisions and a 7x14 product per frequency; or by the direct solve
// (K + i w C - w^2 M) q = (K_r + i w C_r) w of frequency_response (spectral.hpp), a 7x7
// complex factorisation per frequency. The modal form is used unless it disagrees with
// the direct solve by more than kModalCheckTolerance (relative, at every mode's natural
// frequency and at both ends of the road band): a nearly defective state matrix (equal
// modes at equal damping, as in four identical quarter cars) makes V ill-conditioned.
//
// Cost: building it, one 14x14 eigendecomposition and a few direct solves (tens of us);
// at(), about 60 + 28 r complex multiply-adds for r outputs (modal) or a 7x7 complex LU
// (direct).
#pragma once

#include <Eigen/Dense>
#include <complex>

#include "hydroride/linear_model.hpp"

namespace hydroride {

// Linear functions of q the caller wants (rows of at most kLinearDof), q itself by default:
// the damper iteration asks for the four strut compressions only.
using OutputRows = Eigen::Matrix<double, Eigen::Dynamic, kLinearDof, Eigen::RowMajor, kLinearDof, kLinearDof>;
using TrackVector = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 1, 0, kLinearDof, 1>;
struct TrackResponse {
  TrackVector left, right;  // the outputs per metre of road height on the left / right track
};

inline constexpr double kModalCheckTolerance = 1e-9;

class TrackResponder {
 public:
  // `check_low_Hz`, `check_high_Hz`: the band the responses will be asked for (the check
  // covers its ends); `outputs`: what at() returns, rows of linear functions of q.
  TrackResponder(const LinearSystem& system, double check_low_Hz, double check_high_Hz,
                 const OutputRows& outputs = OutputRows::Identity(kLinearDof, kLinearDof));
  TrackResponse at(double frequency_Hz, std::complex<double> rear_delay) const;
  // The direct solve, whatever the modal form would give (the reference, and the check).
  TrackResponse direct(double frequency_Hz, std::complex<double> rear_delay) const;
  bool modal() const { return modal_; }

 private:
  static constexpr int kStates = 2 * kLinearDof;
  using StateVector = Eigen::Matrix<std::complex<double>, kStates, 1>;
  TrackResponse modal_at(double frequency_Hz, std::complex<double> rear_delay) const;

  LinearSystem system_;
  OutputRows outputs_;
  bool modal_ = false;
  StateVector eigenvalues_;
  // The outputs' modal shapes: outputs times V's q rows.
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, kStates, 0, kLinearDof, kStates> shapes_;
  Eigen::Matrix<std::complex<double>, kStates, kCorners> from_k_, from_c_;  // V^-1 [0; M^-1 K_r], C_r
};

}  // namespace hydroride
