// The per-sample sums of the metrics (docs/model.md 7, 12), each written once: what one
// in-window sample adds to a lane's sums of squares, peaks, stroke use, damper energy and
// stop entries. The reference loop (lane_metrics.cpp, kFused = false: each product
// rounded) and the batched kernel (block_metrics.hpp, kFused = true: the products fused
// into the sums with std::fma) both call these; the two agree to round-off. Inline,
// allocation-free, never throw.
#pragma once

#include <algorithm>
#include <cmath>

#include "lane_maths.hpp"

#include "kernel_isa.hpp"

namespace hydroride::detail {
inline namespace HYDRORIDE_KERNEL_ISA {

// sum += x^2.
template <bool kFused>
[[gnu::always_inline]] inline void add_square(double& sum, double x) {
  sum = multiply_add<kFused>(x, x, sum);
}
// peak = max(peak, |x|).
[[gnu::always_inline]] inline void add_peak(double& peak, double x) { peak = std::max(peak, std::abs(x)); }

// A stroke in either stop: beyond s_max or below 0. A hit is an entry into a stop.
[[gnu::always_inline]] inline bool in_stop(double stroke_m, double stroke_max_m) {
  return stroke_m > stroke_max_m || stroke_m < 0.0;
}

// One corner's in-window sample: the strut's travel from its static stroke, the tyre's
// dynamic load ratio dF / F_static, the stroke use s / s_max, and the damper's work
// F_d v dt.
template <bool kFused>
[[gnu::always_inline]] inline void add_corner_sample(double stroke_m, double static_stroke_m, double tyre_N,
                                                     double tyre_static_N, double inv_tyre_static,
                                                     double inv_stroke_max, double damper_N,
                                                     double velocity_mps, double dt,
                                                     double& sum_travel2, double& sum_tyre_ratio2,
                                                     double& max_use, double& min_use, double& energy_J) {
  add_square<kFused>(sum_travel2, stroke_m - static_stroke_m);
  add_square<kFused>(sum_tyre_ratio2, (tyre_N - tyre_static_N) * inv_tyre_static);
  const double use = stroke_m * inv_stroke_max;
  max_use = std::max(max_use, use);
  min_use = std::min(min_use, use);
  energy_J = multiply_add<kFused>(damper_N * velocity_mps, dt, energy_J);
}

// The body's in-window sample: its accelerations' squares and peaks, and the Wk-weighted
// heave's square and fourth power times dt (the VDV's integral).
struct BodySums {
  double &sum_heave2, &sum_pitch2, &sum_roll2, &peak_heave, &peak_pitch, &peak_roll, &sum_wk2, &sum_wk4_dt;
};
template <bool kFused>
[[gnu::always_inline]] inline void add_body_sample(double heave, double pitch, double roll, double weighted,
                                                   double dt, const BodySums& s) {
  add_square<kFused>(s.sum_heave2, heave);
  add_square<kFused>(s.sum_pitch2, pitch);
  add_square<kFused>(s.sum_roll2, roll);
  add_peak(s.peak_heave, heave);
  add_peak(s.peak_pitch, pitch);
  add_peak(s.peak_roll, roll);
  add_square<kFused>(s.sum_wk2, weighted);
  s.sum_wk4_dt = multiply_add<kFused>(weighted * weighted * weighted * weighted, dt, s.sum_wk4_dt);
}

}  // namespace HYDRORIDE_KERNEL_ISA
}  // namespace hydroride::detail
