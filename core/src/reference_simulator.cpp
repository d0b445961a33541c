// The plain one-candidate reference loop: the same model as the batched kernel, written
// the direct way through StrutModel's methods, and kept as the kernel's oracle in tests.
// It shares the kernel's inputs (step_inputs.hpp), lane preparation (lane.hpp), control
// law (control_law.hpp) and per-lane formulas (lane_maths.hpp, in their plain arithmetic).
#include "hydroride/reference_simulator.hpp"

#include <algorithm>
#include <cmath>

#include "control_law.hpp"
#include "lane.hpp"
#include "lane_maths.hpp"
#include "lane_metrics.hpp"
#include "step_inputs.hpp"

namespace hydroride {

using namespace detail;

namespace {

void evaluate_rate(const LaneConfig& c, const LaneState& s, const CornerRoad& road,
                   const Drive& drive, const std::array<double, kCorners>& x_cmd, LaneRate& rate,
                   CornerForces* forces) {
  const double z = s.q[0], theta = s.q[1], phi = s.q[2];
  const double zd = s.qd[0], thetad = s.qd[1], phid = s.qd[2];
  double x[kCorners], y[kCorners], dev[kCorners];
  for (int i = 0; i < kCorners; ++i) {
    x[i] = c.x[i];
    y[i] = c.y[i];
    const double zs = body_at_corner<false>(c.x[i], c.y[i], z, theta, phi);
    const double zsd = body_at_corner<false>(c.x[i], c.y[i], zd, thetad, phid);
    const double zu = s.q[3 + i], zud = s.qd[3 + i];
    const double stroke = c.strut[i].static_stroke_m() + (zu - zs);
    const double velocity = zud - zsd;
    const double spring = c.strut[i].spring_force_N(stroke) + c.strut[i].stop_force_N(stroke, velocity);
    const double damper = c.strut[i].damper_force_N(velocity, s.xe[i]);
    const double strut_dev = spring + damper - c.strut_static_N[i];
    const TyreForce tyre_force_N = tyre_force<false>(c.tyre_k[i], c.tyre_c[i], c.tyre_static_N[i],
                                                     -c.tyre_static_N[i], road.height[i] - zu, road.rate[i] - zud);
    const double tyre = tyre_force_N.absolute_N;
    rate.qdd[3 + i] = wheel_acceleration(tyre_force_N.deviation_N, strut_dev, c.inv_unsprung[i]);
    rate.xed[i] = valve_rate(x_cmd[i], s.xe[i], c.inv_valve_tau[i]);
    dev[i] = strut_dev;
    if (forces) {
      forces->stroke[i] = stroke;
      forces->velocity[i] = velocity;
      forces->spring_dev[i] = spring - c.strut_static_N[i];
      forces->damper[i] = damper;
      forces->tyre[i] = tyre;
      forces->strut[i] = spring + damper;
    }
  }
  const BodyAccelerations body =
      body_accelerations<false>(x, y, dev, c.inv_sprung, c.inv_pitch_inertia, c.inv_roll_inertia,
                                c.sprung_h_pitch, c.sprung_h_roll, c.weight_h_pitch, c.weight_h_roll,
                                theta, phi, drive.ax_mps2, drive.ay_mps2);
  rate.qdd[0] = body.heave;
  rate.qdd[1] = body.pitch;
  rate.qdd[2] = body.roll;
  rate.qd = s.qd;
}

void add_scaled(const LaneState& s, const LaneRate& r, double h, LaneState& out) {
  for (int k = 0; k < kDof; ++k) {
    out.q[k] = stage_value<false>(s.q[k], r.qd[k], h);
    out.qd[k] = stage_value<false>(s.qd[k], r.qdd[k], h);
  }
  for (int i = 0; i < kCorners; ++i) out.xe[i] = stage_value<false>(s.xe[i], r.xed[i], h);
}


}  // namespace

RunResult simulate_reference(const Scenario& scenario, const Candidate& candidate) {
  Lane lane = prepare_lane(scenario, candidate);
  if (!lane.running) return lane.result;
  const double dt = scenario.dt_s;
  const long steps = step_count(scenario);
  const WkFilter wk(dt);
  const LaneConfig& c = lane.config;
  double x = 0.0, u = scenario.speed_mps;
  for (long n = 0; n < steps && lane.running; ++n) {
    const double t = n * dt;
    StepInputs in;
    step_inputs(scenario, c.wheelbase_m, t, x, u, in);
    const std::array<Drive, 4>& d = in.drive;
    const CornerRoad* roads = in.road;
    LaneRate k1, k2, k3, k4;
    CornerForces forces;
    evaluate_rate(c, lane.state, roads[0], d[0], lane.x_cmd, k1, &forces);
    for (int i = 0; i < kCorners; ++i) {
      if (c.strut[i].gas_locked(forces.stroke[i])) end_locked(lane, i, t);
    }
    if (!lane.running) break;
    control(c, lane.state, forces, d[0], {k1.qdd[0], k1.qdd[1], k1.qdd[2]}, roads[0], lane.x_cmd);
    for (int i = 0; i < kCorners; ++i) k1.xed[i] = valve_rate(lane.x_cmd[i], lane.state.xe[i], c.inv_valve_tau[i]);
    const bool in_window = t >= scenario.warmup_s - 1e-12;
    accumulate(lane, {k1.qdd[0], k1.qdd[1], k1.qdd[2]}, forces, wk, dt, in_window);
    if (in_window && c.fatigue.enabled) accumulate_frame(lane, forces, roads[0].height, d[0].x_m);
    LaneState stage;
    add_scaled(lane.state, k1, dt / 2, stage);
    evaluate_rate(c, stage, roads[1], d[1], lane.x_cmd, k2, nullptr);
    add_scaled(lane.state, k2, dt / 2, stage);
    evaluate_rate(c, stage, roads[2], d[2], lane.x_cmd, k3, nullptr);
    add_scaled(lane.state, k3, dt, stage);
    evaluate_rate(c, stage, roads[3], d[3], lane.x_cmd, k4, nullptr);
    LaneState& s = lane.state;
    double sum = 0;
    auto rk4 = [dt](double base, double r1, double r2, double r3, double r4) {
      return rk4_end<false>(base, rk4_sum<false>(rk4_sum<false>(r1, r2), r3), r4, dt);
    };
    for (int k = 0; k < kDof; ++k) {
      s.q[k] = rk4(s.q[k], k1.qd[k], k2.qd[k], k3.qd[k], k4.qd[k]);
      s.qd[k] = rk4(s.qd[k], k1.qdd[k], k2.qdd[k], k3.qdd[k], k4.qdd[k]);
      sum += s.q[k] + s.qd[k];
    }
    for (int i = 0; i < kCorners; ++i) s.xe[i] = rk4(s.xe[i], k1.xed[i], k2.xed[i], k3.xed[i], k4.xed[i]);
    if (!std::isfinite(sum)) end_nonfinite(lane, t + dt);
    advance_drive(d, dt, x, u);
  }
  lane.acc.frame.window_end_x_m = x;
  if (lane.result.status == RunStatus::ok) finish_metrics(lane, dt);
  return lane.result;
}

}  // namespace hydroride
