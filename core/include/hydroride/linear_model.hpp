// The 7-DOF truck linearised about its static equilibrium (docs/model.md 2 and 13), and its
// modes.
//
//   M q'' + C q' + K q = K_r w + C_r w'
//
// q = (z, theta, phi, zu_FL, zu_FR, zu_RL, zu_RR): heave of the CG (m, up +), pitch (rad,
// nose down +), roll (rad, left side up +) and the four wheel heights (m, up +), all
// deviations from static equilibrium, in the frame of vehicle.hpp; w = the road heights
// under the four tyres (m), in the same corner order. The modes come from the state-space
// form x = (q, q') (14 states), x' = [0 I; -M^-1 K  -M^-1 C] x + ...
//
// What is linearised, and how:
// - gas spring: k = dF_gas/ds at the static stroke (StrutModel::spring_rate_Npm, through
//   the strut's own process law: isothermal or polytropic); a linear strut's k as given;
// - tyres: k_t and c_t (the lift-off floor is left out: the tyre is assumed in contact);
// - the tilted body's weight: M_d,y = m g h_p theta, M_d,x = m g h_r phi (negative
//   stiffness); the manoeuvre moments are inputs, zero here; the bump stops lie outside
//   the free stroke and do not enter;
// - dampers, per strut (DamperLinearisation): a linear strut's c exactly; the orifice
//   damper at the passive valve opening by an equivalent c supplied by the caller
//   (statistical linearisation, spectral.hpp); a skyhook-type law (any law that asks for a
//   force) as that force itself, acting like an ideal linear actuator. The semi-active
//   damper realises only the dissipative part of that force and adds its fully-open
//   orifice force, so this is the active counterpart of the law, not the law. Clipped LQ
//   enters the same way, as its unclipped state feedback (the road's terms enter the road
//   matrices).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "hydroride/simulate.hpp"

namespace hydroride {

inline constexpr int kLinearDof = 7;
using LinearMatrix = Eigen::Matrix<double, kLinearDof, kLinearDof>;
using LinearRoadMatrix = Eigen::Matrix<double, kLinearDof, kCorners>;
// Names of q's coordinates: "heave", "pitch", "roll", "front_left_wheel", ...
const char* linear_coordinate_name(int k);

enum class DamperLinearisation {
  linear,        // a linear strut: F = c v, exact
  statistical,   // the orifice damper at a fixed opening: c_eq = E[F v] / E[v^2]
  ideal_active,  // the force a skyhook-type law asks for, as an ideal actuator
};
const char* damper_linearisation_name(DamperLinearisation d);  // "linear", ...

// The truck at static equilibrium, reduced to what the linear model needs; built from a
// candidate and a load case the way the simulator builds its runs.
struct LinearTruck {
  bool feasible = true;
  std::string reason;  // why not, in the simulator's words (strut, load case, cause)
  std::string load_case;
  double sprung_kg = 0, pitch_inertia_kgm2 = 0, roll_inertia_kgm2 = 0, wheelbase_m = 0;
  double gravity_pitch_Nm_per_rad = 0, gravity_roll_Nm_per_rad = 0;  // m g h_p, m g h_r
  std::array<double, kCorners> x_m{}, y_m{};  // corner positions from the CG
  std::array<double, kCorners> unsprung_kg{}, tyre_k_Npm{}, tyre_c_Nspm{}, tyre_static_N{};
  std::array<double, kCorners> static_stroke_m{}, spring_rate_Npm{};
  std::array<DamperLinearisation, kCorners> damper{};
  std::array<double, kCorners> linear_c_Nspm{};   // linear struts
  std::array<double, kCorners> valve_opening{};   // statistical: the fixed opening
  std::vector<StrutModel> struts;                 // per corner, for the damper law
  // A wanted-force law's gains (the simulator's, see core/src/lane_maths.hpp): F*_i =
  // body zs_i' + wheel zu_i' + heave z' + pitch theta' + roll phi'
  // + net_pitch M_net,y + net_roll M_net,x.
  std::array<double, kCorners> k_body{}, k_wheel{}, k_heave{}, k_pitch{}, k_roll{},
      k_net_pitch{}, k_net_roll{};
  // The clipped LQ law's state feedback (docs/model.md 5.3), added to the above: F*_i +=
  // feedback_q_i^T q + feedback_qd_i^T q' + feedback_road_i^T w + feedback_road_rate_i^T w'.
  std::array<std::array<double, kLinearDof>, kCorners> feedback_q{}, feedback_qd{};
  std::array<std::array<double, kCorners>, kCorners> feedback_road{}, feedback_road_rate{};
  struct Point {
    std::string name;
    double x_m, y_m, h_m;  // from the CG: forward, left, up
  };
  std::vector<Point> points;
  std::string law;  // the controller's law name
};

// The truck of `candidate` under `load_case` at gas temperature T (<= 0: the precharge
// temperature). Infeasible (feasible = false, reason) when a static stroke does not
// exist (or, for clipped_lq, when its Riccati equation has no stabilising solution);
// throws std::invalid_argument for a law without a linear counterpart (has_linear_form():
// skyhook_onoff, add and sh_add switch between the valve's ends).
LinearTruck linear_truck(const Candidate& candidate, const std::string& load_case,
                         double gas_temperature_K = 0.0);

struct LinearSystem {
  LinearMatrix mass = LinearMatrix::Zero(), damping = LinearMatrix::Zero(),
               stiffness = LinearMatrix::Zero();
  LinearRoadMatrix road_stiffness = LinearRoadMatrix::Zero(), road_damping = LinearRoadMatrix::Zero();
};

// Gradient of strut i's compression d_i = zu_i - z + x_i theta - y_i phi over q.
Eigen::Matrix<double, kLinearDof, 1> strut_deflection_gradient(const LinearTruck& truck, int corner);

// M, C, K and the road matrices, with `damper_Nspm[i]` as strut i's linear damping where
// it is linear or statistical (ignored for ideal_active struts).
LinearSystem assemble_linear_system(const LinearTruck& truck,
                                    const std::array<double, kCorners>& damper_Nspm);

// One mode: an eigenvalue pair lambda = -zeta w_n +- i w_n sqrt(1 - zeta^2) of the state
// matrix, or one real eigenvalue (overdamped, or a zero-stiffness drift).
struct Mode {
  std::string name;             // "body bounce", "front wheel hop", ...
  double frequency_Hz = 0;      // |lambda| / 2 pi (undamped natural frequency)
  double damped_frequency_Hz = 0;  // Im lambda / 2 pi (0 for a real eigenvalue)
  double damping_ratio = 0;     // -Re lambda / |lambda| (1 for a real eigenvalue)
  bool real = false;            // a real eigenvalue: no oscillation
  // Share of the mode's kinetic energy in each coordinate of q (M_kk |psi_k|^2, summing to
  // 1): a unit-free answer to "how much of this mode is heave, pitch, front wheel hop".
  std::array<double, kLinearDof> share{};
};
// Every mode, sorted by frequency. Throws std::runtime_error if the eigensolver fails.
std::vector<Mode> linear_modes(const LinearSystem& system);

}  // namespace hydroride
