// The result of one candidate on one scenario: a status, and the metrics of docs/model.md
// section 7 over the window after warm-up, under exactly these keys.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace hydroride {

enum class RunStatus { ok, infeasible, diverged };
const char* run_status_name(RunStatus status);  // "ok", "infeasible", "diverged"

inline constexpr std::array<const char*, 15> kMetricKeys = {
    "rms_heave_acc_mps2",      // RMS of z'' at the CG
    "rms_pitch_acc_radps2",    // RMS of theta''
    "rms_roll_acc_radps2",     // RMS of phi''
    "peak_heave_acc_mps2",     // max |z''|
    "peak_pitch_acc_radps2",   // max |theta''|
    "peak_roll_acc_radps2",    // max |phi''|
    "iso2631_wk_rms_mps2",     // ISO 2631-1 Wk-weighted RMS of z'' at the CG
    "vdv_mps175",              // vibration dose value of the Wk-weighted z''
    "rms_travel_m",            // RMS strut deflection from static, worst strut
    "max_stroke_use",          // max s / s_max over struts and time
    "min_stroke_use",          // min s / s_max over struts and time
    "bumpstop_hits",           // entries into either stop, all struts
    "rms_dyn_tyre_load_ratio", // RMS dF_tyre / F_tyre,static, worst wheel
    "wheel_lift_fraction",     // share of time any tyre force is zero
    "energy_dissipated_J",     // damper work, all struts
};

// Keys of a named body point's metrics: "<point>_" followed by one of these.
inline constexpr std::array<const char*, 4> kPointMetricSuffixes = {
    "iso2631_wk_rms_mps2",   // Wk-weighted RMS of the vertical acceleration
    "rms_vertical_acc_mps2",
    "rms_lateral_acc_mps2",      // from roll acceleration at the point's height
    "rms_longitudinal_acc_mps2", // from pitch acceleration at the point's height
};

// Frame loads and fatigue (docs/model.md 12, frame_loads.hpp), after the point keys, when the
// truck's fatigue metrics are enabled. Twist W and its moment are deviations from static;
// the fatigue keys rainflow-count each channel over the window (its own S-N curve): DEL at
// the truck's del_reference_cycles_per_hour, Miner damage per hour and per 1000 km of the
// drive (0 when the window covers no distance, a standing truck).
inline constexpr std::array<const char*, 21> kFrameMetricKeys = {
    "twist_rms_N", "twist_peak_N",                  // W = (F_FL + F_RR) - (F_FR + F_RL)
    "twist_moment_rms_Nm", "twist_moment_peak_Nm",  // the frame's torsion between the axles
    "road_twist_rms_m", "road_twist_peak_m",        // q_FL + q_RR - q_FR - q_RL
    "strut_FL_force_del_N", "strut_FL_force_damage_per_hour", "strut_FL_force_damage_per_1000km",
    "strut_FR_force_del_N", "strut_FR_force_damage_per_hour", "strut_FR_force_damage_per_1000km",
    "strut_RL_force_del_N", "strut_RL_force_damage_per_hour", "strut_RL_force_damage_per_1000km",
    "strut_RR_force_del_N", "strut_RR_force_damage_per_hour", "strut_RR_force_damage_per_1000km",
    "twist_del_N", "twist_damage_per_hour", "twist_damage_per_1000km",
};

struct RunResult {
  RunStatus status = RunStatus::ok;
  std::string reason;  // why it is not ok; empty when ok
  // kMetricKeys, point keys, frame keys, then (with the frame keys) each body point's
  // "<point>_vertical_acc_del_mps2" (frame_loads.hpp: kBodyPointDelSuffix)
  std::vector<std::pair<std::string, double>> metrics;

  // Throws std::out_of_range naming the key when absent.
  double metric(const std::string& key) const;
};

}  // namespace hydroride
