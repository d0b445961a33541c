// Frame loads (docs/model.md 12): the twist (warp) the four strut forces put into the frame,
// the road's own twist, and the S-N settings of the fatigue metrics counted on them.
//
// Corners in the order of vehicle.hpp: front_left, front_right, rear_left, rear_right.
// Forces are deviations from the static ones (the static twist of a symmetric truck is 0).
#pragma once

#include <array>

namespace hydroride {

// W = (F_FL + F_RR) - (F_FR + F_RL).
inline double twist_load_N(const double (&dev)[4]) { return (dev[0] + dev[3]) - (dev[1] + dev[2]); }

// The torsion moment the frame carries between its axles: half the difference of the
// front and rear axles' roll moments of the strut forces, with the struts at y_i (left +):
// ((y_FL F_FL + y_FR F_FR) - (y_RL F_RL + y_RR F_RR)) / 2. With the same spacing t on
// both axles it is t W / 4.
inline double twist_moment_Nm(const double (&y)[4], const double (&dev)[4]) {
  return 0.5 * ((y[0] * dev[0] + y[1] * dev[1]) - (y[2] * dev[2] + y[3] * dev[3]));
}

// The road's twist input: q_FL + q_RR - q_FR - q_RL (heights under the tyres at one time).
inline double road_twist_m(const double (&q)[4]) { return (q[0] + q[3]) - (q[1] + q[2]); }

// The force channels rainflow-counted per run, and their names in study files and metric
// keys (<channel>_del_N, <channel>_damage_per_hour, <channel>_damage_per_1000km).
inline constexpr int kFatigueChannels = 5;
inline constexpr std::array<const char*, kFatigueChannels> kFatigueChannelNames = {
    "strut_FL_force", "strut_FR_force", "strut_RL_force", "strut_RR_force", "twist"};
inline constexpr int kTwistChannel = 4;

// An S-N (Wöhler) curve: N = N_S (S / S_ref)^-m. The default reference point is nominal
// (the model has no frame data): damages compare designs, they do not predict a life.
struct SnCurve {
  double wohler_exponent = 3.0;     // m: 3 for welded steel, 5 for the long-life branch
  double reference_range_N = 1.0e6;  // S_ref
  double reference_cycles = 2.0e6;   // N_S: cycles of range S_ref to failure
};

struct FatigueParams {
  bool enabled = true;  // false leaves the frame metrics out (and their cost)
  // DEL reference count, as a rate: the DEL is the constant range that, repeated this
  // many times an hour, does the damage of an hour of the drive (3600: the "1 Hz"
  // equivalent load; independent of the run's length).
  double del_reference_cycles_per_hour = 3600.0;
  std::array<SnCurve, kFatigueChannels> channels{};
  // The Wöhler exponent of the body points' vertical-acceleration DEL
  // (<point>_vertical_acc_del_mps2, [truck.fatigue.body_points]; by default the table's
  // wohler_exponent). A DEL only: there is no S-N curve of the equipment on the frame, and
  // the DEL at the reference count is what compares with an equipment's test level.
  double body_point_wohler_exponent = 3.0;
};

// The table of [truck.fatigue] that sets the body points' exponent, and the suffix of
// their DEL keys ("<point>_" + suffix).
inline constexpr const char* kBodyPointFatigueTable = "body_points";
inline constexpr const char* kBodyPointDelSuffix = "vertical_acc_del_mps2";

}  // namespace hydroride
