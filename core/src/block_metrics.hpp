// The batched kernel's metric bookkeeping (MODEL.md 7, 12), apart from its fused stages:
// the sums of every lane of a block, fed once per step from the first stage's rates and
// forces (the per-sample formulas of metric_sums.hpp, fused), the frame loads with the
// turning-point test of each fatigue channel run over the lanes in vectors, and the hand-
// over of a lane's sums to its Accumulator for finish_metrics(). Header-only templates;
// about a fifth of a block's step. Nothing here throws; the rainflow counters' memory is
// the lanes' own (allocated by prepare_lane()).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "block_layout.hpp"
#include "hydroride/frame_loads.hpp"
#include "hydroride/iso2631.hpp"
#include "hydroride/rainflow.hpp"
#include "metric_sums.hpp"
#include "step_inputs.hpp"

namespace hydroride::detail {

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

// The frame loads of a block (MODEL.md 12), lane by lane: the twist sums, and each fatigue
// channel's turning-point detection (rainflow::passes_turn over the lanes in vectors). Only
// a lane whose channel turned hands the point to its rainflow counter, one by one: the
// counting is branchy, its turns rare (a force turns every few tens of steps).
template <int W>
struct alignas(kLaneAlignment) BlockFrame {
  using Lanes = double[W];
  Lanes sum_twist2{}, peak_twist{}, sum_moment2{}, peak_moment{};
  // Each channel's last sample, in two buffers the steps take in turn (last[current] the
  // newest). A turning point is the sample before the newest, so a step's test writes the
  // new samples into the other buffer and the turned lanes' points are read where they
  // lie (copying every sample aside for the few that turned cost more than the test).
  double last[2][kFatigueChannels][W]{};
  double slope[kFatigueChannels][W]{};
  int current = 0;
  double sum_road2 = 0, peak_road = 0, window_start_x_m = 0;  // the road's, shared
  bool started = false;
};

// The metric sums of one block of W lanes (the first `count` real, the rest repeats).
template <int W>
class BlockMetricSums {
 public:
  BlockMetricSums(Lane* lanes, int count) {
    for (int l = 0; l < W; ++l) {
      lane_bit_[l] = std::uint64_t{1} << l;
      const bool counted = l < count && lanes[l].config.fatigue.enabled;
      frame_on_ = frame_on_ || counted;
      for (int k = 0; k < kFatigueChannels; ++k)
        counter_[k][l] = counted ? &lanes[l].acc.frame.counters[k] : nullptr;
      if (counted) counted_lanes_ |= std::uint64_t{1} << l;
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
  // Hands the turning points waiting in pending_ to their counters, in the order they came.
  void flush_turns();
  // Hands the block's sums to a lane's accumulator, for finish_metrics(); the window ended
  // with the front axle at end_x_m. After flush_turns().
  void store(int l, Accumulator& a, double end_x_m) const;

 private:
  template <bool kFirst>
  void frame_pass(const BlockArrays<W>& a, const BlockForces<W>& f);
  // Each channel's turning-point test with last[kBefore] the samples before this step's;
  // turned[k] gets channel k's lanes that turned, as bits.
  template <int kBefore>
  [[gnu::always_inline]] inline void turn_tests(const double* strut_samples, const double* twist_N,
                                                std::uint64_t (&turned)[kFatigueChannels]);

  BlockMetrics<W> metrics_;
  BlockFrame<W> frame_;
  rainflow::Counter* counter_[kFatigueChannels][W];  // a lane's counters; null: not counted
  bool frame_on_ = false;  // some lane counts its frame loads
  std::uint64_t counted_lanes_ = 0;  // bit l: lane l counts them
  alignas(kLaneAlignment) std::uint64_t lane_bit_[W];  // 1 << l, the test's bit of lane l
  struct PendingTurn {
    double point;
    rainflow::Counter* counter;
  };
  static constexpr int kPendingTurns = 1024;  // flushed when a full step of turns might not fit
  static_assert(kPendingTurns > 2 * kFatigueChannels * W);
  PendingTurn pending_[kPendingTurns];
  int pending_count_ = 0;
  static_assert(W <= 64, "a block's lanes are bits of one word");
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
  constexpr int kAll = kFatigueChannels * W;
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
  static_assert(kTwistChannel == kCorners, "the strut forces, then the twist");
  const double* __restrict strut_samples = &f.strut[0][0];
  if constexpr (kFirst) {  // the window's first sample starts every count (Counter::start)
    double* __restrict last = &m.last[m.current][0][0];
    double* __restrict slope = &m.slope[0][0];
    for (int j = 0; j < kCorners * W; ++j) last[j] = strut_samples[j];
    for (int l = 0; l < W; ++l) last[kCorners * W + l] = twist_N[l];
    for (int j = 0; j < kAll; ++j) slope[j] = 0.0;
    for (int k = 0; k < kFatigueChannels; ++k) {
      for (int l = 0; l < W; ++l) {
        if (counter_[k][l]) counter_[k][l]->start(last[k * W + l]);
      }
    }
    return;
  }
  // Every channel of every lane through rainflow::passes_turn (turn_tests()); the buffers
  // change roles every step, each way round compiled with fixed offsets.
  std::uint64_t turned[kFatigueChannels];
  if (m.current == 0) {
    turn_tests<0>(strut_samples, twist_N, turned);
  } else {
    turn_tests<1>(strut_samples, twist_N, turned);
  }
  const double* before = &m.last[m.current][0][0];
  m.current ^= 1;
  // The points wait in one short list (written in order, so it stays in cache) and go to
  // their counters in a batch: each counter is heap memory of its own lane, and reaching
  // one in the middle of the step's work missed the cache at nearly every turn.
  for (int k = 0; k < kFatigueChannels; ++k) {
    for (std::uint64_t b = turned[k] & counted_lanes_; b != 0; b &= b - 1) {
      const int l = __builtin_ctzll(b);
      pending_[pending_count_++] = {before[k * W + l], counter_[k][l]};
    }
  }
  if (pending_count_ > kPendingTurns - kAll) flush_turns();
}

template <int W>
template <int kBefore>
void BlockMetricSums<W>::turn_tests(const double* __restrict strut_samples, const double* __restrict twist_N,
                                    std::uint64_t (&turned)[kFatigueChannels]) {
  // Flat loops that also OR the turned lanes' bits into one word per channel (bit l: lane
  // l turned), so a channel no lane turned costs no more than its test.
  BlockFrame<W>& __restrict m = frame_;
  auto test = [&](int k, int l, double x) {
    double at = m.last[kBefore][k][l], rate = m.slope[k][l];
    const bool turned_here = rainflow::passes_turn(x, at, rate);
    m.last[1 - kBefore][k][l] = at;
    m.slope[k][l] = rate;
    return turned_here ? lane_bit_[l] : std::uint64_t{0};
  };
  for (int k = 0; k < kCorners; ++k) {
    std::uint64_t bits = 0;
    for (int l = 0; l < W; ++l) bits |= test(k, l, strut_samples[k * W + l]);
    turned[k] = bits;
  }
  std::uint64_t bits = 0;
  for (int l = 0; l < W; ++l) bits |= test(kTwistChannel, l, twist_N[l]);
  turned[kTwistChannel] = bits;
}

template <int W>
void BlockMetricSums<W>::flush_turns() {
  for (int n = 0; n < pending_count_; ++n) pending_[n].counter->push(pending_[n].point);
  pending_count_ = 0;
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
    if (counter_[k][l]) counter_[k][l]->set_tail(frame.last[frame.current][k][l], frame.slope[k][l]);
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

}  // namespace hydroride::detail
