// ISO 2631-1 frequency weighting Wk (vertical whole-body vibration), docs/model.md section 7:
// W = Hh Hl Ht Hs with band limits f1 = 0.4 Hz, f2 = 100 Hz (Q = 1/sqrt 2), the
// acceleration-velocity transition f3 = f4 = 12.5 Hz (Q4 = 0.63) and the upward step
// f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91, gain 1.
//
// Cost: wk_magnitude() a few complex products; the filter 20 flops per sample. Nothing
// here throws.
#pragma once

#include <array>
#include <cmath>

namespace hydroride {

// |Wk(j 2 pi f)| of the analogue weighting.
double wk_magnitude(double frequency_Hz);

// One second-order section, transposed direct form II: y = (b0 + b1 z^-1 + b2 z^-2) /
// (1 + a1 z^-1 + a2 z^-2) x.
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
  // One sample through the section, its two states s1, s2 updated:
  //   y = b0 x + s1,  s1 <- b1 x - a1 y + s2,  s2 <- b2 x - a2 y.
  // kFused (the simulator's batched kernel) fuses the products with std::fma and adds
  // s1 <- b1 x + (s2 - a1 y); plain (WkFilter::step, the reference loop) rounds each
  // product and adds left to right. The two agree to round-off, not bit for bit.
  template <bool kFused>
  [[gnu::always_inline]] inline double step(double x, double& s1, double& s2) const {
    if constexpr (kFused) {
      const double y = std::fma(b0, x, s1);
      s1 = std::fma(b1, x, std::fma(-a1, y, s2));
      s2 = std::fma(b2, x, -(a2 * y));
      return y;
    } else {
      const double y = b0 * x + s1;
      s1 = b1 * x - a1 * y + s2;
      s2 = b2 * x - a2 * y;
      return y;
    }
  }
};

// The weighting discretised for a sample interval (bilinear transform, each section
// pre-warped at its own corner frequency). The state lives with the caller, so one
// set of coefficients serves every candidate of a batch.
struct WkFilter {
  std::array<Biquad, 4> sections;
  using State = std::array<double, 8>;  // two per section

  explicit WkFilter(double dt_s);
  // Filters one sample, updating `state` (the sections in turn, plain arithmetic).
  double step(double input, State& state) const {
    double x = input;
    for (int k = 0; k < 4; ++k) x = sections[k].step<false>(x, state[2 * k], state[2 * k + 1]);
    return x;
  }
};

}  // namespace hydroride
