#include "hydroride/vehicle.hpp"

#include <stdexcept>

#include "hydroride/constants.hpp"

namespace hydroride {

const char* corner_name(int corner) {
  static const char* const names[kCorners] = {"front_left", "front_right", "rear_left",
                                              "rear_right"};
  return names[corner];
}

const char* axle_name(Axle axle) { return axle == Axle::front ? "front" : "rear"; }

const LoadCase& TruckParams::load_case(const std::string& name) const {
  for (const auto& load : load_cases) {
    if (load.name == name) return load;
  }
  throw std::out_of_range("load case '" + name + "' is not defined by the truck");
}

double cg_to_front_axle_m(const TruckParams& truck, const LoadCase& load) {
  return (1.0 - load.front_axle_share) * truck.wheelbase_m;
}

double cg_to_rear_axle_m(const TruckParams& truck, const LoadCase& load) {
  return load.front_axle_share * truck.wheelbase_m;
}

double static_strut_load_N(const LoadCase& load, Axle axle) {
  const double weight_N = load.sprung_mass_kg * kGravity_mps2;
  const double share = axle == Axle::front ? load.front_axle_share : 1.0 - load.front_axle_share;
  return weight_N * share / 2.0;
}

}  // namespace hydroride
