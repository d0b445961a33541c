// The binary codec of what crosses between MPI ranks: candidates, scenarios (with their
// sampled road) and run results. Byte images of the native doubles, so a decoded value
// is the encoded one bit for bit and a run on another rank gives the same numbers; the
// ranks of one job must share the byte order and the double format (every cluster of
// one architecture does). Independent of MPI, so it is tested in every build.
//
// Adding a field to one of these types: the static_asserts in codec.cpp stop the build
// until encode and decode carry the new field, and the round-trip test checks them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hydroride/metrics.hpp"
#include "hydroride/road.hpp"
#include "hydroride/scenario.hpp"
#include "hydroride/simulate.hpp"

namespace hydroride::cluster {

// Appends values to a byte buffer.
class ByteWriter {
 public:
  void u64(std::uint64_t value) { raw(&value, sizeof value); }
  void i32(std::int32_t value) { raw(&value, sizeof value); }
  void f64(double value) { raw(&value, sizeof value); }
  void str(const std::string& value);
  void f64s(const std::vector<double>& values);
  const std::vector<char>& bytes() const { return bytes_; }
  std::vector<char> take() { return std::move(bytes_); }

 private:
  void raw(const void* data, std::size_t size);
  std::vector<char> bytes_;
};

// Reads them back in the same order; a message too short for what is read, or an
// impossible count, throws std::runtime_error (a codec mismatch between ranks, never
// user input).
class ByteReader {
 public:
  ByteReader(const char* data, std::size_t size) : at_(data), end_(data + size) {}
  explicit ByteReader(const std::vector<char>& bytes) : ByteReader(bytes.data(), bytes.size()) {}
  std::uint64_t u64();
  std::int32_t i32();
  double f64();
  std::string str();
  std::vector<double> f64s();
  bool done() const { return at_ == end_; }

 private:
  void raw(void* data, std::size_t size);
  std::size_t count(std::size_t element_size);
  const char* at_;
  const char* end_;
};

void encode(ByteWriter& out, const Candidate& candidate);
void encode(ByteWriter& out, const Scenario& scenario);
void encode(ByteWriter& out, const RunResult& result);
void encode(ByteWriter& out, const RoadSpectrum& spectrum);
Candidate decode_candidate(ByteReader& in);
RoadSpectrum decode_road_spectrum(ByteReader& in);
Scenario decode_scenario(ByteReader& in);
RunResult decode_run_result(ByteReader& in);

// A scenario without its road: what identifies it together with the road's address.
void encode_without_road(ByteWriter& out, const Scenario& scenario);

}  // namespace hydroride::cluster
