// The sign-convention check of a damper fit (damper_fit.hpp): the same fit of the data
// mirrored. A table recorded rebound-positive and read as compression-positive puts the
// check valves' soft side where the model has the stiff one, and fits far worse than its
// mirror image (R^2 0.73 against 0.99 for a production damper).

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/fit/damper_fit.hpp"
#include "hydroride/studies/number_text.hpp"

namespace hydroride::optimize {

using studies::number_text;

void check_sign_convention(const StrutParams& strut, const BenchData& data, const FitOptions& options,
                           DamperFit& fit) {
  fit.convention = sign_convention_name(data.convention);
  DamperFit other;
  try {
    other = fit_damper(strut, mirrored(data), options);
  } catch (const InputError&) {
    return;  // the mirror cannot be fitted (no coefficient left free): nothing to compare
  }
  fit.r2_mirrored = other.r2;
  fit.rmse_mirrored_N = other.rmse_N;
  fit.mirrored_fits_better = (1.0 - other.r2) < 0.5 * (1.0 - fit.r2) && other.r2 >= fit.r2 + 0.01;
  if (!fit.mirrored_fits_better) return;
  const char* other_name = sign_convention_name(data.convention == SignConvention::rebound_positive
                                                    ? SignConvention::compression_positive
                                                    : SignConvention::rebound_positive);
  fit.warnings.push_back("the data fit R^2 " + number_text("%.3f", other.r2) +
                         " mirrored (velocity and force negated) against R^2 " + number_text("%.3f", fit.r2) +
                         " as read (" + fit.convention + "): is the table " + other_name +
                         "? If so, fit it with --convention " + other_name);
}

}  // namespace hydroride::optimize
