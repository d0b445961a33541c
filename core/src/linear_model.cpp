// The linear model of linear_model.hpp: the truck read off the simulator's own lane
// preparation (so corner positions, static loads and control gains are the simulator's),
// the matrices M, C, K, and the modes of the state matrix.
#include "hydroride/linear_model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <stdexcept>

#include "hydroride/constants.hpp"
#include "lane.hpp"
#include "linear_mechanics.hpp"

namespace hydroride {

namespace {

using Vector7 = Eigen::Matrix<double, kLinearDof, 1>;

}  // namespace

const char* linear_coordinate_name(int k) {
  static const char* const names[kLinearDof] = {"heave",           "pitch",          "roll",
                                                "front_left_wheel", "front_right_wheel",
                                                "rear_left_wheel",  "rear_right_wheel"};
  return names[k];
}

const char* damper_linearisation_name(DamperLinearisation d) {
  switch (d) {
    case DamperLinearisation::linear: return "linear";
    case DamperLinearisation::statistical: return "statistical";
    case DamperLinearisation::ideal_active: return "ideal_active";
  }
  return "?";
}

void detail::fill_linear_mechanics(const detail::LaneConfig& c, LinearTruck& t) {
  t.sprung_kg = c.sprung_kg;
  t.pitch_inertia_kgm2 = c.pitch_inertia;
  t.roll_inertia_kgm2 = c.roll_inertia;
  t.wheelbase_m = c.wheelbase_m;
  t.gravity_pitch_Nm_per_rad = c.weight_h_pitch;
  t.gravity_roll_Nm_per_rad = c.weight_h_roll;
  t.struts = c.strut;
  for (int i = 0; i < kCorners; ++i) {
    const StrutModel& strut = c.strut[i];
    t.x_m[i] = c.x[i];
    t.y_m[i] = c.y[i];
    t.unsprung_kg[i] = c.unsprung_kg[i];
    t.tyre_k_Npm[i] = c.tyre_k[i];
    t.tyre_c_Nspm[i] = c.tyre_c[i];
    t.tyre_static_N[i] = c.tyre_static_N[i];
    t.static_stroke_m[i] = strut.static_stroke_m();
    t.spring_rate_Npm[i] = strut.spring_rate_Npm(strut.static_stroke_m());
  }
}

LinearTruck linear_truck(const Candidate& candidate, const std::string& load_case,
                         double gas_temperature_K) {
  if (!has_linear_form(candidate.controller.law)) {
    throw std::invalid_argument("controller '" + candidate.controller.name + "': " +
                                control_law_name(candidate.controller.law) +
                                " switches the valve between its ends and has no linear counterpart");
  }
  // The simulator's preparation needs a scenario; only the load case and the gas
  // temperature matter to it here, and the road is never read.
  Scenario scenario;
  scenario.road = std::make_shared<RoadProfile>();
  scenario.load_case = load_case;
  scenario.gas_temperature_K = gas_temperature_K;
  const detail::Lane lane = detail::prepare_lane(scenario, candidate);
  LinearTruck t;
  t.load_case = load_case;
  t.law = control_law_name(candidate.controller.law);
  if (!lane.running) {
    t.feasible = false;
    t.reason = lane.result.reason;
    return t;
  }
  const detail::LaneConfig& c = lane.config;
  detail::fill_linear_mechanics(c, t);
  const detail::ControlGains& g = c.gains;
  for (int i = 0; i < kCorners; ++i) {
    const StrutModel& strut = c.strut[i];
    t.valve_opening[i] = g.opening[i];
    if (strut.type() == StrutType::linear) {
      // A linear strut has no valve: c v whatever the law asks (StrutModel).
      t.damper[i] = DamperLinearisation::linear;
      t.linear_c_Nspm[i] = strut.coefficients().linear_c_Nspm;
    } else if (g.mode == detail::ControlGains::fixed_opening) {
      t.damper[i] = DamperLinearisation::statistical;
    } else {
      t.damper[i] = DamperLinearisation::ideal_active;
      t.k_body[i] = g.body[i];
      t.k_wheel[i] = g.wheel[i];
      t.k_heave[i] = g.heave[i];
      t.k_pitch[i] = g.pitch[i];
      t.k_roll[i] = g.roll[i];
      t.k_net_pitch[i] = g.net_pitch[i];
      t.k_net_roll[i] = g.net_roll[i];
      if (g.mode == detail::ControlGains::state_feedback) {
        const auto& k = g.feedback[i];  // (q, q', w, w'), lane.hpp
        for (int j = 0; j < kLinearDof; ++j) {
          t.feedback_q[i][j] = k[j];
          t.feedback_qd[i][j] = k[kLinearDof + j];
        }
        for (int j = 0; j < kCorners; ++j) {
          t.feedback_road[i][j] = k[2 * kLinearDof + j];
          t.feedback_road_rate[i][j] = k[2 * kLinearDof + kCorners + j];
        }
      }
    }
  }
  for (std::size_t p = 0; p < c.points.size(); ++p)
    t.points.push_back({c.point_names[p], c.points[p].x_m, c.points[p].y_m, c.points[p].h_m});
  return t;
}

Eigen::Matrix<double, kLinearDof, 1> strut_deflection_gradient(const LinearTruck& truck, int corner) {
  Vector7 g = Vector7::Zero();
  g << -1.0, truck.x_m[corner], -truck.y_m[corner], 0, 0, 0, 0;
  g[3 + corner] = 1.0;
  return g;
}

LinearSystem assemble_linear_system(const LinearTruck& truck,
                                    const std::array<double, kCorners>& damper_Nspm) {
  LinearSystem s;
  s.mass.diagonal() << truck.sprung_kg, truck.pitch_inertia_kgm2, truck.roll_inertia_kgm2,
      truck.unsprung_kg[0], truck.unsprung_kg[1], truck.unsprung_kg[2], truck.unsprung_kg[3];
  // The strut force on the body F_i acts on q through -g_i (heave +F, pitch -x F, roll
  // +y F, wheel -F), so F_i = k d_i + c d_i' adds k g g^T to K and c g g^T to C.
  std::array<Vector7, kCorners> grad;
  for (int i = 0; i < kCorners; ++i) grad[i] = strut_deflection_gradient(truck, i);
  for (int i = 0; i < kCorners; ++i) {
    s.stiffness += truck.spring_rate_Npm[i] * grad[i] * grad[i].transpose();
    s.stiffness(3 + i, 3 + i) += truck.tyre_k_Npm[i];
    s.damping(3 + i, 3 + i) += truck.tyre_c_Nspm[i];
    s.road_stiffness(3 + i, i) = truck.tyre_k_Npm[i];
    s.road_damping(3 + i, i) = truck.tyre_c_Nspm[i];
  }
  // The tilted body's weight turns it further: a negative pitch and roll stiffness.
  s.stiffness(1, 1) -= truck.gravity_pitch_Nm_per_rad;
  s.stiffness(2, 2) -= truck.gravity_roll_Nm_per_rad;

  // The unbalanced moments the torque compensation reads (docs/model.md 5): the tilted weight
  // and the spring forces' moments, linear in q.
  Vector7 net_pitch = Vector7::Zero(), net_roll = Vector7::Zero();
  net_pitch[1] = truck.gravity_pitch_Nm_per_rad;
  net_roll[2] = truck.gravity_roll_Nm_per_rad;
  for (int j = 0; j < kCorners; ++j) {
    net_pitch -= truck.x_m[j] * truck.spring_rate_Npm[j] * grad[j];
    net_roll += truck.y_m[j] * truck.spring_rate_Npm[j] * grad[j];
  }
  for (int i = 0; i < kCorners; ++i) {
    if (truck.damper[i] != DamperLinearisation::ideal_active) {
      s.damping += damper_Nspm[i] * grad[i] * grad[i].transpose();
      continue;
    }
    // F*_i = a^T q' + b^T q: through -g_i it adds g a^T to C and g b^T to K (not symmetric).
    Vector7 a = Vector7::Zero();
    a[0] = truck.k_body[i] + truck.k_heave[i];
    a[1] = -truck.x_m[i] * truck.k_body[i] + truck.k_pitch[i];
    a[2] = truck.y_m[i] * truck.k_body[i] + truck.k_roll[i];
    a[3 + i] = truck.k_wheel[i];
    Vector7 b = truck.k_net_pitch[i] * net_pitch + truck.k_net_roll[i] * net_roll;
    for (int j = 0; j < kLinearDof; ++j) {
      a[j] += truck.feedback_qd[i][j];
      b[j] += truck.feedback_q[i][j];
    }
    s.damping += grad[i] * a.transpose();
    s.stiffness += grad[i] * b.transpose();
    // The law's road terms c^T w + d^T w' act through -g_i as well, on the right-hand side.
    for (int j = 0; j < kCorners; ++j) {
      s.road_stiffness.col(j) -= truck.feedback_road[i][j] * grad[i];
      s.road_damping.col(j) -= truck.feedback_road_rate[i][j] * grad[i];
    }
  }
  return s;
}

namespace {

std::string mode_name(const Mode& m, const Eigen::Matrix<std::complex<double>, kLinearDof, 1>& shape) {
  const auto& s = m.share;
  const double body = s[0] + s[1] + s[2];
  const double wheels = 1.0 - body;
  std::string name;
  if (body >= wheels) {
    static const char* const words[3] = {"bounce", "pitch", "roll"};
    int first = 0;
    for (int k = 1; k < 3; ++k) first = s[k] > s[first] ? k : first;
    int second = first == 0 ? 1 : 0;
    for (int k = 0; k < 3; ++k) second = (k != first && s[k] > s[second]) ? k : second;
    name = std::string("body ") + words[first];
    // A coupled mode says so: 20% of its energy in a second body motion.
    if (s[second] >= 0.2) name += std::string(" with ") + words[second];
  } else {
    const double front = s[3] + s[4], rear = s[5] + s[6];
    const int left = front >= rear ? 3 : 5;
    const std::string axle = front >= 0.8 * wheels ? "front" : rear >= 0.8 * wheels ? "rear" : "front and rear";
    // Both wheels of the axle in phase: hop; against each other: tramp.
    const bool both = std::min(s[left], s[left + 1]) >= 0.2 * (s[left] + s[left + 1]);
    const bool in_phase = std::real(shape[left] * std::conj(shape[left + 1])) > 0.0;
    if (!both) name = std::string(s[left] >= s[left + 1] ? "left " : "right ") + axle + " wheel hop";
    else name = axle + (in_phase ? " wheel hop" : " axle tramp");
  }
  if (m.real) name = (m.frequency_Hz == 0.0 ? "drift: " : "overdamped: ") + name;
  return name;
}

}  // namespace

std::vector<Mode> linear_modes(const LinearSystem& system) {
  constexpr int n = kLinearDof;
  Eigen::Matrix<double, 2 * n, 2 * n> a = Eigen::Matrix<double, 2 * n, 2 * n>::Zero();
  const LinearMatrix inv_mass = system.mass.inverse();
  a.topRightCorner<n, n>().setIdentity();
  a.bottomLeftCorner<n, n>() = -inv_mass * system.stiffness;
  a.bottomRightCorner<n, n>() = -inv_mass * system.damping;
  Eigen::EigenSolver<Eigen::Matrix<double, 2 * n, 2 * n>> solver(a);
  if (solver.info() != Eigen::Success) throw std::runtime_error("linear_modes: the eigensolver failed");
  const double scale = a.cwiseAbs().maxCoeff();
  std::vector<Mode> modes;
  for (int k = 0; k < 2 * n; ++k) {
    const std::complex<double> lambda = solver.eigenvalues()[k];
    const double magnitude = std::abs(lambda);
    // A pair counts once (its upper member); a real eigenvalue is a mode of its own.
    const bool real = std::abs(lambda.imag()) <= 1e-9 * std::max(magnitude, 1.0);
    if (!real && lambda.imag() < 0.0) continue;
    Mode m;
    m.real = real;
    m.frequency_Hz = magnitude <= 1e-12 * scale ? 0.0 : magnitude / (2.0 * kPi);
    m.damped_frequency_Hz = real ? 0.0 : lambda.imag() / (2.0 * kPi);
    m.damping_ratio = real || magnitude == 0.0 ? 1.0 : -lambda.real() / magnitude;
    const Eigen::Matrix<std::complex<double>, n, 1> shape = solver.eigenvectors().col(k).head<n>();
    double total = 0.0;
    for (int c = 0; c < n; ++c) total += system.mass(c, c) * std::norm(shape[c]);
    for (int c = 0; c < n; ++c) m.share[c] = total > 0.0 ? system.mass(c, c) * std::norm(shape[c]) / total : 0.0;
    m.name = mode_name(m, shape);
    modes.push_back(std::move(m));
  }
  std::stable_sort(modes.begin(), modes.end(),
                   [](const Mode& x, const Mode& y) { return x.frequency_Hz < y.frequency_Hz; });
  return modes;
}

}  // namespace hydroride
