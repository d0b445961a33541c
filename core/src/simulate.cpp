// The simulator's inner loop: the 7-DOF truck on four struts (MODEL.md 2), the control
// laws (5), RK4 with zero-order-hold control (6) and the metric accumulators (7).
//
// Each candidate is a "lane"; lanes of a block advance step by step together and share
// the scenario's road and drive (speed, manoeuvre) inputs, which are computed once per
// stage for the block. A lane's arithmetic never reads another lane, so its numbers do
// not depend on the block it runs in.
#include "hydroride/simulate.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "hydroride/constants.hpp"
#include "hydroride/iso2631.hpp"

namespace hydroride {

namespace {

constexpr int kDof = 7;  // z, theta, phi, zu[4]

struct PointGeometry {  // from the CG: x forward, y left, h up
  double x_m, y_m, h_m;
};

// Everything one lane needs, derived once from its candidate and the scenario.
struct LaneConfig {
  std::vector<StrutModel> strut;  // per corner
  std::array<double, kCorners> x{}, y{};  // corner positions from the CG
  std::array<double, kCorners> unsprung_kg{}, tyre_k{}, tyre_c{}, tyre_static_N{},
      strut_static_N{}, valve_tau_s{};
  double sprung_kg = 0, pitch_inertia = 0, roll_inertia = 0, h_pitch = 0, h_roll = 0;
  double wheelbase_m = 0;
  ControllerParams control;
  std::array<double, kCorners> c_sky{}, c_gnd{}, axle_weight{}, strut_spacing{};
  double c_heave = 0, c_pitch = 0, c_roll = 0;
  std::vector<PointGeometry> points;
  std::vector<std::string> point_names;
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
    rate.qdd[3 + i] = ((tyre - c.tyre_static_N[i]) - strut_dev) / c.unsprung_kg[i];
    rate.xed[i] = (x_cmd[i] - s.xe[i]) / c.valve_tau_s[i];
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
  const double pitch_manoeuvre = -c.sprung_kg * drive.ax_mps2 * c.h_pitch;
  const double roll_manoeuvre = c.sprung_kg * drive.ay_mps2 * c.h_roll;
  const double pitch_gravity = c.sprung_kg * kGravity_mps2 * c.h_pitch * theta;
  const double roll_gravity = c.sprung_kg * kGravity_mps2 * c.h_roll * phi;
  rate.qdd[0] = sum_f / c.sprung_kg;
  rate.qdd[1] = (-sum_xf + pitch_manoeuvre + pitch_gravity) / c.pitch_inertia;
  rate.qdd[2] = (sum_yf + roll_manoeuvre + roll_gravity) / c.roll_inertia;
  rate.qd = s.qd;
}

// Corner force that realises a body pitch moment with no net vertical force.
double pitch_share(const LaneConfig& c, int i, double moment) {
  return (corner_axle(i) == Axle::front ? -moment : moment) / (2.0 * c.wheelbase_m);
}
// Corner force that realises a body roll moment, split between axles by static load.
double roll_share(const LaneConfig& c, int i, double moment) {
  const double f = moment * c.axle_weight[i] / c.strut_spacing[i];
  return corner_is_left(i) ? f : -f;
}

// The control law: a valve command per strut from the state at the control sample.
void control(const LaneConfig& c, const LaneState& s, const CornerForces& f, const Drive& drive,
             std::array<double, kCorners>& x_cmd) {
  const ControllerParams& p = c.control;
  if (p.law == ControlLaw::passive) {
    for (int i = 0; i < kCorners; ++i)
      x_cmd[i] = std::clamp(p.passive_opening, c.strut[i].min_opening(), 1.0);
    return;
  }
  double pitch_moment = 0, roll_moment = 0;  // body moments to add through the dampers
  if (p.law == ControlLaw::modal_skyhook) {
    pitch_moment = -c.c_pitch * s.qd[1];
    roll_moment = -c.c_roll * s.qd[2];
  } else if (p.law == ControlLaw::compensated_skyhook) {
    // Unbalanced moments from the manoeuvre, the tilted body's weight and the spring
    // (gas + stop) force deviations; the damper forces stay out (MODEL.md 5 [fix]).
    double spring_pitch = 0, spring_roll = 0;
    for (int i = 0; i < kCorners; ++i) {
      spring_pitch -= c.x[i] * f.spring_dev[i];
      spring_roll += c.y[i] * f.spring_dev[i];
    }
    const double net_pitch = -c.sprung_kg * drive.ax_mps2 * c.h_pitch +
                             c.sprung_kg * kGravity_mps2 * c.h_pitch * s.q[1] + spring_pitch;
    const double net_roll = c.sprung_kg * drive.ay_mps2 * c.h_roll +
                            c.sprung_kg * kGravity_mps2 * c.h_roll * s.q[2] + spring_roll;
    pitch_moment = -p.k_pitch * net_pitch;
    roll_moment = -p.k_roll * net_roll;
  }
  for (int i = 0; i < kCorners; ++i) {
    const double zsd = s.qd[0] - c.x[i] * s.qd[1] + c.y[i] * s.qd[2];
    const double zud = s.qd[3 + i];
    const double v = f.velocity[i];
    const StrutModel& strut = c.strut[i];
    double wanted = 0;
    switch (p.law) {
      case ControlLaw::skyhook_onoff:
        // Near v = 0 the command holds (MODEL.md 3.2), so sensor noise cannot chatter it.
        if (std::abs(v) >= strut.hold_velocity_mps())
          x_cmd[i] = (-zsd * v > 0.0) ? strut.min_opening() : 1.0;
        continue;
      case ControlLaw::skyhook:
      case ControlLaw::compensated_skyhook:
        wanted = -c.c_sky[i] * zsd;
        break;
      case ControlLaw::groundhook:
        wanted = c.c_gnd[i] * zud;
        break;
      case ControlLaw::hybrid:
        wanted = p.hybrid_alpha * (-c.c_sky[i] * zsd) + (1.0 - p.hybrid_alpha) * (c.c_gnd[i] * zud);
        break;
      case ControlLaw::modal_skyhook:
        wanted = -c.c_heave * s.qd[0] * c.axle_weight[i] / 2.0;
        break;
      case ControlLaw::passive:
        break;
    }
    wanted += pitch_share(c, i, pitch_moment) + roll_share(c, i, roll_moment);
    x_cmd[i] = strut.opening_for_force(wanted, v, x_cmd[i]);
  }
}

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
};

struct Lane {
  LaneConfig config;
  LaneState state;
  std::array<double, kCorners> x_cmd{};
  Accumulator acc;
  RunResult result;
  bool running = true;
};

void accumulate(Lane& lane, const LaneRate& k1, const CornerForces& f, const WkFilter& wk,
                double dt, bool in_window, double* wk_out) {
  const LaneConfig& c = lane.config;
  Accumulator& a = lane.acc;
  const double heave = k1.qdd[0], pitch = k1.qdd[1], roll = k1.qdd[2];
  // The weighting filters run from t = 0 so their transient is over by the window.
  const double weighted = wk.step(heave, a.wk_state);
  if (wk_out) *wk_out = weighted;
  for (std::size_t p = 0; p < c.points.size(); ++p) {
    const PointGeometry& g = c.points[p];
    const double vertical = heave - g.x_m * pitch + g.y_m * roll;
    const double point_weighted = wk.step(vertical, a.points[p].wk_state);
    if (in_window) {
      a.points[p].sum_wk2 += point_weighted * point_weighted;
      a.points[p].sum_vertical2 += vertical * vertical;
      const double lateral = -g.h_m * roll, longitudinal = g.h_m * pitch;
      a.points[p].sum_lateral2 += lateral * lateral;
      a.points[p].sum_longitudinal2 += longitudinal * longitudinal;
    }
  }
  bool any_lift = false;
  for (int i = 0; i < kCorners; ++i) {
    const double s = f.stroke[i], s_max = c.strut[i].stroke_max_m();
    const bool in_stop = s > s_max || s < 0.0;
    if (in_window) {
      if (in_stop && !a.in_stop[i]) ++a.hits;
      const double travel = s - c.strut[i].static_stroke_m();
      a.sum_travel2[i] += travel * travel;
      const double ratio = (f.tyre[i] - c.tyre_static_N[i]) / c.tyre_static_N[i];
      a.sum_tyre_ratio2[i] += ratio * ratio;
      a.max_use = std::max(a.max_use, s / s_max);
      a.min_use = std::min(a.min_use, s / s_max);
      a.energy_J += f.damper[i] * f.velocity[i] * dt;
      any_lift = any_lift || f.tyre[i] <= 0.0;
    }
    a.in_stop[i] = in_stop;
  }
  if (!in_window) return;
  ++a.samples;
  if (any_lift) ++a.lift_samples;
  a.sum_heave2 += heave * heave;
  a.sum_pitch2 += pitch * pitch;
  a.sum_roll2 += roll * roll;
  a.peak_heave = std::max(a.peak_heave, std::abs(heave));
  a.peak_pitch = std::max(a.peak_pitch, std::abs(pitch));
  a.peak_roll = std::max(a.peak_roll, std::abs(roll));
  a.sum_wk2 += weighted * weighted;
  a.sum_wk4_dt += weighted * weighted * weighted * weighted * dt;
}

void finish_metrics(Lane& lane) {
  const Accumulator& a = lane.acc;
  const double n = static_cast<double>(std::max(1L, a.samples));
  auto rms = [n](double sum) { return std::sqrt(sum / n); };
  double worst_travel = 0, worst_tyre = 0;
  for (int i = 0; i < kCorners; ++i) {
    worst_travel = std::max(worst_travel, rms(a.sum_travel2[i]));
    worst_tyre = std::max(worst_tyre, rms(a.sum_tyre_ratio2[i]));
  }
  const std::array<double, kMetricKeys.size()> values = {
      rms(a.sum_heave2), rms(a.sum_pitch2), rms(a.sum_roll2),
      a.peak_heave, a.peak_pitch, a.peak_roll,
      rms(a.sum_wk2), std::pow(a.sum_wk4_dt, 0.25),
      worst_travel, a.max_use, a.min_use, static_cast<double>(a.hits),
      worst_tyre, a.lift_samples / n, a.energy_J};
  auto& metrics = lane.result.metrics;
  metrics.clear();
  for (std::size_t k = 0; k < kMetricKeys.size(); ++k) metrics.emplace_back(kMetricKeys[k], values[k]);
  for (double value : values) {
    if (!std::isfinite(value)) {  // never pass a NaN on as a result
      lane.result.status = RunStatus::diverged;
      lane.result.reason = "a metric is not finite (the weighting filter or a state overflowed)";
      metrics.clear();
      return;
    }
  }
  for (std::size_t p = 0; p < a.points.size(); ++p) {
    const auto& point = a.points[p];
    const std::string& name = lane.config.point_names[p];
    const std::array<double, 4> point_values = {rms(point.sum_wk2), rms(point.sum_vertical2),
                                                rms(point.sum_lateral2),
                                                rms(point.sum_longitudinal2)};
    for (std::size_t k = 0; k < kPointMetricSuffixes.size(); ++k)
      metrics.emplace_back(name + "_" + kPointMetricSuffixes[k], point_values[k]);
  }
}

// Builds a lane, or answers it as infeasible without simulating.
Lane prepare_lane(const Scenario& scenario, const Candidate& candidate) {
  Lane lane;
  auto reject = [&lane](const std::string& reason) {
    lane.result.status = RunStatus::infeasible;
    lane.result.reason = reason;
    lane.running = false;
    return lane;
  };
  if (!scenario.road) return reject("the scenario has no road");
  if (!(scenario.dt_s > 0.0) || !(scenario.duration_s > scenario.warmup_s) || scenario.warmup_s < 0.0)
    return reject("the scenario needs dt > 0 and 0 <= warm-up < duration");
  const TruckParams& truck = candidate.truck;
  LaneConfig& c = lane.config;
  const LoadCase* load = nullptr;
  for (const auto& l : truck.load_cases) {
    if (l.name == scenario.load_case) load = &l;
  }
  if (!load) return reject("the truck has no load case '" + scenario.load_case + "'");
  const double a = cg_to_front_axle_m(truck, *load), b = cg_to_rear_axle_m(truck, *load);
  c.sprung_kg = load->sprung_mass_kg;
  c.pitch_inertia = load->pitch_inertia_kgm2;
  c.roll_inertia = load->roll_inertia_kgm2;
  c.h_pitch = load->cg_height_m - truck.pitch_centre_height_m;
  c.h_roll = load->cg_height_m - truck.roll_centre_height_m;
  c.wheelbase_m = truck.wheelbase_m;
  c.control = candidate.controller;
  for (int i = 0; i < kCorners; ++i) {
    const Axle axle = corner_axle(i);
    const AxleParams& ap = truck.axle(axle);
    const double temperature = scenario.gas_temperature_K > 0.0
                                   ? scenario.gas_temperature_K
                                   : truck.strut(axle).precharge_temperature_K;
    c.strut.emplace_back(truck.strut(axle), static_strut_load_N(*load, axle), temperature);
    if (!c.strut.back().feasible() && lane.running) {
      lane.result.status = RunStatus::infeasible;
      lane.result.reason = std::string("strut ") + axle_name(axle) + ", load case " + load->name +
                           ": " + c.strut.back().reason();
      lane.running = false;
    }
    c.x[i] = axle == Axle::front ? a : -b;
    c.y[i] = (corner_is_left(i) ? 0.5 : -0.5) * ap.strut_spacing_m;
    c.unsprung_kg[i] = ap.unsprung_mass_kg;
    c.tyre_k[i] = ap.tyre_stiffness_Npm;
    c.tyre_c[i] = ap.tyre_damping_Nspm;
    c.strut_spacing[i] = ap.strut_spacing_m;
    c.axle_weight[i] = axle == Axle::front ? b / truck.wheelbase_m : a / truck.wheelbase_m;
    c.c_sky[i] = axle == Axle::front ? c.control.c_sky_front_Nspm : c.control.c_sky_rear_Nspm;
    c.c_gnd[i] = axle == Axle::front ? c.control.c_gnd_front_Nspm : c.control.c_gnd_rear_Nspm;
  }
  if (!lane.running) return lane;
  for (int i = 0; i < kCorners; ++i) {
    // The static force is the spring force at the solved static stroke, so the flat
    // road is an exact equilibrium whatever the root finder's last bit.
    c.strut_static_N[i] = c.strut[i].spring_force_N(c.strut[i].static_stroke_m());
    c.tyre_static_N[i] = c.strut_static_N[i] + c.unsprung_kg[i] * kGravity_mps2;
    c.valve_tau_s[i] = c.strut[i].valve_time_constant_s();
  }
  const auto& p = c.control;
  c.c_heave = p.c_heave_Nspm, c.c_pitch = p.c_pitch_Nmspr, c.c_roll = p.c_roll_Nmspr;
  if (p.c_heave_Nspm < 0 || p.c_pitch_Nmspr < 0 || p.c_roll_Nmspr < 0) {
    double heave = 0, pitch = 0, roll = 0;
    for (int i = 0; i < kCorners; ++i) {
      heave += c.c_sky[i];
      pitch += c.c_sky[i] * c.x[i] * c.x[i];
      roll += c.c_sky[i] * c.y[i] * c.y[i];
    }
    if (p.c_heave_Nspm < 0) c.c_heave = heave;
    if (p.c_pitch_Nmspr < 0) c.c_pitch = pitch;
    if (p.c_roll_Nmspr < 0) c.c_roll = roll;
  }
  for (const auto& point : truck.points) {
    c.points.push_back({a - point.x_behind_front_axle_m, point.y_left_m,
                        point.height_m - (load->cg_height_m)});
    c.point_names.push_back(point.name);
  }
  lane.acc.points.resize(c.points.size());

  lane.state.q = scenario.initial_displacement;
  for (int i = 0; i < kCorners; ++i) {
    const double start = std::clamp(p.passive_opening, c.strut[i].min_opening(), 1.0);
    lane.state.xe[i] = start;  // the valve starts at the passive opening
    lane.x_cmd[i] = start;
  }
  return lane;
}

// Braking to a stop holds the truck still: once stopped, a braking demand no longer
// decelerates the body (no speed change, no dive moment).
Drive drive_at(const Scenario& scenario, double t, double x, double u) {
  double ax = scenario.longitudinal.at(t);
  if (u <= 0.0 && ax < 0.0) ax = 0.0;
  return {x, u, ax, scenario.lateral.at(t)};
}

double speed_rate(const Drive& d) { return d.ax_mps2; }

void road_under(const RoadProfile& road, double x_front, double u, double wheelbase,
                CornerRoad& out) {
  const RoadProfile::Sample front = road.at(x_front);
  const RoadProfile::Sample rear = road.at(x_front - wheelbase);
  out.height = {front.z_left_m, front.z_right_m, rear.z_left_m, rear.z_right_m};
  out.rate = {front.slope_left * u, front.slope_right * u, rear.slope_left * u,
              rear.slope_right * u};
}

void add_scaled(const LaneState& s, const LaneRate& r, double h, LaneState& out) {
  for (int k = 0; k < kDof; ++k) {
    out.q[k] = s.q[k] + h * r.qd[k];
    out.qd[k] = s.qd[k] + h * r.qdd[k];
  }
  for (int i = 0; i < kCorners; ++i) out.xe[i] = s.xe[i] + h * r.xed[i];
}

bool finite_state(const LaneState& s) {
  double sum = 0;
  for (int k = 0; k < kDof; ++k) sum += s.q[k] + s.qd[k];
  for (int i = 0; i < kCorners; ++i) sum += s.xe[i];
  return std::isfinite(sum);
}

std::string format_time(double t) {
  std::ostringstream out;
  out.precision(4);
  out << t << " s";
  return out.str();
}

std::vector<std::string> series_columns() {
  std::vector<std::string> columns = {
      "time_s", "road_position_m", "heave_m", "pitch_rad", "roll_rad",
      "heave_vel_mps", "pitch_vel_radps", "roll_vel_radps", "heave_acc_mps2",
      "pitch_acc_radps2", "roll_acc_radps2", "heave_acc_wk_mps2"};
  for (int i = 0; i < kCorners; ++i) {
    const std::string n = corner_name(i);
    for (const char* suffix : {"_wheel_m", "_stroke_m", "_stroke_vel_mps", "_strut_force_N",
                               "_damper_force_N", "_valve_opening", "_valve_command",
                               "_tyre_force_N", "_road_m"})
      columns.push_back(n + suffix);
  }
  return columns;
}

// Runs the lanes of one block through the scenario in lockstep.
void run_block(const Scenario& scenario, Lane* lanes, int count, TimeSeries* series) {
  const double dt = scenario.dt_s;
  const long steps = std::lround(scenario.duration_s / dt);
  const WkFilter wk(dt);
  const RoadProfile& road = *scenario.road;
  if (series) series->columns = series_columns();
  double x = 0.0, u = scenario.speed_mps;
  std::array<CornerRoad, 3> roads;  // at t, t + dt/2, t + dt (per lane: wheelbase may differ)
  for (long n = 0; n < steps; ++n) {
    const double t = n * dt;
    // The shared drive through one RK4 step: stage positions and speeds.
    const Drive d1 = drive_at(scenario, t, x, u);
    const Drive d2 = drive_at(scenario, t + dt / 2, x + dt / 2 * d1.u_mps, u + dt / 2 * speed_rate(d1));
    const Drive d3 = drive_at(scenario, t + dt / 2, x + dt / 2 * d2.u_mps, u + dt / 2 * speed_rate(d2));
    const Drive d4 = drive_at(scenario, t + dt, x + dt * d3.u_mps, u + dt * speed_rate(d3));
    const bool in_window = t >= scenario.warmup_s - 1e-12;
    for (int l = 0; l < count; ++l) {
      Lane& lane = lanes[l];
      if (!lane.running) continue;
      const LaneConfig& c = lane.config;
      road_under(road, d1.x_m, d1.u_mps, c.wheelbase_m, roads[0]);
      road_under(road, d2.x_m, d2.u_mps, c.wheelbase_m, roads[1]);
      CornerRoad road3;
      road_under(road, d3.x_m, d3.u_mps, c.wheelbase_m, road3);
      road_under(road, d4.x_m, d4.u_mps, c.wheelbase_m, roads[2]);

      LaneRate k1, k2, k3, k4;
      CornerForces forces;
      evaluate_rate(c, lane.state, roads[0], d1, lane.x_cmd, k1, &forces);
      for (int i = 0; i < kCorners; ++i) {
        if (c.strut[i].gas_locked(forces.stroke[i])) {
          lane.result.status = RunStatus::diverged;
          lane.result.reason = std::string("strut ") + corner_name(i) +
                               ": gas volume at its co-volume (strut locked) at t = " + format_time(t);
          lane.running = false;
        }
      }
      if (!lane.running) continue;
      control(c, lane.state, forces, d1, lane.x_cmd);
      for (int i = 0; i < kCorners; ++i) k1.xed[i] = (lane.x_cmd[i] - lane.state.xe[i]) / c.valve_tau_s[i];
      double weighted = 0;
      accumulate(lane, k1, forces, wk, dt, in_window, &weighted);
      if (series && l == 0) {
        std::vector<double> row = {t, d1.x_m};
        for (int k = 0; k < 3; ++k) row.push_back(lane.state.q[k]);
        for (int k = 0; k < 3; ++k) row.push_back(lane.state.qd[k]);
        for (int k = 0; k < 3; ++k) row.push_back(k1.qdd[k]);
        row.push_back(weighted);
        for (int i = 0; i < kCorners; ++i) {
          row.insert(row.end(), {lane.state.q[3 + i], forces.stroke[i], forces.velocity[i], forces.strut[i],
                                 forces.damper[i], lane.state.xe[i], lane.x_cmd[i],
                                 forces.tyre[i], roads[0].height[i]});
        }
        series->rows.push_back(std::move(row));
      }

      LaneState stage;
      add_scaled(lane.state, k1, dt / 2, stage);
      evaluate_rate(c, stage, roads[1], d2, lane.x_cmd, k2, nullptr);
      add_scaled(lane.state, k2, dt / 2, stage);
      evaluate_rate(c, stage, road3, d3, lane.x_cmd, k3, nullptr);
      add_scaled(lane.state, k3, dt, stage);
      evaluate_rate(c, stage, roads[2], d4, lane.x_cmd, k4, nullptr);
      LaneState& s = lane.state;
      for (int k = 0; k < kDof; ++k) {
        s.q[k] += dt / 6 * (k1.qd[k] + 2 * k2.qd[k] + 2 * k3.qd[k] + k4.qd[k]);
        s.qd[k] += dt / 6 * (k1.qdd[k] + 2 * k2.qdd[k] + 2 * k3.qdd[k] + k4.qdd[k]);
      }
      for (int i = 0; i < kCorners; ++i)
        s.xe[i] += dt / 6 * (k1.xed[i] + 2 * k2.xed[i] + 2 * k3.xed[i] + k4.xed[i]);
      if (!finite_state(s)) {
        lane.result.status = RunStatus::diverged;
        lane.result.reason = "the state became non-finite at t = " + format_time(t + dt);
        lane.running = false;
      }
    }
    x += dt / 6 * (d1.u_mps + 2 * d2.u_mps + 2 * d3.u_mps + d4.u_mps);
    u += dt / 6 * (speed_rate(d1) + 2 * speed_rate(d2) + 2 * speed_rate(d3) + speed_rate(d4));
    u = std::max(0.0, u);
  }
  for (int l = 0; l < count; ++l) {
    if (lanes[l].result.status == RunStatus::ok) finish_metrics(lanes[l]);
  }
}

}  // namespace

RunResult simulate(const Scenario& scenario, const Candidate& candidate, TimeSeries* series) {
  Lane lane = prepare_lane(scenario, candidate);
  if (lane.running) run_block(scenario, &lane, 1, series);
  return lane.result;
}

std::vector<RunResult> simulate_batch(const Scenario& scenario,
                                      const std::vector<Candidate>& candidates, int threads) {
  const int count = static_cast<int>(candidates.size());
  const int blocks = (count + kBlockSize - 1) / kBlockSize;
  std::vector<RunResult> results(candidates.size());
  const int team = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (int block = 0; block < blocks; ++block) {
    const int first = block * kBlockSize;
    const int size = std::min(kBlockSize, count - first);
    std::vector<Lane> lanes;
    lanes.reserve(size);
    for (int l = 0; l < size; ++l) lanes.push_back(prepare_lane(scenario, candidates[first + l]));
    // Infeasible lanes were answered without simulating; run_block passes them by.
    run_block(scenario, lanes.data(), size, nullptr);
    for (int l = 0; l < size; ++l) results[first + l] = std::move(lanes[l].result);
  }
  return results;
}

}  // namespace hydroride
