#include "hydroride/vehicle.hpp"

#include <cmath>
#include <cstdio>
#include <string>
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

double static_corner_load_N(const TruckParams& truck, const LoadCase& load, int corner, double cg_lateral_m) {
  const Axle axle = corner_axle(corner);
  if (cg_lateral_m == 0.0) return static_strut_load_N(load, axle);  // the same bits as before
  const double spacing = truck.axle(axle).strut_spacing_m;
  const double arm = corner_is_left(corner) ? 0.5 * spacing + cg_lateral_m : 0.5 * spacing - cg_lateral_m;
  return 2.0 * static_strut_load_N(load, axle) * arm / spacing;
}

PayloadBody payload_body(const TruckParams& truck, double fraction, double offset_m) {
  const LoadCase* empty = nullptr;
  const LoadCase* loaded = nullptr;
  for (const auto& l : truck.load_cases) {
    if (l.name == "empty") empty = &l;
    if (l.name == "loaded") loaded = &l;
  }
  if (!empty || !loaded)
    throw std::invalid_argument("a payload fraction needs the truck's load cases \"empty\" and \"loaded\"");
  if (!(fraction >= 0.0)) throw std::invalid_argument("the payload fraction must be >= 0");
  const double L = truck.wheelbase_m;
  // CG positions behind the front axle, c = (1 - s) L, and the payload body at p = 1.
  const double m_e = empty->sprung_mass_kg, m_l = loaded->sprung_mass_kg;
  const double c_e = (1.0 - empty->front_axle_share) * L, c_l = (1.0 - loaded->front_axle_share) * L;
  const double h_e = empty->cg_height_m, h_l = loaded->cg_height_m;
  const double m_p = m_l - m_e;
  if (!(m_p > 0.0))
    throw std::invalid_argument("load cases \"empty\" and \"loaded\": the loaded body must be heavier");
  const double c_p = (m_l * c_l - m_e * c_e) / m_p;
  const double h_p = (m_l * h_l - m_e * h_e) / m_p;
  auto sq = [](double v) { return v * v; };
  const double Iyy_p = loaded->pitch_inertia_kgm2 - empty->pitch_inertia_kgm2 -
                       m_e * (sq(c_e - c_l) + sq(h_e - h_l)) - m_p * (sq(c_p - c_l) + sq(h_p - h_l));
  const double Ixx_p = loaded->roll_inertia_kgm2 - empty->roll_inertia_kgm2 - m_e * sq(h_e - h_l) -
                       m_p * sq(h_p - h_l);
  if (!(Iyy_p >= 0.0) || !(Ixx_p >= 0.0))
    throw std::invalid_argument("load cases \"empty\" and \"loaded\" are inconsistent: the payload's own " +
                                std::string(Iyy_p < 0.0 ? "pitch" : "roll") + " inertia comes out negative");
  PayloadBody body;
  // The two cases themselves, bit for bit, when the payload is centred at 0 or 1.
  if (offset_m == 0.0 && (fraction == 0.0 || fraction == 1.0)) {
    body.load = fraction == 0.0 ? *empty : *loaded;
    return body;
  }
  const double m = m_e + fraction * m_p;
  const double c = (m_e * c_e + fraction * m_p * c_p) / m;
  const double h = (m_e * h_e + fraction * m_p * h_p) / m;
  const double y = fraction * m_p * offset_m / m;
  body.load.sprung_mass_kg = m;
  body.load.front_axle_share = 1.0 - c / L;
  body.load.cg_height_m = h;
  body.load.pitch_inertia_kgm2 = empty->pitch_inertia_kgm2 + fraction * Iyy_p + m_e * (sq(c_e - c) + sq(h_e - h)) +
                                 fraction * m_p * (sq(c_p - c) + sq(h_p - h));
  body.load.roll_inertia_kgm2 = empty->roll_inertia_kgm2 + fraction * Ixx_p + m_e * (sq(h_e - h) + sq(y)) +
                                fraction * m_p * (sq(h_p - h) + sq(offset_m - y));
  body.cg_lateral_m = y;
  char name[64];
  std::snprintf(name, sizeof name, "payload %.4g", fraction);
  body.load.name = name;
  return body;
}

}  // namespace hydroride
