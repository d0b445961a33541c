// Field by field, in declaration order. Each type's tripwires sit above its encoder: the
// structured binding fails to compile when a field is added or removed (the count is
// exact), the sizeof check when a field changes type; both mean "update encode and
// decode below, then the numbers in the tripwire".
#include "hydroride/cluster/codec.hpp"

#include <cstring>
#include <memory>
#include <stdexcept>

namespace hydroride::cluster {

// ---- The buffer.

void ByteWriter::raw(const void* data, std::size_t size) {
  const char* bytes = static_cast<const char*>(data);
  bytes_.insert(bytes_.end(), bytes, bytes + size);
}

void ByteWriter::str(const std::string& value) {
  u64(value.size());
  raw(value.data(), value.size());
}

void ByteWriter::f64s(const std::vector<double>& values) {
  u64(values.size());
  raw(values.data(), values.size() * sizeof(double));
}

void ByteReader::raw(void* data, std::size_t size) {
  if (static_cast<std::size_t>(end_ - at_) < size)
    throw std::runtime_error("cluster codec: message ends early (the ranks run different hydroride builds?)");
  std::memcpy(data, at_, size);
  at_ += size;
}

std::size_t ByteReader::count(std::size_t element_size) {
  const std::uint64_t n = u64();
  if (n > static_cast<std::uint64_t>(end_ - at_) / element_size)
    throw std::runtime_error("cluster codec: a count exceeds the message (the ranks run different hydroride builds?)");
  return static_cast<std::size_t>(n);
}

std::uint64_t ByteReader::u64() {
  std::uint64_t value;
  raw(&value, sizeof value);
  return value;
}

std::int32_t ByteReader::i32() {
  std::int32_t value;
  raw(&value, sizeof value);
  return value;
}

double ByteReader::f64() {
  double value;
  raw(&value, sizeof value);
  return value;
}

std::string ByteReader::str() {
  std::string value(count(1), '\0');
  raw(value.data(), value.size());
  return value;
}

std::vector<double> ByteReader::f64s() {
  std::vector<double> values(count(sizeof(double)));
  raw(values.data(), values.size() * sizeof(double));
  return values;
}

namespace {

template <typename Enum>
void put_enum(ByteWriter& out, Enum value) {
  out.i32(static_cast<std::int32_t>(value));
}

template <typename Enum>
Enum get_enum(ByteReader& in, Enum last) {
  const std::int32_t value = in.i32();
  if (value < 0 || value > static_cast<std::int32_t>(last))
    throw std::runtime_error("cluster codec: an enum value out of range (the ranks run different hydroride builds?)");
  return static_cast<Enum>(value);
}

// The byte sizes below are those of x86-64 with libstdc++; elsewhere the exact field
// counts of the structured bindings still guard every type.
#if defined(__x86_64__) && defined(__GLIBCXX__)
#define HYDRORIDE_CODEC_SIZE(type, bytes) \
  static_assert(sizeof(type) == (bytes), #type " changed: update its encode/decode in cluster/src/codec.cpp")
#else
#define HYDRORIDE_CODEC_SIZE(type, bytes) static_assert(true)
#endif

// ---- Struts.

HYDRORIDE_CODEC_SIZE(VanDerWaalsConstants, 16);
HYDRORIDE_CODEC_SIZE(StrutParams, 272);
[[maybe_unused]] void strut_field_count(const StrutParams& p) {
  [[maybe_unused]] const auto& [f1, f2, f3, f4, f5, f6, f7, f8, f9, f10, f11, f12, f13, f14, f15, f16, f17, f18,
                                f19, f20, f21, f22, f23, f24, f25, f26, f27, f28, f29, f30, f31, f32, f33] = p;
  [[maybe_unused]] const auto& [a, b] = p.gas_constants;
}

void encode_strut(ByteWriter& out, const StrutParams& p) {
  put_enum(out, p.type);
  for (const double v : {p.bore_m, p.rod_m, p.stroke_m, p.oil_density_kgpm3, p.precharge_Pa, p.gas_volume_m3,
                         p.precharge_temperature_K, p.gas_constants.a_Pa_m6_per_mol2, p.gas_constants.b_m3_per_mol})
    out.f64(v);
  put_enum(out, p.gas_process);
  out.f64(p.polytropic_exponent);
  out.i32(p.orifice_count);
  out.f64(p.orifice_diameter_m);
  out.f64(p.orifice_discharge_coeff);
  out.i32(p.check_valve_count);
  for (const double v : {p.check_ball_radius_m, p.check_port_diameter_m, p.check_lift_m, p.check_discharge_coeff,
                         p.valve_diameter_m, p.valve_discharge_coeff, p.valve_min_opening, p.valve_time_constant_s,
                         p.relief_pressure_Pa, p.flow_exponent, p.laminar_damping_Nspm, p.friction_force_N,
                         p.friction_velocity_mps, p.hold_velocity_mps, p.bumpstop_stiffness_Npm,
                         p.bumpstop_damping_Nspm, p.spring_stiffness_Npm, p.damping_Nspm})
    out.f64(v);
}

StrutParams decode_strut(ByteReader& in) {
  StrutParams p;
  p.type = get_enum(in, StrutType::linear);
  for (double* v : {&p.bore_m, &p.rod_m, &p.stroke_m, &p.oil_density_kgpm3, &p.precharge_Pa, &p.gas_volume_m3,
                    &p.precharge_temperature_K, &p.gas_constants.a_Pa_m6_per_mol2, &p.gas_constants.b_m3_per_mol})
    *v = in.f64();
  p.gas_process = get_enum(in, GasProcess::polytropic);
  p.polytropic_exponent = in.f64();
  p.orifice_count = in.i32();
  p.orifice_diameter_m = in.f64();
  p.orifice_discharge_coeff = in.f64();
  p.check_valve_count = in.i32();
  for (double* v : {&p.check_ball_radius_m, &p.check_port_diameter_m, &p.check_lift_m, &p.check_discharge_coeff,
                    &p.valve_diameter_m, &p.valve_discharge_coeff, &p.valve_min_opening, &p.valve_time_constant_s,
                    &p.relief_pressure_Pa, &p.flow_exponent, &p.laminar_damping_Nspm, &p.friction_force_N,
                    &p.friction_velocity_mps, &p.hold_velocity_mps, &p.bumpstop_stiffness_Npm,
                    &p.bumpstop_damping_Nspm, &p.spring_stiffness_Npm, &p.damping_Nspm})
    *v = in.f64();
  return p;
}

// ---- The truck.

HYDRORIDE_CODEC_SIZE(AxleParams, 32);
HYDRORIDE_CODEC_SIZE(LoadCase, 72);
HYDRORIDE_CODEC_SIZE(BodyPoint, 56);
HYDRORIDE_CODEC_SIZE(SnCurve, 24);
HYDRORIDE_CODEC_SIZE(FatigueParams, 136);
HYDRORIDE_CODEC_SIZE(TruckParams, 824);
[[maybe_unused]] void truck_field_count(const TruckParams& t) {
  [[maybe_unused]] const auto& [a1, a2, a3, a4] = t.front;
  [[maybe_unused]] const auto& [l1, l2, l3, l4, l5, l6] = t.load_cases.front();
  [[maybe_unused]] const auto& [p1, p2, p3, p4] = t.points.front();
  [[maybe_unused]] const auto& [f1, f2, f3] = t.fatigue;
  [[maybe_unused]] const auto& [n1, n2, n3] = t.fatigue.channels.front();
  [[maybe_unused]] const auto& [t1, t2, t3, t4, t5, t6, t7, t8, t9, t10, t11] = t;
}

void encode_truck(ByteWriter& out, const TruckParams& t) {
  for (const double v : {t.wheelbase_m, t.pitch_centre_height_m, t.roll_centre_height_m, t.road_track_m}) out.f64(v);
  for (const AxleParams* a : {&t.front, &t.rear}) {
    for (const double v : {a->unsprung_mass_kg, a->tyre_stiffness_Npm, a->tyre_damping_Nspm, a->strut_spacing_m})
      out.f64(v);
  }
  encode_strut(out, t.strut_front);
  encode_strut(out, t.strut_rear);
  out.u64(t.load_cases.size());
  for (const LoadCase& l : t.load_cases) {
    out.str(l.name);
    for (const double v : {l.sprung_mass_kg, l.front_axle_share, l.pitch_inertia_kgm2, l.roll_inertia_kgm2,
                           l.cg_height_m})
      out.f64(v);
  }
  out.u64(t.points.size());
  for (const BodyPoint& p : t.points) {
    out.str(p.name);
    for (const double v : {p.x_behind_front_axle_m, p.y_left_m, p.height_m}) out.f64(v);
  }
  out.i32(t.fatigue.enabled ? 1 : 0);
  out.f64(t.fatigue.del_reference_cycles_per_hour);
  for (const SnCurve& n : t.fatigue.channels) {
    for (const double v : {n.wohler_exponent, n.reference_range_N, n.reference_cycles}) out.f64(v);
  }
}

// A count of elements read from a message, bounded so a corrupt count cannot allocate
// without limit.
std::size_t element_count(ByteReader& in) {
  const std::uint64_t n = in.u64();
  if (n > (1u << 20)) throw std::runtime_error("cluster codec: an impossible element count");
  return static_cast<std::size_t>(n);
}

TruckParams decode_truck(ByteReader& in) {
  TruckParams t;
  for (double* v : {&t.wheelbase_m, &t.pitch_centre_height_m, &t.roll_centre_height_m, &t.road_track_m}) *v = in.f64();
  for (AxleParams* a : {&t.front, &t.rear}) {
    for (double* v : {&a->unsprung_mass_kg, &a->tyre_stiffness_Npm, &a->tyre_damping_Nspm, &a->strut_spacing_m})
      *v = in.f64();
  }
  t.strut_front = decode_strut(in);
  t.strut_rear = decode_strut(in);
  t.load_cases.resize(element_count(in));
  for (LoadCase& l : t.load_cases) {
    l.name = in.str();
    for (double* v : {&l.sprung_mass_kg, &l.front_axle_share, &l.pitch_inertia_kgm2, &l.roll_inertia_kgm2,
                      &l.cg_height_m})
      *v = in.f64();
  }
  t.points.resize(element_count(in));
  for (BodyPoint& p : t.points) {
    p.name = in.str();
    for (double* v : {&p.x_behind_front_axle_m, &p.y_left_m, &p.height_m}) *v = in.f64();
  }
  t.fatigue.enabled = in.i32() != 0;
  t.fatigue.del_reference_cycles_per_hour = in.f64();
  for (SnCurve& n : t.fatigue.channels) {
    for (double* v : {&n.wohler_exponent, &n.reference_range_N, &n.reference_cycles}) *v = in.f64();
  }
  return t;
}

// ---- The controller.

HYDRORIDE_CODEC_SIZE(ControllerParams, 128);
[[maybe_unused]] void controller_field_count(const ControllerParams& c) {
  [[maybe_unused]] const auto& [c1, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, c12, c13] = c;
}

void encode_controller(ByteWriter& out, const ControllerParams& c) {
  out.str(c.name);
  put_enum(out, c.law);
  for (const double v : {c.passive_opening, c.c_sky_front_Nspm, c.c_sky_rear_Nspm, c.c_gnd_front_Nspm,
                         c.c_gnd_rear_Nspm, c.hybrid_alpha, c.c_heave_Nspm, c.c_pitch_Nmspr, c.c_roll_Nmspr,
                         c.k_pitch, c.k_roll})
    out.f64(v);
}

ControllerParams decode_controller(ByteReader& in) {
  ControllerParams c;
  c.name = in.str();
  c.law = get_enum(in, ControlLaw::compensated_skyhook);
  for (double* v : {&c.passive_opening, &c.c_sky_front_Nspm, &c.c_sky_rear_Nspm, &c.c_gnd_front_Nspm,
                    &c.c_gnd_rear_Nspm, &c.hybrid_alpha, &c.c_heave_Nspm, &c.c_pitch_Nmspr, &c.c_roll_Nmspr,
                    &c.k_pitch, &c.k_roll})
    *v = in.f64();
  return c;
}

HYDRORIDE_CODEC_SIZE(Candidate, 952);
[[maybe_unused]] void candidate_field_count(const Candidate& c) {
  [[maybe_unused]] const auto& [truck, controller] = c;
}

// ---- The scenario.

HYDRORIDE_CODEC_SIZE(Manoeuvre, 32);
HYDRORIDE_CODEC_SIZE(RoadProfile, 64);
HYDRORIDE_CODEC_SIZE(Scenario, 256);
[[maybe_unused]] void scenario_field_count(const Scenario& s) {
  [[maybe_unused]] const auto& [m1, m2, m3, m4] = s.longitudinal;
  [[maybe_unused]] const auto& [r1, r2, r3, r4] = *s.road;
  [[maybe_unused]] const auto& [s1, s2, s3, s4, s5, s6, s7, s8, s9, s10, s11, s12, s13] = s;
}

void encode_manoeuvre(ByteWriter& out, const Manoeuvre& m) {
  for (const double v : {m.value_mps2, m.start_s, m.hold_s, m.ramp_s}) out.f64(v);
}

Manoeuvre decode_manoeuvre(ByteReader& in) {
  Manoeuvre m;
  for (double* v : {&m.value_mps2, &m.start_s, &m.hold_s, &m.ramp_s}) *v = in.f64();
  return m;
}

// ---- The result.

HYDRORIDE_CODEC_SIZE(RunResult, 64);
[[maybe_unused]] void result_field_count(const RunResult& r) {
  [[maybe_unused]] const auto& [status, reason, metrics] = r;
}

}  // namespace

void encode(ByteWriter& out, const Candidate& candidate) {
  encode_truck(out, candidate.truck);
  encode_controller(out, candidate.controller);
}

Candidate decode_candidate(ByteReader& in) {
  Candidate c;
  c.truck = decode_truck(in);
  c.controller = decode_controller(in);
  return c;
}

void encode_without_road(ByteWriter& out, const Scenario& s) {
  out.str(s.name);
  for (const double v : {s.speed_mps, s.duration_s, s.dt_s, s.warmup_s}) out.f64(v);
  out.str(s.load_case);
  out.f64(s.payload_fraction);
  out.f64(s.payload_offset_m);
  encode_manoeuvre(out, s.longitudinal);
  encode_manoeuvre(out, s.lateral);
  out.f64(s.gas_temperature_K);
  for (const double v : s.initial_displacement) out.f64(v);
}

void encode(ByteWriter& out, const Scenario& s) {
  encode_without_road(out, s);
  out.i32(s.road ? 1 : 0);
  if (!s.road) return;
  out.f64(s.road->x_start_m);
  out.f64(s.road->dx_m);
  out.f64s(s.road->z_left_m);
  out.f64s(s.road->z_right_m);
}

Scenario decode_scenario(ByteReader& in) {
  Scenario s;
  s.name = in.str();
  for (double* v : {&s.speed_mps, &s.duration_s, &s.dt_s, &s.warmup_s}) *v = in.f64();
  s.load_case = in.str();
  s.payload_fraction = in.f64();
  s.payload_offset_m = in.f64();
  s.longitudinal = decode_manoeuvre(in);
  s.lateral = decode_manoeuvre(in);
  s.gas_temperature_K = in.f64();
  for (double& v : s.initial_displacement) v = in.f64();
  if (in.i32() == 0) return s;
  auto road = std::make_shared<RoadProfile>();
  road->x_start_m = in.f64();
  road->dx_m = in.f64();
  road->z_left_m = in.f64s();
  road->z_right_m = in.f64s();
  s.road = std::move(road);
  return s;
}

void encode(ByteWriter& out, const RunResult& r) {
  put_enum(out, r.status);
  out.str(r.reason);
  out.u64(r.metrics.size());
  for (const auto& [name, value] : r.metrics) {
    out.str(name);
    out.f64(value);
  }
}

RunResult decode_run_result(ByteReader& in) {
  RunResult r;
  r.status = get_enum(in, RunStatus::diverged);
  r.reason = in.str();
  r.metrics.resize(element_count(in));
  for (auto& [name, value] : r.metrics) {
    name = in.str();
    value = in.f64();
  }
  return r;
}

}  // namespace hydroride::cluster
