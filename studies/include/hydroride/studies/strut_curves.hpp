// One axle's strut as a user asks for it (`hydroride strut`, the Python module's
// strut_curve()): its curves as named columns, and each load case's static state, from
// a truck file (or the embedded reference truck) with overrides. Options are named in
// messages through OptionName (studies/road_request.hpp).
#pragma once

#include <string>
#include <vector>

#include "hydroride/studies/road_request.hpp"

namespace hydroride::studies {

struct StrutRequest {
  std::string truck_file;               // "": the embedded reference truck
  std::vector<std::string> overrides;   // "key=value"
  std::string axle = "front";           // or "rear"
  std::string curve = "force-velocity"; // or "force-stroke"
  std::vector<double> openings{0.05, 0.25, 0.5, 0.75, 1.0};
  std::string load_case = "loaded";
  double velocity_max_mps = 1.5;
  int points = 301;
};

// Columns with units in their names, one value per row each.
//   force-velocity: velocity_m_per_s, force_N_opening_<x_e> per opening: the damper
//     alone (no spring, no stop), velocity swept -v..v (> 0 when the strut shortens);
//   force-stroke: stroke_m, gas_force_N, gas_pressure_Pa, spring_rate_Npm, stop_force_N
//     over the free stroke and 10 % of it into each stop, at rest.
struct StrutCurve {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  // [column][row]
};

// A load case's static state of the strut; the numbers are 0 when it is infeasible.
struct StrutLoadCaseState {
  std::string name;
  double load_N = 0.0;
  bool feasible = false;
  std::string reason;  // why not feasible
  double static_stroke_m = 0.0;
  double stroke_use = 0.0;  // static stroke over the free stroke
  double spring_rate_Npm = 0.0;
  double strut_frequency_Hz = 0.0;   // sqrt(k / m) / (2 pi), m = static load / g
  double series_frequency_Hz = 0.0;  // the same with the tyre in series
};

struct StrutReport {
  std::string truck_name;  // the truck document's name, for messages
  std::string table;       // "strut.front" or "strut.rear"
  StrutCurve curve;
  std::vector<StrutLoadCaseState> load_cases;
  // Non-empty when the strut is infeasible in every load case: the command line's
  // one-line error naming the precharge and each load case's reason.
  std::string infeasible_message;
};

// Reads the truck, checks the request (InputError naming the option) and computes the
// curve and the load cases' states.
StrutReport strut_report(const StrutRequest& request, const OptionName& name);

}  // namespace hydroride::studies
