// The strut model (docs/model.md section 3), its loader and `hydroride strut`, against closed
// forms and hand computations, with tolerances that a wrong factor 2 or sqrt(2) fails.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "hydroride/constants.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/strut.hpp"
#include "hydroride/studies/study_document.hpp"
#include "hydroride/studies/truck_loader.hpp"
#include "hydroride/vehicle.hpp"
#include "cli_fixtures.hpp"
#include "scratch_dir.hpp"

using namespace hydroride;
using Catch::Contains;

namespace {

constexpr double kT0_K = 293.15;

StrutParams front_strut() { return StrutParams{}; }  // the defaults are the reference front strut

using fixtures::read_text;

std::string reference_truck_text() {
  return read_text(std::filesystem::path(HYDRORIDE_SOURCE_DIR) / "studies" / "reference_truck.toml");
}

// The reference truck with the line `key = ...` of [strut.front] replaced by `line`
// (removed when `line` is empty).
std::string edit_front_strut(std::string text, const std::string& key, const std::string& line) {
  const auto section = text.find("[strut.front]");
  const auto next_section = text.find("[strut.rear]");
  const auto at = text.find("\n" + key + " ", section);
  REQUIRE(at != std::string::npos);
  REQUIRE(at < next_section);
  const auto end = text.find('\n', at + 1);
  text.replace(at + 1, end - at - 1, line);
  return text;
}

std::string edit_front_strut(const std::string& key, const std::string& line) {
  return edit_front_strut(reference_truck_text(), key, line);
}

std::filesystem::path temp_dir() {
  static const auto dir = fixtures::scratch_dir("hydroride_test_strut");
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  return fixtures::write_text(temp_dir(), name, text);
}

struct Run {
  int status = -1;
  std::string out, err;
};

// Runs the real binary with `arguments`, capturing its exit status, stdout and stderr.
Run run_hydroride(const std::string& arguments) {
  const auto out = temp_dir() / "stdout.txt";
  const auto err = temp_dir() / "stderr.txt";
  const std::string command = std::string("\"") + HYDRORIDE_BINARY + "\" " + arguments + " > \"" +
                              out.string() + "\" 2> \"" + err.string() + "\"";
  const int raw = std::system(command.c_str());
  Run run;
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  run.out = read_text(out);
  run.err = read_text(err);
  return run;
}

using fixtures::line_count;

// Damper flow area of docs/model.md 3.2, written out again from the parameters.
double hand_flow_area_m2(const StrutParams& p, double v, double x, double check_area_m2) {
  return p.orifice_count * p.orifice_discharge_coeff * kPi * p.orifice_diameter_m * p.orifice_diameter_m / 4.0 +
         (v > 0.0 ? p.check_valve_count * p.check_discharge_coeff * check_area_m2 : 0.0) +
         p.valve_discharge_coeff * kPi * p.valve_diameter_m * p.valve_diameter_m * x / 4.0;
}

}  // namespace

// ---------------------------------------------------------------- gas spring

TEST_CASE("van der Waals with a = b = 0 is the ideal gas law") {
  const auto ideal = VanDerWaalsConstants::ideal();
  const double n = vdw_moles(ideal, 3.6e6, 0.022, kT0_K);
  CHECK(n == Approx(3.6e6 * 0.022 / (kGasConstant_J_per_molK * kT0_K)).epsilon(1e-13));
  CHECK(vdw_pressure_Pa(ideal, 30.0, 0.01, 350.0) ==
        Approx(30.0 * kGasConstant_J_per_molK * 350.0 / 0.01).epsilon(1e-13));
}

TEST_CASE("the precharge's gas amount satisfies the van der Waals equation") {
  for (const auto& c : {VanDerWaalsConstants::paper(), VanDerWaalsConstants::handbook()}) {
    for (const double P : {1.0e6, 3.4e6, 3.6e6, 2.0e7}) {
      const double V = 0.027, T = kT0_K;
      const double n = vdw_moles(c, P, V, T);
      const double lhs = (P + c.a_Pa_m6_per_mol2 * n * n / (V * V)) * (V - n * c.b_m3_per_mol);
      const double rhs = n * kGasConstant_J_per_molK * T;
      CHECK(std::abs(lhs - rhs) <= 1e-9 * rhs);
      CHECK(vdw_pressure_Pa(c, n, V, T) == Approx(P).epsilon(1e-9));
    }
  }
  // The real-gas terms matter at these pressures: with the paper's constants the
  // attraction wins and the charge holds ~0.4 % more gas than the ideal law says.
  const double ideal_n = 3.6e6 * 0.022 / (kGasConstant_J_per_molK * kT0_K);
  CHECK(vdw_moles(VanDerWaalsConstants::paper(), 3.6e6, 0.022, kT0_K) / ideal_n == Approx(1.00375).margin(5e-4));
}

TEST_CASE("the reference truck's static strokes match REFERENCE_TRUCK.md") {
  const TruckParams truck = studies::read_truck(studies::StudyDocument::embedded_reference_truck());
  struct Expected {
    const char* load;
    Axle axle;
    double stroke_use;
  };
  for (const Expected e : {Expected{"loaded", Axle::front, 0.70}, Expected{"loaded", Axle::rear, 0.83},
                           Expected{"empty", Axle::front, 0.18}, Expected{"empty", Axle::rear, 0.09}}) {
    INFO(e.load << " " << axle_name(e.axle));
    const StrutParams& p = truck.strut(e.axle);
    const double load_N = static_strut_load_N(truck.load_case(e.load), e.axle);
    const StrutModel strut(p, load_N, p.precharge_temperature_K);
    REQUIRE(strut.feasible());
    CHECK(strut.static_stroke_m() / strut.stroke_max_m() == Approx(e.stroke_use).margin(0.01));
    CHECK(strut.spring_force_N(strut.static_stroke_m()) == Approx(load_N).epsilon(1e-9));
    CHECK(!strut.gas_locked(strut.stroke_max_m()));
  }
}

TEST_CASE("an ideal-gas static stroke equals the closed form at the operating temperature") {
  StrutParams p = front_strut();
  p.gas_constants = VanDerWaalsConstants::ideal();
  const double load_N = 4.0e5, T_op = 323.15;
  const StrutModel strut(p, load_N, T_op);
  REQUIRE(strut.feasible());
  const double A1 = kPi * p.bore_m * p.bore_m / 4.0;
  const double n = p.precharge_Pa * p.gas_volume_m3 / (kGasConstant_J_per_molK * p.precharge_temperature_K);
  const double P_static = load_N / A1 + kAtmosphere_Pa;
  const double V_static = n * kGasConstant_J_per_molK * T_op / P_static;
  CHECK(strut.static_stroke_m() == Approx((p.gas_volume_m3 - V_static) / A1).epsilon(1e-9));
  CHECK(strut.gas_pressure_Pa(0.1) == Approx(n * kGasConstant_J_per_molK * T_op / (p.gas_volume_m3 - A1 * 0.1)));
  CHECK(strut.piston_area_m2() == Approx(A1).epsilon(1e-14));
  CHECK(strut.annulus_area_m2() == Approx(kPi * (0.28 * 0.28 - 0.22 * 0.22) / 4.0).epsilon(1e-14));
}

TEST_CASE("a precharge that cannot carry the load, or tops out, or locks, is infeasible with a reason") {
  const double load_N = 5.3e5;  // the loaded front strut
  StrutParams low = front_strut();
  low.precharge_Pa = 1.2e6;
  const StrutModel sagging(low, load_N, kT0_K);
  CHECK(!sagging.feasible());
  CHECK(sagging.static_stroke_m() > sagging.stroke_max_m());
  CHECK_THAT(sagging.reason(), Contains("exceeds the free stroke 0.300 m") &&
                                   Contains("cannot carry the static load of 530.0 kN"));

  StrutParams high = front_strut();
  high.precharge_Pa = 1.2e7;
  const StrutModel topped(high, load_N, kT0_K);
  CHECK(!topped.feasible());
  CHECK(topped.static_stroke_m() < 0.0);
  CHECK(topped.spring_force_N(topped.static_stroke_m()) == Approx(load_N).epsilon(1e-9));
  CHECK_THAT(topped.reason(), Contains("below 0") && Contains("tops the strut out"));

  // 4 L of gas at 20 MPa: the co-volume is reached at 0.049 m, inside the free stroke.
  StrutParams small = front_strut();
  small.gas_volume_m3 = 0.004;
  small.precharge_Pa = 2.0e7;
  const StrutModel locking(small, 3.0e6, kT0_K);
  CHECK(!locking.feasible());
  CHECK_THAT(locking.reason(), Contains("co-volume") && Contains("lock"));

  CHECK(!StrutModel(front_strut(), 0.0, kT0_K).feasible());
}

TEST_CASE("the static stroke is bracketed: a load that nearly locks the gas still converges") {
  const StrutParams p = front_strut();
  const double load_N = 5.0e8;  // far beyond anything the precharge can hold in its stroke
  const StrutModel strut(p, load_N, kT0_K);
  const double lock_m = (p.gas_volume_m3 - strut.co_volume_m3()) / strut.piston_area_m2();
  CHECK(!strut.feasible());
  CHECK(strut.static_stroke_m() > strut.stroke_max_m());
  CHECK(strut.static_stroke_m() < lock_m);
  CHECK(!strut.gas_locked(strut.static_stroke_m()));
  CHECK(strut.spring_force_N(strut.static_stroke_m()) == Approx(load_N).epsilon(1e-6));
  CHECK(strut.gas_locked(lock_m + 1e-9));
  CHECK(std::isfinite(strut.spring_force_N(lock_m + 0.01)));  // past the lock: huge but finite
}

TEST_CASE("the polytropic process keeps (P + a n^2/V^2)(V - n b)^gamma through the static state") {
  StrutParams p = front_strut();
  p.gas_process = GasProcess::polytropic;
  p.polytropic_exponent = 1.3;
  const double load_N = 5.3e5;
  const StrutModel iso(front_strut(), load_N, kT0_K);
  const StrutModel poly(p, load_N, kT0_K);
  REQUIRE(poly.feasible());
  CHECK(poly.static_stroke_m() == iso.static_stroke_m());  // found isothermally either way
  CHECK(poly.spring_force_N(poly.static_stroke_m()) == Approx(load_N).epsilon(1e-9));

  const double a = p.gas_constants.a_Pa_m6_per_mol2, nb = poly.co_volume_m3(), n = poly.gas_moles();
  const auto invariant = [&](double s) {
    const double V = poly.gas_volume_m3(s);
    return (poly.gas_pressure_Pa(s) + a * n * n / (V * V)) * std::pow(V - nb, 1.3);
  };
  const double at_static = invariant(poly.static_stroke_m());
  for (const double s : {0.0, 0.05, 0.15, 0.25, 0.3}) CHECK(invariant(s) == Approx(at_static).epsilon(1e-9));
  // Stiffer than isothermal when compressed further, softer in extension.
  CHECK(poly.spring_force_N(0.28) > iso.spring_force_N(0.28));
  CHECK(poly.spring_force_N(0.05) < iso.spring_force_N(0.05));
}

TEST_CASE("spring rates: ideal isothermal A1^2 P / V, polytropic exactly gamma times that") {
  StrutParams p = front_strut();
  p.gas_constants = VanDerWaalsConstants::ideal();
  const double load_N = 5.3e5;
  const StrutModel iso(p, load_N, kT0_K);
  p.gas_process = GasProcess::polytropic;
  p.polytropic_exponent = 1.4;
  const StrutModel poly(p, load_N, kT0_K);
  const double s = iso.static_stroke_m();
  const double A1 = iso.piston_area_m2();
  CHECK(iso.spring_rate_Npm(s) == Approx(A1 * A1 * iso.gas_pressure_Pa(s) / iso.gas_volume_m3(s)).epsilon(1e-12));
  CHECK(poly.spring_rate_Npm(s) / iso.spring_rate_Npm(s) == Approx(1.4).epsilon(1e-12));

  // The van der Waals rate is the derivative of the force (central difference).
  const StrutModel real(front_strut(), load_N, kT0_K);
  for (const double x : {0.02, 0.15, 0.29}) {
    const double h = 1e-6;
    const double numeric = (real.spring_force_N(x + h) - real.spring_force_N(x - h)) / (2.0 * h);
    CHECK(real.spring_rate_Npm(x) == Approx(numeric).epsilon(1e-6));
  }
}

// ---------------------------------------------------------------- damper

TEST_CASE("check-valve flow area matches the hand computation of the corrected eq. 3") {
  // r = 6 mm, D = 8 mm, delta = 2 mm: sqrt(r^2 - D^2/4) = sqrt(20) mm = 4.47214 mm,
  // R^2 = 36 + 4 * 4.47214 + 4 = 57.8885 mm^2, R = 7.60845 mm,
  // S_c = pi 8 (57.8885 - 36) / (2 * 7.60845) = 36.1518 mm^2.
  CHECK(check_valve_area_m2(0.006, 0.008, 0.002) == Approx(3.61518e-5).epsilon(1e-5));
  // No lift, no flow.
  CHECK(check_valve_area_m2(0.006, 0.008, 0.0) == Approx(0.0).margin(1e-15));
}

TEST_CASE("exponent-2 damper force is rho A2^3 v|v| / (2 C^2), check valves open in compression only") {
  const StrutParams p = front_strut();
  const StrutModel strut(p, 5.3e5, kT0_K);
  const double A2 = kPi * (p.bore_m * p.bore_m - p.rod_m * p.rod_m) / 4.0;
  const double check_m2 = 3.61518e-5;  // hand value above
  int below_relief = 0;
  for (const double v : {0.3, -0.3, 0.05, -0.05, 0.8, -0.15}) {
    for (const double x : {0.05, 0.5, 1.0}) {
      const double C = hand_flow_area_m2(p, v, x, check_m2);
      CHECK(strut.flow_area_m2(v, x) == Approx(C).epsilon(1e-4));
      const double expected = p.oil_density_kgpm3 * A2 * A2 * A2 * v * std::abs(v) / (2.0 * C * C);
      if (std::abs(expected) >= A2 * p.relief_pressure_Pa) continue;  // the relief test's job
      ++below_relief;
      INFO("v = " << v << ", x = " << x);
      CHECK(strut.damper_force_N(v, x) == Approx(expected).epsilon(1e-4));
    }
  }
  CHECK(below_relief >= 14);
  // Rebound is stiffer: the same speed gives more force with the check valves shut.
  CHECK(-strut.damper_force_N(-0.3, 0.5) > 1.5 * strut.damper_force_N(0.3, 0.5));
  CHECK(strut.damper_force_N(0.0, 0.5) == 0.0);
}

TEST_CASE("a general flow exponent follows sign(v) A2 (rho/2) (A2 |v| / C)^n_e") {
  StrutParams p = front_strut();
  p.flow_exponent = 1.7;
  const StrutModel strut(p, 5.3e5, kT0_K);
  const double A2 = strut.annulus_area_m2();
  for (const double v : {0.4, -0.25}) {
    const double C = hand_flow_area_m2(p, v, 0.5, 3.61518e-5);
    const double expected = std::copysign(A2 * p.oil_density_kgpm3 / 2.0 * std::pow(A2 * std::abs(v) / C, 1.7), v);
    CHECK(strut.damper_force_N(v, 0.5) == Approx(expected).epsilon(1e-4));
  }
}

TEST_CASE("the relief valve caps |F| at A2 dP_relief; laminar and friction terms add on top") {
  StrutParams p = front_strut();
  const StrutModel plain(p, 5.3e5, kT0_K);
  const double cap_N = plain.annulus_area_m2() * p.relief_pressure_Pa;
  CHECK(plain.damper_force_N(1.5, 0.05) == Approx(cap_N).epsilon(1e-12));
  CHECK(plain.damper_force_N(-1.5, 1.0) == Approx(-cap_N).epsilon(1e-12));

  p.laminar_damping_Nspm = 2.0e4;
  p.friction_force_N = 3.0e3;
  p.friction_velocity_mps = 0.02;
  const StrutModel rich(p, 5.3e5, kT0_K);
  for (const double v : {0.01, 0.3, -0.2, 1.5}) {
    const double extra = 2.0e4 * v + 3.0e3 * std::tanh(v / 0.02);
    CHECK(rich.damper_force_N(v, 0.5) == Approx(plain.damper_force_N(v, 0.5) + extra).epsilon(1e-12));
  }
}

TEST_CASE("the inverse valve map round-trips inside the achievable force range and clips outside") {
  StrutParams plain = front_strut();
  StrutParams rich = front_strut();
  rich.laminar_damping_Nspm = 2.0e4;
  rich.friction_force_N = 3.0e3;
  rich.flow_exponent = 1.8;
  for (const auto& p : {plain, rich}) {
    const StrutModel strut(p, 5.3e5, kT0_K);
    for (const double v : {-1.2, -0.3, -0.01, 0.002, 0.05, 0.4, 1.5}) {
      const double open_N = strut.damper_force_N(v, 1.0);
      const double closed_N = strut.damper_force_N(v, strut.min_opening());
      const double lo = std::min(open_N, closed_N), hi = std::max(open_N, closed_N);
      for (const double t : {-0.5, 0.0, 0.1, 0.5, 0.9, 1.0, 2.0, 5.0}) {
        const double wanted = open_N + t * (closed_N - open_N);
        const double x = strut.opening_for_force(wanted, v, 0.5);
        INFO("n_e = " << p.flow_exponent << ", v = " << v << ", wanted = " << wanted);
        CHECK(x >= strut.min_opening());
        CHECK(x <= 1.0);
        CHECK(strut.damper_force_N(v, x) == Approx(std::clamp(wanted, lo, hi)).epsilon(1e-9).margin(1e-6));
      }
    }
  }
}

TEST_CASE("a non-dissipative force opens the valve fully; near v = 0 the command holds") {
  const StrutModel strut(front_strut(), 5.3e5, kT0_K);
  CHECK(strut.opening_for_force(-1.0e4, 0.3, 0.4) == 1.0);
  CHECK(strut.opening_for_force(1.0e4, -0.3, 0.4) == 1.0);
  CHECK(strut.opening_for_force(0.0, 0.3, 0.4) == 1.0);
  // The hold rule comes first, whatever the force.
  CHECK(strut.opening_for_force(1.0e4, 5e-5, 0.37) == 0.37);
  CHECK(strut.opening_for_force(-1.0e4, -9e-5, 0.37) == 0.37);
  CHECK(strut.opening_for_force(1.0e4, 2e-4, 0.37) != 0.37);
}

// ---------------------------------------------------------------- bump stops

TEST_CASE("bump stops act beyond both ends of the free stroke and never pull") {
  const StrutModel strut(front_strut(), 5.3e5, kT0_K);
  CHECK(strut.stop_force_N(0.31, 0.2) == Approx(5.0e7 * 0.01 + 5.0e4 * 0.2).epsilon(1e-12));
  CHECK(strut.stop_force_N(-0.01, -0.2) == Approx(5.0e7 * -0.01 + 5.0e4 * -0.2).epsilon(1e-12));
  CHECK(strut.stop_force_N(0.15, 3.0) == 0.0);
  CHECK(strut.stop_force_N(0.0, -3.0) == 0.0);
  CHECK(strut.stop_force_N(0.30, 3.0) == 0.0);
  // Leaving a stop fast: k x + c v changes sign, the elastomer just lets go.
  CHECK(strut.stop_force_N(0.3005, -1.0) == 0.0);
  CHECK(strut.stop_force_N(-0.0005, 1.0) == 0.0);
}

// ---------------------------------------------------------------- linear strut

TEST_CASE("a linear strut is F_static + k (s - s_max/2) + c v at any valve opening") {
  StrutParams p;
  p.type = StrutType::linear;
  p.stroke_m = 0.4;
  p.spring_stiffness_Npm = 2.0e5;
  p.damping_Nspm = 3.0e3;
  const StrutModel strut(p, 1.0e5, kT0_K);
  REQUIRE(strut.feasible());
  CHECK(strut.static_stroke_m() == Approx(0.2));
  CHECK(strut.spring_force_N(0.25) == Approx(1.0e5 + 2.0e5 * 0.05));
  CHECK(strut.spring_rate_Npm(0.1) == 2.0e5);
  CHECK(strut.damper_force_N(0.7, 0.05) == Approx(3.0e3 * 0.7));
  CHECK(strut.damper_force_N(-0.7, 1.0) == Approx(-3.0e3 * 0.7));
  CHECK(strut.opening_for_force(5.0e3, 0.5, 0.3) == 0.3);
  CHECK(!strut.gas_locked(10.0));
  CHECK(strut.stop_force_N(0.41, 0.0) == Approx(5.0e7 * 0.01));
}

// ---------------------------------------------------------------- loader

TEST_CASE("the strut loader reads the reference truck and the optional keys") {
  const TruckParams truck = studies::read_truck(studies::StudyDocument::embedded_reference_truck());
  const StrutParams& rear = truck.strut_rear;
  CHECK(rear.bore_m == 0.32);
  CHECK(rear.rod_m == 0.25);
  CHECK(rear.precharge_Pa == 3.4e6);
  CHECK(rear.gas_volume_m3 == 0.027);
  CHECK(rear.orifice_diameter_m == 0.005);
  CHECK(rear.valve_diameter_m == 0.012);
  CHECK(rear.gas_constants.b_m3_per_mol == 3.05e-5);
  CHECK(truck.strut_front.valve_diameter_m == 0.010);

  std::string text = edit_front_strut("gas_constants", "gas_constants = \"handbook\"");
  text = edit_front_strut(text, "gas_process", "gas_process = \"polytropic\"");
  text = text.replace(text.find("[strut.rear]"), 0,
                      "vdw_b_m3_per_mol = 3.5e-5\npolytropic_exponent = 1.3\n"
                      "flow_exponent = 1.9\nlaminar_damping_Nspm = 1e4\nfriction_force_N = 2e3\n"
                      "friction_velocity_mps = 0.02\nhold_velocity_mps = 2e-4\n"
                      "bumpstop_stiffness_Npm = 4e7\nbumpstop_damping_Nspm = 3e4\n\n");
  const StrutParams front = studies::read_truck(studies::StudyDocument::from_string(text, "t.toml")).strut_front;
  CHECK(front.gas_constants.a_Pa_m6_per_mol2 == 0.137);  // the handbook set
  CHECK(front.gas_constants.b_m3_per_mol == 3.5e-5);     // overridden explicitly
  CHECK(front.gas_process == GasProcess::polytropic);
  CHECK(front.polytropic_exponent == 1.3);
  CHECK(front.flow_exponent == 1.9);
  CHECK(front.laminar_damping_Nspm == 1e4);
  CHECK(front.friction_force_N == 2e3);
  CHECK(front.friction_velocity_mps == 0.02);
  CHECK(front.hold_velocity_mps == 2e-4);
  CHECK(front.bumpstop_stiffness_Npm == 4e7);
  CHECK(front.bumpstop_damping_Nspm == 3e4);
}

TEST_CASE("the handbook-constant variant of the reference truck selects the handbook gas") {
  const auto file = std::filesystem::path(HYDRORIDE_SOURCE_DIR) / "studies" / "struts" / "handbook_gas.toml";
  const TruckParams truck = studies::read_truck(studies::StudyDocument::from_file(file));
  for (const Axle axle : {Axle::front, Axle::rear}) {
    const StrutParams& p = truck.strut(axle);
    CHECK(p.gas_constants.a_Pa_m6_per_mol2 == 0.137);
    CHECK(p.gas_constants.b_m3_per_mol == 3.87e-5);
    const double load_N = static_strut_load_N(truck.load_case("loaded"), axle);
    StrutParams paper = p;
    paper.gas_constants = VanDerWaalsConstants::paper();
    const StrutModel handbook_strut(p, load_N, kT0_K), paper_strut(paper, load_N, kT0_K);
    REQUIRE(handbook_strut.feasible());
    // More attraction per mole: a little more sag, about 1 % of the stroke.
    CHECK(handbook_strut.static_stroke_m() > paper_strut.static_stroke_m());
    CHECK(handbook_strut.static_stroke_m() < paper_strut.static_stroke_m() + 0.02 * p.stroke_m);
  }
}

TEST_CASE("the strut loader names the file, key, value and expectation of a bad value") {
  const auto load = [](const std::string& text) {
    studies::read_truck(studies::StudyDocument::from_string(text, "bad_truck.toml"));
  };
  REQUIRE_THROWS_WITH(load(edit_front_strut("bore_m", "bore_m = -0.28")),
                      Contains("bad_truck.toml: strut.front.bore_m = -0.28: must be > 0"));
  REQUIRE_THROWS_WITH(load(edit_front_strut("rod_m", "rod_m = 0.28")),
                      Contains("strut.front.rod_m = 0.28: must be smaller than bore_m"));
  REQUIRE_THROWS_WITH(load(edit_front_strut("valve_min_opening", "valve_min_opening = 0.0")),
                      Contains("strut.front.valve_min_opening = 0") && Contains("(0, 1]"));
  REQUIRE_THROWS_WITH(load(edit_front_strut("valve_min_opening", "valve_min_opening = 1.5")),
                      Contains("strut.front.valve_min_opening = 1.5") && Contains("(0, 1]"));
  REQUIRE_THROWS_WITH(load(edit_front_strut("check_port_diameter_m", "check_port_diameter_m = 0.012")),
                      Contains("strut.front.check_port_diameter_m = 0.012: must be smaller than the ball"));
  REQUIRE_THROWS_WITH(load(edit_front_strut("precharge_Pa", "")),
                      Contains("bad_truck.toml: strut.front.precharge_Pa: missing"));
  REQUIRE_THROWS_WITH(load(edit_front_strut("orifice_count", "")),
                      Contains("strut.front.orifice_count: missing"));
  REQUIRE_THROWS_WITH(load(edit_front_strut("precharge_Pa", "precharge_Pa = 5e4")),
                      Contains("strut.front.precharge_Pa = 50000: must exceed the atmosphere"));
  REQUIRE_THROWS_WITH(load(edit_front_strut("gas_constants", "gas_constants = \"argon\"")),
                      Contains("strut.front.gas_constants = \"argon\": expected one of: paper, handbook, ideal"));
  REQUIRE_THROWS_WITH(load(edit_front_strut("gas_volume_m3", "gas_volume_m3 = 0.019")),
                      Contains("strut.front.gas_volume_m3 = 0.019: too small") && Contains("lock"));
  REQUIRE_THROWS_WITH(load(edit_front_strut("gas_constants", "vdw_a_Pa_m6_per_mol2 = 1e3\nvdw_b_m3_per_mol = 0")),
                      Contains("strut.front.vdw_a_Pa_m6_per_mol2 = 1000: no van der Waals gas amount"));
  REQUIRE_THROWS_WITH(load(edit_front_strut("orifice_count", "orifice_count = 2.5")),
                      Contains("strut.front.orifice_count = 2.5: expected an integer"));
  REQUIRE_THROWS_WITH(load(edit_front_strut("relief_pressure_Pa", "relief_pressure_Pa = 25e6\nspring_stiffness_Npm = 1e5")),
                      Contains("strut.front.spring_stiffness_Npm") && Contains("unknown key"));
}

TEST_CASE("a linear strut reads k, c and the stroke, and rejects gas keys") {
  const std::string base = reference_truck_text();
  const auto linear_text = [&](const std::string& body) {
    std::string text = base;
    const auto start = text.find("[strut.front]");
    const auto end = text.find("[strut.rear]");
    return text.replace(start, end - start, "[strut.front]\n" + body + "\n");
  };
  const auto read = [](const std::string& text) {
    return studies::read_truck(studies::StudyDocument::from_string(text, "linear.toml")).strut_front;
  };
  const StrutParams p =
      read(linear_text("type = \"linear\"\nstroke_m = 0.4\nspring_stiffness_Npm = 1.6e6\ndamping_Nspm = 1e5\n"));
  CHECK(p.type == StrutType::linear);
  CHECK(p.stroke_m == 0.4);
  CHECK(p.spring_stiffness_Npm == 1.6e6);
  CHECK(p.damping_Nspm == 1e5);
  REQUIRE_THROWS_WITH(read(linear_text("type = \"linear\"\nstroke_m = 0.4\nspring_stiffness_Npm = 1.6e6\n")),
                      Contains("strut.front.damping_Nspm: missing"));
  REQUIRE_THROWS_WITH(read(linear_text("type = \"linear\"\nstroke_m = 0.4\nspring_stiffness_Npm = 1.6e6\n"
                                       "damping_Nspm = 1e5\nprecharge_Pa = 3e6\n")),
                      Contains("strut.front.precharge_Pa = 3000000: applies only to type = \"hydropneumatic\""));
}

// ---------------------------------------------------------------- the command

TEST_CASE("hydroride strut writes both curves and the static state of each load case") {
  // DIR/strut_<axle>_<curve>.csv
  const auto csv = temp_dir() / "fs" / "strut_rear_force_stroke.csv";
  Run run = run_hydroride("strut --axle rear --curve force-stroke --out \"" + (temp_dir() / "fs").string() +
                          "\" --points 101");
  REQUIRE(run.status == 0);
  CHECK(run.err.empty());
  CHECK_THAT(run.out, Contains("loaded, 1080.8, 0.25") && Contains(", 0.834,") && Contains("empty, 288.5, 0.02"));
  const std::string table = read_text(csv);
  CHECK(table.rfind("stroke_m,gas_force_N,gas_pressure_Pa,spring_rate_Npm,stop_force_N\n", 0) == 0);
  CHECK(line_count(table) == 102);

  const auto fv = temp_dir() / "fv" / "strut_front_force_velocity.csv";
  run = run_hydroride("strut --axle front --curve force-velocity --openings 0.05,0.5,1 --out \"" +
                      (temp_dir() / "fv").string() + "\"");
  REQUIRE(run.status == 0);
  const std::string damper = read_text(fv);
  CHECK(damper.rfind("velocity_m_per_s,force_N_opening_0.05,force_N_opening_0.5,force_N_opening_1\n", 0) == 0);
  CHECK(line_count(damper) == 302);
  CHECK_THAT(run.out, Contains("loaded, 532.4, 0.2098, 0.699,"));
}

TEST_CASE("hydroride strut: bad truck files give a one-line error naming file and key") {
  const auto csv = (temp_dir() / "bad").string();
  struct Case {
    const char* file;
    std::string text;
    std::string expected;
  };
  const Case cases[] = {
      {"missing_key.toml", edit_front_strut("gas_volume_m3", ""), "strut.front.gas_volume_m3: missing"},
      {"negative_diameter.toml", edit_front_strut("orifice_diameter_m", "orifice_diameter_m = -0.004"),
       "strut.front.orifice_diameter_m = -0.004: must be > 0"},
      {"non_numeric.toml", edit_front_strut("precharge_Pa", "precharge_Pa = \"high\""),
       "strut.front.precharge_Pa = \"high\": expected a number"},
  };
  for (const auto& c : cases) {
    INFO(c.file);
    const auto path = write_temp(c.file, c.text);
    const Run run = run_hydroride("strut --truck \"" + path.string() + "\" --axle front --curve force-stroke --out \"" + csv + "\"");
    CHECK(run.status != 0);
    CHECK_THAT(run.err, Contains(path.string()) && Contains(c.expected));
    CHECK(line_count(run.err) == 1);
  }
}

TEST_CASE("hydroride strut reports an infeasible load case and fails only when every case is") {
  const auto csv = (temp_dir() / "infeasible").string();
  // 1.2 MPa: the loaded front strut bottoms (0.308 m), the empty one sits at 0.257 m.
  const auto some = write_temp("low_precharge.toml", edit_front_strut("precharge_Pa", "precharge_Pa = 1.2e6"));
  Run run = run_hydroride("strut --truck \"" + some.string() + "\" --axle front --curve force-stroke --out \"" + csv + "\"");
  CHECK(run.status == 0);
  CHECK_THAT(run.out, Contains("loaded, 532.4, infeasible: static stroke") &&
                          Contains("exceeds the free stroke 0.300 m: the precharge") && Contains("empty, 255.8, 0.25"));

  // 0.5 MPa carries neither load (0.337 m loaded, 0.315 m empty).
  const auto none = write_temp("no_precharge.toml", edit_front_strut("precharge_Pa", "precharge_Pa = 0.5e6"));
  run = run_hydroride("strut --truck \"" + none.string() + "\" --axle front --curve force-stroke --out \"" + csv + "\"");
  CHECK(run.status != 0);
  CHECK_THAT(run.err, Contains(none.string()) && Contains("strut.front.precharge_Pa = 500000") &&
                          Contains("infeasible in every load case") && Contains("cannot carry"));
  CHECK(line_count(run.err) == 1);

  run = run_hydroride("strut --axle front --curve force-velocity --openings 0.01 --out \"" + csv + "\"");
  CHECK(run.status != 0);
  CHECK_THAT(run.err, Contains("--openings 0.01: must be within [0.05, 1]"));
  run = run_hydroride("strut --axle front --curve force-velocity --load-case heavy --out \"" + csv + "\"");
  CHECK(run.status != 0);
  CHECK_THAT(run.err, Contains("--load-case heavy: not a load case") &&
                          Contains("empty") && Contains("loaded"));
}
