// The 7-DOF code path reduced to quarter cars against the closed-form (Lyapunov) RMS
// responses to white-noise road velocity (docs/model.md 10, STYLE.md 7).
//
// Reduction (the truck of linear_fixtures.hpp): a = b = L/2, I_yy = m_s a b, pitch and
// roll centres at the CG height and the same road on both tracks. Then the front and rear
// corners move independently, each a quarter car with sprung mass m_s / 4, and linear
// struts (k_s, c_s) on tyres k_t without damping make the closed forms exact (up to the
// road's band limits).
#include <catch2/catch.hpp>

#include <cmath>

#include "hydroride/constants.hpp"
#include "hydroride/simulate.hpp"
#include "linear_fixtures.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;

using fixtures::kQcDamper_Nspm;
using fixtures::kQcSpeed_mps;
using fixtures::kQcSpring_Npm;
using fixtures::kQcSprung_kg;
using fixtures::kQcTyre_Npm;
using fixtures::kQcUnsprung_kg;
using fixtures::quarter_car_truck;

TEST_CASE("a quarter car on a white-velocity road matches the Lyapunov RMS responses") {
  const double gd_n0 = iso8608_gd_n0_m3('C', RoadLevel::mean);
  const double q = 2.0 * kPi * kPi * 0.1 * 0.1 * gd_n0 * kQcSpeed_mps;  // road velocity intensity
  REQUIRE(q == Approx(1.0106e-3).epsilon(1e-3));
  const double ms = kQcSprung_kg, mu = kQcUnsprung_kg, ks = kQcSpring_Npm, cs = kQcDamper_Nspm,
               kt = kQcTyre_Npm, m = ms + mu;
  const double body_acc = std::sqrt(q * (kt * cs * cs + ks * ks * m) / (2 * cs * ms * ms));
  const double travel = std::sqrt(q * m / (2 * cs));
  const double tyre = std::sqrt(q *
                                (cs * cs * kt * m * m + ks * ks * m * m * m -
                                 2 * ks * kt * ms * mu * m + kt * kt * ms * ms * mu) /
                                (2 * cs * kt * kt * ms * ms));
  REQUIRE(body_acc == Approx(1.372).epsilon(2e-3));  // docs/model.md's worked example
  REQUIRE(travel == Approx(12.00e-3).epsilon(2e-3));
  REQUIRE(tyre == Approx(4.431e-3).epsilon(2e-3));

  // A wide band, so the white-velocity idealisation holds: 0.04 to 100 Hz at 20 m/s.
  Iso8608Params p;
  p.road_class = 'C';
  p.n_min_cycles_per_m = 0.002;
  p.n_max_cycles_per_m = 5.0;
  const double duration_s = 80.0, warmup_s = 5.0;
  auto road = std::make_shared<RoadProfile>(
      iso8608_harmonic(p, -20.0, kQcSpeed_mps * duration_s + 40.0, 0.05, 11));
  blend_in(*road, 10.0);
  road->z_right_m = road->z_left_m;
  Scenario scenario;
  scenario.road = road;
  scenario.speed_mps = kQcSpeed_mps;
  scenario.duration_s = duration_s;
  scenario.warmup_s = warmup_s;

  const RunResult result =
      simulate(scenario, {quarter_car_truck(), fixtures::controller(ControlLaw::passive)});
  REQUIRE(result.status == RunStatus::ok);
  const double tyre_static_N = (kQcSprung_kg + kQcUnsprung_kg) * kGravity_mps2;
  const double simulated_tyre = result.metric("rms_dyn_tyre_load_ratio") * tyre_static_N / kQcTyre_Npm;
  CHECK(result.metric("front_left_corner_rms_vertical_acc_mps2") == Approx(body_acc).epsilon(0.03));
  CHECK(result.metric("rms_travel_m") == Approx(travel).epsilon(0.03));
  CHECK(simulated_tyre == Approx(tyre).epsilon(0.03));
  CHECK(result.metric("wheel_lift_fraction") < 1e-3);  // the closed forms assume no lift-off
}
