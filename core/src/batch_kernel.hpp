// The batched kernel: W candidates ("lanes") advance through a scenario in lockstep, their
// states and coefficients kept as structure-of-arrays (block_layout.hpp) so each per-corner
// loop over the lanes is plain arithmetic the compiler vectorises. This file holds the
// RK4 stages, the control pass and the run loop; the metric sums are block_metrics.hpp's.
//
// What it computes: docs/model.md 2, 5 and 6, the same model as the reference loop
// (reference_simulator.cpp) through the same per-lane formulas (lane_maths.hpp,
// strut_law.hpp, metric_sums.hpp), but not with the same arithmetic: the kernel fuses the
// products that feed a sum (std::fma) and in places sums in another order (each formula
// says where), so it agrees with the reference loop to round-off (1e-12 relative in
// tests/test_batch_kernel.cpp), not bit for bit. What it does guarantee bit for bit: every
// lane does the same operations in the same order whatever W is and whichever lanes share
// its block, so a candidate's numbers do not depend on its block. (A block leaves out the
// bump stops' force while it is +0.0 for every lane, which gives the same bits, see
// run_stage().)
// Struts of the common kind (fast_struts()) run on coefficient arrays; any other strut
// runs through StrutModel's methods (the same formulas, lane by lane), in blocks of its own.
//
// Cost per lane and step: four stages of the corners' strut and tyre forces (one division
// per corner and stage for the common struts), one control pass (a division and a root per
// corner) and one metric sample; `hydroride bench` measures it. The block object is
// allocated once; a step allocates nothing beyond the rainflow counters' growth and the
// recorded rows. The constructor throws
// std::logic_error when the lanes' wheelbases differ (simulate_batch never mixes them);
// run() does not throw: a lane that locks or goes non-finite ends diverged with a reason.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "block_layout.hpp"
#include "block_metrics.hpp"
#include "control_law.hpp"
#include "hydroride/strut_law.hpp"
#include "kernels.hpp"
#include "lane_maths.hpp"
#include "lane_metrics.hpp"
#include "step_inputs.hpp"

#include "kernel_isa.hpp"

namespace hydroride::detail {
inline namespace HYDRORIDE_KERNEL_ISA {

template <int W, bool kFast>
class BlockKernel {
 public:
  // `count` lanes (1..W); the rest of the block repeats the last lane and is discarded.
  BlockKernel(Lane* lanes, int count) : lanes_(lanes), count_(count), sums_(lanes, count) {
    for (int l = 0; l < W; ++l) {
      const Lane& lane = lanes[l < count ? l : count - 1];
      const LaneConfig& c = lane.config;
      model_[l] = &c;
      a_.pack(l, c);
      for (int i = 0; i < kCorners; ++i) {
        state_.xe[i][l] = lane.state.xe[i];
        x_cmd_[i][l] = lane.x_cmd[i];
      }
      all_wanted_force_ = all_wanted_force_ && c.gains.mode == ControlGains::wanted_force;
      lane_by_lane_ = lane_by_lane_ || c.gains.mode >= ControlGains::acceleration_on_off;
      for (int k = 0; k < kDof; ++k) {
        state_.q[k][l] = lane.state.q[k];
        state_.qd[k][l] = lane.state.qd[k];
      }
    }
    for (int l = 0; l < count; ++l) has_points_ = has_points_ || !lanes[l].config.points.empty();
    wheelbase_ = lanes[0].config.wheelbase_m;
    for (int l = 1; l < count; ++l) {
      if (lanes[l].config.wheelbase_m != wheelbase_)
        throw std::logic_error("BlockKernel: the lanes of a block must share their wheelbase");
    }
  }

  // Runs the scenario; `series` (W = 1 only) records every step of lane 0.
  void run(const Scenario& scenario, TimeSeries* series);

 private:
  // The state's rate; with kKeepForces, `f` receives the corner forces (first stage).
  template <bool kKeepForces>
  void rate(const BlockState<W>& __restrict s, const CornerRoad& __restrict road, const Drive& d,
            BlockRate<W>& __restrict r, BlockForces<W>& __restrict f) const;
  // The rest of an RK4 step at W > 1: one pass over the lanes per stage, the four corners,
  // the stage's rate, the RK4 sum and the next stage's state together. A middle stage
  // (2 or 3) adds twice its rate to the running sum `prev` into `out` and puts the next
  // stage's state at h_next; the end stage (kEnd, 4) writes the step's end state from the
  // sum `prev` into state_, and `sum` gets the end state's sum. Stages 2 and 3 share one
  // body (not inlined into run(), which then stays a third smaller).
  // Without kStops (stages 1-3 only: they leave state_ alone, so they can run again),
  // `margin` gets each lane's least distance of a stroke inside [0, s_max] (see
  // run_stage()).
  template <bool kEnd, bool kStops>
  [[gnu::noinline]] void fused_stage(const BlockState<W>& __restrict s, const CornerRoad& __restrict road,
                                     const Drive& d, const BlockRate<W>& __restrict prev,
                                     BlockRate<W>& __restrict out, double h_next, double dt,
                                     BlockState<W>& __restrict next, double* __restrict sum,
                                     double* __restrict margin);
  // The first stage at W > 1 in one pass: rate<true>() and the next stage's q and qd (its
  // valve states wait for the control law).
  template <bool kStops>
  void fused_first_stage(const CornerRoad& __restrict road, const Drive& d, double h_next,
                         BlockRate<W>& __restrict k1, BlockForces<W>& __restrict f,
                         BlockState<W>& __restrict next, double* __restrict margin) const;
  // Runs a stage (a callable taking std::bool_constant<kStops> and the margins) of a block
  // of fast struts without the elastomer stops, which are +0.0 while every stroke is inside
  // [0, s_max] and take about a tenth of a stage's operations, and again with them when some
  // stroke was not: the same numbers either way. A block that needed its stops keeps them
  // for kStopHoldSteps steps, so a lane that rides a stop does not pay twice each step.
  static constexpr int kStopHoldSteps = 128;
  template <class Stage>
  void run_stage(Stage&& stage) {
    if constexpr (kFast && W > 1) {
      if (stop_steps_ == 0) {
        alignas(kLaneAlignment) double margin[W];
        stage(std::false_type{}, margin);
        double least = std::numeric_limits<double>::infinity();
        for (int l = 0; l < W; ++l) least = std::min(least, margin[l]);  // a NaN stroke has no stop force
        if (!(least < 0.0)) return;
        stop_steps_ = kStopHoldSteps;
      }
    }
    stage(std::true_type{}, nullptr);
  }
  // Each lane's margin of its strokes: min(margin, s, s_max - s), negative when a stroke is
  // in a stop (below 0 or beyond s_max), where the stops' force may not be 0.
  [[gnu::always_inline]] inline double stop_margin(int i, int l, double stroke, double margin) const {
    return std::min(margin, std::min(stroke, a_.s_max[i][l] - stroke));
  }
  // The same stages at W = 1 (the corners vectorise), through the same lane arithmetic.
  void corner_stages(const CornerRoad* roads, const Drive* d, const BlockRate<W>& k1,
                     double dt, double* sum);
  // One corner of one lane at a stage: the strut and tyre forces and the wheel's
  // acceleration (the arithmetic every loop shape of the kernel shares; the reference loop's
  // differs, see the top of this file).
  // Forces as deviations from the static ones (spring, tyre, strut). `axle_q`, `axle_qd`:
  // the body's heave and its rate at the corner's axle (axle_point()), shared by its two
  // corners.
  struct Corner {
    double stroke, velocity, spring_dev, damper, tyre_dev, strut_dev, wheel_acc;
  };
  // kStops = false leaves the elastomer stops out (fast struts): exact while the stroke is
  // inside [0, s_max], where their force is +0.0; the caller checks that it was.
  template <bool kStops = true>
  [[gnu::always_inline]] inline Corner corner(int i, int l, double axle_q, double axle_qd, double q2,
                                              double qd2, double zu, double zud, double xe,
                                              double road_height, double road_rate) const;
  // corner() of corner i of lane l at stage state s: the fused stages' loop body. The
  // axle point is taken at the axle's first corner, so the two corners of an axle share
  // it once the corner loop is unrolled.
  template <bool kStops>
  [[gnu::always_inline]] inline Corner stage_corner(int i, int l, const BlockState<W>& s,
                                                    const CornerRoad& road) const {
    const int axle = i & ~1;
    return corner<kStops>(i, l, axle_point(axle, l, s.q[0][l], s.q[1][l]), axle_point(axle, l, s.qd[0][l], s.qd[1][l]),
                  s.q[2][l], s.qd[2][l], s.q[3 + i][l], s.qd[3 + i][l], s.xe[i][l], road.height[i],
                  road.rate[i]);
  }
  // Keeps corner i of lane l's forces for control, metrics and recording (the tyre and
  // strut ones absolute).
  [[gnu::always_inline]] inline void keep_forces(int i, int l, const Corner& c, BlockForces<W>& f) const {
    f.stroke[i][l] = c.stroke;
    f.velocity[i][l] = c.velocity;
    f.spring_dev[i][l] = c.spring_dev;
    f.damper[i][l] = c.damper;
    f.tyre[i][l] = c.tyre_dev + a_.tyre_static[i][l];
    f.strut[i][l] = c.strut_dev + a_.strut_static[i][l];
  }
  // z - x theta at the axle of corner i (both corners of an axle sit at the same x).
  [[gnu::always_inline]] inline double axle_point(int i, int l, double z, double theta) const {
    return at_axle<true>(a_.axle_x[i >> 1][l], z, theta);
  }
  // The body's accelerations of lane l from its four strut force deviations.
  [[gnu::always_inline]] inline void body_acc(int l, const double (&dev)[kCorners], double q1, double q2,
                                       const Drive& d, double& heave, double& pitch,
                                       double& roll) const;
  static void add_scaled(const BlockState<W>& s, const BlockRate<W>& r, double h, BlockState<W>& out);
  // True when some lane's strut has driven its gas to the co-volume (the strut locked).
  // A block's first stage flags each lane as it computes the forces (a separate pass over
  // the strokes cost the block 5%); a lone run tests its four strokes here.
  bool any_locked(const BlockForces<W>& f) const {
    double locked = 0.0;
    if constexpr (W == 1) {
      for (int i = 0; i < kCorners; ++i) locked = lock_flag(i, 0, f.stroke[i][0], locked);
    } else {
      for (int l = 0; l < W; ++l) locked += f.locked[l];
    }
    return locked > 0.0;
  }
  // StrutModel::gas_locked()'s test (its unfused volume, not the force's fused one): 1 when
  // the strut has locked, else `locked`.
  [[gnu::always_inline]] inline double lock_flag(int i, int l, double stroke, double locked) const {
    const double volume = strut_law::gas_volume_m3(a_.volume0[i][l], a_.piston_area[i][l], stroke);
    return strut_law::gas_locked(volume, a_.co_volume[i][l]) ? 1.0 : locked;
  }
  // The control law for every lane at once (fast struts only), with the valves' rates k1.xed
  // that follow from their commands and the valve states of the next stage at h_next.
  // A block whose lanes all ask for a damper force (ControlGains::wanted_force: every law
  // but passive and the switching ones) skips the other modes' commands and selects. The
  // laws that read the body's acceleration or the whole state (ADD, SH-ADD, clipped LQ)
  // are worked out lane by lane (lane_by_lane_command()) in a pass of their own, which
  // blocks without them never take.
  void control_lanes(const BlockForces<W>& f, const Drive& d, const CornerRoad& road,
                     BlockRate<W>& __restrict k1, double h_next, BlockState<W>& __restrict next) {
    if (lane_by_lane_) {
      control_pass<false, true>(f, d, road, k1, h_next, next);
    } else if (all_wanted_force_) {
      control_pass<true, false>(f, d, road, k1, h_next, next);
    } else {
      control_pass<false, false>(f, d, road, k1, h_next, next);
    }
  }
  template <bool kAllWantedForce, bool kLaneByLane>
  void control_pass(const BlockForces<W>& f, const Drive& d, const CornerRoad& road,
                    BlockRate<W>& __restrict k1, double h_next, BlockState<W>& __restrict next);
  // The command of corner i of lane l under ADD, SH-ADD or clipped LQ (fast struts), the
  // formulas of control() in the kernel's arithmetic.
  double lane_by_lane_command(int i, int l, const BlockForces<W>& f, const BlockRate<W>& k1,
                              const FeedbackSignals& signals) const;
  // The control law of one lane through StrutModel (struts of any kind).
  void control_lane(int l, const BlockForces<W>& forces, const Drive& d, const BlockRate<W>& k1,
                    const CornerRoad& road);
  // One row of the time series (lane 0).
  void record(TimeSeries& series, double t, const Drive& d, const BlockRate<W>& k1,
              const BlockForces<W>& f, const CornerRoad& road) const;

  Lane* lanes_;
  int count_;
  const LaneConfig* model_[W];
  BlockArrays<W> a_;
  BlockState<W> state_;
  BlockMetricSums<W> sums_;
  alignas(kLaneAlignment) double x_cmd_[kCorners][W];
  double wheelbase_ = 0.0;
  bool has_points_ = false;
  bool all_wanted_force_ = true;  // see control_lanes()
  bool lane_by_lane_ = false;      // some lane's law is ADD, SH-ADD or clipped LQ (control_lanes())
  int stop_steps_ = 0;  // steps left in which the stages keep the stops (run_stage())
};

// The arithmetic of one lane, shared by every loop shape (W) of the kernel. Products that
// feed a sum are fused with std::fma (correctly rounded: the same bits scalar or in any
// vector width), which the reference loop's StrutModel calls are not.
template <int W, bool kFast>
template <bool kStops>
typename BlockKernel<W, kFast>::Corner BlockKernel<W, kFast>::corner(
    int i, int l, double axle_q, double axle_qd, double q2, double qd2, double zu, double zud,
    double xe, double road_height, double road_rate) const {
  const double zs = at_corner<true>(a_.y[i][l], q2, axle_q);
  const double zsd = at_corner<true>(a_.y[i][l], qd2, axle_qd);
  Corner c;
  c.stroke = a_.s_static[i][l] + (zu - zs);
  c.velocity = zud - zsd;
  const double v = c.velocity;
  if constexpr (kFast) {
    const double volume = strut_law::gas_volume_m3<true>(a_.volume0[i][l], a_.piston_area[i][l], c.stroke);
    const double area = strut_law::flow_area_fused_m2(v, xe, a_.min_opening[i][l], a_.fixed_area[i][l],
                                                      a_.compression_area[i][l], a_.valve_area[i][l]);
    const auto gas = strut_law::gas_and_orifice(volume, a_.lock_volume[i][l], a_.co_volume[i][l],
                                                a_.gas_A1[i][l], a_.attraction_A1[i][l],
                                                a_.gas_offset[i][l], v, area, a_.orifice_coeff[i][l],
                                                a_.relief[i][l]);
    if constexpr (kStops) {
      c.spring_dev = gas.gas_N + strut_law::stop_force_fused_N(c.stroke, v, a_.s_max[i][l],
                                                               a_.stop_k[i][l], a_.stop_c[i][l]);
    } else {
      // The same bits as adding the stops' +0.0: the gas force is never -0.0, its offset
      // (the atmosphere's push and the static force) being nonzero.
      c.spring_dev = gas.gas_N;
    }
    c.damper = std::fma(a_.laminar[i][l], v, gas.orifice_N);
  } else {
    const StrutModel& strut = model_[l]->strut[i];
    c.spring_dev = (strut.spring_force_N(c.stroke) + strut.stop_force_N(c.stroke, v)) - a_.strut_static[i][l];
    c.damper = strut.damper_force_N(v, xe);
  }
  c.strut_dev = c.spring_dev + c.damper;
  // The floor of the tyre's deviation, -static, negated here (exact) rather than kept as
  // an array of its own: one array fewer for the step to read.
  c.tyre_dev = tyre_force<true>(a_.tyre_k[i][l], a_.tyre_c[i][l], a_.tyre_static[i][l], -a_.tyre_static[i][l],
                                road_height - zu, road_rate - zud)
                   .deviation_N;
  c.wheel_acc = wheel_acceleration(c.tyre_dev, c.strut_dev, a_.inv_unsprung[i][l]);
  return c;
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::body_acc(int l, const double (&dev)[kCorners], double q1, double q2,
                                     const Drive& d, double& heave, double& pitch, double& roll) const {
  double x[kCorners], y[kCorners];
  for (int i = 0; i < kCorners; ++i) {
    x[i] = a_.axle_x[i >> 1][l];
    y[i] = a_.y[i][l];
  }
  const BodyAccelerations acc =
      body_accelerations<true>(x, y, dev, a_.inv_sprung[l], a_.inv_pitch[l], a_.inv_roll[l],
                               a_.sprung_h_pitch[l], a_.sprung_h_roll[l], a_.weight_h_pitch[l],
                               a_.weight_h_roll[l], q1, q2, d.ax_mps2, d.ay_mps2);
  heave = acc.heave;
  pitch = acc.pitch;
  roll = acc.roll;
}

template <int W, bool kFast>
template <bool kKeepForces>
void BlockKernel<W, kFast>::rate(const BlockState<W>& __restrict s, const CornerRoad& __restrict road,
                                 const Drive& d, BlockRate<W>& __restrict r,
                                 BlockForces<W>& __restrict f) const {
  double dev[W][kCorners];
  for (int i = 0; i < kCorners; ++i) {
    for (int l = 0; l < W; ++l) {
      const Corner c = corner(i, l, axle_point(i, l, s.q[0][l], s.q[1][l]),
                              axle_point(i, l, s.qd[0][l], s.qd[1][l]), s.q[2][l], s.qd[2][l],
                              s.q[3 + i][l], s.qd[3 + i][l], s.xe[i][l], road.height[i],
                              road.rate[i]);
      r.qdd[3 + i][l] = c.wheel_acc;
      r.xed[i][l] = valve_rate(x_cmd_[i][l], s.xe[i][l], a_.inv_tau[i][l]);
      dev[l][i] = c.strut_dev;
      if constexpr (kKeepForces) keep_forces(i, l, c, f);
    }
  }
  for (int l = 0; l < W; ++l) body_acc(l, dev[l], s.q[1][l], s.q[2][l], d, r.qdd[0][l], r.qdd[1][l], r.qdd[2][l]);
  for (int k = 0; k < kDof; ++k) {
    for (int l = 0; l < W; ++l) r.qd[k][l] = s.qd[k][l];
  }
}

template <int W, bool kFast>
template <bool kEnd, bool kStops>
void BlockKernel<W, kFast>::fused_stage(const BlockState<W>& __restrict s,
                                        const CornerRoad& __restrict road, const Drive& d,
                                        const BlockRate<W>& __restrict prev, BlockRate<W>& __restrict out,
                                        double h_next, double dt, BlockState<W>& __restrict next,
                                        double* __restrict sum, double* __restrict margin) {
  static_assert(kStops || !kEnd, "the end stage writes state_ and cannot run again");
  for (int l = 0; l < W; ++l) {
    double dev[kCorners], qdd[kDof], xed[kCorners];
    double least = std::numeric_limits<double>::infinity();
#pragma GCC unroll 4
    for (int i = 0; i < kCorners; ++i) {
      const Corner c = stage_corner<kStops>(i, l, s, road);
      qdd[3 + i] = c.wheel_acc;
      xed[i] = valve_rate(x_cmd_[i][l], s.xe[i][l], a_.inv_tau[i][l]);
      dev[i] = c.strut_dev;
      if constexpr (!kStops) least = stop_margin(i, l, c.stroke, least);
    }
    if constexpr (!kStops) margin[l] = least;
    body_acc(l, dev, s.q[1][l], s.q[2][l], d, qdd[0], qdd[1], qdd[2]);
    if constexpr (!kEnd) {
#pragma GCC unroll 7
      for (int k = 0; k < kDof; ++k) {
        const double qd = s.qd[k][l];
        out.qd[k][l] = rk4_sum<true>(prev.qd[k][l], qd);
        out.qdd[k][l] = rk4_sum<true>(prev.qdd[k][l], qdd[k]);
        next.q[k][l] = stage_value<true>(state_.q[k][l], qd, h_next);
        next.qd[k][l] = stage_value<true>(state_.qd[k][l], qdd[k], h_next);
      }
#pragma GCC unroll 4
      for (int i = 0; i < kCorners; ++i) {
        out.xed[i][l] = rk4_sum<true>(prev.xed[i][l], xed[i]);
        next.xe[i][l] = stage_value<true>(state_.xe[i][l], xed[i], h_next);
      }
    } else {
      double total = 0.0;
#pragma GCC unroll 7
      for (int k = 0; k < kDof; ++k) {
        const double q = rk4_end<true>(state_.q[k][l], prev.qd[k][l], s.qd[k][l], dt);
        const double qd = rk4_end<true>(state_.qd[k][l], prev.qdd[k][l], qdd[k], dt);
        state_.q[k][l] = q;
        state_.qd[k][l] = qd;
        total += q + qd;
      }
#pragma GCC unroll 4
      for (int i = 0; i < kCorners; ++i) state_.xe[i][l] = rk4_end<true>(state_.xe[i][l], prev.xed[i][l], xed[i], dt);
      sum[l] = total;
    }
  }
}

template <int W, bool kFast>
template <bool kStops>
void BlockKernel<W, kFast>::fused_first_stage(const CornerRoad& __restrict road, const Drive& d,
                                              double h_next, BlockRate<W>& __restrict k1,
                                              BlockForces<W>& __restrict f,
                                              BlockState<W>& __restrict next,
                                              double* __restrict margin) const {
  const BlockState<W>& s = state_;
  for (int l = 0; l < W; ++l) {
    double dev[kCorners], qdd[kDof], locked = 0.0;
    double least = std::numeric_limits<double>::infinity();
#pragma GCC unroll 4
    for (int i = 0; i < kCorners; ++i) {
      const Corner c = stage_corner<kStops>(i, l, s, road);
      if constexpr (!kStops) least = stop_margin(i, l, c.stroke, least);
      qdd[3 + i] = c.wheel_acc;
      dev[i] = c.strut_dev;
      keep_forces(i, l, c, f);
      locked = lock_flag(i, l, c.stroke, locked);
    }
    f.locked[l] = locked;
    if constexpr (!kStops) margin[l] = least;
    body_acc(l, dev, s.q[1][l], s.q[2][l], d, qdd[0], qdd[1], qdd[2]);
#pragma GCC unroll 7
    for (int k = 0; k < kDof; ++k) {
      const double qd = s.qd[k][l];
      k1.qd[k][l] = qd;
      k1.qdd[k][l] = qdd[k];
      next.q[k][l] = stage_value<true>(s.q[k][l], qd, h_next);
      next.qd[k][l] = stage_value<true>(qd, qdd[k], h_next);
    }
  }
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::corner_stages(const CornerRoad* roads, const Drive* d,
                                          const BlockRate<W>& k1, double dt, double* sum) {
  BlockState<W> stage;
  BlockRate<W> k, acc;
  BlockForces<W> unused;
  add_scaled(state_, k1, dt / 2, stage);
  for (int n = 2; n <= 4; ++n) {
    rate<false>(stage, roads[n - 1], d[n - 1], k, unused);
    if (n < 4) {
      const BlockRate<W>& prev = n == 2 ? k1 : acc;
      for (int j = 0; j < kDof; ++j) {
        for (int l = 0; l < W; ++l) {
          acc.qd[j][l] = rk4_sum<true>(prev.qd[j][l], k.qd[j][l]);
          acc.qdd[j][l] = rk4_sum<true>(prev.qdd[j][l], k.qdd[j][l]);
        }
      }
      for (int i = 0; i < kCorners; ++i) {
        for (int l = 0; l < W; ++l) acc.xed[i][l] = rk4_sum<true>(prev.xed[i][l], k.xed[i][l]);
      }
      add_scaled(state_, k, n == 2 ? dt / 2 : dt, stage);
    }
  }
  for (int l = 0; l < W; ++l) sum[l] = 0.0;
  for (int j = 0; j < kDof; ++j) {
    for (int l = 0; l < W; ++l) {
      state_.q[j][l] = rk4_end<true>(state_.q[j][l], acc.qd[j][l], k.qd[j][l], dt);
      state_.qd[j][l] = rk4_end<true>(state_.qd[j][l], acc.qdd[j][l], k.qdd[j][l], dt);
      sum[l] += state_.q[j][l] + state_.qd[j][l];
    }
  }
  for (int i = 0; i < kCorners; ++i) {
    for (int l = 0; l < W; ++l) state_.xe[i][l] = rk4_end<true>(state_.xe[i][l], acc.xed[i][l], k.xed[i][l], dt);
  }
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::add_scaled(const BlockState<W>& s, const BlockRate<W>& r, double h,
                                       BlockState<W>& out) {
  for (int k = 0; k < kDof; ++k) {
    for (int l = 0; l < W; ++l) {
      out.q[k][l] = stage_value<true>(s.q[k][l], r.qd[k][l], h);
      out.qd[k][l] = stage_value<true>(s.qd[k][l], r.qdd[k][l], h);
    }
  }
  for (int i = 0; i < kCorners; ++i) {
    for (int l = 0; l < W; ++l) out.xe[i][l] = stage_value<true>(s.xe[i][l], r.xed[i][l], h);
  }
}

template <int W, bool kFast>
template <bool kAllWantedForce, bool kLaneByLane>
void BlockKernel<W, kFast>::control_pass(const BlockForces<W>& f, const Drive& d, const CornerRoad& road,
                                         BlockRate<W>& __restrict k1, double h_next,
                                         BlockState<W>& __restrict next) {
  const BlockState<W>& s = state_;
  // One pass over the lanes with the four corners inside, so their division and root
  // chains overlap.
  for (int l = 0; l < W; ++l) {
    if constexpr (kLaneByLane) {
      if (a_.mode[l] >= double(ControlGains::acceleration_on_off)) {
        double q[kDof], qd[kDof];
        for (int k = 0; k < kDof; ++k) {
          q[k] = s.q[k][l];
          qd[k] = s.qd[k][l];
        }
        const FeedbackSignals signals = feedback_signals(q, qd, road.height, road.rate);
        for (int i = 0; i < kCorners; ++i) {
          const double command = lane_by_lane_command(i, l, f, k1, signals);
          x_cmd_[i][l] = command;
          const double xed = valve_rate(command, s.xe[i][l], a_.inv_tau[i][l]);
          k1.xed[i][l] = xed;
          next.xe[i][l] = stage_value<true>(s.xe[i][l], xed, h_next);
        }
        continue;
      }
    }
    double x[kCorners], y[kCorners], spring_dev[kCorners];
#pragma GCC unroll 4
    for (int i = 0; i < kCorners; ++i) {
      x[i] = a_.axle_x[i >> 1][l];
      y[i] = a_.y[i][l];
      spring_dev[i] = f.spring_dev[i][l];
    }
    const NetMoments net = net_moments<true>(x, y, spring_dev, a_.sprung_h_pitch[l], a_.sprung_h_roll[l],
                                             a_.weight_h_pitch[l], a_.weight_h_roll[l], s.q[1][l],
                                             s.q[2][l], d.ax_mps2, d.ay_mps2);
#pragma GCC unroll 4
    for (int i = 0; i < kCorners; ++i) {
      const double zsd = body_at_corner<true>(x[i], y[i], s.qd[0][l], s.qd[1][l], s.qd[2][l]);
      const double v = f.velocity[i][l];
      const double hold = x_cmd_[i][l];
      const CornerGains k{a_.k_body[i][l], a_.k_wheel[i][l],     a_.k_heave[i][l],   a_.k_pitch[i][l],
                          a_.k_roll[i][l], a_.k_net_pitch[i][l], a_.k_net_roll[i][l]};
      const double wanted = wanted_force_N<true>(k, zsd, s.qd[3 + i][l], s.qd[0][l], s.qd[1][l], s.qd[2][l], net);
      // StrutModel's other force for these struts: laminar, plus the absent friction (0.0).
      const double other = a_.laminar[i][l] * v + 0.0;
      const double continuous = strut_law::valve_opening<true>(
          wanted, v, hold, a_.hold_velocity[i][l], other, a_.half_rho_A2[i][l], a_.annulus[i][l], 2.0,
          a_.fixed_area[i][l], a_.check_area[i][l], a_.inv_valve_area[i][l], a_.min_opening[i][l]);
      double command = continuous;
      if constexpr (!kAllWantedForce) {
        const double onoff =
            strut_law::onoff_opening(zsd, v, hold, a_.hold_velocity[i][l], a_.min_opening[i][l]);
        // Loaded whatever the mode: a load under the select would be a masked one.
        const double fixed = a_.opening[i][l];
        const double mode = a_.mode[l];
        command = mode == double(ControlGains::fixed_opening) ? fixed
                  : mode == double(ControlGains::on_off)      ? onoff
                                                              : continuous;
      }
      x_cmd_[i][l] = command;
      const double xed = valve_rate(command, s.xe[i][l], a_.inv_tau[i][l]);
      k1.xed[i][l] = xed;
      next.xe[i][l] = stage_value<true>(s.xe[i][l], xed, h_next);
    }
  }
}

template <int W, bool kFast>
double BlockKernel<W, kFast>::lane_by_lane_command(int i, int l, const BlockForces<W>& f, const BlockRate<W>& k1,
                                                   const FeedbackSignals& signals) const {
  const BlockState<W>& s = state_;
  const ControlGains& g = model_[l]->gains;
  const double x = a_.axle_x[i >> 1][l], y = a_.y[i][l];
  const double v = f.velocity[i][l];
  const double hold = x_cmd_[i][l];
  if (g.mode == ControlGains::state_feedback) {
    const double wanted = state_feedback_force_N(g.feedback[i], signals);
    const double other = a_.laminar[i][l] * v + 0.0;  // as in control_pass()
    return strut_law::valve_opening<true>(wanted, v, hold, a_.hold_velocity[i][l], other, a_.half_rho_A2[i][l],
                                          a_.annulus[i][l], 2.0, a_.fixed_area[i][l], a_.check_area[i][l],
                                          a_.inv_valve_area[i][l], a_.min_opening[i][l]);
  }
  const double zsd = body_at_corner<true>(x, y, s.qd[0][l], s.qd[1][l], s.qd[2][l]);
  const double zsdd = body_at_corner<true>(x, y, k1.qdd[0][l], k1.qdd[1][l], k1.qdd[2][l]);
  const double signal = switch_signal(g.mode, zsd, zsdd, g.mix_alpha_radps);
  return strut_law::onoff_opening(signal, v, hold, a_.hold_velocity[i][l], a_.min_opening[i][l]);
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::run(const Scenario& scenario, TimeSeries* series) {
  const double dt = scenario.dt_s;
  const long steps = step_count(scenario);
  const WkFilter wk(dt);
  if (series) series->columns = series_columns();
  double x = 0.0, u = scenario.speed_mps;
  int running = 0;
  for (int l = 0; l < count_; ++l) running += lanes_[l].running ? 1 : 0;
  BlockRate<W> k1, acc;  // k1, then (once stage 2 has read it) k1 + 2 k2 + 2 k3; k1 + 2 k2
  BlockForces<W> forces;
  BlockState<W> stage, stage2;
  for (long n = 0; n < steps && running > 0; ++n) {
    const double t = n * dt;
    if (stop_steps_ > 0) --stop_steps_;
    StepInputs in;  // the drive and road at the step's four stages
    step_inputs(scenario, wheelbase_, t, x, u, in);
    const std::array<Drive, 4>& d = in.drive;
    const CornerRoad* roads = in.road;
    const bool in_window = t >= scenario.warmup_s - 1e-12;

    if constexpr (W == 1) {
      rate<true>(state_, roads[0], d[0], k1, forces);
    } else {
      run_stage([&](auto stops, double* margin) {
        fused_first_stage<stops.value>(roads[0], d[0], dt / 2, k1, forces, stage, margin);
      });
    }
    // A strut driven to its gas's co-volume has locked: that lane has diverged. The test
    // runs over all lanes at once; only a lane that locked is looked at one by one.
    if (any_locked(forces)) {
      for (int l = 0; l < count_; ++l) {
        Lane& lane = lanes_[l];
        for (int i = 0; i < kCorners && lane.running; ++i) {
          if (lane.config.strut[i].gas_locked(forces.stroke[i][l])) {
            end_locked(lane, i, t);
            --running;
          }
        }
      }
    }
    if constexpr (kFast) {
      control_lanes(forces, d[0], roads[0], k1, dt / 2, stage);  // a lone run's stages set their own
    } else {
      for (int l = 0; l < count_; ++l) control_lane(l, forces, d[0], k1, roads[0]);
      for (int i = 0; i < kCorners; ++i) {
        for (int l = 0; l < W; ++l) {
          k1.xed[i][l] = valve_rate(x_cmd_[i][l], state_.xe[i][l], a_.inv_tau[i][l]);
          stage.xe[i][l] = stage_value<true>(state_.xe[i][l], k1.xed[i][l], dt / 2);
        }
      }
    }
    sums_.add(a_, k1, forces, wk, dt, in_window);
    if (sums_.frame_on() && in_window) sums_.make_room_for_step();
    if (has_points_) {
      for (int l = 0; l < count_; ++l)
        accumulate_points(lanes_[l], {k1.qdd[0][l], k1.qdd[1][l], k1.qdd[2][l]}, wk, in_window,
                          sums_.point_queue());
    }
    if (series) record(*series, t, d[0], k1, forces, roads[0]);
    alignas(kLaneAlignment) double sum[W];
    if constexpr (W == 1) {
      corner_stages(roads, d.data(), k1, dt, sum);
    } else {
      run_stage([&](auto stops, double* margin) {
        fused_stage<false, stops.value>(stage, roads[1], d[1], k1, acc, dt / 2, dt, stage2, sum, margin);
      });
      run_stage([&](auto stops, double* margin) {
        fused_stage<false, stops.value>(stage2, roads[2], d[2], acc, k1, dt, dt, stage, sum, margin);
      });
      fused_stage<true, true>(stage, roads[3], d[3], k1, acc, 0.0, dt, stage2, sum, nullptr);
    }
    double finite = 0.0;  // sum * 0 is 0 for finite sums and NaN otherwise
    for (int l = 0; l < W; ++l) finite += sum[l] * 0.0;
    if (finite != 0.0 || running < count_) {
      for (int l = 0; l < count_; ++l) {
        Lane& lane = lanes_[l];
        if (lane.running && !std::isfinite(sum[l])) {
          end_nonfinite(lane, t + dt);
          --running;
        }
        // A lane that stopped is still integrated with the others (its numbers are never
        // read again); keep its state finite so it cannot slow the block down.
        if (!lane.running) {
          for (int k = 0; k < kDof; ++k) state_.q[k][l] = state_.qd[k][l] = 0.0;
        }
      }
    }
    if (sums_.frame_on() && in_window) sums_.add_frame(a_, forces, roads[0], d[0].x_m);
    advance_drive(d, dt, x, u);
  }
  sums_.flush_turns();
  for (int l = 0; l < count_; ++l) {
    if (lanes_[l].result.status != RunStatus::ok) continue;
    sums_.store(l, lanes_[l].acc, x);
    finish_metrics(lanes_[l], dt);
  }
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::control_lane(int l, const BlockForces<W>& forces, const Drive& d,
                                         const BlockRate<W>& k1, const CornerRoad& road) {
  if (!lanes_[l].running) return;
  CornerForces f;
  LaneState s;
  std::array<double, kCorners> command;
  for (int i = 0; i < kCorners; ++i) {
    f.velocity[i] = forces.velocity[i][l];
    f.spring_dev[i] = forces.spring_dev[i][l];
    s.xe[i] = state_.xe[i][l];
    command[i] = x_cmd_[i][l];
  }
  for (int k = 0; k < kDof; ++k) {
    s.q[k] = state_.q[k][l];
    s.qd[k] = state_.qd[k][l];
  }
  control(lanes_[l].config, s, f, d, {k1.qdd[0][l], k1.qdd[1][l], k1.qdd[2][l]}, road, command);
  for (int i = 0; i < kCorners; ++i) x_cmd_[i][l] = command[i];
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::record(TimeSeries& series, double t, const Drive& d, const BlockRate<W>& k1,
                                   const BlockForces<W>& f, const CornerRoad& road) const {
  constexpr int l = 0;
  std::vector<double> row = {t, d.x_m};
  for (int k = 0; k < 3; ++k) row.push_back(state_.q[k][l]);
  for (int k = 0; k < 3; ++k) row.push_back(state_.qd[k][l]);
  for (int k = 0; k < 3; ++k) row.push_back(k1.qdd[k][l]);
  row.push_back(sums_.weighted(l));
  for (int i = 0; i < kCorners; ++i) {
    row.insert(row.end(), {state_.q[3 + i][l], f.stroke[i][l], f.velocity[i][l], f.strut[i][l],
                           f.damper[i][l], state_.xe[i][l], x_cmd_[i][l], f.tyre[i][l],
                           road.height[i]});
  }
  double dev[kCorners], y[kCorners];
  for (int i = 0; i < kCorners; ++i) {
    dev[i] = f.strut[i][l] - a_.strut_static[i][l];
    y[i] = a_.y[i][l];
  }
  row.insert(row.end(), {twist_load_N(dev), twist_moment_Nm(y, dev), road_twist_m(road.height)});
  series.rows.push_back(std::move(row));
}

}  // namespace HYDRORIDE_KERNEL_ISA
}  // namespace hydroride::detail
