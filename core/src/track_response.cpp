// The truck's response to each track, by modal superposition or the direct solve
// (track_response.hpp).
#include "hydroride/track_response.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "hydroride/constants.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride {

namespace {

using Complex = std::complex<double>;

// Largest |entry| of both vectors: the scale the check compares against.
double magnitude(const TrackResponse& r) {
  return std::max(r.left.cwiseAbs().maxCoeff(), r.right.cwiseAbs().maxCoeff());
}

// The road inputs of a track: wheel i's column of (K_r + s C_r), the rear one delayed.
template <class Columns>
auto track_input(const Columns& at_s, int front, int rear, Complex rear_delay) {
  return (at_s.col(front) + rear_delay * at_s.col(rear)).eval();
}

}  // namespace

TrackResponder::TrackResponder(const LinearSystem& system, double check_low_Hz, double check_high_Hz,
                               const OutputRows& outputs)
    : system_(system), outputs_(outputs) {
  constexpr int n = kLinearDof;
  Eigen::Matrix<double, kStates, kStates> a = Eigen::Matrix<double, kStates, kStates>::Zero();
  const LinearMatrix inv_mass = system.mass.inverse();
  a.topRightCorner<n, n>().setIdentity();
  a.bottomLeftCorner<n, n>() = -inv_mass * system.stiffness;
  a.bottomRightCorner<n, n>() = -inv_mass * system.damping;
  Eigen::EigenSolver<Eigen::Matrix<double, kStates, kStates>> solver(a);
  if (solver.info() != Eigen::Success) return;  // the direct solve answers
  const Eigen::Matrix<Complex, kStates, kStates> v = solver.eigenvectors();
  const Eigen::PartialPivLU<Eigen::Matrix<Complex, kStates, kStates>> lu(v);
  const Eigen::Matrix<Complex, kStates, kStates> v_inv = lu.inverse();
  if (!v_inv.allFinite()) return;
  eigenvalues_ = solver.eigenvalues();
  shapes_ = outputs.cast<Complex>() * v.topRows<n>();
  // x' = A x + [0; M^-1 (K_r w + C_r w')]: the input enters through V^-1's velocity columns.
  const Eigen::Matrix<Complex, kStates, n> into = v_inv.rightCols<n>() * inv_mass.cast<Complex>();
  from_k_ = into * system.road_stiffness.cast<Complex>();
  from_c_ = into * system.road_damping.cast<Complex>();

  // Trust the modal form only where it reproduces the direct solve.
  std::vector<double> checks = {check_low_Hz, check_high_Hz};
  for (int k = 0; k < kStates; ++k) {
    // A conjugate pair once: its members share the frequency.
    if (eigenvalues_[k].imag() < 0.0) continue;
    const double f = std::abs(eigenvalues_[k]) / (2.0 * kPi);
    if (f > check_low_Hz && f < check_high_Hz) checks.push_back(f);
  }
  for (const double f : checks) {
    if (!(f > 0.0)) continue;
    const Complex delay = std::polar(1.0, -1.0);  // any phase: both wheels of a track count
    const TrackResponse exact = direct(f, delay), fast = modal_at(f, delay);
    const double scale = magnitude(exact);
    TrackResponse error{fast.left - exact.left, fast.right - exact.right};
    if (!(magnitude(error) <= kModalCheckTolerance * scale)) return;
  }
  modal_ = true;
}

TrackResponse TrackResponder::at(double frequency_Hz, Complex rear_delay) const {
  return modal_ ? modal_at(frequency_Hz, rear_delay) : direct(frequency_Hz, rear_delay);
}

TrackResponse TrackResponder::modal_at(double frequency_Hz, Complex rear_delay) const {
  const double w = 2.0 * kPi * frequency_Hz;
  const Complex s(0.0, w);
  StateVector left, right;
  for (int k = 0; k < kStates; ++k) {
    // 1 / (s - lambda) in real arithmetic: the library's complex division guards against
    // overflow this cannot have, at several times the cost.
    const double re = -eigenvalues_[k].real(), im = w - eigenvalues_[k].imag();
    const double scale = 1.0 / (re * re + im * im);
    const Complex pole(re * scale, -im * scale);
    const Complex front_l = from_k_(k, front_left) + s * from_c_(k, front_left);
    const Complex rear_l = from_k_(k, rear_left) + s * from_c_(k, rear_left);
    const Complex front_r = from_k_(k, front_right) + s * from_c_(k, front_right);
    const Complex rear_r = from_k_(k, rear_right) + s * from_c_(k, rear_right);
    left[k] = pole * (front_l + rear_delay * rear_l);
    right[k] = pole * (front_r + rear_delay * rear_r);
  }
  return {shapes_ * left, shapes_ * right};
}

TrackResponse TrackResponder::direct(double frequency_Hz, Complex rear_delay) const {
  const double w = 2.0 * kPi * frequency_Hz;
  const Complex iw(0.0, w);
  using ComplexMatrix7 = Eigen::Matrix<Complex, kLinearDof, kLinearDof>;
  const ComplexMatrix7 dynamic = system_.stiffness.cast<Complex>() + iw * system_.damping.cast<Complex>() -
                                 (w * w) * system_.mass.cast<Complex>();
  const Eigen::Matrix<Complex, kLinearDof, kCorners> input =
      system_.road_stiffness.cast<Complex>() + iw * system_.road_damping.cast<Complex>();
  Eigen::Matrix<Complex, kLinearDof, 2> tracks;
  tracks.col(0) = track_input(input, front_left, rear_left, rear_delay);
  tracks.col(1) = track_input(input, front_right, rear_right, rear_delay);
  const Eigen::Matrix<Complex, kLinearDof, 2> q = dynamic.partialPivLu().solve(tracks);
  return {outputs_.cast<Complex>() * q.col(0), outputs_.cast<Complex>() * q.col(1)};
}

}  // namespace hydroride
