// The parameter tables (parameter_table.hpp): one per parameter struct, in the order
// files are written. Adding a parameter is one line in its table (plus its use in the
// physics); the file loader, the design keys, the MPI codec, the fitted-strut writer,
// `hydroride params` and the validation below pick it up. A static_assert beside each
// table counts the struct's members against it, so a member missing from its table does
// not compile.
//
// Structural members are not parameters and stay out of the tables: a load case's and a
// controller's name (their table key in files).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "hydroride/controller.hpp"
#include "hydroride/parameter_table.hpp"
#include "hydroride/strut.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride {

std::span<const Param<StrutParams>> strut_parameters();        // [strut.front], [strut.rear]
std::span<const Param<AxleParams>> axle_parameters();          // [truck.front], [truck.rear]
std::span<const Param<LoadCase>> load_case_parameters();       // [truck.load_case.<name>]
std::span<const Param<TruckParams>> truck_parameters();        // [truck]: its own numbers
std::span<const Param<ControllerParams>> controller_parameters();  // [controller.<name>]

// kGasStrut or kLinearStrut.
inline unsigned strut_kind(const StrutParams& p) {
  return p.type == StrutType::linear ? kLinearStrut : kGasStrut;
}

// What is wrong with a parameter struct: the key and the expectation ("must be > 0"),
// both empty when nothing is. The check of Ceres' Options::IsValid: the table's bounds,
// then the rules between parameters.
struct ParamProblem {
  std::string key;
  std::string expectation;
  explicit operator bool() const { return !key.empty(); }
};

// A strut's bounds for its kind, then: rod_m < bore_m; for a gas strut
// check_port_diameter_m < 2 check_ball_radius_m, and check_lift_m > 0 when it has check
// valves. (Whether the gas can carry a load is a design verdict, StrutModel's.)
ParamProblem strut_parameter_problem(const StrutParams& p);

// Every table as text, for `hydroride params`: each key with its unit, default, bounds,
// kinds, whether files must give it, and its meaning.
std::string parameter_reference();

// The same reference as rows of fields, one table per file table, for the other formats
// of `hydroride params` (the Markdown of docs/reference/params.md).
struct ParameterRow {
  std::string key, unit, default_value, bounds, need, kinds;  // kinds empty for tables without
  std::string meaning;
};
struct ParameterTableRows {
  std::string heading;  // "[strut.front], [strut.rear]"
  bool has_kinds = false;
  std::vector<ParameterRow> rows;
};
std::vector<ParameterTableRows> parameter_reference_rows();

// The table's bounds only (these structs have no rules between their parameters).
template <class S>
ParamProblem table_problem(std::span<const Param<S>> table, const S& s) {
  if (const Param<S>* bad = first_out_of_bounds(table, s, kAnyKind))
    return {std::string(bad->key), bad->expectation()};
  return {};
}

}  // namespace hydroride
