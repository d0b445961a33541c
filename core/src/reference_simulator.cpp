// The plain one-candidate reference loop: the same model as the batched kernel, written
// the direct way through StrutModel's methods, and kept as the kernel's oracle in tests.
#include "hydroride/reference_simulator.hpp"

#include <algorithm>
#include <cmath>

#include "hydroride/constants.hpp"
#include "simulation_parts.hpp"

namespace hydroride {

using namespace detail;

namespace {

void evaluate_rate(const LaneConfig& c, const LaneState& s, const CornerRoad& road,
                   const Drive& drive, const std::array<double, kCorners>& x_cmd, LaneRate& rate,
                   CornerForces* forces) {
  const double z = s.q[0], theta = s.q[1], phi = s.q[2];
  const double zd = s.qd[0], thetad = s.qd[1], phid = s.qd[2];
  double sum_f = 0, sum_xf = 0, sum_yf = 0;
  for (int i = 0; i < kCorners; ++i) {
    const double zs = z - c.x[i] * theta + c.y[i] * phi;
    const double zsd = zd - c.x[i] * thetad + c.y[i] * phid;
    const double zu = s.q[3 + i], zud = s.qd[3 + i];
    const double stroke = c.strut[i].static_stroke_m() + (zu - zs);
    const double velocity = zud - zsd;
    const double spring = c.strut[i].spring_force_N(stroke) + c.strut[i].stop_force_N(stroke, velocity);
    const double damper = c.strut[i].damper_force_N(velocity, s.xe[i]);
    const double strut_dev = spring + damper - c.strut_static_N[i];
    const double tyre = std::max(0.0, c.tyre_static_N[i] + c.tyre_k[i] * (road.height[i] - zu) +
                                          c.tyre_c[i] * (road.rate[i] - zud));
    rate.qdd[3 + i] = ((tyre - c.tyre_static_N[i]) - strut_dev) * c.inv_unsprung[i];
    rate.xed[i] = (x_cmd[i] - s.xe[i]) * c.inv_valve_tau[i];
    sum_f += strut_dev;
    sum_xf += c.x[i] * strut_dev;
    sum_yf += c.y[i] * strut_dev;
    if (forces) {
      forces->stroke[i] = stroke;
      forces->velocity[i] = velocity;
      forces->spring_dev[i] = spring - c.strut_static_N[i];
      forces->damper[i] = damper;
      forces->tyre[i] = tyre;
      forces->strut[i] = spring + damper;
    }
  }
  const double pitch_moment = -sum_xf - c.sprung_h_pitch * drive.ax_mps2 + c.weight_h_pitch * theta;
  const double roll_moment = sum_yf + c.sprung_h_roll * drive.ay_mps2 + c.weight_h_roll * phi;
  rate.qdd[0] = sum_f * c.inv_sprung;
  rate.qdd[1] = pitch_moment * c.inv_pitch_inertia;
  rate.qdd[2] = roll_moment * c.inv_roll_inertia;
  rate.qd = s.qd;
}

void add_scaled(const LaneState& s, const LaneRate& r, double h, LaneState& out) {
  for (int k = 0; k < kDof; ++k) {
    out.q[k] = s.q[k] + h * r.qd[k];
    out.qd[k] = s.qd[k] + h * r.qdd[k];
  }
  for (int i = 0; i < kCorners; ++i) out.xe[i] = s.xe[i] + h * r.xed[i];
}


}  // namespace

RunResult simulate_reference(const Scenario& scenario, const Candidate& candidate) {
  Lane lane = prepare_lane(scenario, candidate);
  if (!lane.running) return lane.result;
  const double dt = scenario.dt_s;
  const long steps = std::lround(scenario.duration_s / dt);
  const WkFilter wk(dt);
  const RoadProfile& road = *scenario.road;
  const LaneConfig& c = lane.config;
  double x = 0.0, u = scenario.speed_mps;
  for (long n = 0; n < steps && lane.running; ++n) {
    const double t = n * dt;
    const auto d = rk4_drive(scenario, t, dt, x, u);
    std::array<CornerRoad, 4> roads;
    for (int k = 0; k < 4; ++k) road_under(road, d[k].x_m, d[k].u_mps, c.wheelbase_m, roads[k]);
    LaneRate k1, k2, k3, k4;
    CornerForces forces;
    evaluate_rate(c, lane.state, roads[0], d[0], lane.x_cmd, k1, &forces);
    for (int i = 0; i < kCorners; ++i) {
      if (c.strut[i].gas_locked(forces.stroke[i])) {
        lane.result.status = RunStatus::diverged;
        lane.result.reason = std::string("strut ") + corner_name(i) +
                             ": gas volume at its co-volume (strut locked) at t = " + format_time(t);
        lane.running = false;
      }
    }
    if (!lane.running) break;
    control(c, lane.state, forces, d[0], lane.x_cmd);
    for (int i = 0; i < kCorners; ++i) k1.xed[i] = (lane.x_cmd[i] - lane.state.xe[i]) * c.inv_valve_tau[i];
    const bool in_window = t >= scenario.warmup_s - 1e-12;
    accumulate(lane, {k1.qdd[0], k1.qdd[1], k1.qdd[2]}, forces, wk, dt, in_window);
    if (in_window && c.fatigue.enabled) accumulate_frame(lane, forces, roads[0], d[0].x_m);
    LaneState stage;
    add_scaled(lane.state, k1, dt / 2, stage);
    evaluate_rate(c, stage, roads[1], d[1], lane.x_cmd, k2, nullptr);
    add_scaled(lane.state, k2, dt / 2, stage);
    evaluate_rate(c, stage, roads[2], d[2], lane.x_cmd, k3, nullptr);
    add_scaled(lane.state, k3, dt, stage);
    evaluate_rate(c, stage, roads[3], d[3], lane.x_cmd, k4, nullptr);
    LaneState& s = lane.state;
    double sum = 0;
    for (int k = 0; k < kDof; ++k) {
      s.q[k] += dt / 6 * (k1.qd[k] + 2 * k2.qd[k] + 2 * k3.qd[k] + k4.qd[k]);
      s.qd[k] += dt / 6 * (k1.qdd[k] + 2 * k2.qdd[k] + 2 * k3.qdd[k] + k4.qdd[k]);
      sum += s.q[k] + s.qd[k];
    }
    for (int i = 0; i < kCorners; ++i) s.xe[i] += dt / 6 * (k1.xed[i] + 2 * k2.xed[i] + 2 * k3.xed[i] + k4.xed[i]);
    if (!std::isfinite(sum)) {
      lane.result.status = RunStatus::diverged;
      lane.result.reason = "the state became non-finite at t = " + format_time(t + dt);
      lane.running = false;
    }
    advance_drive(d, dt, x, u);
  }
  lane.acc.frame.window_end_x_m = x;
  if (lane.result.status == RunStatus::ok) finish_metrics(lane, dt);
  return lane.result;
}

}  // namespace hydroride
