// The curves and static states of one axle's strut: the body of `hydroride strut`,
// shared with the Python module so both give the same numbers.
#include "hydroride/studies/strut_curves.hpp"

#include <cmath>

#include "hydroride/constants.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/strut.hpp"
#include "hydroride/studies/number_text.hpp"
#include "hydroride/studies/study_document.hpp"
#include "hydroride/studies/truck_loader.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride::studies {

namespace {

StrutCurve force_velocity(const StrutModel& strut, const StrutRequest& request) {
  StrutCurve curve;
  curve.columns.push_back("velocity_m_per_s");
  for (const double x : request.openings) curve.columns.push_back("force_N_opening_" + number_text("%g", x));
  curve.values.resize(curve.columns.size());
  for (int i = 0; i < request.points; ++i) {
    const double v = request.velocity_max_mps * (2.0 * i / (request.points - 1) - 1.0);
    curve.values[0].push_back(v);
    for (std::size_t k = 0; k < request.openings.size(); ++k)
      curve.values[k + 1].push_back(strut.damper_force_N(v, request.openings[k]));
  }
  return curve;
}

StrutCurve force_stroke(const StrutModel& strut, const StrutRequest& request) {
  StrutCurve curve;
  curve.columns = {"stroke_m", "gas_force_N", "gas_pressure_Pa", "spring_rate_Npm", "stop_force_N"};
  curve.values.resize(curve.columns.size());
  const double margin_m = 0.1 * strut.stroke_max_m();
  const double first_m = -margin_m;
  const double span_m = strut.stroke_max_m() + 2.0 * margin_m;
  for (int i = 0; i < request.points; ++i) {
    const double s = first_m + span_m * i / (request.points - 1);
    curve.values[0].push_back(s);
    curve.values[1].push_back(strut.spring_force_N(s));
    curve.values[2].push_back(strut.gas_pressure_Pa(s));
    curve.values[3].push_back(strut.spring_rate_Npm(s));
    curve.values[4].push_back(strut.stop_force_N(s, 0.0));
  }
  return curve;
}

}  // namespace

StrutReport strut_report(const StrutRequest& request, const OptionName& name) {
  StudyDocument document = request.truck_file.empty() ? StudyDocument::embedded_reference_truck()
                                                      : StudyDocument::from_file(request.truck_file);
  for (const auto& assignment : request.overrides) document.apply_override(assignment);
  const TruckParams truck = read_truck(document);
  if (request.axle != "front" && request.axle != "rear")
    throw InputError(name("axle") + " " + request.axle + ": must be front or rear");
  if (request.curve != "force-velocity" && request.curve != "force-stroke")
    throw InputError(name("curve") + " " + request.curve + ": must be force-velocity or force-stroke");
  const Axle axle = request.axle == "rear" ? Axle::rear : Axle::front;
  const StrutParams& params = truck.strut(axle);
  StrutReport report;
  report.truck_name = document.name();
  report.table = std::string("strut.") + axle_name(axle);

  const LoadCase* chosen = nullptr;
  std::string known;
  for (const auto& load : truck.load_cases) {
    if (load.name == request.load_case) chosen = &load;
    known += (known.empty() ? "" : ", ") + load.name;
  }
  if (!chosen)
    throw InputError(name("load-case") + " " + request.load_case + ": not a load case of " + document.name() +
                     " (defined: " + known + ")");
  if (request.points < 3)
    throw InputError(name("points") + " " + std::to_string(request.points) + ": must be >= 3");
  if (!(request.velocity_max_mps > 0.0))
    throw InputError(name("velocity-max") + " " + number_text("%g", request.velocity_max_mps) + ": must be > 0 m/s");
  for (const double x : request.openings) {
    if (!(x >= params.valve_min_opening && x <= 1.0))
      throw InputError(name("openings") + " " + number_text("%g", x) + ": must be within [" +
                       number_text("%g", params.valve_min_opening) + ", 1] (" + report.table +
                       ".valve_min_opening up to fully open)");
  }

  // The curve: for the chosen load case (the gas law of a polytropic strut is taken
  // through that load's static state; the damper does not depend on the load).
  const StrutModel curve_strut(params, static_strut_load_N(*chosen, axle), params.precharge_temperature_K);
  report.curve = request.curve == "force-velocity" ? force_velocity(curve_strut, request)
                                                   : force_stroke(curve_strut, request);

  const double tyre_Npm = truck.axle(axle).tyre_stiffness_Npm;
  std::string reasons;
  bool any_feasible = false;
  for (const auto& load : truck.load_cases) {
    StrutLoadCaseState state;
    state.name = load.name;
    state.load_N = static_strut_load_N(load, axle);
    const StrutModel strut(params, state.load_N, params.precharge_temperature_K);
    state.feasible = strut.feasible();
    if (!state.feasible) {
      state.reason = strut.reason();
      reasons += (reasons.empty() ? "" : "; ") + load.name + ": " + strut.reason();
    } else {
      any_feasible = true;
      state.static_stroke_m = strut.static_stroke_m();
      state.stroke_use = strut.static_stroke_m() / strut.stroke_max_m();
      state.spring_rate_Npm = strut.spring_rate_Npm(strut.static_stroke_m());
      // sqrt(k/m) with m the sprung mass the strut carries: a quick estimate of the body
      // modes, which the tyre in series lowers.
      const double corner_mass_kg = state.load_N / kGravity_mps2;
      const double series_Npm = state.spring_rate_Npm * tyre_Npm / (state.spring_rate_Npm + tyre_Npm);
      state.strut_frequency_Hz = std::sqrt(state.spring_rate_Npm / corner_mass_kg) / (2.0 * kPi);
      state.series_frequency_Hz = std::sqrt(series_Npm / corner_mass_kg) / (2.0 * kPi);
    }
    report.load_cases.push_back(state);
  }
  if (!any_feasible) {
    const std::string key = report.table + ".precharge_Pa";
    report.infeasible_message = document.origin(key) + ": " + key + " = " + number_text("%g", params.precharge_Pa) +
                                ": the strut is infeasible in every load case (" + reasons + ")";
  }
  return report;
}

}  // namespace hydroride::studies
