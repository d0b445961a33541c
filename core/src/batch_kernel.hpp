// The batched kernel: W candidates ("lanes") advance through a scenario in lockstep, their
// states and coefficients kept as structure-of-arrays so each per-corner loop over the
// lanes is plain arithmetic the compiler vectorises.
//
// Every lane does exactly the arithmetic of the reference loop (reference_simulator.cpp)
// in the same order, whatever W is, so a candidate's numbers do not depend on its block.
// Struts of the common kind (van der Waals gas, isothermal, square-law orifices, no seal
// friction) run on coefficient arrays; any other strut runs through StrutModel's methods
// (the same formulas, lane by lane), in blocks of its own.
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "hydroride/constants.hpp"
#include "simulation_parts.hpp"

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

template <int W>
struct BlockArrays {
  using Lanes = double[W];
  using CornerLanes = double[kCorners][W];
  // Body and corners.
  CornerLanes x, y, inv_unsprung, tyre_k, tyre_c, tyre_static, strut_static, inv_tau;
  Lanes inv_sprung, inv_pitch, inv_roll, sprung_h_pitch, sprung_h_roll, weight_h_pitch, weight_h_roll;
  // Strut coefficients (fast kind).
  CornerLanes s_static, s_max, piston_area, volume0, co_volume, min_free, attraction, gas_k;
  CornerLanes annulus, half_rho_A2, fixed_area, check_area, valve_area, inv_valve_area, min_opening,
      relief, laminar;
  CornerLanes inv_tyre_static, inv_s_max;
  CornerLanes stop_k, stop_c, hold_velocity;
  // Control gains (see ControlGains); the mode as a number so a select can use it.
  Lanes mode;
  CornerLanes opening, k_body, k_wheel, k_heave, k_pitch, k_roll, k_net_pitch, k_net_roll;
};

// The metric accumulators of a block, lane by lane: the same sums as accumulate() in the
// same order, so a lane's metrics equal its lone run's.
template <int W>
struct BlockMetrics {
  using Lanes = double[W];
  using CornerLanes = double[kCorners][W];
  long samples = 0;
  Lanes sum_heave2{}, sum_pitch2{}, sum_roll2{}, peak_heave{}, peak_pitch{}, peak_roll{};
  double wk_state[8][W]{};
  Lanes weighted{}, sum_wk2{}, sum_wk4_dt{}, hits{}, lift{}, energy{};
  CornerLanes sum_travel2{}, sum_tyre2{}, in_stop{};
  Lanes max_use, min_use;
  BlockMetrics() {
    for (int l = 0; l < W; ++l) {
      max_use[l] = -std::numeric_limits<double>::infinity();
      min_use[l] = std::numeric_limits<double>::infinity();
    }
  }
};

template <int W>
struct BlockState {
  double q[kDof][W], qd[kDof][W], xe[kCorners][W];
};

template <int W>
struct BlockRate {
  double qd[kDof][W], qdd[kDof][W], xed[kCorners][W];
};

template <int W>
struct BlockForces {
  double stroke[kCorners][W], velocity[kCorners][W], spring_dev[kCorners][W], damper[kCorners][W],
      tyre[kCorners][W], strut[kCorners][W];
};

template <int W>
struct BlockRoad {
  double height[kCorners][W], rate[kCorners][W];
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
        a_.x[i][l] = c.x[i];
        a_.y[i][l] = c.y[i];
        a_.inv_unsprung[i][l] = c.inv_unsprung[i];
        a_.tyre_k[i][l] = c.tyre_k[i];
        a_.tyre_c[i][l] = c.tyre_c[i];
        a_.tyre_static[i][l] = c.tyre_static_N[i];
        a_.strut_static[i][l] = c.strut_static_N[i];
        a_.inv_tau[i][l] = c.inv_valve_tau[i];
        const StrutCoefficients k = c.strut[i].coefficients();
        a_.s_static[i][l] = k.static_stroke_m;
        a_.s_max[i][l] = k.stroke_max_m;
        a_.piston_area[i][l] = k.piston_area_m2;
        a_.volume0[i][l] = k.volume0_m3;
        a_.co_volume[i][l] = k.co_volume_m3;
        a_.min_free[i][l] = k.min_free_volume_m3;
        a_.attraction[i][l] = k.attraction_Pa_m6;
        a_.gas_k[i][l] = k.gas_constant_K;
        a_.annulus[i][l] = k.annulus_area_m2;
        a_.half_rho_A2[i][l] = k.half_rho_A2;
        a_.fixed_area[i][l] = k.fixed_area_m2;
        a_.check_area[i][l] = k.check_area_m2;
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
      wheelbase_[l] = c.wheelbase_m;
    }
    for (int l = 0; l < count; ++l) has_points_ = has_points_ || !lanes[l].config.points.empty();
    same_wheelbase_ = true;
    for (int l = 1; l < W; ++l) same_wheelbase_ = same_wheelbase_ && wheelbase_[l] == wheelbase_[0];
  }

  // Runs the scenario; `series` (W = 1 only) records every step of lane 0.
  void run(const Scenario& scenario, TimeSeries* series);

 private:
  void road_inputs(const RoadProfile& road, const Drive& d, BlockRoad<W>& out) const;
  // The state's rate; with kKeepForces, `f` receives the corner forces (first stage).
  template <bool kKeepForces>
  void rate(const BlockState<W>& __restrict s, const BlockRoad<W>& __restrict road, const Drive& d,
            BlockRate<W>& __restrict r, BlockForces<W>& __restrict f) const;
  static void add_scaled(const BlockState<W>& s, const BlockRate<W>& r, double h, BlockState<W>& out);
  // True when some lane's strut has driven its gas to the co-volume (the strut locked).
  bool any_locked(const BlockForces<W>& f) const {
    double locked = 0.0;
    for (int i = 0; i < kCorners; ++i) {
      for (int l = 0; l < W; ++l) {
        const double volume = a_.volume0[i][l] - a_.piston_area[i][l] * f.stroke[i][l];
        locked += volume <= a_.co_volume[i][l] ? 1.0 : 0.0;
      }
    }
    return locked > 0.0;
  }
  // The control law for every lane at once (fast struts only).
  void control_lanes(const BlockForces<W>& f, const Drive& d);
  // The metrics of every lane at once (everything but the body points).
  void accumulate_lanes(const BlockRate<W>& k1, const BlockForces<W>& f, const WkFilter& wk,
                        double dt, bool in_window);
  // Hands the block's sums to a lane's accumulator, for finish_metrics().
  void store_metrics(int l, Accumulator& a) const;
  // The control law of one lane through StrutModel (struts of any kind).
  void control_lane(int l, const BlockForces<W>& forces, const Drive& d);
  // One row of the time series (lane 0).
  void record(TimeSeries& series, double t, const Drive& d, const BlockRate<W>& k1,
              const BlockForces<W>& f, const BlockRoad<W>& road) const;

  Lane* lanes_;
  int count_;
  const LaneConfig* model_[W];
  BlockArrays<W> a_;
  BlockState<W> state_;
  BlockMetrics<W> metrics_;
  double x_cmd_[kCorners][W];
  double wheelbase_[W];
  bool same_wheelbase_ = true;
  bool has_points_ = false;
};

template <int W, bool kFast>
void BlockKernel<W, kFast>::road_inputs(const RoadProfile& road, const Drive& d, BlockRoad<W>& out) const {
  const RoadProfile::Sample front = road.at(d.x_m);
  const double front_values[4] = {front.z_left_m, front.z_right_m, front.slope_left * d.u_mps,
                                  front.slope_right * d.u_mps};
  for (int l = 0; l < W; ++l) out.height[front_left][l] = front_values[0];
  for (int l = 0; l < W; ++l) out.height[front_right][l] = front_values[1];
  for (int l = 0; l < W; ++l) out.rate[front_left][l] = front_values[2];
  for (int l = 0; l < W; ++l) out.rate[front_right][l] = front_values[3];
  if (same_wheelbase_) {  // the usual case: one rear sample serves the block
    const RoadProfile::Sample rear = road.at(d.x_m - wheelbase_[0]);
    const double rear_values[4] = {rear.z_left_m, rear.z_right_m, rear.slope_left * d.u_mps,
                                   rear.slope_right * d.u_mps};
    for (int l = 0; l < W; ++l) out.height[rear_left][l] = rear_values[0];
    for (int l = 0; l < W; ++l) out.height[rear_right][l] = rear_values[1];
    for (int l = 0; l < W; ++l) out.rate[rear_left][l] = rear_values[2];
    for (int l = 0; l < W; ++l) out.rate[rear_right][l] = rear_values[3];
    return;
  }
  for (int l = 0; l < W; ++l) {
    const RoadProfile::Sample rear = road.at(d.x_m - wheelbase_[l]);
    out.height[rear_left][l] = rear.z_left_m;
    out.height[rear_right][l] = rear.z_right_m;
    out.rate[rear_left][l] = rear.slope_left * d.u_mps;
    out.rate[rear_right][l] = rear.slope_right * d.u_mps;
  }
}

template <int W, bool kFast>
template <bool kKeepForces>
void BlockKernel<W, kFast>::rate(const BlockState<W>& __restrict s, const BlockRoad<W>& __restrict road,
                                 const Drive& d, BlockRate<W>& __restrict r,
                                 BlockForces<W>& __restrict f) const {
  double sum_f[W], sum_xf[W], sum_yf[W];
  for (int l = 0; l < W; ++l) sum_f[l] = sum_xf[l] = sum_yf[l] = 0.0;
  for (int i = 0; i < kCorners; ++i) {
    double stroke[W], velocity[W], spring[W], damper[W];
    for (int l = 0; l < W; ++l) {
      const double zs = s.q[0][l] - a_.x[i][l] * s.q[1][l] + a_.y[i][l] * s.q[2][l];
      const double zsd = s.qd[0][l] - a_.x[i][l] * s.qd[1][l] + a_.y[i][l] * s.qd[2][l];
      stroke[l] = a_.s_static[i][l] + (s.q[3 + i][l] - zs);
      velocity[l] = s.qd[3 + i][l] - zsd;
    }
    if constexpr (kFast) {
      for (int l = 0; l < W; ++l) {
        const double volume = a_.volume0[i][l] - a_.piston_area[i][l] * stroke[l];
        const double area = strut_law::flow_area_m2(velocity[l], s.xe[i][l], a_.min_opening[i][l],
                                                    a_.fixed_area[i][l], a_.check_area[i][l],
                                                    a_.valve_area[i][l]);
        const auto gas = strut_law::gas_and_orifice(volume, a_.co_volume[i][l], a_.min_free[i][l],
                                                    a_.attraction[i][l], a_.gas_k[i][l], velocity[l],
                                                    area, a_.annulus[i][l], a_.half_rho_A2[i][l],
                                                    a_.relief[i][l]);
        spring[l] = (gas.pressure_Pa - kAtmosphere_Pa) * a_.piston_area[i][l] +
                    strut_law::stop_force_N(stroke[l], velocity[l], a_.s_max[i][l], a_.stop_k[i][l],
                                            a_.stop_c[i][l]);
        damper[l] = gas.orifice_N + a_.laminar[i][l] * velocity[l];
      }
    } else {
      for (int l = 0; l < W; ++l) {
        const StrutModel& strut = model_[l]->strut[i];
        spring[l] = strut.spring_force_N(stroke[l]) + strut.stop_force_N(stroke[l], velocity[l]);
        damper[l] = strut.damper_force_N(velocity[l], s.xe[i][l]);
      }
    }
    for (int l = 0; l < W; ++l) {
      const double strut_dev = spring[l] + damper[l] - a_.strut_static[i][l];
      const double zu = s.q[3 + i][l], zud = s.qd[3 + i][l];
      const double tyre = std::max(0.0, a_.tyre_static[i][l] + a_.tyre_k[i][l] * (road.height[i][l] - zu) +
                                            a_.tyre_c[i][l] * (road.rate[i][l] - zud));
      r.qdd[3 + i][l] = ((tyre - a_.tyre_static[i][l]) - strut_dev) * a_.inv_unsprung[i][l];
      r.xed[i][l] = (x_cmd_[i][l] - s.xe[i][l]) * a_.inv_tau[i][l];
      sum_f[l] += strut_dev;
      sum_xf[l] += a_.x[i][l] * strut_dev;
      sum_yf[l] += a_.y[i][l] * strut_dev;
      if constexpr (kKeepForces) {
        f.stroke[i][l] = stroke[l];
        f.velocity[i][l] = velocity[l];
        f.spring_dev[i][l] = spring[l] - a_.strut_static[i][l];
        f.damper[i][l] = damper[l];
        f.tyre[i][l] = tyre;
        f.strut[i][l] = spring[l] + damper[l];
      }
    }
  }
  for (int l = 0; l < W; ++l) {
    const double pitch_moment = -sum_xf[l] - a_.sprung_h_pitch[l] * d.ax_mps2 + a_.weight_h_pitch[l] * s.q[1][l];
    const double roll_moment = sum_yf[l] + a_.sprung_h_roll[l] * d.ay_mps2 + a_.weight_h_roll[l] * s.q[2][l];
    r.qdd[0][l] = sum_f[l] * a_.inv_sprung[l];
    r.qdd[1][l] = pitch_moment * a_.inv_pitch[l];
    r.qdd[2][l] = roll_moment * a_.inv_roll[l];
  }
  for (int k = 0; k < kDof; ++k) {
    for (int l = 0; l < W; ++l) r.qd[k][l] = s.qd[k][l];
  }
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::add_scaled(const BlockState<W>& s, const BlockRate<W>& r, double h,
                                       BlockState<W>& out) {
  for (int k = 0; k < kDof; ++k) {
    for (int l = 0; l < W; ++l) {
      out.q[k][l] = s.q[k][l] + h * r.qd[k][l];
      out.qd[k][l] = s.qd[k][l] + h * r.qdd[k][l];
    }
  }
  for (int i = 0; i < kCorners; ++i) {
    for (int l = 0; l < W; ++l) out.xe[i][l] = s.xe[i][l] + h * r.xed[i][l];
  }
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::control_lanes(const BlockForces<W>& f, const Drive& d) {
  double net_pitch[W], net_roll[W];
  for (int l = 0; l < W; ++l) {
    double spring_pitch = 0, spring_roll = 0;
    for (int i = 0; i < kCorners; ++i) {
      spring_pitch -= a_.x[i][l] * f.spring_dev[i][l];
      spring_roll += a_.y[i][l] * f.spring_dev[i][l];
    }
    net_pitch[l] = -a_.sprung_h_pitch[l] * d.ax_mps2 + a_.weight_h_pitch[l] * state_.q[1][l] + spring_pitch;
    net_roll[l] = a_.sprung_h_roll[l] * d.ay_mps2 + a_.weight_h_roll[l] * state_.q[2][l] + spring_roll;
  }
  const BlockState<W>& s = state_;
  for (int i = 0; i < kCorners; ++i) {
    for (int l = 0; l < W; ++l) {
      const double zsd = s.qd[0][l] - a_.x[i][l] * s.qd[1][l] + a_.y[i][l] * s.qd[2][l];
      const double v = f.velocity[i][l];
      const double hold = x_cmd_[i][l];
      const double wanted = wanted_force_N(a_.k_body[i][l], a_.k_wheel[i][l], a_.k_heave[i][l],
                                           a_.k_pitch[i][l], a_.k_roll[i][l], a_.k_net_pitch[i][l],
                                           a_.k_net_roll[i][l], zsd, s.qd[3 + i][l], s.qd[0][l],
                                           s.qd[1][l], s.qd[2][l], net_pitch[l], net_roll[l]);
      // StrutModel's other force for these struts: laminar, plus the absent friction (0.0).
      const double other = a_.laminar[i][l] * v + 0.0;
      const double continuous = strut_law::valve_opening<true>(
          wanted, v, hold, a_.hold_velocity[i][l], other, a_.half_rho_A2[i][l], a_.annulus[i][l], 2.0,
          a_.fixed_area[i][l], a_.check_area[i][l], a_.inv_valve_area[i][l], a_.min_opening[i][l]);
      const double onoff =
          strut_law::onoff_opening(zsd, v, hold, a_.hold_velocity[i][l], a_.min_opening[i][l]);
      const double mode = a_.mode[l];
      x_cmd_[i][l] = mode == double(ControlGains::fixed_opening) ? a_.opening[i][l]
                     : mode == double(ControlGains::on_off)      ? onoff
                                                                 : continuous;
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
      const double y = q.b0 * x + m.wk_state[2 * k][l];
      m.wk_state[2 * k][l] = q.b1 * x - q.a1 * y + m.wk_state[2 * k + 1][l];
      m.wk_state[2 * k + 1][l] = q.b2 * x - q.a2 * y;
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
  double any_lift[W];
  for (int l = 0; l < W; ++l) any_lift[l] = 0.0;
  for (int i = 0; i < kCorners; ++i) {
    for (int l = 0; l < W; ++l) {
      const double s = f.stroke[i][l];
      const double travel = s - a_.s_static[i][l];
      m.sum_travel2[i][l] += travel * travel;
      const double ratio = (f.tyre[i][l] - a_.tyre_static[i][l]) * a_.inv_tyre_static[i][l];
      m.sum_tyre2[i][l] += ratio * ratio;
      const double use = s * a_.inv_s_max[i][l];
      m.max_use[l] = std::max(m.max_use[l], use);
      m.min_use[l] = std::min(m.min_use[l], use);
      m.energy[l] += f.damper[i][l] * f.velocity[i][l] * dt;
      any_lift[l] = f.tyre[i][l] <= 0.0 ? 1.0 : any_lift[l];
    }
  }
  ++m.samples;
  for (int l = 0; l < W; ++l) {
    const double heave = k1.qdd[0][l], pitch = k1.qdd[1][l], roll = k1.qdd[2][l];
    const double w = m.weighted[l];
    m.lift[l] += any_lift[l];
    m.sum_heave2[l] += heave * heave;
    m.sum_pitch2[l] += pitch * pitch;
    m.sum_roll2[l] += roll * roll;
    m.peak_heave[l] = std::max(m.peak_heave[l], std::abs(heave));
    m.peak_pitch[l] = std::max(m.peak_pitch[l], std::abs(pitch));
    m.peak_roll[l] = std::max(m.peak_roll[l], std::abs(roll));
    m.sum_wk2[l] += w * w;
    m.sum_wk4_dt[l] += w * w * w * w * dt;
  }
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::store_metrics(int l, Accumulator& a) const {
  const BlockMetrics<W>& m = metrics_;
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
  const long steps = std::lround(scenario.duration_s / dt);
  const WkFilter wk(dt);
  const RoadProfile& road = *scenario.road;
  if (series) series->columns = series_columns();
  double x = 0.0, u = scenario.speed_mps;
  int running = 0;
  for (int l = 0; l < count_; ++l) running += lanes_[l].running ? 1 : 0;
  BlockRoad<W> roads[4];
  BlockRate<W> k1, k2, k3, k4;
  BlockForces<W> forces;
  BlockState<W> stage;
  for (long n = 0; n < steps && running > 0; ++n) {
    const double t = n * dt;
    const auto d = rk4_drive(scenario, t, dt, x, u);
    for (int k = 0; k < 4; ++k) {
      // The two mid-step stages sit at the same place unless the speed is changing.
      if (k == 2 && d[2].x_m == d[1].x_m && d[2].u_mps == d[1].u_mps) {
        roads[2] = roads[1];
      } else {
        road_inputs(road, d[k], roads[k]);
      }
    }
    const bool in_window = t >= scenario.warmup_s - 1e-12;

    rate<true>(state_, roads[0], d[0], k1, forces);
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
      control_lanes(forces, d[0]);
    } else {
      for (int l = 0; l < count_; ++l) control_lane(l, forces, d[0]);
    }
    for (int i = 0; i < kCorners; ++i) {
      for (int l = 0; l < W; ++l) k1.xed[i][l] = (x_cmd_[i][l] - state_.xe[i][l]) * a_.inv_tau[i][l];
    }
    accumulate_lanes(k1, forces, wk, dt, in_window);
    if (has_points_) {
      for (int l = 0; l < count_; ++l)
        accumulate_points(lanes_[l], {k1.qdd[0][l], k1.qdd[1][l], k1.qdd[2][l]}, wk, in_window);
    }
    if (series) record(*series, t, d[0], k1, forces, roads[0]);
    add_scaled(state_, k1, dt / 2, stage);
    rate<false>(stage, roads[1], d[1], k2, forces);
    add_scaled(state_, k2, dt / 2, stage);
    rate<false>(stage, roads[2], d[2], k3, forces);
    add_scaled(state_, k3, dt, stage);
    rate<false>(stage, roads[3], d[3], k4, forces);
    double sum[W];
    for (int l = 0; l < W; ++l) sum[l] = 0.0;
    for (int k = 0; k < kDof; ++k) {
      for (int l = 0; l < W; ++l) {
        state_.q[k][l] += dt / 6 * (k1.qd[k][l] + 2 * k2.qd[k][l] + 2 * k3.qd[k][l] + k4.qd[k][l]);
        state_.qd[k][l] += dt / 6 * (k1.qdd[k][l] + 2 * k2.qdd[k][l] + 2 * k3.qdd[k][l] + k4.qdd[k][l]);
        sum[l] += state_.q[k][l] + state_.qd[k][l];
      }
    }
    for (int i = 0; i < kCorners; ++i) {
      for (int l = 0; l < W; ++l)
        state_.xe[i][l] += dt / 6 * (k1.xed[i][l] + 2 * k2.xed[i][l] + 2 * k3.xed[i][l] + k4.xed[i][l]);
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
  for (int l = 0; l < count_; ++l) {
    if (lanes_[l].result.status != RunStatus::ok) continue;
    store_metrics(l, lanes_[l].acc);
    finish_metrics(lanes_[l]);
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
                                   const BlockForces<W>& f, const BlockRoad<W>& road) const {
  constexpr int l = 0;
  std::vector<double> row = {t, d.x_m};
  for (int k = 0; k < 3; ++k) row.push_back(state_.q[k][l]);
  for (int k = 0; k < 3; ++k) row.push_back(state_.qd[k][l]);
  for (int k = 0; k < 3; ++k) row.push_back(k1.qdd[k][l]);
  row.push_back(metrics_.weighted[l]);
  for (int i = 0; i < kCorners; ++i) {
    row.insert(row.end(), {state_.q[3 + i][l], f.stroke[i][l], f.velocity[i][l], f.strut[i][l],
                           f.damper[i][l], state_.xe[i][l], x_cmd_[i][l], f.tyre[i][l],
                           road.height[i][l]});
  }
  series.rows.push_back(std::move(row));
}

}  // namespace hydroride::detail
