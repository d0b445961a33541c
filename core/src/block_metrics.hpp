// The batched kernel's metric bookkeeping (docs/model.md 7, 12), apart from its fused stages:
// the sums of every lane of a block, fed once per step from the first stage's rates and
// forces (the per-sample formulas of metric_sums.hpp, fused), the frame loads with the
// turning-point test of each fatigue channel run over the lanes in vectors, and the hand-
// over of a lane's sums to its Accumulator for finish_metrics(). Header-only templates;
// about a fifth of a block's step. Nothing here throws; the rainflow counters' memory is
// the lanes' own (allocated by prepare_lane()).
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "block_layout.hpp"
#include "deferred_pushes.hpp"
#include "hydroride/frame_loads.hpp"
#include "hydroride/iso2631.hpp"
#include "hydroride/rainflow.hpp"
#include "metric_sums.hpp"
#include "step_inputs.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "kernel_isa.hpp"

namespace hydroride::detail {
inline namespace HYDRORIDE_KERNEL_ISA {

// The metric accumulators of a block, lane by lane, summed in the same order at every
// width, so a lane's metrics equal its lone run's.
template <int W>
struct alignas(kLaneAlignment) BlockMetrics {
  using Lanes = double[W];
  using CornerLanes = double[kCorners][W];
  Lanes sum_heave2{}, sum_pitch2{}, sum_roll2{}, peak_heave{}, peak_pitch{}, peak_roll{};
  double wk_state[8][W]{};
  Lanes weighted{}, sum_wk2{}, sum_wk4_dt{}, hits{}, lift{}, energy{};
  CornerLanes sum_travel2{}, sum_tyre2{}, in_stop{};
  Lanes max_use, min_use;
  long samples = 0;  // after the lane arrays, which must start on cache lines
  BlockMetrics() {
    for (int l = 0; l < W; ++l) {
      max_use[l] = -std::numeric_limits<double>::infinity();
      min_use[l] = std::numeric_limits<double>::infinity();
    }
  }
};

// The frame loads of a block (docs/model.md 12), lane by lane: the twist sums, and each fatigue
// channel's turning-point detection (rainflow::passes_turn over the lanes in vectors). Only
// a lane whose channel turned hands the point to its rainflow counter, one by one: the
// counting is branchy, its turns rare (a force turns every few tens of steps).
template <int W>
struct alignas(kLaneAlignment) BlockFrame {
  using Lanes = double[W];
  Lanes sum_twist2{}, peak_twist{}, sum_moment2{}, peak_moment{};
  // Each channel's last sample and slope (rainflow::passes_turn's state). A turning point
  // is the sample before the newest: a step tests every point first, takes the turned
  // ones' points from `last`, then moves `last` and `slope` on (one buffer, not two taken
  // in turn: fewer lines for the step to touch).
  // Point k W + l is channel k of lane l.
  double last[kFatigueChannels * W]{};
  double slope[kFatigueChannels * W]{};
  double sum_road2 = 0, peak_road = 0, window_start_x_m = 0;  // the road's, shared
  bool started = false;
};

// The metric sums of one block of W lanes (the first `count` real, the rest repeats).
template <int W>
class BlockMetricSums {
 public:
  BlockMetricSums(Lane* lanes, int count) {
    for (int j = 0; j < kStrutPoints; ++j) strut_bit_[j] = std::uint64_t{1} << j;
    int points = 0;
    for (int l = 0; l < count; ++l) {
      if (lanes[l].config.fatigue.enabled) points += static_cast<int>(lanes[l].config.points.size());
    }
    points_queued_ = kPoints + 8 + points <= DeferredPushes::kCapacity / 2;
    room_ = kPoints + 8 + (points_queued_ ? points : 0);  // DeferredPushes::add8 writes eight entries
    for (int l = 0; l < W; ++l) {
      const bool counted = l < count && lanes[l].config.fatigue.enabled;
      frame_on_ = frame_on_ || counted;
      for (int k = 0; k < kFatigueChannels; ++k) {
        const int j = k * W + l;
        counter_[j] = counted ? &lanes[l].acc.frame.counters[k] : nullptr;
        if (counted) (k < kCorners ? counted_.struts : counted_.twist) |= std::uint64_t{1} << (j % kStrutPoints);
      }
    }
  }
  // Some lane counts its frame loads.
  bool frame_on() const { return frame_on_; }
  // The metrics of every lane at once (everything but the body points and the frame).
  void add(const BlockArrays<W>& a, const BlockRate<W>& k1, const BlockForces<W>& f, const WkFilter& wk,
           double dt, bool in_window);
  // The frame loads of every lane at once, from the first stage's forces and the road
  // under the corners, the front axle at x_m.
  void add_frame(const BlockArrays<W>& a, const BlockForces<W>& f, const CornerRoad& road, double x_m);
  // The Wk-weighted heave acceleration of lane l at the last sample.
  double weighted(int l) const { return metrics_.weighted[l]; }
  // The pushes that wait: the turning points of the frame's channels, and of the body
  // points' counters, which the kernel queues here. Each in-window step starts with
  // make_room_for_step(), before anything of the step is queued.
  void make_room_for_step() { deferred_.make_room(room_); }
  // The queue for the body points' counters; null (push at once) for a block whose points
  // are too many for one step's room in it.
  DeferredPushes* point_queue() { return points_queued_ ? &deferred_ : nullptr; }
  // Hands the turning points that wait to their counters, in the order they came.
  void flush_turns() { deferred_.flush(); }
  // Hands the block's sums to a lane's accumulator, for finish_metrics(); the window ended
  // with the front axle at end_x_m. After flush_turns().
  void store(int l, Accumulator& a, double end_x_m) const;

 private:
  template <bool kFirst>
  void frame_pass(const BlockArrays<W>& a, const BlockForces<W>& f);
  // The fatigue channels of all lanes, channel-major: point j = k W + l is channel k of
  // lane l, as in BlockFrame's arrays. A step's turns are bits: bit j of `struts` for the
  // strut channels' points (j < kStrutPoints: one flat loop, one reduction), bit l of
  // `twist` for point kStrutPoints + l.
  static constexpr int kPoints = kFatigueChannels * W;
  static constexpr int kStrutPoints = kCorners * W;
  static_assert(kStrutPoints <= 64, "a block's strut points are bits of one word");
  static_assert(kTwistChannel == kCorners, "the strut forces, then the twist");
  struct Turns {
    std::uint64_t struts = 0, twist = 0;
  };
  // Every channel's turning-point test against BlockFrame's last and slope, which it
  // leaves as they are; advance_turns() moves them on to this step's samples.
  [[gnu::always_inline]] inline Turns turn_tests(const double* strut_samples, const double* twist_N) const;
  [[gnu::always_inline]] inline void advance_turns(const double* strut_samples, const double* twist_N);
  // With AVX-512 (and whole vectors of lanes): turn_tests(), the queueing of the turned
  // points and advance_turns() in one pass of eight points at a time, the turned points
  // compressed into the queue (DeferredPushes::add8) rather than found bit by bit in a
  // loop whose exit no predictor learns (that loop cost a block about 2.5% of its time).
#if defined(__AVX512F__)
  static constexpr bool kVectorTurns = W % 8 == 0;
  [[gnu::always_inline]] inline void vector_turns(const double* strut_samples, const double* twist_N);
#endif

  BlockMetrics<W> metrics_;
  BlockFrame<W> frame_;
  rainflow::Counter* counter_[kPoints];  // point j's counter; null: its lane is not counted
  bool frame_on_ = false;  // some lane counts its frame loads
  // The portable turn pass's: the bits of the counted points, and 1 << j, point j's bit.
  Turns counted_;
  alignas(kLaneAlignment) std::uint64_t strut_bit_[kStrutPoints];
  // The pushes wait for a batch: flushed when a step's worth of turns might not fit, every
  // five hundred steps (a block's points turn about twice a step); shorter batches cost the
  // kernel more cache misses (DeferredPushes).
  DeferredPushes deferred_;
  int room_ = 0;  // entries a step may write: every point's, the body points' if queued
  bool points_queued_ = false;  // the body points' pushes wait in deferred_ too
  static_assert(DeferredPushes::kCapacity > 2 * kPoints);
};

template <int W>
void BlockMetricSums<W>::add(const BlockArrays<W>& __restrict a, const BlockRate<W>& k1,
                             const BlockForces<W>& f, const WkFilter& wk, double dt, bool in_window) {
  BlockMetrics<W>& m = metrics_;
  for (int l = 0; l < W; ++l) {  // the Wk weighting, fused (see Biquad::step)
    double x = k1.qdd[0][l];
    for (int k = 0; k < 4; ++k) x = wk.sections[k].template step<true>(x, m.wk_state[2 * k][l], m.wk_state[2 * k + 1][l]);
    m.weighted[l] = x;
  }
  for (int i = 0; i < kCorners; ++i) {
    for (int l = 0; l < W; ++l) {
      const double stopped = in_stop(f.stroke[i][l], a.s_max[i][l]) ? 1.0 : 0.0;
      if (in_window) m.hits[l] += (stopped == 1.0 && m.in_stop[i][l] == 0.0) ? 1.0 : 0.0;
      m.in_stop[i][l] = stopped;
    }
  }
  if (!in_window) return;
  alignas(kLaneAlignment) double any_lift[W];
  for (int l = 0; l < W; ++l) any_lift[l] = 0.0;
  for (int i = 0; i < kCorners; ++i) {
    for (int l = 0; l < W; ++l) {
      add_corner_sample<true>(f.stroke[i][l], a.s_static[i][l], f.tyre[i][l], a.tyre_static[i][l],
                              a.inv_tyre_static[i][l], a.inv_s_max[i][l], f.damper[i][l], f.velocity[i][l],
                              dt, m.sum_travel2[i][l], m.sum_tyre2[i][l], m.max_use[l], m.min_use[l],
                              m.energy[l]);
      any_lift[l] = f.tyre[i][l] <= 0.0 ? 1.0 : any_lift[l];
    }
  }
  ++m.samples;
  for (int l = 0; l < W; ++l) {
    m.lift[l] += any_lift[l];
    add_body_sample<true>(k1.qdd[0][l], k1.qdd[1][l], k1.qdd[2][l], m.weighted[l], dt,
                          {m.sum_heave2[l], m.sum_pitch2[l], m.sum_roll2[l], m.peak_heave[l],
                           m.peak_pitch[l], m.peak_roll[l], m.sum_wk2[l], m.sum_wk4_dt[l]});
  }
}

template <int W>
void BlockMetricSums<W>::add_frame(const BlockArrays<W>& __restrict a, const BlockForces<W>& f,
                                  const CornerRoad& road, double x_m) {
  BlockFrame<W>& m = frame_;
  const double road_twist = road_twist_m(road.height);
  add_square<true>(m.sum_road2, road_twist);
  add_peak(m.peak_road, road_twist);
  if (!m.started) {
    m.started = true;
    m.window_start_x_m = x_m;
    frame_pass<true>(a, f);
  } else {
    frame_pass<false>(a, f);
  }
}

template <int W>
template <bool kFirst>
void BlockMetricSums<W>::frame_pass(const BlockArrays<W>& __restrict a, const BlockForces<W>& __restrict f) {
  BlockFrame<W>& __restrict m = frame_;
  // The twist and its sums over the lanes (it vectorises).
  alignas(kLaneAlignment) double twist_N[W];
  for (int l = 0; l < W; ++l) {
    double dev[kCorners], y[kCorners];
#pragma GCC unroll 4
    for (int i = 0; i < kCorners; ++i) {
      dev[i] = f.strut[i][l] - a.strut_static[i][l];
      y[i] = a.y[i][l];
    }
    const double twist = twist_load_N(dev), moment = twist_moment_Nm(y, dev);
    twist_N[l] = twist;
    add_square<true>(m.sum_twist2[l], twist);
    add_peak(m.peak_twist[l], twist);
    add_square<true>(m.sum_moment2[l], moment);
    add_peak(m.peak_moment[l], moment);
  }
  // The channels' samples (frame_channels()): the strut forces as they lie in f, then the
  // twist, so the turning-point test reads them without a copy.
  const double* __restrict strut_samples = &f.strut[0][0];
  if constexpr (kFirst) {  // the window's first sample starts every count (Counter::start)
    double* __restrict last = m.last;
    double* __restrict slope = m.slope;
    for (int j = 0; j < kCorners * W; ++j) last[j] = strut_samples[j];
    for (int l = 0; l < W; ++l) last[kCorners * W + l] = twist_N[l];
    for (int j = 0; j < kPoints; ++j) slope[j] = 0.0;
    for (int j = 0; j < kPoints; ++j) {
      if (counter_[j]) counter_[j]->start(last[j]);
    }
    return;
  }
  // The turned points wait in deferred_ (see DeferredPushes), in the order of the points
  // (the step made room for them, make_room_for_step()).
#if defined(__AVX512F__)
  if constexpr (kVectorTurns) {
    vector_turns(strut_samples, twist_N);
    return;
  }
#endif
  // Every channel of every lane through rainflow::passes_turn's test (turn_tests()), and
  // the turned points queued (about two of a block's points turn in a step). One loop over
  // both words: its exit is a branch no predictor learns, so one loop costs one miss a
  // step, not one a word.
  const Turns turned = turn_tests(strut_samples, twist_N);
  std::uint64_t struts = turned.struts & counted_.struts, twist = turned.twist & counted_.twist;
  const double* before = m.last;
  while ((struts | twist) != 0) {
    const bool strut = struts != 0;
    const int j = strut ? std::countr_zero(struts) : kStrutPoints + std::countr_zero(twist);
    deferred_.add(before[j], counter_[j], true);
    struts &= struts - 1;  // 0 stays 0
    twist = strut ? twist : twist & (twist - 1);
  }
  advance_turns(strut_samples, twist_N);
}

#if defined(__AVX512F__)
template <int W>
void BlockMetricSums<W>::vector_turns(const double* __restrict strut_samples, const double* __restrict twist_N) {
  double* __restrict last = frame_.last;
  double* __restrict slope = frame_.slope;
  const __m512d zero = _mm512_setzero_pd();
  int queued = deferred_.size();
  // Eight points at a time, rainflow::passes_turn's operations as they are.
  const auto pass = [&](const double* samples, int j) {
    const __m512d sample = _mm512_loadu_pd(samples), before = _mm512_loadu_pd(last + j);
    const __m512d was = _mm512_loadu_pd(slope + j), step = _mm512_sub_pd(sample, before);
    const __m512i counters = _mm512_loadu_si512(counter_ + j);
    const __mmask8 turned = _mm512_cmp_pd_mask(_mm512_mul_pd(step, was), zero, _CMP_LT_OQ) &
                            _mm512_test_epi64_mask(counters, counters);  // and counted
    queued = deferred_.add8(queued, before, counters, turned);
    // slope = step != 0 ? step : slope (unordered: a NaN step is not 0, as in C++).
    _mm512_storeu_pd(slope + j, _mm512_mask_blend_pd(_mm512_cmp_pd_mask(step, zero, _CMP_NEQ_UQ), was, step));
    _mm512_storeu_pd(last + j, sample);
  };
#pragma GCC unroll 8
  for (int j = 0; j < kStrutPoints; j += 8) pass(strut_samples + j, j);
#pragma GCC unroll 2
  for (int l = 0; l < W; l += 8) pass(twist_N + l, kStrutPoints + l);
  deferred_.resize(queued);
}
#endif

template <int W>
typename BlockMetricSums<W>::Turns BlockMetricSums<W>::turn_tests(const double* __restrict strut_samples,
                                                                  const double* __restrict twist_N) const {
  // Flat loops that also OR the turned points' bits into one word (the shape GCC
  // vectorises: one horizontal OR a loop): the strut channels lie in f and in BlockFrame's
  // arrays as one run of points, so they are one loop; the twist is the other.
  const double* __restrict last = frame_.last;
  const double* __restrict slope = frame_.slope;
  std::uint64_t struts = 0, twist = 0;
  for (int j = 0; j < kStrutPoints; ++j)
    struts |= rainflow::turns(strut_samples[j], last[j], slope[j]) ? strut_bit_[j] : std::uint64_t{0};
  for (int l = 0; l < W; ++l)
    twist |= rainflow::turns(twist_N[l], last[kStrutPoints + l], slope[kStrutPoints + l]) ? strut_bit_[l]
                                                                                           : std::uint64_t{0};
  return {struts, twist};
}

template <int W>
void BlockMetricSums<W>::advance_turns(const double* __restrict strut_samples, const double* __restrict twist_N) {
  double* __restrict last = frame_.last;
  double* __restrict slope = frame_.slope;
  for (int j = 0; j < kStrutPoints; ++j) rainflow::advance_turn(strut_samples[j], last[j], slope[j]);
  for (int l = 0; l < W; ++l) rainflow::advance_turn(twist_N[l], last[kStrutPoints + l], slope[kStrutPoints + l]);
}

template <int W>
void BlockMetricSums<W>::store(int l, Accumulator& a, double end_x_m) const {
  const BlockMetrics<W>& m = metrics_;
  const BlockFrame<W>& frame = frame_;
  Accumulator::Frame& af = a.frame;
  af.sum_twist2 = frame.sum_twist2[l];
  af.peak_twist = frame.peak_twist[l];
  af.sum_moment2 = frame.sum_moment2[l];
  af.peak_moment = frame.peak_moment[l];
  af.sum_road2 = frame.sum_road2;
  af.peak_road = frame.peak_road;
  af.started = frame.started;
  af.window_start_x_m = frame.window_start_x_m;
  af.window_end_x_m = end_x_m;
  for (int k = 0; k < kFatigueChannels; ++k) {
    if (counter_[k * W + l]) counter_[k * W + l]->set_tail(frame.last[k * W + l], frame.slope[k * W + l]);
  }
  a.samples = m.samples;
  a.sum_heave2 = m.sum_heave2[l];
  a.sum_pitch2 = m.sum_pitch2[l];
  a.sum_roll2 = m.sum_roll2[l];
  a.peak_heave = m.peak_heave[l];
  a.peak_pitch = m.peak_pitch[l];
  a.peak_roll = m.peak_roll[l];
  a.sum_wk2 = m.sum_wk2[l];
  a.sum_wk4_dt = m.sum_wk4_dt[l];
  for (int i = 0; i < kCorners; ++i) {
    a.sum_travel2[i] = m.sum_travel2[i][l];
    a.sum_tyre_ratio2[i] = m.sum_tyre2[i][l];
  }
  a.max_use = m.max_use[l];
  a.min_use = m.min_use[l];
  a.hits = static_cast<long>(m.hits[l]);
  a.lift_samples = static_cast<long>(m.lift[l]);
  a.energy_J = m.energy[l];
}

}  // namespace HYDRORIDE_KERNEL_ISA
}  // namespace hydroride::detail
