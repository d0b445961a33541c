// Bench data sets (bench_data.hpp): the sign conventions' names, several files as one set,
// and the mirror image of a set.
#include <string>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/fit/bench_data.hpp"

namespace hydroride::optimize {

SignConvention parse_sign_convention(std::string_view text, const std::string& where) {
  if (text == "compression-positive") return SignConvention::compression_positive;
  if (text == "rebound-positive") return SignConvention::rebound_positive;
  throw InputError(where + " = \"" + std::string(text) +
                   "\": expected compression-positive (v > 0 and F > 0 in compression, hydroride's) or "
                   "rebound-positive (v > 0 and F > 0 in rebound, common on dynamometers)");
}

const char* sign_convention_name(SignConvention convention) {
  return convention == SignConvention::rebound_positive ? "rebound-positive" : "compression-positive";
}

BenchData merge_bench_data(const std::vector<BenchData>& parts) {
  if (parts.size() == 1) return parts.front();
  BenchData all;
  bool every_temperature = true;
  for (const auto& part : parts) every_temperature = every_temperature && part.temperature_K.size() == part.size();
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const BenchData& part = parts[p];
    all.source += (p ? " + " : "") + part.source;
    all.files.push_back(part.source);
    all.velocity_mps.insert(all.velocity_mps.end(), part.velocity_mps.begin(), part.velocity_mps.end());
    all.force_N.insert(all.force_N.end(), part.force_N.begin(), part.force_N.end());
    all.opening.insert(all.opening.end(), part.opening.begin(), part.opening.end());
    all.line_numbers.insert(all.line_numbers.end(), part.line_numbers.begin(), part.line_numbers.end());
    all.file_index.insert(all.file_index.end(), part.size(), p);
    // A column only when every sample has it: a half-filled column would misalign.
    if (part.stroke_m.size() == part.size())
      all.stroke_m.insert(all.stroke_m.end(), part.stroke_m.begin(), part.stroke_m.end());
    if (every_temperature)
      all.temperature_K.insert(all.temperature_K.end(), part.temperature_K.begin(), part.temperature_K.end());
    all.opening_measured = all.opening_measured || part.opening_measured;
    if (all.rejected_rows == 0 && part.rejected_rows > 0) all.first_rejection = part.first_rejection;
    all.rejected_rows += part.rejected_rows;
    for (const auto& note : part.notes)
      all.notes.push_back(note.rfind(part.source, 0) == 0 ? note : part.source + ": " + note);
  }
  if (all.stroke_m.size() != all.size()) all.stroke_m.clear();
  all.convention = parts.front().convention;
  return all;
}

BenchData mirrored(const BenchData& data) {
  BenchData other = data;
  for (double& v : other.velocity_mps) v = -v;
  for (double& f : other.force_N) f = -f;
  other.convention = data.convention == SignConvention::rebound_positive ? SignConvention::compression_positive
                                                                         : SignConvention::rebound_positive;
  return other;
}

}  // namespace hydroride::optimize
