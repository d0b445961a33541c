// `hydroride params`: the parameter tables as a reference, one line per key with its
// unit, default (the struct's default member initialiser), bounds, the strut kinds it
// applies to, whether a file must give it, and its meaning.
#include <algorithm>
#include <string>
#include <vector>

#include "hydroride/parameter_tables.hpp"

namespace hydroride {

namespace {

std::string kinds_text(unsigned kinds) {
  if (kinds == kAnyKind) return "both";
  return kinds == kGasStrut ? "gas" : "linear";
}

template <class S>
std::string bounds_text(const Param<S>& p) {
  if (p.type == ParamType::choice || p.type == ParamType::preset) {
    std::string names;
    for (const auto name : p.choices) names += (names.empty() ? "" : " | ") + std::string(name);
    return names;
  }
  std::string text = p.expectation();
  if (text.rfind("must be ", 0) == 0) text.erase(0, 8);
  return text;
}

template <class S>
std::string need_text(const Param<S>& p, bool has_kinds) {
  if (p.required_for == kAnyKind || (!has_kinds && p.required_for != 0)) return "required";
  if (p.required_for != 0) return "required (" + kinds_text(p.required_for) + ")";
  if (!p.required_if.empty()) return "required if " + std::string(p.required_if) + " > 0";
  return "optional";
}

template <class S>
void append_table(std::string& out, const char* heading, std::span<const Param<S>> table, bool has_kinds) {
  out += heading;
  out += "\n";
  const S defaults{};
  std::size_t width = 0;
  for (const auto& p : table) width = std::max(width, p.key.size());
  for (const auto& p : table) {
    std::string line = "  " + std::string(p.key) + std::string(width + 2 - p.key.size(), ' ');
    line += "[" + std::string(p.unit) + "] ";
    if (p.type == ParamType::preset) {
      line += "default " + std::string(p.choices.front());
    } else if (p.sentinel_default) {
      line += "default " + value_text(p, defaults) + " (derived)";
    } else {
      line += "default " + value_text(p, defaults);
    }
    line += "; " + bounds_text(p) + "; " + need_text(p, has_kinds);
    if (has_kinds) line += "; " + kinds_text(p.kinds);
    line += "\n      " + std::string(p.meaning) + "\n";
    out += line;
  }
  out += "\n";
}

}  // namespace

std::string parameter_reference() {
  std::string out =
      "Parameters of a truck or study file, by table: key [unit] default; bounds; whether a file must\n"
      "give it; for struts, the kinds it applies to (gas: type = \"hydropneumatic\"). Every real key is\n"
      "also a design key and a --set key (strut.front.precharge_Pa, controller.<name>.c_sky_front_Nspm).\n\n";
  append_table(out, "[strut.front], [strut.rear]", strut_parameters(), true);
  append_table(out, "[truck]", truck_parameters(), false);
  append_table(out, "[truck.front], [truck.rear] (per corner)", axle_parameters(), false);
  append_table(out, "[truck.load_case.<name>]", load_case_parameters(), false);
  append_table(out, "[controller.<name>]", controller_parameters(), false);
  return out;
}

}  // namespace hydroride
