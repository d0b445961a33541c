// The truck (docs/model.md section 2): a rigid body in heave, pitch and roll on four struts,
// each above an unsprung wheel mass on a tyre. Topology here, numbers in data files.
//
// Frame (ISO 8855): x forward, y left, z up; pitch theta nose down +, roll phi left side
// up +. Corner i sits at (x_i, y_i) from the CG: front x = +a, rear x = -b, left
// y = +spacing/2, right y = -spacing/2. Body states are deviations from static
// equilibrium.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hydroride/frame_loads.hpp"
#include "hydroride/strut.hpp"

namespace hydroride {

enum class Axle { front, rear };
enum Corner { front_left = 0, front_right = 1, rear_left = 2, rear_right = 3 };
inline constexpr int kCorners = 4;
inline constexpr Axle corner_axle(int corner) { return corner < 2 ? Axle::front : Axle::rear; }
inline constexpr bool corner_is_left(int corner) { return corner % 2 == 0; }
const char* corner_name(int corner);  // "front_left", ...
const char* axle_name(Axle axle);     // "front", "rear"

// The defaults of these structs are those a truck file gets for a key it leaves out
// (parameter_tables.hpp); a required key's default only shows in `hydroride params`.
struct AxleParams {           // per corner of the axle
  double unsprung_mass_kg = 7000.0;
  double tyre_stiffness_Npm = 6.0e6;
  double tyre_damping_Nspm = 0.0;
  double strut_spacing_m = 4.0;  // lateral distance between the axle's two struts
};

struct LoadCase {
  std::string name = "loaded";
  double sprung_mass_kg = 329000.0;
  double front_axle_share = 0.33;  // share of the sprung weight on the front axle = b / L
  double pitch_inertia_kgm2 = 3.5e6;
  double roll_inertia_kgm2 = 1.8e6;
  double cg_height_m = 3.2;
};

// A named point of the body whose acceleration is reported (cab, sensor mast).
struct BodyPoint {
  std::string name;
  double x_behind_front_axle_m = 0.0;  // negative: ahead of the front axle
  double y_left_m = 0.0;               // from the centreline
  double height_m = 0.0;               // above the ground at static equilibrium
};

struct TruckParams {
  double wheelbase_m = 5.9;
  double pitch_centre_height_m = 0.0;
  double roll_centre_height_m = 0.0;
  double road_track_m = 5.3;  // lateral spacing of the two wheel tracks
  AxleParams front, rear;
  StrutParams strut_front, strut_rear;
  std::vector<LoadCase> load_cases;
  std::vector<BodyPoint> points;
  FatigueParams fatigue;  // S-N settings of the frame metrics (frame_loads.hpp)

  const AxleParams& axle(Axle a) const { return a == Axle::front ? front : rear; }
  const StrutParams& strut(Axle a) const { return a == Axle::front ? strut_front : strut_rear; }
  // Throws std::out_of_range naming the load case when it is not defined.
  const LoadCase& load_case(const std::string& name) const;
};

// CG to front axle a = (1 - share) L, CG to rear axle b = share L.
double cg_to_front_axle_m(const TruckParams& truck, const LoadCase& load);
double cg_to_rear_axle_m(const TruckParams& truck, const LoadCase& load);
// Static load on one strut of the axle: front m_s g b / (2L), rear m_s g a / (2L).
double static_strut_load_N(const LoadCase& load, Axle axle);

// The sprung body with the payload as a variable (docs/model.md 11): the truck's "empty" and
// "loaded" load cases define the payload as a second body; `fraction` scales it (0 =
// empty, 1 = rated, above 1 overload) and `offset_m` moves its CG left (+) of the
// centreline. The body's CG then sits `cg_lateral_m` left of the centreline.
struct PayloadBody {
  LoadCase load;              // mass, axle share, inertias and CG height of the whole body
  double cg_lateral_m = 0.0;  // y_cg, left +
};
// Throws std::invalid_argument naming the load cases when the truck lacks "empty" or
// "loaded", when they are inconsistent (the payload's own inertia comes out negative, or
// it has no mass), or when fraction < 0. Fractions 0 and 1 give the two cases exactly.
PayloadBody payload_body(const TruckParams& truck, double fraction, double offset_m);

// Static load on one corner's strut when the CG sits `cg_lateral_m` left of the
// centreline: the axle's share split by the lever rule, left (t/2 + y_cg)/t, right
// (t/2 - y_cg)/t with t the axle's strut spacing (the plain half when y_cg = 0).
double static_corner_load_N(const TruckParams& truck, const LoadCase& load, int corner, double cg_lateral_m);

}  // namespace hydroride
