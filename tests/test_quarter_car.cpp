// The 7-DOF code path reduced to quarter cars against the closed-form (Lyapunov) RMS
// responses to white-noise road velocity (MODEL.md 10, STYLE.md 7).
//
// Reduction: a = b = L/2, I_yy = m_s a b, pitch and roll centres at the CG height and
// the same road on both tracks. Then the front and rear corners move independently,
// each a quarter car with sprung mass m_s / 4, and linear struts (k_s, c_s) on tyres
// k_t without damping make the closed forms exact (up to the road's band limits).
#include <catch2/catch.hpp>

#include <cmath>

#include "hydroride/constants.hpp"
#include "hydroride/simulate.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;

namespace {

// The worked example of MODEL.md 10.
constexpr double kSprung_kg = 250.0, kUnsprung_kg = 35.0, kSpring_Npm = 16.0e3,
                 kDamper_Nspm = 1000.0, kTyre_Npm = 160.0e3, kSpeed_mps = 20.0;

TruckParams quarter_car_truck() {
  TruckParams truck;
  truck.wheelbase_m = 2.0;
  truck.pitch_centre_height_m = 1.0;
  truck.roll_centre_height_m = 1.0;
  truck.road_track_m = 1.6;
  LoadCase load;
  load.name = "loaded";
  load.sprung_mass_kg = 4.0 * kSprung_kg;
  load.front_axle_share = 0.5;
  load.pitch_inertia_kgm2 = load.sprung_mass_kg * 1.0 * 1.0;  // m_s a b decouples the axles
  load.roll_inertia_kgm2 = 400.0;
  load.cg_height_m = 1.0;  // on the pitch and roll centres: no gravity or manoeuvre moments
  truck.load_cases = {load};
  for (AxleParams* axle : {&truck.front, &truck.rear}) {
    axle->unsprung_mass_kg = kUnsprung_kg;
    axle->tyre_stiffness_Npm = kTyre_Npm;
    axle->tyre_damping_Nspm = 0.0;
    axle->strut_spacing_m = 1.6;
  }
  for (StrutParams* strut : {&truck.strut_front, &truck.strut_rear}) {
    strut->type = StrutType::linear;
    strut->spring_stiffness_Npm = kSpring_Npm;
    strut->damping_Nspm = kDamper_Nspm;
    strut->stroke_m = 1.0;  // far from the stops
  }
  truck.points = {{"front_left_corner", 0.0, 0.8, 1.0}};
  return truck;
}

}  // namespace

TEST_CASE("a quarter car on a white-velocity road matches the Lyapunov RMS responses") {
  const double gd_n0 = iso8608_gd_n0_m3('C', RoadLevel::mean);
  const double q = 2.0 * kPi * kPi * 0.1 * 0.1 * gd_n0 * kSpeed_mps;  // road velocity intensity
  REQUIRE(q == Approx(1.0106e-3).epsilon(1e-3));
  const double ms = kSprung_kg, mu = kUnsprung_kg, ks = kSpring_Npm, cs = kDamper_Nspm,
               kt = kTyre_Npm, m = ms + mu;
  const double body_acc = std::sqrt(q * (kt * cs * cs + ks * ks * m) / (2 * cs * ms * ms));
  const double travel = std::sqrt(q * m / (2 * cs));
  const double tyre = std::sqrt(q *
                                (cs * cs * kt * m * m + ks * ks * m * m * m -
                                 2 * ks * kt * ms * mu * m + kt * kt * ms * ms * mu) /
                                (2 * cs * kt * kt * ms * ms));
  REQUIRE(body_acc == Approx(1.372).epsilon(2e-3));  // MODEL.md's worked example
  REQUIRE(travel == Approx(12.00e-3).epsilon(2e-3));
  REQUIRE(tyre == Approx(4.431e-3).epsilon(2e-3));

  // A wide band, so the white-velocity idealisation holds: 0.04 to 100 Hz at 20 m/s.
  Iso8608Params p;
  p.road_class = 'C';
  p.n_min_cycles_per_m = 0.002;
  p.n_max_cycles_per_m = 5.0;
  const double duration_s = 80.0, warmup_s = 5.0;
  auto road = std::make_shared<RoadProfile>(
      iso8608_harmonic(p, -20.0, kSpeed_mps * duration_s + 40.0, 0.05, 11));
  blend_in(*road, 10.0);
  road->z_right_m = road->z_left_m;
  Scenario scenario;
  scenario.road = road;
  scenario.speed_mps = kSpeed_mps;
  scenario.duration_s = duration_s;
  scenario.warmup_s = warmup_s;

  const RunResult result =
      simulate(scenario, {quarter_car_truck(), fixtures::controller(ControlLaw::passive)});
  REQUIRE(result.status == RunStatus::ok);
  const double tyre_static_N = (kSprung_kg + kUnsprung_kg) * kGravity_mps2;
  const double simulated_tyre = result.metric("rms_dyn_tyre_load_ratio") * tyre_static_N / kTyre_Npm;
  CHECK(result.metric("front_left_corner_rms_vertical_acc_mps2") == Approx(body_acc).epsilon(0.03));
  CHECK(result.metric("rms_travel_m") == Approx(travel).epsilon(0.03));
  CHECK(simulated_tyre == Approx(tyre).epsilon(0.03));
  CHECK(result.metric("wheel_lift_fraction") < 1e-3);  // the closed forms assume no lift-off
}
