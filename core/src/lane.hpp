// A candidate prepared for one scenario (a "lane" of the simulator): its configuration
// derived once from the candidate, its state, its metric accumulators and its result.
// Both simulation paths run lanes: the batched kernel (batch_kernel.hpp) and the plain
// reference loop (reference_simulator.cpp). Internal to hydroride::core.
//
// prepare_lane() costs one static-stroke solve per strut (StrutModel's constructor); it
// never throws: a candidate that cannot run (no road, a bad load case, an infeasible strut)
// comes back with running = false and its result already final.
#pragma once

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

// The signals the clipped LQ law feeds back (lane_maths.hpp, state_feedback_force_N()):
// q, q', the road heights and their rates under the four tyres.
constexpr int kFeedbackSignals = 2 * kDof + 2 * kCorners;

// A control law reduced to per-corner gains (docs/model.md 5): every continuous law asks for
// the wanted force of lane_maths.hpp (wanted_force_N()), realised through the inverse
// valve map; passive holds a fixed opening and the switching laws (skyhook_onoff, add,
// sh_add) switch between the valve's ends on the sign of their signal (switch_signal());
// the clipped LQ law asks for its state feedback's force through the same valve map.
struct ControlGains {
  enum Mode {
    wanted_force = 0, fixed_opening = 1, on_off = 2,
    // The laws whose commands the kernel's blocks work out lane by lane (its extended pass).
    acceleration_on_off = 3, mixed_on_off = 4, state_feedback = 5
  };
  int mode = wanted_force;
  std::array<double, kCorners> opening{};  // fixed_opening mode
  std::array<double, kCorners> body{}, wheel{}, heave{}, pitch{}, roll{}, net_pitch{}, net_roll{};
  double mix_alpha_radps = 0;  // mixed_on_off
  std::array<std::array<double, kFeedbackSignals>, kCorners> feedback{};  // state_feedback
  bool solved = true;  // false: the LQ design's Riccati equation was not solved (lq_gain.hpp)
};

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

// Metric accumulators of one lane over the window after warm-up (lane_metrics.hpp fills
// them in the reference loop; the batched kernel keeps its own per block and hands its
// sums over at the end, block_metrics.hpp).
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
    // The vertical acceleration's rainflow count (its DEL), when the frame loads are on.
    rainflow::Counter vertical_counter;
  };
  std::vector<Point> points;
  // Frame loads over the window (docs/model.md 12): twist and road twist sums, and one rainflow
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

// Ends a lane's run as diverged (docs/model.md 6): the strut at `corner` locked (its gas at
// the co-volume) at time t, or the state became non-finite at t.
void end_locked(Lane& lane, int corner, double t);
void end_nonfinite(Lane& lane, double t);

}  // namespace hydroride::detail
