// A lane's metrics (docs/model.md 7 and 12) as the reference loop accumulates them sample by
// sample, and the turning of any lane's accumulators into its result's metrics. (The
// batched kernel keeps the same sums per block, block_metrics.hpp, hands them to the
// lane's Accumulator at the end and calls finish_metrics() too.)
//
// Cost: a few dozen operations per sample, plus the Wk filter of each body point and, with
// the frame loads on, a rainflow counter per fatigue channel. finish_metrics() never
// throws: a metric that is not finite makes the result diverged, with the metric named.
#pragma once

#include <array>

#include "deferred_pushes.hpp"
#include "lane.hpp"

namespace hydroride::detail {

// Adds one sample (accelerations at the step's start, corner forces) to the lane's
// metrics; the Wk filters run from t = 0 so their transient is over by the window.
// Returns the Wk-weighted heave acceleration.
double accumulate(Lane& lane, const std::array<double, 3>& body_acc, const CornerForces& f,
                  const WkFilter& wk, double dt, bool in_window);
// The body points' part of accumulate(), in plain arithmetic in both paths (the batched
// kernel calls it for its lanes' points). With `deferred`, the points' rainflow counters'
// pushes wait there (the batched kernel's, which has made room for them); without, they
// are done at once.
void accumulate_points(Lane& lane, const std::array<double, 3>& body_acc, const WkFilter& wk,
                       bool in_window, DeferredPushes* deferred = nullptr);
// The frame loads of one in-window sample: strut forces, the road heights under the
// corners, the front axle's position.
void accumulate_frame(Lane& lane, const CornerForces& f, const double (&road_height_m)[kCorners],
                      double x_m);
// The fatigue channels' values of a sample: the four strut forces and the twist load.
inline void frame_channels(const double (&strut_N)[kCorners], double twist_N, double (&out)[kFatigueChannels]) {
  for (int i = 0; i < kCorners; ++i) out[i] = strut_N[i];
  out[kTwistChannel] = twist_N;
}
// Turns the accumulators into the result's metrics (or a diverged status if any is not
// finite). `dt`: the step, for the frame metrics' window length.
void finish_metrics(Lane& lane, double dt);

}  // namespace hydroride::detail
