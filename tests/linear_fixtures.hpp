// Trucks of linear struts that reduce the 7-DOF model to cases with closed forms: four
// independent quarter cars (docs/model.md 10), and a symmetric half car whose bounce and
// pitch couple.
#pragma once

#include "hydroride/simulate.hpp"
#include "hydroride/vehicle.hpp"

namespace fixtures {

// docs/model.md 10's worked example.
constexpr double kQcSprung_kg = 250.0, kQcUnsprung_kg = 35.0, kQcSpring_Npm = 16.0e3,
                 kQcDamper_Nspm = 1000.0, kQcTyre_Npm = 160.0e3, kQcSpeed_mps = 20.0;

// a = b = L/2 and I_yy = m_s a b: the front and rear corners move independently, each a
// quarter car with sprung mass m_s / 4; pitch and roll centres at the CG (no gravity
// moments). `damper_Nspm` lets a test take the damping out.
inline hydroride::TruckParams quarter_car_truck(double damper_Nspm = kQcDamper_Nspm) {
  using namespace hydroride;
  TruckParams truck;
  truck.wheelbase_m = 2.0;
  truck.pitch_centre_height_m = 1.0;
  truck.roll_centre_height_m = 1.0;
  truck.road_track_m = 1.6;
  LoadCase load;
  load.name = "loaded";
  load.sprung_mass_kg = 4.0 * kQcSprung_kg;
  load.front_axle_share = 0.5;
  load.pitch_inertia_kgm2 = load.sprung_mass_kg * 1.0 * 1.0;
  load.roll_inertia_kgm2 = 400.0;
  load.cg_height_m = 1.0;
  truck.load_cases = {load};
  for (AxleParams* axle : {&truck.front, &truck.rear}) {
    axle->unsprung_mass_kg = kQcUnsprung_kg;
    axle->tyre_stiffness_Npm = kQcTyre_Npm;
    axle->tyre_damping_Nspm = 0.0;
    axle->strut_spacing_m = 1.6;
  }
  for (StrutParams* strut : {&truck.strut_front, &truck.strut_rear}) {
    strut->type = StrutType::linear;
    strut->spring_stiffness_Npm = kQcSpring_Npm;
    strut->damping_Nspm = damper_Nspm;
    strut->stroke_m = 1.0;
  }
  truck.points = {{"front_left_corner", 0.0, 0.8, 1.0}};
  return truck;
}

// A half car: CG 1.2 m behind the front axle of a 3 m wheelbase, different front and rear
// springs, dampers, wheels and tyres, left and right alike, so the symmetric motions
// (bounce, pitch, the axles' wheel hop) are a 4-DOF half car with per-axle values twice a
// corner's. The CG sits `cg_above_pitch_centre_m` above the pitch centre (gravity moment).
struct HalfCar {
  double sprung_kg = 1200.0, pitch_inertia_kgm2 = 1500.0, wheelbase_m = 3.0, a_m = 1.2;
  double k_front_Npm = 20.0e3, k_rear_Npm = 28.0e3;       // per corner
  double c_front_Nspm = 1500.0, c_rear_Nspm = 1800.0;     // per corner
  double mu_front_kg = 40.0, mu_rear_kg = 50.0;           // per corner
  double kt_front_Npm = 180.0e3, kt_rear_Npm = 200.0e3;   // per corner
  double ct_front_Nspm = 100.0, ct_rear_Nspm = 150.0;     // per corner
  double cg_above_pitch_centre_m = 0.3;
};

inline hydroride::TruckParams half_car_truck(const HalfCar& h) {
  using namespace hydroride;
  TruckParams truck;
  truck.wheelbase_m = h.wheelbase_m;
  truck.pitch_centre_height_m = 0.3;
  truck.roll_centre_height_m = 0.6;
  truck.road_track_m = 1.5;
  LoadCase load;
  load.name = "loaded";
  load.sprung_mass_kg = h.sprung_kg;
  load.front_axle_share = (h.wheelbase_m - h.a_m) / h.wheelbase_m;  // b / L
  load.pitch_inertia_kgm2 = h.pitch_inertia_kgm2;
  load.roll_inertia_kgm2 = 500.0;
  load.cg_height_m = truck.pitch_centre_height_m + h.cg_above_pitch_centre_m;
  truck.load_cases = {load};
  truck.front = {h.mu_front_kg, h.kt_front_Npm, h.ct_front_Nspm, 1.5};
  truck.rear = {h.mu_rear_kg, h.kt_rear_Npm, h.ct_rear_Nspm, 1.5};
  truck.strut_front.type = truck.strut_rear.type = StrutType::linear;
  truck.strut_front.spring_stiffness_Npm = h.k_front_Npm;
  truck.strut_rear.spring_stiffness_Npm = h.k_rear_Npm;
  truck.strut_front.damping_Nspm = h.c_front_Nspm;
  truck.strut_rear.damping_Nspm = h.c_rear_Nspm;
  truck.strut_front.stroke_m = truck.strut_rear.stroke_m = 1.0;
  return truck;
}

}  // namespace fixtures
