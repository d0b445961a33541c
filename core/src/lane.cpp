// A candidate prepared for a scenario (lane.hpp): the body, corners and struts at the
// scenario's load, the derived inverses and moments the inner loops multiply by, the
// control law as gains, the body points and the fatigue counters, and the starting state.
#include "lane.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "control_law.hpp"
#include "hydroride/constants.hpp"

namespace hydroride::detail {

namespace {

// "0.123 s": a time in a run's diverged reason.
std::string format_time(double t) {
  std::ostringstream out;
  out.precision(4);
  out << t << " s";
  return out.str();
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
  c.gains = control_gains(c);  // control_law.cpp
  if (!c.gains.solved) {
    lane.result.status = RunStatus::infeasible;
    lane.result.reason = "controller " + c.control.name +
                         ": the LQ design's Riccati equation was not solved (no stabilising solution, or the "
                         "lq_ scales too far apart for an accurate one, docs/model.md 5.3)";
    lane.running = false;
    return lane;
  }
  for (const auto& point : truck.points) {
    c.points.push_back({a - point.x_behind_front_axle_m, point.y_left_m - y_cg,
                        point.height_m - (load->cg_height_m)});
    c.point_names.push_back(point.name);
  }
  lane.acc.points.resize(c.points.size());
  c.fatigue = truck.fatigue;
  if (c.fatigue.enabled) {
    for (const SnCurve& sn : c.fatigue.channels) lane.acc.frame.counters.emplace_back(std::vector<double>{sn.wohler_exponent});
    for (Accumulator::Point& point : lane.acc.points)
      point.vertical_counter = rainflow::Counter({c.fatigue.body_point_wohler_exponent});
  }

  lane.state.q = scenario.initial_displacement;
  for (int i = 0; i < kCorners; ++i) {
    const double start = std::clamp(p.passive_opening, c.strut[i].min_opening(), 1.0);
    lane.state.xe[i] = start;  // the valve starts at the passive opening
    lane.x_cmd[i] = start;
  }
  return lane;
}

void end_locked(Lane& lane, int corner, double t) {
  lane.result.status = RunStatus::diverged;
  lane.result.reason = std::string("strut ") + corner_name(corner) +
                       ": gas volume at its co-volume (strut locked) at t = " + format_time(t);
  lane.running = false;
}

void end_nonfinite(Lane& lane, double t) {
  lane.result.status = RunStatus::diverged;
  lane.result.reason = "the state became non-finite at t = " + format_time(t);
  lane.running = false;
}

}  // namespace hydroride::detail
