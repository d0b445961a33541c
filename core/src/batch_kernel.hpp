// The batched kernel: W candidates ("lanes") advance through a scenario in lockstep, their
// states and coefficients kept as structure-of-arrays so each per-corner loop over the
// lanes is plain arithmetic the compiler vectorises.
//
// Every lane does exactly the arithmetic of the reference loop (reference_simulator.cpp)
// in the same order, whatever W is, so a candidate's numbers do not depend on its block.
// (One exception gives the same bits: a block leaves out the bump stops' force while it
// is +0.0 for every lane, see run_stage().)
// Struts of the common kind (van der Waals gas, isothermal, square-law orifices, no seal
// friction) run on coefficient arrays; any other strut runs through StrutModel's methods
// (the same formulas, lane by lane), in blocks of its own.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "hydroride/constants.hpp"
#include "hydroride/strut_law.hpp"
#include "simulation_parts.hpp"
#include "step_inputs.hpp"

namespace hydroride::detail {

// True when a lane's struts are all of the common kind the vectorised path covers.
inline bool fast_struts(const LaneConfig& c) {
  for (const auto& strut : c.strut) {
    const StrutCoefficients k = strut.coefficients();
    if (k.type != StrutType::hydropneumatic || k.gas_exponent != 1.0 || k.flow_exponent != 2.0 ||
        k.friction_N != 0.0)
      return false;
  }
  return true;
}

// Every lane array starts on a cache line: a block's loops load a whole vector register
// of lanes at a time, and a load that straddles two lines costs two. (A block kernel
// whose arrays the heap happened to place off a line ran 20% slower.)
inline constexpr std::size_t kLaneAlignment = 64;

template <int W>
struct alignas(kLaneAlignment) BlockArrays {
  using Lanes = double[W];
  using CornerLanes = double[kCorners][W];
  // Body and corners.
  CornerLanes x, y, inv_unsprung, tyre_k, tyre_c, tyre_static, neg_tyre_static, strut_static, inv_tau;
  Lanes inv_sprung, inv_pitch, inv_roll, sprung_h_pitch, sprung_h_roll, weight_h_pitch, weight_h_roll;
  // Strut coefficients (fast kind), premultiplied as strut_law::gas_and_orifice() takes them.
  CornerLanes s_static, s_max, piston_area, volume0, co_volume, lock_volume, gas_A1, attraction_A1,
      gas_offset;
  CornerLanes annulus, half_rho_A2, orifice_coeff, fixed_area, check_area, compression_area,
      valve_area, inv_valve_area, min_opening, relief, laminar;
  CornerLanes inv_tyre_static, inv_s_max;
  CornerLanes stop_k, stop_c, hold_velocity;
  // Control gains (see ControlGains); the mode as a number so a select can use it.
  Lanes mode;
  CornerLanes opening, k_body, k_wheel, k_heave, k_pitch, k_roll, k_net_pitch, k_net_roll;
};

// The metric accumulators of a block, lane by lane: the same sums as accumulate() in the
// same order, so a lane's metrics equal its lone run's.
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
  double last[kFatigueChannels][W]{}, slope[kFatigueChannels][W]{};
  double sum_road2 = 0, peak_road = 0, window_start_x_m = 0;  // the road's, shared
  bool started = false;
};

template <int W>
struct alignas(kLaneAlignment) BlockState {
  double q[kDof][W], qd[kDof][W], xe[kCorners][W];
};

template <int W>
struct alignas(kLaneAlignment) BlockRate {
  double qd[kDof][W], qdd[kDof][W], xed[kCorners][W];
};

template <int W>
struct alignas(kLaneAlignment) BlockForces {
  double stroke[kCorners][W], velocity[kCorners][W], spring_dev[kCorners][W], damper[kCorners][W],
      tyre[kCorners][W], strut[kCorners][W];
  double locked[W];  // W > 1: 1 where some strut's gas is at its co-volume (StrutModel::gas_locked)
};


template <int W, bool kFast>
class BlockKernel {
 public:
  // `count` lanes (1..W); the rest of the block repeats the last lane and is discarded.
  BlockKernel(Lane* lanes, int count) : lanes_(lanes), count_(count) {
    for (int l = 0; l < W; ++l) {
      const Lane& lane = lanes[l < count ? l : count - 1];
      const LaneConfig& c = lane.config;
      model_[l] = &c;
      for (int i = 0; i < kCorners; ++i) {
        a_.x[i][l] = c.x[i & ~1];  // the axle's x (both its corners have it; see axle_point())
        a_.y[i][l] = c.y[i];
        a_.inv_unsprung[i][l] = c.inv_unsprung[i];
        a_.tyre_k[i][l] = c.tyre_k[i];
        a_.tyre_c[i][l] = c.tyre_c[i];
        a_.tyre_static[i][l] = c.tyre_static_N[i];
        a_.neg_tyre_static[i][l] = -c.tyre_static_N[i];  // the floor of the tyre's deviation
        a_.strut_static[i][l] = c.strut_static_N[i];
        a_.inv_tau[i][l] = c.inv_valve_tau[i];
        const StrutCoefficients k = c.strut[i].coefficients();
        a_.s_static[i][l] = k.static_stroke_m;
        a_.s_max[i][l] = k.stroke_max_m;
        a_.piston_area[i][l] = k.piston_area_m2;
        a_.volume0[i][l] = k.volume0_m3;
        a_.co_volume[i][l] = k.co_volume_m3;
        a_.lock_volume[i][l] = k.co_volume_m3 + k.min_free_volume_m3;
        a_.gas_A1[i][l] = k.gas_constant_K * k.piston_area_m2;
        a_.attraction_A1[i][l] = k.attraction_Pa_m6 * k.piston_area_m2;
        // The atmosphere's push and the static force, taken off the gas force in one go.
        a_.gas_offset[i][l] = kAtmosphere_Pa * k.piston_area_m2 + c.strut_static_N[i];
        a_.annulus[i][l] = k.annulus_area_m2;
        a_.half_rho_A2[i][l] = k.half_rho_A2;
        a_.orifice_coeff[i][l] = k.half_rho_A2 * k.annulus_area_m2 * k.annulus_area_m2;
        a_.fixed_area[i][l] = k.fixed_area_m2;
        a_.check_area[i][l] = k.check_area_m2;
        a_.compression_area[i][l] = k.fixed_area_m2 + k.check_area_m2;
        a_.valve_area[i][l] = k.valve_full_area_m2;
        a_.inv_valve_area[i][l] = 1.0 / k.valve_full_area_m2;
        a_.inv_tyre_static[i][l] = c.inv_tyre_static[i];
        a_.inv_s_max[i][l] = c.inv_stroke_max[i];
        a_.min_opening[i][l] = k.min_opening;
        a_.relief[i][l] = k.relief_force_N;
        a_.laminar[i][l] = k.laminar_Nspm;
        a_.stop_k[i][l] = k.stop_stiffness_Npm;
        a_.stop_c[i][l] = k.stop_damping_Nspm;
        a_.hold_velocity[i][l] = k.hold_velocity_mps;
        const ControlGains& g = c.gains;
        a_.opening[i][l] = g.opening[i];
        a_.k_body[i][l] = g.body[i];
        a_.k_wheel[i][l] = g.wheel[i];
        a_.k_heave[i][l] = g.heave[i];
        a_.k_pitch[i][l] = g.pitch[i];
        a_.k_roll[i][l] = g.roll[i];
        a_.k_net_pitch[i][l] = g.net_pitch[i];
        a_.k_net_roll[i][l] = g.net_roll[i];
        state_.xe[i][l] = lane.state.xe[i];
        x_cmd_[i][l] = lane.x_cmd[i];
      }
      a_.mode[l] = c.gains.mode;
      all_wanted_force_ = all_wanted_force_ && c.gains.mode == ControlGains::wanted_force;
      a_.inv_sprung[l] = c.inv_sprung;
      a_.inv_pitch[l] = c.inv_pitch_inertia;
      a_.inv_roll[l] = c.inv_roll_inertia;
      a_.sprung_h_pitch[l] = c.sprung_h_pitch;
      a_.sprung_h_roll[l] = c.sprung_h_roll;
      a_.weight_h_pitch[l] = c.weight_h_pitch;
      a_.weight_h_roll[l] = c.weight_h_roll;
      for (int k = 0; k < kDof; ++k) {
        state_.q[k][l] = lane.state.q[k];
        state_.qd[k][l] = lane.state.qd[k];
      }
    }
    for (int l = 0; l < count; ++l) has_points_ = has_points_ || !lanes[l].config.points.empty();
    for (int l = 0; l < W; ++l) {
      const bool counted = l < count && lanes[l].config.fatigue.enabled;
      frame_on_ = frame_on_ || counted;
      for (int k = 0; k < kFatigueChannels; ++k)
        counter_[k][l] = counted ? &lanes[l].acc.frame.counters[k] : nullptr;
      if (counted) counted_lanes_ |= std::uint64_t{1} << l;
    }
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
  void rate(const BlockState<W>& __restrict s, const BlockRoad& __restrict road, const Drive& d,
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
  [[gnu::noinline]] void fused_stage(const BlockState<W>& __restrict s, const BlockRoad& __restrict road,
                                     const Drive& d, const BlockRate<W>& __restrict prev,
                                     BlockRate<W>& __restrict out, double h_next, double dt,
                                     BlockState<W>& __restrict next, double* __restrict sum,
                                     double* __restrict margin);
  // The first stage at W > 1 in one pass: rate<true>() and the next stage's q and qd (its
  // valve states wait for the control law).
  template <bool kStops>
  void fused_first_stage(const BlockRoad& __restrict road, const Drive& d, double h_next,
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
  void corner_stages(const BlockRoad* roads, const Drive* d, const BlockRate<W>& k1,
                     double dt, double* sum);
  // One corner of one lane at a stage: the strut and tyre forces and the wheel's
  // acceleration (the arithmetic every path shares).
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
                                                    const BlockRoad& road) const {
    const int axle = i & ~1;
    return corner<kStops>(i, l, axle_point(axle, l, s.q[0][l], s.q[1][l]), axle_point(axle, l, s.qd[0][l], s.qd[1][l]),
                  s.q[2][l], s.qd[2][l], s.q[3 + i][l], s.qd[3 + i][l], s.xe[i][l], road.height[i],
                  road.rate[i]);
  }
  // z - x theta at the axle of corner i (both corners of an axle sit at the same x).
  [[gnu::always_inline]] inline double axle_point(int i, int l, double z, double theta) const {
    return std::fma(-a_.x[i][l], theta, z);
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
  // The gas volume as StrutModel::gas_locked() computes it (unfused), against the
  // co-volume: 1 when the strut has locked, else `locked`.
  [[gnu::always_inline]] inline double lock_flag(int i, int l, double stroke, double locked) const {
    const double volume = a_.volume0[i][l] - a_.piston_area[i][l] * stroke;
    return volume <= a_.co_volume[i][l] ? 1.0 : locked;
  }
  // The control law for every lane at once (fast struts only), with the valves' rates k1.xed
  // that follow from their commands and the valve states of the next stage at h_next.
  // A block whose lanes all ask for a damper force (ControlGains::wanted_force: every law
  // but passive and on/off skyhook) skips the other modes' commands and selects.
  void control_lanes(const BlockForces<W>& f, const Drive& d, BlockRate<W>& __restrict k1,
                     double h_next, BlockState<W>& __restrict next) {
    if (all_wanted_force_) {
      control_pass<true>(f, d, k1, h_next, next);
    } else {
      control_pass<false>(f, d, k1, h_next, next);
    }
  }
  template <bool kAllWantedForce>
  void control_pass(const BlockForces<W>& f, const Drive& d, BlockRate<W>& __restrict k1,
                    double h_next, BlockState<W>& __restrict next);
  // The metrics of every lane at once (everything but the body points).
  void accumulate_lanes(const BlockRate<W>& k1, const BlockForces<W>& f, const WkFilter& wk,
                        double dt, bool in_window);
  // The frame loads of every lane at once, from the first stage's forces and the road
  // under the corners, the front axle at x_m.
  void accumulate_frame_lanes(const BlockForces<W>& f, const BlockRoad& road, double x_m);
  template <bool kFirst>
  void frame_pass(const BlockForces<W>& f);
  // Hands the turning points waiting in pending_ to their counters, in the order they came.
  void flush_turns();
  // Hands the block's sums to a lane's accumulator, for finish_metrics(); the window ended
  // with the front axle at end_x_m.
  void store_metrics(int l, Accumulator& a, double end_x_m) const;
  // The control law of one lane through StrutModel (struts of any kind).
  void control_lane(int l, const BlockForces<W>& forces, const Drive& d);
  // One row of the time series (lane 0).
  void record(TimeSeries& series, double t, const Drive& d, const BlockRate<W>& k1,
              const BlockForces<W>& f, const BlockRoad& road) const;

  Lane* lanes_;
  int count_;
  const LaneConfig* model_[W];
  BlockArrays<W> a_;
  BlockState<W> state_;
  BlockMetrics<W> metrics_;
  BlockFrame<W> frame_;
  rainflow::Counter* counter_[kFatigueChannels][W];  // a lane's counters; null: not counted
  bool frame_on_ = false;  // some lane counts its frame loads
  std::uint64_t counted_lanes_ = 0;  // bit l: lane l counts them
  struct PendingTurn {
    double point;
    rainflow::Counter* counter;
  };
  static constexpr int kPendingTurns = 1024;  // flushed when a full step of turns might not fit
  static_assert(kPendingTurns > 2 * kFatigueChannels * W);
  PendingTurn pending_[kPendingTurns];
  int pending_count_ = 0;
  static_assert(W <= 64, "a block's lanes are bits of one word");
  alignas(kLaneAlignment) double x_cmd_[kCorners][W];
  double wheelbase_ = 0.0;
  bool has_points_ = false;
  bool all_wanted_force_ = true;  // see control_lanes()
  int stop_steps_ = 0;  // steps left in which the stages keep the stops (run_stage())
};

// The arithmetic of one lane, shared by every loop shape. Products that feed a sum are
// fused with std::fma (correctly rounded: the same bits scalar or in any vector width).
template <int W, bool kFast>
template <bool kStops>
typename BlockKernel<W, kFast>::Corner BlockKernel<W, kFast>::corner(
    int i, int l, double axle_q, double axle_qd, double q2, double qd2, double zu, double zud,
    double xe, double road_height, double road_rate) const {
  const double zs = std::fma(a_.y[i][l], q2, axle_q);
  const double zsd = std::fma(a_.y[i][l], qd2, axle_qd);
  Corner c;
  c.stroke = a_.s_static[i][l] + (zu - zs);
  c.velocity = zud - zsd;
  const double v = c.velocity;
  if constexpr (kFast) {
    const double volume = std::fma(-a_.piston_area[i][l], c.stroke, a_.volume0[i][l]);
    const double opening = std::min(std::max(xe, a_.min_opening[i][l]), 1.0);  // std::clamp's values
    const double fixed = a_.fixed_area[i][l], compression = a_.compression_area[i][l];
    const double area = std::fma(a_.valve_area[i][l], opening, v > 0.0 ? compression : fixed);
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
  // The tyre cannot pull: its force k (h - zu) + c (h' - zu') + F_static stays >= 0.
  c.tyre_dev = std::max(a_.neg_tyre_static[i][l],
                        std::fma(a_.tyre_c[i][l], road_rate - zud, a_.tyre_k[i][l] * (road_height - zu)));
  c.wheel_acc = (c.tyre_dev - c.strut_dev) * a_.inv_unsprung[i][l];
  return c;
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::body_acc(int l, const double (&dev)[kCorners], double q1, double q2,
                                     const Drive& d, double& heave, double& pitch, double& roll) const {
  const double sum_f = (dev[0] + dev[1]) + (dev[2] + dev[3]);
  const double sum_xf = std::fma(a_.x[3][l], dev[3], std::fma(a_.x[2][l], dev[2],
                                 std::fma(a_.x[1][l], dev[1], a_.x[0][l] * dev[0])));
  // Unfused, so equal left and right forces cancel exactly (no roll on a symmetric road).
  const double sum_yf = (a_.y[0][l] * dev[0] + a_.y[1][l] * dev[1]) + (a_.y[2][l] * dev[2] + a_.y[3][l] * dev[3]);
  const double pitch_moment =
      std::fma(a_.weight_h_pitch[l], q1, std::fma(-a_.sprung_h_pitch[l], d.ax_mps2, -sum_xf));
  const double roll_moment =
      std::fma(a_.weight_h_roll[l], q2, std::fma(a_.sprung_h_roll[l], d.ay_mps2, sum_yf));
  heave = sum_f * a_.inv_sprung[l];
  pitch = pitch_moment * a_.inv_pitch[l];
  roll = roll_moment * a_.inv_roll[l];
}

// The stage arithmetic of RK4, element by element (every loop shape uses these).
inline double stage_value(double base, double rate, double h) { return std::fma(h, rate, base); }
// k1 + 2 k2, then + 2 k3: the running RK4 sum.
inline double rk4_sum(double sum, double rate) { return std::fma(2.0, rate, sum); }
inline double rk4_end(double base, double sum, double k4, double dt) {
  return std::fma(dt / 6, sum + k4, base);
}

template <int W, bool kFast>
template <bool kKeepForces>
void BlockKernel<W, kFast>::rate(const BlockState<W>& __restrict s, const BlockRoad& __restrict road,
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
      r.xed[i][l] = (x_cmd_[i][l] - s.xe[i][l]) * a_.inv_tau[i][l];
      dev[l][i] = c.strut_dev;
      if constexpr (kKeepForces) {
        f.stroke[i][l] = c.stroke;
        f.velocity[i][l] = c.velocity;
        f.spring_dev[i][l] = c.spring_dev;
        f.damper[i][l] = c.damper;
        f.tyre[i][l] = c.tyre_dev + a_.tyre_static[i][l];
        f.strut[i][l] = c.strut_dev + a_.strut_static[i][l];
      }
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
                                        const BlockRoad& __restrict road, const Drive& d,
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
      xed[i] = (x_cmd_[i][l] - s.xe[i][l]) * a_.inv_tau[i][l];
      dev[i] = c.strut_dev;
      if constexpr (!kStops) least = stop_margin(i, l, c.stroke, least);
    }
    if constexpr (!kStops) margin[l] = least;
    body_acc(l, dev, s.q[1][l], s.q[2][l], d, qdd[0], qdd[1], qdd[2]);
    if constexpr (!kEnd) {
#pragma GCC unroll 7
      for (int k = 0; k < kDof; ++k) {
        const double qd = s.qd[k][l];
        out.qd[k][l] = rk4_sum(prev.qd[k][l], qd);
        out.qdd[k][l] = rk4_sum(prev.qdd[k][l], qdd[k]);
        next.q[k][l] = stage_value(state_.q[k][l], qd, h_next);
        next.qd[k][l] = stage_value(state_.qd[k][l], qdd[k], h_next);
      }
#pragma GCC unroll 4
      for (int i = 0; i < kCorners; ++i) {
        out.xed[i][l] = rk4_sum(prev.xed[i][l], xed[i]);
        next.xe[i][l] = stage_value(state_.xe[i][l], xed[i], h_next);
      }
    } else {
      double total = 0.0;
#pragma GCC unroll 7
      for (int k = 0; k < kDof; ++k) {
        const double q = rk4_end(state_.q[k][l], prev.qd[k][l], s.qd[k][l], dt);
        const double qd = rk4_end(state_.qd[k][l], prev.qdd[k][l], qdd[k], dt);
        state_.q[k][l] = q;
        state_.qd[k][l] = qd;
        total += q + qd;
      }
#pragma GCC unroll 4
      for (int i = 0; i < kCorners; ++i) state_.xe[i][l] = rk4_end(state_.xe[i][l], prev.xed[i][l], xed[i], dt);
      sum[l] = total;
    }
  }
}

template <int W, bool kFast>
template <bool kStops>
void BlockKernel<W, kFast>::fused_first_stage(const BlockRoad& __restrict road, const Drive& d,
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
      f.stroke[i][l] = c.stroke;
      f.velocity[i][l] = c.velocity;
      f.spring_dev[i][l] = c.spring_dev;
      f.damper[i][l] = c.damper;
      f.tyre[i][l] = c.tyre_dev + a_.tyre_static[i][l];
      f.strut[i][l] = c.strut_dev + a_.strut_static[i][l];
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
      next.q[k][l] = stage_value(s.q[k][l], qd, h_next);
      next.qd[k][l] = stage_value(qd, qdd[k], h_next);
    }
  }
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::corner_stages(const BlockRoad* roads, const Drive* d,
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
          acc.qd[j][l] = rk4_sum(prev.qd[j][l], k.qd[j][l]);
          acc.qdd[j][l] = rk4_sum(prev.qdd[j][l], k.qdd[j][l]);
        }
      }
      for (int i = 0; i < kCorners; ++i) {
        for (int l = 0; l < W; ++l) acc.xed[i][l] = rk4_sum(prev.xed[i][l], k.xed[i][l]);
      }
      add_scaled(state_, k, n == 2 ? dt / 2 : dt, stage);
    }
  }
  for (int l = 0; l < W; ++l) sum[l] = 0.0;
  for (int j = 0; j < kDof; ++j) {
    for (int l = 0; l < W; ++l) {
      state_.q[j][l] = rk4_end(state_.q[j][l], acc.qd[j][l], k.qd[j][l], dt);
      state_.qd[j][l] = rk4_end(state_.qd[j][l], acc.qdd[j][l], k.qdd[j][l], dt);
      sum[l] += state_.q[j][l] + state_.qd[j][l];
    }
  }
  for (int i = 0; i < kCorners; ++i) {
    for (int l = 0; l < W; ++l) state_.xe[i][l] = rk4_end(state_.xe[i][l], acc.xed[i][l], k.xed[i][l], dt);
  }
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::add_scaled(const BlockState<W>& s, const BlockRate<W>& r, double h,
                                       BlockState<W>& out) {
  for (int k = 0; k < kDof; ++k) {
    for (int l = 0; l < W; ++l) {
      out.q[k][l] = stage_value(s.q[k][l], r.qd[k][l], h);
      out.qd[k][l] = stage_value(s.qd[k][l], r.qdd[k][l], h);
    }
  }
  for (int i = 0; i < kCorners; ++i) {
    for (int l = 0; l < W; ++l) out.xe[i][l] = stage_value(s.xe[i][l], r.xed[i][l], h);
  }
}

template <int W, bool kFast>
template <bool kAllWantedForce>
void BlockKernel<W, kFast>::control_pass(const BlockForces<W>& f, const Drive& d,
                                         BlockRate<W>& __restrict k1, double h_next,
                                         BlockState<W>& __restrict next) {
  const BlockState<W>& s = state_;
  // One pass over the lanes with the four corners inside, so their division and root
  // chains overlap.
  for (int l = 0; l < W; ++l) {
    double spring_pitch = 0, spring_roll = 0;
#pragma GCC unroll 4
    for (int i = 0; i < kCorners; ++i) {
      spring_pitch = std::fma(-a_.x[i][l], f.spring_dev[i][l], spring_pitch);
      spring_roll += a_.y[i][l] * f.spring_dev[i][l];  // unfused: left and right cancel exactly
    }
    const double net_pitch = std::fma(a_.weight_h_pitch[l], state_.q[1][l],
                                      std::fma(-a_.sprung_h_pitch[l], d.ax_mps2, spring_pitch));
    const double net_roll = std::fma(a_.weight_h_roll[l], state_.q[2][l],
                                     std::fma(a_.sprung_h_roll[l], d.ay_mps2, spring_roll));
#pragma GCC unroll 4
    for (int i = 0; i < kCorners; ++i) {
      const double zsd = std::fma(a_.y[i][l], s.qd[2][l], std::fma(-a_.x[i][l], s.qd[1][l], s.qd[0][l]));
      const double v = f.velocity[i][l];
      const double hold = x_cmd_[i][l];
      // wanted_force_N() with its products fused.
      const double wanted = std::fma(
          a_.k_net_roll[i][l], net_roll,
          std::fma(a_.k_net_pitch[i][l], net_pitch,
                   std::fma(a_.k_roll[i][l], s.qd[2][l],
                            std::fma(a_.k_pitch[i][l], s.qd[1][l],
                                     std::fma(a_.k_heave[i][l], s.qd[0][l],
                                              std::fma(a_.k_wheel[i][l], s.qd[3 + i][l],
                                                       a_.k_body[i][l] * zsd))))));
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
      const double xed = (command - s.xe[i][l]) * a_.inv_tau[i][l];
      k1.xed[i][l] = xed;
      next.xe[i][l] = stage_value(s.xe[i][l], xed, h_next);
    }
  }
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::accumulate_lanes(const BlockRate<W>& k1, const BlockForces<W>& f,
                                             const WkFilter& wk, double dt, bool in_window) {
  BlockMetrics<W>& m = metrics_;
  for (int l = 0; l < W; ++l) {  // the Wk weighting, as WkFilter::step
    double x = k1.qdd[0][l];
    for (int k = 0; k < 4; ++k) {
      const Biquad& q = wk.sections[k];
      const double y = std::fma(q.b0, x, m.wk_state[2 * k][l]);
      m.wk_state[2 * k][l] = std::fma(q.b1, x, std::fma(-q.a1, y, m.wk_state[2 * k + 1][l]));
      m.wk_state[2 * k + 1][l] = std::fma(q.b2, x, -(q.a2 * y));
      x = y;
    }
    m.weighted[l] = x;
  }
  for (int i = 0; i < kCorners; ++i) {
    for (int l = 0; l < W; ++l) {
      const double s = f.stroke[i][l];
      const double in_stop = (s > a_.s_max[i][l] || s < 0.0) ? 1.0 : 0.0;
      if (in_window) m.hits[l] += (in_stop == 1.0 && m.in_stop[i][l] == 0.0) ? 1.0 : 0.0;
      m.in_stop[i][l] = in_stop;
    }
  }
  if (!in_window) return;
  alignas(kLaneAlignment) double any_lift[W];
  for (int l = 0; l < W; ++l) any_lift[l] = 0.0;
  for (int i = 0; i < kCorners; ++i) {
    for (int l = 0; l < W; ++l) {
      const double s = f.stroke[i][l];
      const double travel = s - a_.s_static[i][l];
      m.sum_travel2[i][l] = std::fma(travel, travel, m.sum_travel2[i][l]);
      const double ratio = (f.tyre[i][l] - a_.tyre_static[i][l]) * a_.inv_tyre_static[i][l];
      m.sum_tyre2[i][l] = std::fma(ratio, ratio, m.sum_tyre2[i][l]);
      const double use = s * a_.inv_s_max[i][l];
      m.max_use[l] = std::max(m.max_use[l], use);
      m.min_use[l] = std::min(m.min_use[l], use);
      m.energy[l] = std::fma(f.damper[i][l] * f.velocity[i][l], dt, m.energy[l]);
      any_lift[l] = f.tyre[i][l] <= 0.0 ? 1.0 : any_lift[l];
    }
  }
  ++m.samples;
  for (int l = 0; l < W; ++l) {
    const double heave = k1.qdd[0][l], pitch = k1.qdd[1][l], roll = k1.qdd[2][l];
    const double w = m.weighted[l];
    m.lift[l] += any_lift[l];
    m.sum_heave2[l] = std::fma(heave, heave, m.sum_heave2[l]);
    m.sum_pitch2[l] = std::fma(pitch, pitch, m.sum_pitch2[l]);
    m.sum_roll2[l] = std::fma(roll, roll, m.sum_roll2[l]);
    m.peak_heave[l] = std::max(m.peak_heave[l], std::abs(heave));
    m.peak_pitch[l] = std::max(m.peak_pitch[l], std::abs(pitch));
    m.peak_roll[l] = std::max(m.peak_roll[l], std::abs(roll));
    m.sum_wk2[l] = std::fma(w, w, m.sum_wk2[l]);
    m.sum_wk4_dt[l] = std::fma(w * w * w * w, dt, m.sum_wk4_dt[l]);
  }
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::accumulate_frame_lanes(const BlockForces<W>& f, const BlockRoad& road, double x_m) {
  BlockFrame<W>& m = frame_;
  const double road_twist = road_twist_m(road.height);
  m.sum_road2 = std::fma(road_twist, road_twist, m.sum_road2);
  m.peak_road = std::max(m.peak_road, std::abs(road_twist));
  if (!m.started) {
    m.started = true;
    m.window_start_x_m = x_m;
    frame_pass<true>(f);
  } else {
    frame_pass<false>(f);
  }
}

template <int W, bool kFast>
template <bool kFirst>
void BlockKernel<W, kFast>::frame_pass(const BlockForces<W>& __restrict f) {
  BlockFrame<W>& __restrict m = frame_;
  // The twist and its sums over the lanes (it vectorises).
  constexpr int kAll = kFatigueChannels * W;
  alignas(kLaneAlignment) double twist_N[W];
  for (int l = 0; l < W; ++l) {
    double dev[kCorners], y[kCorners];
#pragma GCC unroll 4
    for (int i = 0; i < kCorners; ++i) {
      dev[i] = f.strut[i][l] - a_.strut_static[i][l];
      y[i] = a_.y[i][l];
    }
    const double twist = twist_load_N(dev), moment = twist_moment_Nm(y, dev);
    twist_N[l] = twist;
    m.sum_twist2[l] = std::fma(twist, twist, m.sum_twist2[l]);
    m.peak_twist[l] = std::max(m.peak_twist[l], std::abs(twist));
    m.sum_moment2[l] = std::fma(moment, moment, m.sum_moment2[l]);
    m.peak_moment[l] = std::max(m.peak_moment[l], std::abs(moment));
  }
  // The channels' samples (frame_channels()): the strut forces as they lie in f, then the
  // twist, so the turning-point test reads them without a copy.
  static_assert(kTwistChannel == kCorners, "the strut forces, then the twist");
  const double* __restrict strut_samples = &f.strut[0][0];
  auto sample = [&](int j) { return j < kCorners * W ? strut_samples[j] : twist_N[j - kCorners * W]; };
  double* __restrict last = &m.last[0][0];
  double* __restrict slope = &m.slope[0][0];
  if constexpr (kFirst) {  // the window's first sample starts every count (Counter::start)
    for (int j = 0; j < kAll; ++j) {
      last[j] = sample(j);
      slope[j] = 0.0;
    }
    for (int k = 0; k < kFatigueChannels; ++k) {
      for (int l = 0; l < W; ++l) {
        if (counter_[k][l]) counter_[k][l]->start(last[k * W + l]);
      }
    }
    return;
  }
  // Every channel of every lane through rainflow::passes_turn, in flat loops.
  alignas(kLaneAlignment) double point[kAll];
  alignas(kLaneAlignment) std::int64_t turned[kAll];
  std::int64_t any[kFatigueChannels] = {};  // integer ORs: a sum of doubles would not vectorise
  auto test = [&](int j, double x) {
    double at = last[j], rate = slope[j];
    point[j] = at;
    turned[j] = rainflow::passes_turn(x, at, rate) ? 1 : 0;
    last[j] = at;
    slope[j] = rate;
    return turned[j];
  };
  for (int k = 0; k < kCorners; ++k) {
    std::int64_t turns = 0;
    for (int l = 0; l < W; ++l) turns |= test(k * W + l, strut_samples[k * W + l]);
    any[k] = turns;
  }
  for (int l = 0; l < W; ++l) any[kTwistChannel] |= test(kCorners * W + l, twist_N[l]);
  // The points wait in one short list (written in order, so it stays in cache) and go to
  // their counters in a batch: each counter is heap memory of its own lane, and reaching
  // one in the middle of the step's work missed the cache at nearly every turn.
  for (int k = 0; k < kFatigueChannels; ++k) {
    if (any[k] == 0) continue;  // most steps, most channels: no lane turned
    std::uint64_t bits = 0;
#pragma omp simd reduction(| : bits)
    for (int l = 0; l < W; ++l) bits |= static_cast<std::uint64_t>(turned[k * W + l]) << l;
    for (bits &= counted_lanes_; bits != 0; bits &= bits - 1) {
      const int l = __builtin_ctzll(bits);
      pending_[pending_count_++] = {point[k * W + l], counter_[k][l]};
    }
  }
  if (pending_count_ > kPendingTurns - kAll) flush_turns();
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::flush_turns() {
  for (int n = 0; n < pending_count_; ++n) pending_[n].counter->push(pending_[n].point);
  pending_count_ = 0;
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::store_metrics(int l, Accumulator& a, double end_x_m) const {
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
    if (counter_[k][l]) counter_[k][l]->set_tail(frame.last[k][l], frame.slope[k][l]);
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
    const BlockRoad* roads = in.road;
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
            lane.result.status = RunStatus::diverged;
            lane.result.reason = std::string("strut ") + corner_name(i) +
                                 ": gas volume at its co-volume (strut locked) at t = " + format_time(t);
            lane.running = false;
            --running;
          }
        }
      }
    }
    if constexpr (kFast) {
      control_lanes(forces, d[0], k1, dt / 2, stage);  // a lone run's stages set their own
    } else {
      for (int l = 0; l < count_; ++l) control_lane(l, forces, d[0]);
      for (int i = 0; i < kCorners; ++i) {
        for (int l = 0; l < W; ++l) {
          k1.xed[i][l] = (x_cmd_[i][l] - state_.xe[i][l]) * a_.inv_tau[i][l];
          stage.xe[i][l] = stage_value(state_.xe[i][l], k1.xed[i][l], dt / 2);
        }
      }
    }
    accumulate_lanes(k1, forces, wk, dt, in_window);
    if (frame_on_ && in_window) accumulate_frame_lanes(forces, roads[0], d[0].x_m);
    if (has_points_) {
      for (int l = 0; l < count_; ++l)
        accumulate_points(lanes_[l], {k1.qdd[0][l], k1.qdd[1][l], k1.qdd[2][l]}, wk, in_window);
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
          lane.result.status = RunStatus::diverged;
          lane.result.reason = "the state became non-finite at t = " + format_time(t + dt);
          lane.running = false;
          --running;
        }
        // A lane that stopped is still integrated with the others (its numbers are never
        // read again); keep its state finite so it cannot slow the block down.
        if (!lane.running) {
          for (int k = 0; k < kDof; ++k) state_.q[k][l] = state_.qd[k][l] = 0.0;
        }
      }
    }
    advance_drive(d, dt, x, u);
  }
  flush_turns();
  for (int l = 0; l < count_; ++l) {
    if (lanes_[l].result.status != RunStatus::ok) continue;
    store_metrics(l, lanes_[l].acc, x);
    finish_metrics(lanes_[l], dt);
  }
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::control_lane(int l, const BlockForces<W>& forces, const Drive& d) {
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
  control(lanes_[l].config, s, f, d, command);
  for (int i = 0; i < kCorners; ++i) x_cmd_[i][l] = command[i];
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::record(TimeSeries& series, double t, const Drive& d, const BlockRate<W>& k1,
                                   const BlockForces<W>& f, const BlockRoad& road) const {
  constexpr int l = 0;
  std::vector<double> row = {t, d.x_m};
  for (int k = 0; k < 3; ++k) row.push_back(state_.q[k][l]);
  for (int k = 0; k < 3; ++k) row.push_back(state_.qd[k][l]);
  for (int k = 0; k < 3; ++k) row.push_back(k1.qdd[k][l]);
  row.push_back(metrics_.weighted[l]);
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

}  // namespace hydroride::detail
