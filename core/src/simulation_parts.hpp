// Pieces of the simulator shared by the batched kernel and the plain one-candidate
// reference loop: a lane's configuration prepared from its candidate, the control laws,
// the drive and road inputs, and the metric accumulators. Internal to hydroride::core.
#pragma once

#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "hydroride/frame_loads.hpp"
#include "hydroride/iso2631.hpp"
#include "hydroride/rainflow.hpp"
#include "hydroride/simulate.hpp"

namespace hydroride::detail {

constexpr int kDof = 7;  // z, theta, phi, zu[4]

struct PointGeometry {  // from the CG: x forward, y left, h up
  double x_m, y_m, h_m;
};

// A control law reduced to per-corner gains (MODEL.md 5). Every continuous law wants
// F*_i = body zs'_i + wheel zu'_i + heave z' + pitch theta' + roll phi'
//        + net_pitch M_net,y + net_roll M_net,x
// (the compensation's unbalanced moments M_net from the spring forces, manoeuvre and the
// tilted weight), realised through the inverse valve map; passive holds a fixed opening
// and on/off switches between the valve's ends.
struct ControlGains {
  enum Mode { wanted_force = 0, fixed_opening = 1, on_off = 2 };
  int mode = wanted_force;
  std::array<double, kCorners> opening{};  // fixed_opening mode
  std::array<double, kCorners> body{}, wheel{}, heave{}, pitch{}, roll{}, net_pitch{}, net_roll{};
};

// The wanted force of corner gains (the formula every kernel evaluates, in this order).
inline double wanted_force_N(double k_body, double k_wheel, double k_heave, double k_pitch,
                             double k_roll, double k_net_pitch, double k_net_roll, double body_vel,
                             double wheel_vel, double heave_rate, double pitch_rate, double roll_rate,
                             double net_pitch, double net_roll) {
  return k_body * body_vel + k_wheel * wheel_vel + k_heave * heave_rate + k_pitch * pitch_rate +
         k_roll * roll_rate + k_net_pitch * net_pitch + k_net_roll * net_roll;
}

// Everything one lane needs, derived once from its candidate and the scenario.
struct LaneConfig {
  std::vector<StrutModel> strut;  // per corner
  std::array<double, kCorners> x{}, y{};  // corner positions from the CG
  std::array<double, kCorners> unsprung_kg{}, tyre_k{}, tyre_c{}, tyre_static_N{},
      strut_static_N{}, valve_tau_s{};
  double sprung_kg = 0, pitch_inertia = 0, roll_inertia = 0, h_pitch = 0, h_roll = 0;
  // Derived once so the inner loop multiplies instead of dividing.
  std::array<double, kCorners> inv_unsprung{}, inv_valve_tau{}, inv_tyre_static{}, inv_stroke_max{};
  double inv_sprung = 0, inv_pitch_inertia = 0, inv_roll_inertia = 0;
  double sprung_h_pitch = 0, sprung_h_roll = 0;  // m_s h_p, m_s h_r (manoeuvre moments / a)
  double weight_h_pitch = 0, weight_h_roll = 0;  // m_s g h_p, m_s g h_r (gravity moments / angle)
  double wheelbase_m = 0;
  ControllerParams control;
  std::array<double, kCorners> c_sky{}, c_gnd{}, axle_weight{}, strut_spacing{};
  double c_heave = 0, c_pitch = 0, c_roll = 0;
  ControlGains gains;
  std::vector<PointGeometry> points;
  std::vector<std::string> point_names;
  FatigueParams fatigue;
};

struct LaneState {
  std::array<double, kDof> q{}, qd{};
  std::array<double, kCorners> xe{};
};

struct LaneRate {
  std::array<double, kDof> qd{}, qdd{};
  std::array<double, kCorners> xed{};
};

// Per-corner quantities of one evaluation, kept from the first stage of a step for
// control, metrics and recording.
struct CornerForces {
  std::array<double, kCorners> stroke{}, velocity{}, spring_dev{}, damper{}, tyre{}, strut{};
};

// Road under each corner at one instant: height and vertical rate.
struct CornerRoad {
  std::array<double, kCorners> height{}, rate{};
};

// The shared drive: front-axle road position, speed, manoeuvre accelerations.
struct Drive {
  double x_m, u_mps, ax_mps2, ay_mps2;
};

// Metric accumulators of one lane over the window after warm-up.
struct Accumulator {
  long samples = 0;
  double sum_heave2 = 0, sum_pitch2 = 0, sum_roll2 = 0;
  double peak_heave = 0, peak_pitch = 0, peak_roll = 0;
  WkFilter::State wk_state{};
  double sum_wk2 = 0, sum_wk4_dt = 0;
  std::array<double, kCorners> sum_travel2{}, sum_tyre_ratio2{};
  double max_use = -std::numeric_limits<double>::infinity();
  double min_use = std::numeric_limits<double>::infinity();
  long hits = 0;
  std::array<bool, kCorners> in_stop{};
  long lift_samples = 0;
  double energy_J = 0;
  struct Point {
    WkFilter::State wk_state{};
    double sum_wk2 = 0, sum_vertical2 = 0, sum_lateral2 = 0, sum_longitudinal2 = 0;
  };
  std::vector<Point> points;
  // Frame loads over the window (MODEL.md 12): twist and road twist sums, and one rainflow
  // counter per fatigue channel (its own Wöhler exponent), fed sample by sample.
  struct Frame {
    double sum_twist2 = 0, peak_twist = 0, sum_moment2 = 0, peak_moment = 0;
    double sum_road2 = 0, peak_road = 0;
    std::vector<rainflow::Counter> counters;  // kFatigueChannels, when enabled
    bool started = false;
    double window_start_x_m = 0, window_end_x_m = 0;  // road positions the window spans
  };
  Frame frame;
};

// A candidate prepared for a scenario: its configuration and starting state, or a result
// that is already final (infeasible, answered without simulating).
struct Lane {
  LaneConfig config;
  LaneState state;
  std::array<double, kCorners> x_cmd{};
  Accumulator acc;
  RunResult result;
  bool running = true;
};

Lane prepare_lane(const Scenario& scenario, const Candidate& candidate);

// The control law: a valve command per strut from the state at the control sample.
void control(const LaneConfig& c, const LaneState& s, const CornerForces& f, const Drive& drive,
             std::array<double, kCorners>& x_cmd);

// Adds one sample (accelerations at the step's start, corner forces) to the lane's
// metrics; the Wk filters run from t = 0 so their transient is over by the window.
// Returns the Wk-weighted heave acceleration.
double accumulate(Lane& lane, const std::array<double, 3>& body_acc, const CornerForces& f,
                  const WkFilter& wk, double dt, bool in_window);
// The body points' part of accumulate() (the batched kernel does the rest itself).
void accumulate_points(Lane& lane, const std::array<double, 3>& body_acc, const WkFilter& wk,
                       bool in_window);
// The frame loads of one in-window sample (the reference loop; the batched kernel does the
// same per lane): strut forces, the road under the corners, the front axle's position.
void accumulate_frame(Lane& lane, const CornerForces& f, const CornerRoad& road, double x_m);
// The fatigue channels' values of a sample: the four strut forces and the twist load.
inline void frame_channels(const double (&strut_N)[kCorners], double twist_N, double (&out)[kFatigueChannels]) {
  for (int i = 0; i < kCorners; ++i) out[i] = strut_N[i];
  out[kTwistChannel] = twist_N;
}
// Turns the accumulators into the result's metrics (or a diverged status if any is not
// finite). `dt`: the step, for the frame metrics' window length.
void finish_metrics(Lane& lane, double dt);

// The drive functions run once per step of every run; they are inline so a lone
// candidate's step does not pay for calls (6% of its profile).
// Braking to a stop holds the truck still: once stopped, a braking demand no longer
// decelerates the body (no speed change, no dive moment).
inline Drive drive_at(const Scenario& scenario, double t, double x, double u) {
  double ax = scenario.longitudinal.at(t);
  if (u <= 0.0 && ax < 0.0) ax = 0.0;
  return {x, u, ax, scenario.lateral.at(t)};
}
inline double speed_rate(const Drive& d) { return d.ax_mps2; }
// Road height and vertical rate under each corner, front axle at x_front.
void road_under(const RoadProfile& road, double x_front, double u, double wheelbase, CornerRoad& out);
// The shared drive through one RK4 step: positions and speeds at the four stages.
inline std::array<Drive, 4> rk4_drive(const Scenario& scenario, double t, double dt, double x, double u) {
  const Drive d1 = drive_at(scenario, t, x, u);
  const Drive d2 = drive_at(scenario, t + dt / 2, x + dt / 2 * d1.u_mps, u + dt / 2 * speed_rate(d1));
  const Drive d3 = drive_at(scenario, t + dt / 2, x + dt / 2 * d2.u_mps, u + dt / 2 * speed_rate(d2));
  const Drive d4 = drive_at(scenario, t + dt, x + dt * d3.u_mps, u + dt * speed_rate(d3));
  return {d1, d2, d3, d4};
}
// Advances the drive (x, u) over one step from its stage values.
inline void advance_drive(const std::array<Drive, 4>& d, double dt, double& x, double& u) {
  x += dt / 6 * (d[0].u_mps + 2 * d[1].u_mps + 2 * d[2].u_mps + d[3].u_mps);
  u += dt / 6 * (speed_rate(d[0]) + 2 * speed_rate(d[1]) + 2 * speed_rate(d[2]) + speed_rate(d[3]));
  u = std::max(0.0, u);
}

std::string format_time(double t);
std::vector<std::string> series_columns();

}  // namespace hydroride::detail
