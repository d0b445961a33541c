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
  CornerLanes annulus, half_rho_A2, fixed_area, check_area, valve_area, min_opening, relief, laminar;
  CornerLanes stop_k, stop_c;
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
        a_.min_opening[i][l] = k.min_opening;
        a_.relief[i][l] = k.relief_force_N;
        a_.laminar[i][l] = k.laminar_Nspm;
        a_.stop_k[i][l] = k.stop_stiffness_Npm;
        a_.stop_c[i][l] = k.stop_damping_Nspm;
        state_.xe[i][l] = lane.state.xe[i];
        x_cmd_[i][l] = lane.x_cmd[i];
      }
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
    same_wheelbase_ = true;
    for (int l = 1; l < W; ++l) same_wheelbase_ = same_wheelbase_ && wheelbase_[l] == wheelbase_[0];
  }

  // Runs the scenario; `series` (W = 1 only) records every step of lane 0.
  void run(const Scenario& scenario, TimeSeries* series);

 private:
  void road_inputs(const RoadProfile& road, const Drive& d, BlockRoad<W>& out) const;
  void rate(const BlockState<W>& s, const BlockRoad<W>& road, const Drive& d, BlockRate<W>& r,
            BlockForces<W>* f) const;
  static void add_scaled(const BlockState<W>& s, const BlockRate<W>& r, double h, BlockState<W>& out);

  Lane* lanes_;
  int count_;
  const LaneConfig* model_[W];
  BlockArrays<W> a_;
  BlockState<W> state_;
  double x_cmd_[kCorners][W];
  double wheelbase_[W];
  bool same_wheelbase_ = true;
};

template <int W, bool kFast>
void BlockKernel<W, kFast>::road_inputs(const RoadProfile& road, const Drive& d, BlockRoad<W>& out) const {
  const RoadProfile::Sample front = road.at(d.x_m);
  RoadProfile::Sample rear = road.at(d.x_m - wheelbase_[0]);
  for (int l = 0; l < W; ++l) {
    if (!same_wheelbase_ && l > 0) rear = road.at(d.x_m - wheelbase_[l]);
    out.height[front_left][l] = front.z_left_m;
    out.height[front_right][l] = front.z_right_m;
    out.height[rear_left][l] = rear.z_left_m;
    out.height[rear_right][l] = rear.z_right_m;
    out.rate[front_left][l] = front.slope_left * d.u_mps;
    out.rate[front_right][l] = front.slope_right * d.u_mps;
    out.rate[rear_left][l] = rear.slope_left * d.u_mps;
    out.rate[rear_right][l] = rear.slope_right * d.u_mps;
  }
}

template <int W, bool kFast>
void BlockKernel<W, kFast>::rate(const BlockState<W>& s, const BlockRoad<W>& road, const Drive& d,
                                 BlockRate<W>& r, BlockForces<W>* f) const {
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
        const double pressure = strut_law::gas_pressure_Pa<true>(
            volume, a_.co_volume[i][l], a_.min_free[i][l], a_.attraction[i][l], a_.gas_k[i][l], 1.0);
        spring[l] = (pressure - kAtmosphere_Pa) * a_.piston_area[i][l] +
                    strut_law::stop_force_N(stroke[l], velocity[l], a_.s_max[i][l], a_.stop_k[i][l],
                                            a_.stop_c[i][l]);
        const double area = strut_law::flow_area_m2(velocity[l], s.xe[i][l], a_.min_opening[i][l],
                                                    a_.fixed_area[i][l], a_.check_area[i][l],
                                                    a_.valve_area[i][l]);
        const double orifice = strut_law::orifice_force_N<true>(
            velocity[l], area, a_.annulus[i][l], a_.half_rho_A2[i][l], 2.0, a_.relief[i][l]);
        // "+ 0.0" is the absent seal friction: StrutModel adds it too, so both agree to the bit.
        damper[l] = orifice + a_.laminar[i][l] * velocity[l] + 0.0;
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
      if (f) {
        f->stroke[i][l] = stroke[l];
        f->velocity[i][l] = velocity[l];
        f->spring_dev[i][l] = spring[l] - a_.strut_static[i][l];
        f->damper[i][l] = damper[l];
        f->tyre[i][l] = tyre;
        f->strut[i][l] = spring[l] + damper[l];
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
    for (int k = 0; k < 4; ++k) road_inputs(road, d[k], roads[k]);
    const bool in_window = t >= scenario.warmup_s - 1e-12;

    rate(state_, roads[0], d[0], k1, &forces);
    // Per lane, once per step: the lock check, the control law and the metrics.
    for (int l = 0; l < count_; ++l) {
      Lane& lane = lanes_[l];
      if (!lane.running) continue;
      CornerForces f;
      LaneState s;
      for (int i = 0; i < kCorners; ++i) {
        f.stroke[i] = forces.stroke[i][l];
        f.velocity[i] = forces.velocity[i][l];
        f.spring_dev[i] = forces.spring_dev[i][l];
        f.damper[i] = forces.damper[i][l];
        f.tyre[i] = forces.tyre[i][l];
        f.strut[i] = forces.strut[i][l];
        s.xe[i] = state_.xe[i][l];
      }
      for (int i = 0; i < kCorners; ++i) {
        if (lane.config.strut[i].gas_locked(f.stroke[i]) && lane.running) {
          lane.result.status = RunStatus::diverged;
          lane.result.reason = std::string("strut ") + corner_name(i) +
                               ": gas volume at its co-volume (strut locked) at t = " + format_time(t);
          lane.running = false;
          --running;
        }
      }
      if (!lane.running) continue;
      for (int k = 0; k < kDof; ++k) {
        s.q[k] = state_.q[k][l];
        s.qd[k] = state_.qd[k][l];
      }
      std::array<double, kCorners> command;
      for (int i = 0; i < kCorners; ++i) command[i] = x_cmd_[i][l];
      control(lane.config, s, f, d[0], command);
      for (int i = 0; i < kCorners; ++i) {
        x_cmd_[i][l] = command[i];
        k1.xed[i][l] = (command[i] - s.xe[i]) * a_.inv_tau[i][l];
      }
      const double weighted =
          accumulate(lane, {k1.qdd[0][l], k1.qdd[1][l], k1.qdd[2][l]}, f, wk, dt, in_window);
      if (series && l == 0) {
        std::vector<double> row = {t, d[0].x_m};
        for (int k = 0; k < 3; ++k) row.push_back(s.q[k]);
        for (int k = 0; k < 3; ++k) row.push_back(s.qd[k]);
        for (int k = 0; k < 3; ++k) row.push_back(k1.qdd[k][l]);
        row.push_back(weighted);
        for (int i = 0; i < kCorners; ++i) {
          row.insert(row.end(), {s.q[3 + i], f.stroke[i], f.velocity[i], f.strut[i], f.damper[i],
                                 s.xe[i], command[i], f.tyre[i], roads[0].height[i][l]});
        }
        series->rows.push_back(std::move(row));
      }
    }
    add_scaled(state_, k1, dt / 2, stage);
    rate(stage, roads[1], d[1], k2, nullptr);
    add_scaled(state_, k2, dt / 2, stage);
    rate(stage, roads[2], d[2], k3, nullptr);
    add_scaled(state_, k3, dt, stage);
    rate(stage, roads[3], d[3], k4, nullptr);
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
    for (int l = 0; l < count_; ++l) {
      Lane& lane = lanes_[l];
      if (lane.running && !std::isfinite(sum[l])) {
        lane.result.status = RunStatus::diverged;
        lane.result.reason = "the state became non-finite at t = " + format_time(t + dt);
        lane.running = false;
        --running;
      }
    }
    // A lane that stopped keeps being integrated with the others (its numbers are never
    // read again); keep its state finite so it cannot slow the block down.
    for (int l = 0; l < count_; ++l) {
      if (!lanes_[l].running) {
        for (int k = 0; k < kDof; ++k) state_.q[k][l] = state_.qd[k][l] = 0.0;
      }
    }
    advance_drive(d, dt, x, u);
  }
  for (int l = 0; l < count_; ++l) {
    if (lanes_[l].result.status == RunStatus::ok) finish_metrics(lanes_[l]);
  }
}

}  // namespace hydroride::detail
