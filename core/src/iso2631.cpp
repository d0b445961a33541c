#include "hydroride/iso2631.hpp"

#include <cmath>
#include <complex>

#include "hydroride/constants.hpp"

namespace hydroride {

namespace {

// Analogue section H(s) = (n2 s^2 + n1 s + n0) / (d2 s^2 + d1 s + d0).
struct AnalogSection {
  double n2, n1, n0, d2, d1, d0;
  double prewarp_rad_per_s;
  std::complex<double> at(std::complex<double> s) const {
    return (n2 * s * s + n1 * s + n0) / (d2 * s * s + d1 * s + d0);
  }
};

std::array<AnalogSection, 4> wk_sections() {
  const double w1 = 2 * kPi * 0.4, w2 = 2 * kPi * 100.0, w3 = 2 * kPi * 12.5,
               w4 = 2 * kPi * 12.5, w5 = 2 * kPi * 2.37, w6 = 2 * kPi * 3.35;
  const double q1 = 1.0 / std::sqrt(2.0), q4 = 0.63, q5 = 0.91, q6 = 0.91;
  return {{
      {1, 0, 0, 1, w1 / q1, w1 * w1, w1},                             // Hh: high pass
      {0, 0, w2 * w2, 1, w2 / q1, w2 * w2, w2},                       // Hl: low pass
      {0, 1 / w3, 1, 1 / (w4 * w4), 1 / (q4 * w4), 1, w4},            // Ht: a-v transition
      {1, w5 / q5, w5 * w5, 1, w6 / q6, w6 * w6, std::sqrt(w5 * w6)}, // Hs: upward step
  }};
}

Biquad bilinear(const AnalogSection& a, double dt_s) {
  const double w = a.prewarp_rad_per_s;
  const double k = w / std::tan(w * dt_s / 2.0);
  const double k2 = k * k;
  const double a0 = a.d2 * k2 + a.d1 * k + a.d0;
  Biquad b;
  b.b0 = (a.n2 * k2 + a.n1 * k + a.n0) / a0;
  b.b1 = (2 * a.n0 - 2 * a.n2 * k2) / a0;
  b.b2 = (a.n2 * k2 - a.n1 * k + a.n0) / a0;
  b.a1 = (2 * a.d0 - 2 * a.d2 * k2) / a0;
  b.a2 = (a.d2 * k2 - a.d1 * k + a.d0) / a0;
  return b;
}

}  // namespace

double wk_magnitude(double frequency_Hz) {
  const std::complex<double> s(0.0, 2 * kPi * frequency_Hz);
  std::complex<double> h = 1.0;
  for (const auto& section : wk_sections()) h *= section.at(s);
  return std::abs(h);
}

WkFilter::WkFilter(double dt_s) {
  const auto analog = wk_sections();
  for (int k = 0; k < 4; ++k) sections[k] = bilinear(analog[k], dt_s);
}

}  // namespace hydroride
