// The parameter structs (strut, axle, load case, truck, controller) travel as their
// parameter tables list them; the rest field by field, in declaration order. Each
// hand-coded type's tripwires sit above its encoder: the structured binding fails to
// compile when a field is added or removed (the count is exact), the sizeof check when a
// field changes type; both mean "update encode and decode below, then the numbers in the
// tripwire".
#include "hydroride/cluster/codec.hpp"

#include <cstring>
#include <memory>
#include <span>
#include <stdexcept>

#include "hydroride/parameter_tables.hpp"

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

// ---- Parameter structs: every entry of their tables (hydroride/parameter_tables.hpp), in
// the table's order; the tables' own static_asserts hold them to their structs.

template <class S>
void encode_parameters(ByteWriter& out, std::span<const Param<S>> table, const S& s) {
  for (const Param<S>& p : table) {
    switch (p.type) {
      case ParamType::real: out.f64(p.real_of(s)); break;
      case ParamType::count: out.i32(s.*p.count); break;
      case ParamType::choice: out.i32(p.get_choice(s)); break;
      case ParamType::preset: break;  // no member: the values it set travel as reals
    }
  }
}

template <class S>
void decode_parameters(ByteReader& in, std::span<const Param<S>> table, S& s) {
  for (const Param<S>& p : table) {
    switch (p.type) {
      case ParamType::real: p.real_of(s) = in.f64(); break;
      case ParamType::count: s.*p.count = in.i32(); break;
      case ParamType::choice: {
        const std::int32_t k = in.i32();
        if (k < 0 || k >= static_cast<std::int32_t>(p.choices.size()))
          throw std::runtime_error("cluster codec: an enum value out of range (the ranks run different hydroride builds?)");
        p.set_choice(s, k);
        break;
      }
      case ParamType::preset: break;
    }
  }
}

// ---- The truck.

HYDRORIDE_CODEC_SIZE(BodyPoint, 56);
HYDRORIDE_CODEC_SIZE(SnCurve, 24);
HYDRORIDE_CODEC_SIZE(FatigueParams, 144);
[[maybe_unused]] void truck_field_count(const TruckParams& t) {
  [[maybe_unused]] const auto& [p1, p2, p3, p4] = t.points.front();
  [[maybe_unused]] const auto& [f1, f2, f3, f4] = t.fatigue;
  [[maybe_unused]] const auto& [n1, n2, n3] = t.fatigue.channels.front();
}

void encode_truck(ByteWriter& out, const TruckParams& t) {
  encode_parameters(out, truck_parameters(), t);
  for (const AxleParams* a : {&t.front, &t.rear}) encode_parameters(out, axle_parameters(), *a);
  encode_parameters(out, strut_parameters(), t.strut_front);
  encode_parameters(out, strut_parameters(), t.strut_rear);
  out.u64(t.load_cases.size());
  for (const LoadCase& l : t.load_cases) {
    out.str(l.name);
    encode_parameters(out, load_case_parameters(), l);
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
  out.f64(t.fatigue.body_point_wohler_exponent);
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
  decode_parameters(in, truck_parameters(), t);
  for (AxleParams* a : {&t.front, &t.rear}) decode_parameters(in, axle_parameters(), *a);
  decode_parameters(in, strut_parameters(), t.strut_front);
  decode_parameters(in, strut_parameters(), t.strut_rear);
  t.load_cases.resize(element_count(in));
  for (LoadCase& l : t.load_cases) {
    l.name = in.str();
    decode_parameters(in, load_case_parameters(), l);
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
  t.fatigue.body_point_wohler_exponent = in.f64();
  return t;
}

// ---- The controller.

void encode_controller(ByteWriter& out, const ControllerParams& c) {
  out.str(c.name);
  encode_parameters(out, controller_parameters(), c);
}

ControllerParams decode_controller(ByteReader& in) {
  ControllerParams c;
  c.name = in.str();
  decode_parameters(in, controller_parameters(), c);
  return c;
}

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

// ---- The road spectrum of a spectral cell.

HYDRORIDE_CODEC_SIZE(Iso8608Params, 64);
HYDRORIDE_CODEC_SIZE(RoadSpectrum, 88);
[[maybe_unused]] void spectrum_field_count(const RoadSpectrum& r) {
  [[maybe_unused]] const auto& [params, filtered_noise, dx_m, envelope_m] = r;
  [[maybe_unused]] const auto& [c, level, n_min, n_max, w, k, width, harmonics, rho] = r.params;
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

void encode(ByteWriter& out, const RoadSpectrum& r) {
  const Iso8608Params& p = r.params;
  out.i32(p.road_class);
  put_enum(out, p.level);
  for (const double v : {p.n_min_cycles_per_m, p.n_max_cycles_per_m, p.waviness, p.coherence_k, p.track_width_m})
    out.f64(v);
  out.i32(p.harmonics);
  out.f64(p.noise_track_correlation);
  out.i32(r.filtered_noise ? 1 : 0);
  out.f64(r.dx_m);
  out.f64(r.tyre_envelope_m);
}

RoadSpectrum decode_road_spectrum(ByteReader& in) {
  RoadSpectrum r;
  Iso8608Params& p = r.params;
  p.road_class = static_cast<char>(in.i32());
  p.level = get_enum(in, RoadLevel::upper);
  for (double* v : {&p.n_min_cycles_per_m, &p.n_max_cycles_per_m, &p.waviness, &p.coherence_k, &p.track_width_m})
    *v = in.f64();
  p.harmonics = in.i32();
  p.noise_track_correlation = in.f64();
  r.filtered_noise = in.i32() != 0;
  r.dx_m = in.f64();
  r.tyre_envelope_m = in.f64();
  return r;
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
