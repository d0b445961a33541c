// Pieces of the simulator shared by the batched kernel and the reference loop: lane
// preparation, the control laws as gains, metric accumulation, drive and road inputs.
#include "simulation_parts.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "hydroride/constants.hpp"
#include "hydroride/strut_law.hpp"

namespace hydroride::detail {

void control(const LaneConfig& c, const LaneState& s, const CornerForces& f, const Drive& drive,
             std::array<double, kCorners>& x_cmd) {
  // Unbalanced moments from the manoeuvre, the tilted body's weight and the spring
  // (gas + stop) force deviations; the damper forces stay out (MODEL.md 5 [fix]).
  double spring_pitch = 0, spring_roll = 0;
  for (int i = 0; i < kCorners; ++i) {
    spring_pitch -= c.x[i] * f.spring_dev[i];
    spring_roll += c.y[i] * f.spring_dev[i];
  }
  const double net_pitch = -c.sprung_h_pitch * drive.ax_mps2 + c.weight_h_pitch * s.q[1] + spring_pitch;
  const double net_roll = c.sprung_h_roll * drive.ay_mps2 + c.weight_h_roll * s.q[2] + spring_roll;
  const ControlGains& g = c.gains;
  for (int i = 0; i < kCorners; ++i) {
    const double zsd = s.qd[0] - c.x[i] * s.qd[1] + c.y[i] * s.qd[2];
    const double v = f.velocity[i];
    const StrutModel& strut = c.strut[i];
    if (g.mode == ControlGains::fixed_opening) {
      x_cmd[i] = g.opening[i];
    } else if (g.mode == ControlGains::on_off) {
      x_cmd[i] = strut_law::onoff_opening(zsd, v, x_cmd[i], strut.hold_velocity_mps(), strut.min_opening());
    } else {
      const double wanted = wanted_force_N(g.body[i], g.wheel[i], g.heave[i], g.pitch[i], g.roll[i],
                                           g.net_pitch[i], g.net_roll[i], zsd, s.qd[3 + i], s.qd[0],
                                           s.qd[1], s.qd[2], net_pitch, net_roll);
      x_cmd[i] = strut.opening_for_force(wanted, v, x_cmd[i]);
    }
  }
}

double accumulate(Lane& lane, const std::array<double, 3>& body_acc, const CornerForces& f,
                  const WkFilter& wk, double dt, bool in_window) {
  const LaneConfig& c = lane.config;
  Accumulator& a = lane.acc;
  const double heave = body_acc[0], pitch = body_acc[1], roll = body_acc[2];
  const double weighted = wk.step(heave, a.wk_state);
  accumulate_points(lane, body_acc, wk, in_window);
  bool any_lift = false;
  for (int i = 0; i < kCorners; ++i) {
    const double s = f.stroke[i];
    const bool in_stop = s > c.strut[i].stroke_max_m() || s < 0.0;
    if (in_window) {
      if (in_stop && !a.in_stop[i]) ++a.hits;
      const double travel = s - c.strut[i].static_stroke_m();
      a.sum_travel2[i] += travel * travel;
      const double ratio = (f.tyre[i] - c.tyre_static_N[i]) * c.inv_tyre_static[i];
      a.sum_tyre_ratio2[i] += ratio * ratio;
      const double use = s * c.inv_stroke_max[i];
      a.max_use = std::max(a.max_use, use);
      a.min_use = std::min(a.min_use, use);
      a.energy_J += f.damper[i] * f.velocity[i] * dt;
      any_lift = any_lift || f.tyre[i] <= 0.0;
    }
    a.in_stop[i] = in_stop;
  }
  if (!in_window) return weighted;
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
  return weighted;
}

void accumulate_points(Lane& lane, const std::array<double, 3>& body_acc, const WkFilter& wk,
                       bool in_window) {
  const LaneConfig& c = lane.config;
  Accumulator& a = lane.acc;
  const double heave = body_acc[0], pitch = body_acc[1], roll = body_acc[2];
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
}

void accumulate_frame(Lane& lane, const CornerForces& f, const CornerRoad& road, double x_m) {
  const LaneConfig& c = lane.config;
  Accumulator::Frame& a = lane.acc.frame;
  double dev[kCorners], strut[kCorners], y[kCorners], q[kCorners];
  for (int i = 0; i < kCorners; ++i) {
    strut[i] = f.strut[i];
    dev[i] = f.strut[i] - c.strut_static_N[i];
    y[i] = c.y[i];
    q[i] = road.height[i];
  }
  const double twist = twist_load_N(dev), moment = twist_moment_Nm(y, dev), road_twist = road_twist_m(q);
  a.sum_twist2 = std::fma(twist, twist, a.sum_twist2);
  a.peak_twist = std::max(a.peak_twist, std::abs(twist));
  a.sum_moment2 = std::fma(moment, moment, a.sum_moment2);
  a.peak_moment = std::max(a.peak_moment, std::abs(moment));
  a.sum_road2 = std::fma(road_twist, road_twist, a.sum_road2);
  a.peak_road = std::max(a.peak_road, std::abs(road_twist));
  if (!a.started) a.window_start_x_m = x_m;
  a.started = true;
  double channel[kFatigueChannels];
  frame_channels(strut, twist, channel);
  for (int k = 0; k < kFatigueChannels; ++k) a.counters[k].add(channel[k]);
}

namespace {

// The frame keys' values (kFrameMetricKeys' order) from a lane's accumulators.
std::array<double, kFrameMetricKeys.size()> frame_values(const LaneConfig& c, const Accumulator& acc,
                                                         double dt) {
  const Accumulator::Frame& a = acc.frame;
  const double n = static_cast<double>(std::max(1L, acc.samples));
  const double window_s = acc.samples * dt, window_m = a.window_end_x_m - a.window_start_x_m;
  std::array<double, kFrameMetricKeys.size()> v{};
  std::size_t k = 0;
  for (const double value : {std::sqrt(a.sum_twist2 / n), a.peak_twist, std::sqrt(a.sum_moment2 / n),
                             a.peak_moment, std::sqrt(a.sum_road2 / n), a.peak_road})
    v[k++] = value;
  const double reference_cycles = c.fatigue.del_reference_cycles_per_hour * window_s / 3600.0;
  for (int channel = 0; channel < kFatigueChannels; ++channel) {
    const SnCurve& sn = c.fatigue.channels[channel];
    const double sum = a.counters[channel].damage_sum(0);
    const double damage = rainflow::miner_damage(sum, sn.wohler_exponent, sn.reference_range_N, sn.reference_cycles);
    v[k++] = rainflow::damage_equivalent_load(sum, sn.wohler_exponent, reference_cycles);
    v[k++] = damage * (3600.0 / window_s);
    v[k++] = window_m > 0.0 ? damage * (1.0e6 / window_m) : 0.0;
  }
  return v;
}

}  // namespace

void finish_metrics(Lane& lane, double dt) {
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
  if (!lane.config.fatigue.enabled) return;
  const auto frame = frame_values(lane.config, a, dt);
  for (std::size_t k = 0; k < kFrameMetricKeys.size(); ++k) {
    if (!std::isfinite(frame[k])) {
      lane.result.status = RunStatus::diverged;
      lane.result.reason = std::string("a metric is not finite (") + kFrameMetricKeys[k] + ")";
      metrics.clear();
      return;
    }
    metrics.emplace_back(kFrameMetricKeys[k], frame[k]);
  }
}

// Builds a lane, or answers it as infeasible without simulating.
namespace {

// Reduces the candidate's control law to per-corner gains. A body moment M is realised
// with no net vertical force: pitch -M / (2L) on each front strut and +M / (2L) on each
// rear strut, roll +-M w_axle / t_axle on the left / right strut of each axle.
ControlGains control_gains(const LaneConfig& c) {
  const ControllerParams& p = c.control;
  ControlGains g;
  if (p.law == ControlLaw::passive) g.mode = ControlGains::fixed_opening;
  if (p.law == ControlLaw::skyhook_onoff) g.mode = ControlGains::on_off;
  for (int i = 0; i < kCorners; ++i) {
    g.opening[i] = std::clamp(p.passive_opening, c.strut[i].min_opening(), 1.0);
    const double pitch_share = (corner_axle(i) == Axle::front ? -1.0 : 1.0) / (2.0 * c.wheelbase_m);
    const double roll_share = (corner_is_left(i) ? 1.0 : -1.0) * c.axle_weight[i] / c.strut_spacing[i];
    switch (p.law) {
      case ControlLaw::skyhook:
        g.body[i] = -c.c_sky[i];
        break;
      case ControlLaw::groundhook:
        g.wheel[i] = c.c_gnd[i];
        break;
      case ControlLaw::hybrid:
        g.body[i] = -p.hybrid_alpha * c.c_sky[i];
        g.wheel[i] = (1.0 - p.hybrid_alpha) * c.c_gnd[i];
        break;
      case ControlLaw::modal_skyhook:
        g.heave[i] = -c.c_heave * c.axle_weight[i] / 2.0;
        g.pitch[i] = -c.c_pitch * pitch_share;
        g.roll[i] = -c.c_roll * roll_share;
        break;
      case ControlLaw::compensated_skyhook:
        g.body[i] = -c.c_sky[i];
        g.net_pitch[i] = -p.k_pitch * pitch_share;  // M_c = -k M_net
        g.net_roll[i] = -p.k_roll * roll_share;
        break;
      case ControlLaw::passive:
      case ControlLaw::skyhook_onoff:
        break;
    }
  }
  return g;
}

}  // namespace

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
  PayloadBody payload;  // the body at the scenario's payload fraction, when it sets one
  if (scenario.payload_fraction >= 0.0) {
    try {
      payload = payload_body(truck, scenario.payload_fraction, scenario.payload_offset_m);
    } catch (const std::invalid_argument& error) {
      return reject(error.what());
    }
    load = &payload.load;
  } else {
    for (const auto& l : truck.load_cases) {
      if (l.name == scenario.load_case) load = &l;
    }
    if (!load) return reject("the truck has no load case '" + scenario.load_case + "'");
  }
  const double y_cg = payload.cg_lateral_m;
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
    c.strut.emplace_back(truck.strut(axle), static_corner_load_N(truck, *load, i, y_cg), temperature);
    if (!c.strut.back().feasible() && lane.running) {
      lane.result.status = RunStatus::infeasible;
      lane.result.reason = std::string("strut ") + axle_name(axle) + ", load case " + load->name +
                           ": " + c.strut.back().reason();
      lane.running = false;
    }
    c.x[i] = axle == Axle::front ? a : -b;
    c.y[i] = (corner_is_left(i) ? 0.5 : -0.5) * ap.strut_spacing_m - y_cg;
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
    c.inv_unsprung[i] = 1.0 / c.unsprung_kg[i];
    c.inv_valve_tau[i] = 1.0 / c.valve_tau_s[i];
    c.inv_tyre_static[i] = 1.0 / c.tyre_static_N[i];
    c.inv_stroke_max[i] = 1.0 / c.strut[i].stroke_max_m();
  }
  c.inv_sprung = 1.0 / c.sprung_kg;
  c.inv_pitch_inertia = 1.0 / c.pitch_inertia;
  c.inv_roll_inertia = 1.0 / c.roll_inertia;
  c.sprung_h_pitch = c.sprung_kg * c.h_pitch;
  c.sprung_h_roll = c.sprung_kg * c.h_roll;
  c.weight_h_pitch = c.sprung_kg * kGravity_mps2 * c.h_pitch;
  c.weight_h_roll = c.sprung_kg * kGravity_mps2 * c.h_roll;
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
  c.gains = control_gains(c);
  for (const auto& point : truck.points) {
    c.points.push_back({a - point.x_behind_front_axle_m, point.y_left_m - y_cg,
                        point.height_m - (load->cg_height_m)});
    c.point_names.push_back(point.name);
  }
  lane.acc.points.resize(c.points.size());
  c.fatigue = truck.fatigue;
  if (c.fatigue.enabled) {
    for (const SnCurve& sn : c.fatigue.channels) lane.acc.frame.counters.emplace_back(std::vector<double>{sn.wohler_exponent});
  }

  lane.state.q = scenario.initial_displacement;
  for (int i = 0; i < kCorners; ++i) {
    const double start = std::clamp(p.passive_opening, c.strut[i].min_opening(), 1.0);
    lane.state.xe[i] = start;  // the valve starts at the passive opening
    lane.x_cmd[i] = start;
  }
  return lane;
}

void road_under(const RoadProfile& road, double x_front, double u, double wheelbase,
                CornerRoad& out) {
  const RoadProfile::Sample front = road.at(x_front);
  const RoadProfile::Sample rear = road.at(x_front - wheelbase);
  out.height = {front.z_left_m, front.z_right_m, rear.z_left_m, rear.z_right_m};
  out.rate = {front.slope_left * u, front.slope_right * u, rear.slope_left * u,
              rear.slope_right * u};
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
  // The frame's twist (frame_loads.hpp), after the corners.
  for (const char* name : {"twist_load_N", "twist_moment_Nm", "road_twist_m"}) columns.push_back(name);
  return columns;
}

}  // namespace hydroride::detail
