// `hydroride params`: the parameter tables as a reference, one row per key with its
// unit, default (the struct's default member initialiser), bounds, the strut kinds it
// applies to, whether a file must give it, and its meaning; as rows (for the Markdown
// reference) and as the plain text the command prints by default.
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
ParameterTableRows table_rows(const char* heading, std::span<const Param<S>> table, bool has_kinds) {
  ParameterTableRows out{heading, has_kinds, {}};
  const S defaults{};
  for (const auto& p : table) {
    ParameterRow row;
    row.key = std::string(p.key);
    row.unit = std::string(p.unit);
    if (p.type == ParamType::preset) {
      row.default_value = std::string(p.choices.front());
    } else {
      row.default_value = value_text(p, defaults) + (p.sentinel_default ? " (derived)" : "");
    }
    row.bounds = bounds_text(p);
    row.need = need_text(p, has_kinds);
    if (has_kinds) row.kinds = kinds_text(p.kinds);
    row.meaning = std::string(p.meaning);
    out.rows.push_back(std::move(row));
  }
  return out;
}

void append_table(std::string& out, const ParameterTableRows& table) {
  out += table.heading + "\n";
  std::size_t width = 0;
  for (const auto& row : table.rows) width = std::max(width, row.key.size());
  for (const auto& row : table.rows) {
    out += "  " + row.key + std::string(width + 2 - row.key.size(), ' ');
    out += "[" + row.unit + "] default " + row.default_value + "; " + row.bounds + "; " + row.need;
    if (table.has_kinds) out += "; " + row.kinds;
    out += "\n      " + row.meaning + "\n";
  }
  out += "\n";
}

}  // namespace

std::vector<ParameterTableRows> parameter_reference_rows() {
  return {table_rows("[strut.front], [strut.rear]", strut_parameters(), true),
          table_rows("[truck]", truck_parameters(), false),
          table_rows("[truck.front], [truck.rear] (per corner)", axle_parameters(), false),
          table_rows("[truck.load_case.<name>]", load_case_parameters(), false),
          table_rows("[controller.<name>]", controller_parameters(), false)};
}

std::string parameter_reference() {
  std::string out =
      "Parameters of a truck or study file, by table: key [unit] default; bounds; whether a file must\n"
      "give it; for struts, the kinds it applies to (gas: type = \"hydropneumatic\"). Every real key is\n"
      "also a design key and a --set key (strut.front.precharge_Pa, controller.<name>.c_sky_front_Nspm).\n\n";
  for (const auto& table : parameter_reference_rows()) append_table(out, table);
  return out;
}

}  // namespace hydroride
