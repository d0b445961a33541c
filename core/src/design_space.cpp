#include "hydroride/design_space.hpp"

#include <cmath>
#include <stdexcept>

namespace hydroride {

namespace {

std::vector<std::string_view> split(std::string_view key) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string_view::npos ? dot : dot - start));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

double* axle_value(AxleParams& a, std::string_view field) {
  if (field == "unsprung_mass_kg") return &a.unsprung_mass_kg;
  if (field == "tyre_stiffness_Npm") return &a.tyre_stiffness_Npm;
  if (field == "tyre_damping_Nspm") return &a.tyre_damping_Nspm;
  if (field == "strut_spacing_m") return &a.strut_spacing_m;
  return nullptr;
}

double* load_value(LoadCase& l, std::string_view field) {
  if (field == "sprung_mass_kg") return &l.sprung_mass_kg;
  if (field == "front_axle_share") return &l.front_axle_share;
  if (field == "pitch_inertia_kgm2") return &l.pitch_inertia_kgm2;
  if (field == "roll_inertia_kgm2") return &l.roll_inertia_kgm2;
  if (field == "cg_height_m") return &l.cg_height_m;
  return nullptr;
}

double* strut_value(StrutParams& s, std::string_view field) {
  struct Entry { std::string_view name; double StrutParams::*member; };
  static constexpr Entry kEntries[] = {
      {"bore_m", &StrutParams::bore_m},
      {"rod_m", &StrutParams::rod_m},
      {"stroke_m", &StrutParams::stroke_m},
      {"oil_density_kgpm3", &StrutParams::oil_density_kgpm3},
      {"precharge_Pa", &StrutParams::precharge_Pa},
      {"gas_volume_m3", &StrutParams::gas_volume_m3},
      {"precharge_temperature_K", &StrutParams::precharge_temperature_K},
      {"polytropic_exponent", &StrutParams::polytropic_exponent},
      {"orifice_diameter_m", &StrutParams::orifice_diameter_m},
      {"orifice_discharge_coeff", &StrutParams::orifice_discharge_coeff},
      {"check_ball_radius_m", &StrutParams::check_ball_radius_m},
      {"check_port_diameter_m", &StrutParams::check_port_diameter_m},
      {"check_lift_m", &StrutParams::check_lift_m},
      {"check_discharge_coeff", &StrutParams::check_discharge_coeff},
      {"valve_diameter_m", &StrutParams::valve_diameter_m},
      {"valve_discharge_coeff", &StrutParams::valve_discharge_coeff},
      {"valve_min_opening", &StrutParams::valve_min_opening},
      {"valve_time_constant_s", &StrutParams::valve_time_constant_s},
      {"relief_pressure_Pa", &StrutParams::relief_pressure_Pa},
      {"flow_exponent", &StrutParams::flow_exponent},
      {"laminar_damping_Nspm", &StrutParams::laminar_damping_Nspm},
      {"friction_force_N", &StrutParams::friction_force_N},
      {"friction_velocity_mps", &StrutParams::friction_velocity_mps},
      {"bumpstop_stiffness_Npm", &StrutParams::bumpstop_stiffness_Npm},
      {"bumpstop_damping_Nspm", &StrutParams::bumpstop_damping_Nspm},
      {"spring_stiffness_Npm", &StrutParams::spring_stiffness_Npm},
      {"damping_Nspm", &StrutParams::damping_Nspm},
  };
  for (const auto& entry : kEntries) {
    if (entry.name == field) return &(s.*entry.member);
  }
  return nullptr;
}

double* controller_value(ControllerParams& p, std::string_view field) {
  struct Entry { std::string_view name; double ControllerParams::*member; };
  static constexpr Entry kEntries[] = {
      {"passive_opening", &ControllerParams::passive_opening},
      {"c_sky_front_Nspm", &ControllerParams::c_sky_front_Nspm},
      {"c_sky_rear_Nspm", &ControllerParams::c_sky_rear_Nspm},
      {"c_gnd_front_Nspm", &ControllerParams::c_gnd_front_Nspm},
      {"c_gnd_rear_Nspm", &ControllerParams::c_gnd_rear_Nspm},
      {"hybrid_alpha", &ControllerParams::hybrid_alpha},
      {"c_heave_Nspm", &ControllerParams::c_heave_Nspm},
      {"c_pitch_Nmspr", &ControllerParams::c_pitch_Nmspr},
      {"c_roll_Nmspr", &ControllerParams::c_roll_Nmspr},
      {"k_pitch", &ControllerParams::k_pitch},
      {"k_roll", &ControllerParams::k_roll},
  };
  for (const auto& entry : kEntries) {
    if (entry.name == field) return &(p.*entry.member);
  }
  return nullptr;
}

}  // namespace

double* candidate_value(Candidate& candidate, std::string_view key) {
  const auto parts = split(key);
  TruckParams& truck = candidate.truck;
  if (parts[0] == "truck") {
    if (parts.size() == 2) {
      if (parts[1] == "wheelbase_m") return &truck.wheelbase_m;
      if (parts[1] == "pitch_centre_height_m") return &truck.pitch_centre_height_m;
      if (parts[1] == "roll_centre_height_m") return &truck.roll_centre_height_m;
      if (parts[1] == "road_track_m") return &truck.road_track_m;
      return nullptr;
    }
    if (parts.size() == 3 && parts[1] == "front") return axle_value(truck.front, parts[2]);
    if (parts.size() == 3 && parts[1] == "rear") return axle_value(truck.rear, parts[2]);
    if (parts.size() == 4 && parts[1] == "load_case") {
      for (auto& load : truck.load_cases) {
        if (load.name == parts[2]) return load_value(load, parts[3]);
      }
    }
    return nullptr;
  }
  if (parts[0] == "strut" && parts.size() == 3) {
    if (parts[1] == "front") return strut_value(truck.strut_front, parts[2]);
    if (parts[1] == "rear") return strut_value(truck.strut_rear, parts[2]);
    return nullptr;
  }
  if (parts[0] == "controller" && parts.size() == 3 && parts[1] == candidate.controller.name)
    return controller_value(candidate.controller, parts[2]);
  return nullptr;
}

bool is_design_key(const Candidate& base, std::string_view key) {
  Candidate copy = base;
  return candidate_value(copy, key) != nullptr;
}

DesignSpace::DesignSpace(std::vector<DesignVariable> variables, const Candidate& base)
    : variables_(std::move(variables)) {
  for (const auto& v : variables_) {
    if (v.keys.empty()) throw std::invalid_argument(v.name + ": sets no key");
    for (const auto& key : v.keys) {
      if (!is_design_key(base, key))
        throw std::invalid_argument(key + ": not a numeric key of the truck, its struts or the "
                                          "controller being designed");
    }
    if (!(std::isfinite(v.lower) && std::isfinite(v.upper) && v.lower < v.upper))
      throw std::invalid_argument(v.name + ": bounds [" + std::to_string(v.lower) + ", " +
                                  std::to_string(v.upper) + "] must be finite with lower < upper");
    if (v.scale == Scale::log && !(v.lower > 0.0))
      throw std::invalid_argument(v.name + ": a log-scale variable needs lower > 0");
  }
}

double DesignSpace::value_of_unit(int variable, double unit) const {
  const DesignVariable& v = variables_[variable];
  if (v.scale == Scale::log) return v.lower * std::pow(v.upper / v.lower, unit);
  return v.lower + (v.upper - v.lower) * unit;
}

double DesignSpace::unit_of_value(int variable, double value) const {
  const DesignVariable& v = variables_[variable];
  if (v.scale == Scale::log) return std::log(value / v.lower) / std::log(v.upper / v.lower);
  return (value - v.lower) / (v.upper - v.lower);
}

Candidate DesignSpace::apply(const Candidate& base, const double* values) const {
  Candidate candidate = base;
  for (std::size_t i = 0; i < variables_.size(); ++i) {
    for (const auto& key : variables_[i].keys) *candidate_value(candidate, key) = values[i];
  }
  return candidate;
}

std::vector<Candidate> DesignSpace::apply(const Candidate& base, const Eigen::MatrixXd& batch) const {
  if (batch.rows() != dimension())
    throw std::invalid_argument("a batch needs one row per design variable (" +
                                std::to_string(dimension()) + "), not " + std::to_string(batch.rows()));
  std::vector<Candidate> candidates;
  candidates.reserve(batch.cols());
  for (Eigen::Index c = 0; c < batch.cols(); ++c) candidates.push_back(apply(base, batch.col(c).data()));
  return candidates;
}

}  // namespace hydroride
