// Reads one strut table ([strut.front] or [strut.rear]) into StrutParams through the
// strut's parameter table (hydroride/parameter_tables.hpp): every key of the strut's kind,
// checked as it enters, then the rules between keys and the two checks that need the gas
// law (a solvable precharge, no lock before the bump stop). Each bad value throws an
// InputError naming the file, the key, the value and what was expected. The caller's
// finish() rejects keys read by no one.
#include <exception>
#include <string>

#include "hydroride/parameter_tables.hpp"
#include "hydroride/studies/number_text.hpp"
#include "hydroride/studies/parameter_reader.hpp"
#include "hydroride/studies/truck_loader.hpp"

namespace hydroride::studies {

namespace {

// A key of the other strut kind is a mistake worth naming.
[[noreturn]] void fail_other_kind(const TableReader& table, std::string_view key, unsigned kind) {
  if (kind == kLinearStrut) table.fail(key, "applies only to type = \"hydropneumatic\", not to a linear strut");
  table.fail(key, "unknown key for a hydropneumatic strut (it applies only to type = \"linear\")");
}

// The gas amount of the precharge, and the charge's co-volume against its full compression.
void check_gas_state(const TableReader& table, const StrutParams& p) {
  double moles = 0.0;
  try {
    moles = vdw_moles(p.gas_constants, p.precharge_Pa, p.gas_volume_m3, p.precharge_temperature_K);
  } catch (const std::exception&) {
    table.fail("vdw_a_Pa_m6_per_mol2", "no van der Waals gas amount solves the precharge state with a = " +
                                           number_text("%.6g", p.gas_constants.a_Pa_m6_per_mol2) + " and b = " +
                                           number_text("%.6g", p.gas_constants.b_m3_per_mol));
  }
  // The charge must not reach its co-volume before the bump stop, whatever the load.
  const double covolume_m3 = moles * p.gas_constants.b_m3_per_mol;
  const double compressed_m3 = p.gas_volume_m3 - gas_piston_area_m2(p) * p.stroke_m;
  if (!(compressed_m3 > covolume_m3))
    table.fail("gas_volume_m3", "too small: at full compression the gas volume " +
                                    number_text("%.6g", compressed_m3 * 1e3) + " L is not above its co-volume n b = " +
                                    number_text("%.6g", covolume_m3 * 1e3) + " L (the strut would lock)");
}

}  // namespace

StrutParams read_strut_params(TableReader& table) {
  const auto params = strut_parameters();
  StrutParams p;
  read_parameter(table, params, *find_param(params, "type"), p, kAnyKind);
  const unsigned kind = strut_kind(p);
  for (const auto& param : params) {
    if (param.applies_to(kind)) {
      read_parameter(table, params, param, p, kind);
    } else if (table.has(param.key)) {
      fail_other_kind(table, param.key, kind);
    }
  }
  if (const ParamProblem problem = strut_parameter_problem(p)) table.fail(problem.key, problem.expectation);
  if (kind == kGasStrut) check_gas_state(table, p);
  return p;
}

}  // namespace hydroride::studies
