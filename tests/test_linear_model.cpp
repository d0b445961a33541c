// The linearised truck (linear_model.hpp) against closed forms: the quarter car's
// eigenvalues, a half car's hand-derived pitch-bounce eigenproblem, the gas spring's
// rate from the van der Waals law (docs/model.md 13), and the orifice damper's statistical
// linearisation sqrt(2/pi) (k_c + k_r) sigma.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>

#include "hydroride/constants.hpp"
#include "hydroride/linear_model.hpp"
#include "hydroride/spectral.hpp"
#include "linear_fixtures.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;
using namespace fixtures;

namespace {

LinearSystem system_of(const LinearTruck& lin) {
  std::array<double, kCorners> c{};
  for (int i = 0; i < kCorners; ++i) c[i] = lin.linear_c_Nspm[i];
  return assemble_linear_system(lin, c);
}

std::complex<double> eigenvalue(const Mode& m) {
  const double w = 2 * kPi * m.frequency_Hz;
  return {-m.damping_ratio * w, w * std::sqrt(std::max(0.0, 1 - m.damping_ratio * m.damping_ratio))};
}

}  // namespace

TEST_CASE("the quarter car's modes are the roots of its characteristic polynomial") {
  const double ms = kQcSprung_kg, mu = kQcUnsprung_kg, ks = kQcSpring_Npm, kt = kQcTyre_Npm;
  SECTION("undamped: the two natural frequencies of the closed form") {
    const TruckParams truck = quarter_car_truck(0.0);
    const LinearTruck lin = linear_truck({truck, controller(ControlLaw::passive)}, "loaded");
    REQUIRE(lin.feasible);
    const auto modes = linear_modes(system_of(lin));
    // m_s m_u w^4 - (k_s m_u + (k_s + k_t) m_s) w^2 + k_s k_t = 0
    const double b = ks * mu + (ks + kt) * ms;
    const double root = std::sqrt(b * b - 4 * ms * mu * ks * kt);
    const double body_Hz = std::sqrt((b - root) / (2 * ms * mu)) / (2 * kPi);
    const double wheel_Hz = std::sqrt((b + root) / (2 * ms * mu)) / (2 * kPi);
    CHECK(body_Hz == Approx(1.2133).epsilon(1e-3));  // sanity of the closed form itself
    int body = 0, wheel = 0;
    for (const auto& m : modes) {
      body += std::abs(m.frequency_Hz - body_Hz) < 1e-9 * body_Hz;
      wheel += std::abs(m.frequency_Hz - wheel_Hz) < 1e-9 * wheel_Hz;
    }
    // Heave and pitch are each a quarter car (roll is not: its inertia is its own).
    CHECK(body == 2);
    CHECK(wheel == 2);
  }
  SECTION("damped: each heave and pitch mode solves the quartic") {
    const double cs = kQcDamper_Nspm;
    const TruckParams truck = quarter_car_truck();
    const LinearTruck lin = linear_truck({truck, controller(ControlLaw::passive)}, "loaded");
    const auto modes = linear_modes(system_of(lin));
    REQUIRE(modes.size() == 7);
    int roots = 0;
    for (const auto& m : modes) {
      const std::complex<double> s = eigenvalue(m);
      const std::complex<double> terms[5] = {ms * mu * s * s * s * s, cs * (ms + mu) * s * s * s,
                                             (ks * mu + (ks + kt) * ms) * s * s, cs * kt * s, ks * kt};
      std::complex<double> sum = 0;
      double size = 0;
      for (const auto& t : terms) sum += t, size += std::abs(t);
      roots += std::abs(sum) < 1e-9 * size;
    }
    CHECK(roots == 4);
  }
}

TEST_CASE("a half car's bounce and pitch match the hand-derived eigenproblem") {
  HalfCar h;
  const double a = h.a_m, b = h.wheelbase_m - h.a_m;
  auto hand_modes = [&](const HalfCar& car) {
    // q = (z, theta, zu_front, zu_rear), per axle (two corners): K_f = 2 k_f, ...
    const double Kf = 2 * car.k_front_Npm, Kr = 2 * car.k_rear_Npm, Cf = 2 * car.c_front_Nspm,
                 Cr = 2 * car.c_rear_Nspm, Ktf = 2 * car.kt_front_Npm, Ktr = 2 * car.kt_rear_Npm,
                 Ctf = 2 * car.ct_front_Nspm, Ctr = 2 * car.ct_rear_Nspm;
    const double mgh = car.sprung_kg * kGravity_mps2 * car.cg_above_pitch_centre_m;
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero(), K, C;
    M.diagonal() << car.sprung_kg, car.pitch_inertia_kgm2, 2 * car.mu_front_kg, 2 * car.mu_rear_kg;
    K << Kf + Kr, -Kf * a + Kr * b, -Kf, -Kr,
         -Kf * a + Kr * b, Kf * a * a + Kr * b * b - mgh, Kf * a, -Kr * b,
         -Kf, Kf * a, Kf + Ktf, 0,
         -Kr, -Kr * b, 0, Kr + Ktr;
    C << Cf + Cr, -Cf * a + Cr * b, -Cf, -Cr,
         -Cf * a + Cr * b, Cf * a * a + Cr * b * b, Cf * a, -Cr * b,
         -Cf, Cf * a, Cf + Ctf, 0,
         -Cr, -Cr * b, 0, Cr + Ctr;
    Eigen::Matrix<double, 8, 8> A = Eigen::Matrix<double, 8, 8>::Zero();
    A.topRightCorner<4, 4>().setIdentity();
    A.bottomLeftCorner<4, 4>() = -M.inverse() * K;
    A.bottomRightCorner<4, 4>() = -M.inverse() * C;
    Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> solver(A);
    REQUIRE(solver.info() == Eigen::Success);
    return solver.eigenvalues();
  };
  auto truck_modes = [&](const HalfCar& car) {
    const TruckParams truck = half_car_truck(car);
    const LinearTruck lin = linear_truck({truck, controller(ControlLaw::passive)}, "loaded");
    REQUIRE(lin.feasible);
    return linear_modes(system_of(lin));
  };

  SECTION("damped, with the gravity moment: every eigenvalue of the half car is a mode") {
    const auto expected = hand_modes(h);
    const auto modes = truck_modes(h);
    int found = 0, upper = 0;
    for (int k = 0; k < 8; ++k) {
      const std::complex<double> l = expected[k];
      if (l.imag() <= 0) continue;
      ++upper;
      const double f = std::abs(l) / (2 * kPi), zeta = -l.real() / std::abs(l);
      for (const auto& m : modes)
        found += std::abs(m.frequency_Hz - f) < 1e-8 * f && std::abs(m.damping_ratio - zeta) < 1e-8;
    }
    CHECK(upper == 4);  // bounce, pitch and the two axles' hop all oscillate
    CHECK(found == 4);
    // The body modes are coupled: each carries both bounce and pitch.
    int coupled = 0;
    for (const auto& m : modes) {
      if (m.share[0] + m.share[1] > 0.5) {
        INFO(m.name << " heave " << m.share[0] << " pitch " << m.share[1]);
        coupled += m.share[0] > 0.05 && m.share[1] > 0.05;
      }
    }
    CHECK(coupled == 2);
  }
  SECTION("undamped on rigid tyres: the closed-form pitch-bounce frequencies") {
    HalfCar rigid = h;
    rigid.c_front_Nspm = rigid.c_rear_Nspm = rigid.ct_front_Nspm = rigid.ct_rear_Nspm = 0.0;
    rigid.kt_front_Npm = rigid.kt_rear_Npm = 1e10;
    rigid.cg_above_pitch_centre_m = 0.0;
    const double Kf = 2 * rigid.k_front_Npm, Kr = 2 * rigid.k_rear_Npm;
    const double k11 = Kf + Kr, k12 = Kr * b - Kf * a, k22 = Kf * a * a + Kr * b * b;
    const double m = rigid.sprung_kg, I = rigid.pitch_inertia_kgm2;
    // m I w^4 - (k11 I + k22 m) w^2 + k11 k22 - k12^2 = 0
    const double mean = (k11 / m + k22 / I) / 2;
    const double spread = std::sqrt(std::pow((k11 / m - k22 / I) / 2, 2) + k12 * k12 / (m * I));
    const double low_Hz = std::sqrt(mean - spread) / (2 * kPi), high_Hz = std::sqrt(mean + spread) / (2 * kPi);
    const auto modes = truck_modes(rigid);
    int found = 0;
    for (const auto& mode : modes)
      found += std::abs(mode.frequency_Hz - low_Hz) < 1e-4 * low_Hz ||
               std::abs(mode.frequency_Hz - high_Hz) < 1e-4 * high_Hz;
    CHECK(found == 2);
  }
}

TEST_CASE("the gas spring's rate is A1^2 (-dP/dV) of its process at the static stroke") {
  TruckParams truck = reference_truck();
  const LoadCase& load = truck.load_case("loaded");
  for (const GasProcess process : {GasProcess::isothermal, GasProcess::polytropic}) {
    truck.strut_front.gas_process = process;
    const LinearTruck lin = linear_truck({truck, controller(ControlLaw::passive)}, "loaded");
    REQUIRE(lin.feasible);
    const StrutParams& p = truck.strut_front;
    const double A1 = kPi * p.bore_m * p.bore_m / 4;
    const double n = vdw_moles(p.gas_constants, p.precharge_Pa, p.gas_volume_m3, p.precharge_temperature_K);
    const double nb = n * p.gas_constants.b_m3_per_mol, an2 = p.gas_constants.a_Pa_m6_per_mol2 * n * n;
    const double V = p.gas_volume_m3 - A1 * lin.static_stroke_m[front_left];
    const double RT = kGasConstant_J_per_molK * p.precharge_temperature_K;
    // The static stroke carries the load: (P - P_atm) A1 = F_static.
    const double P = n * RT / (V - nb) - an2 / (V * V);
    CHECK((P - kAtmosphere_Pa) * A1 == Approx(static_strut_load_N(load, Axle::front)).epsilon(1e-9));
    const double expected =
        process == GasProcess::isothermal
            ? A1 * A1 * (n * RT / ((V - nb) * (V - nb)) - 2 * an2 / (V * V * V))
            // (P + a n^2/V^2)(V - nb)^gamma = const through the static state
            : A1 * A1 * (p.polytropic_exponent * (P + an2 / (V * V)) / (V - nb) - 2 * an2 / (V * V * V));
    INFO((process == GasProcess::isothermal ? "isothermal" : "polytropic"));
    CHECK(lin.spring_rate_Npm[front_left] == Approx(expected).epsilon(1e-9));
    CHECK(lin.spring_rate_Npm[front_right] == lin.spring_rate_Npm[front_left]);
  }
}

TEST_CASE("the orifice damper's statistical linearisation is sqrt(2/pi) (k_c + k_r) sigma") {
  const TruckParams truck = reference_truck();
  const LinearTruck lin = linear_truck({truck, controller(ControlLaw::passive)}, "loaded");
  REQUIRE(lin.feasible);
  CHECK(lin.damper[rear_left] == DamperLinearisation::statistical);
  const StrutParams& p = truck.strut_rear;
  const double opening = lin.valve_opening[rear_left];
  CHECK(opening == 0.5);
  const double A2 = kPi * (p.bore_m * p.bore_m - p.rod_m * p.rod_m) / 4;
  const double fixed = p.orifice_count * p.orifice_discharge_coeff * kPi * p.orifice_diameter_m * p.orifice_diameter_m / 4 +
                       p.valve_discharge_coeff * kPi * p.valve_diameter_m * p.valve_diameter_m / 4 * opening;
  const double check = p.check_valve_count * p.check_discharge_coeff *
                       check_valve_area_m2(p.check_ball_radius_m, p.check_port_diameter_m, p.check_lift_m);
  auto k_of = [&](double area) { return p.oil_density_kgpm3 * A2 * A2 * A2 / (2 * area * area); };
  const double k_c = k_of(fixed + check), k_r = k_of(fixed);
  for (const double sigma : {0.01, 0.05, 0.1}) {
    INFO("sigma " << sigma);
    const double expected = std::sqrt(2 / kPi) * (k_c + k_r) * sigma;
    CHECK(statistical_damping_Nspm(lin.struts[rear_left], opening, sigma) == Approx(expected).epsilon(1e-6));
  }
}

TEST_CASE("skyhook-type laws enter as their ideal active force; on/off has no linear form") {
  const TruckParams truck = reference_truck();
  auto sky = controller(ControlLaw::skyhook);
  const LinearTruck lin = linear_truck({truck, sky}, "loaded");
  REQUIRE(lin.feasible);
  for (int i = 0; i < kCorners; ++i) CHECK(lin.damper[i] == DamperLinearisation::ideal_active);
  // F*_i = -c_sky zs_i': the heave row of C is sum c_sky, the wheels' columns are empty.
  const LinearSystem s = assemble_linear_system(lin, {0, 0, 0, 0});
  CHECK(s.damping(0, 0) == Approx(2 * sky.c_sky_front_Nspm + 2 * sky.c_sky_rear_Nspm));
  for (int i = 0; i < kCorners; ++i) CHECK(s.damping(0, 3 + i) == 0.0);
  CHECK(s.damping(3, 0) == Approx(-sky.c_sky_front_Nspm));  // the wheel carries the reaction
  CHECK_THROWS_WITH(linear_truck({truck, controller(ControlLaw::skyhook_onoff)}, "loaded"),
                    Catch::Contains("no linear counterpart"));
}

TEST_CASE("an infeasible design reports the simulator's reason") {
  TruckParams truck = reference_truck();
  truck.strut_front.precharge_Pa = 1.0e6;  // cannot carry the loaded front axle
  const LinearTruck lin = linear_truck({truck, controller(ControlLaw::passive)}, "loaded");
  CHECK_FALSE(lin.feasible);
  CHECK_THAT(lin.reason, Catch::Contains("strut front, load case loaded") && Catch::Contains("static stroke"));
}
