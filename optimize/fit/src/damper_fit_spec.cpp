// The user's choices of a damper fit: which coefficients are free (FitModel) and the
// robust loss (LossSpec), parsed from the command line's words with one-line errors.
#include <charconv>
#include <cstdio>
#include <cmath>
#include <system_error>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/fit/damper_fit.hpp"

namespace hydroride::optimize {

namespace {

std::string known_keys() {
  std::string out;
  for (std::size_t k = 0; k < kCoefficients; ++k)
    out += (k == 0 ? "" : ", ") + std::string(coefficient_info(k).key);
  return out;
}

}  // namespace

FitModel FitModel::orifice() {
  FitModel model;
  model.name = "orifice";
  model.free[kOrificeDischarge] = model.free[kCheckDischarge] = model.free[kValveDischarge] = true;
  return model;
}

FitModel FitModel::full() {
  FitModel model;
  model.name = "full";
  model.free.fill(true);
  return model;
}

FitModel FitModel::named(std::string_view name) {
  if (name == "orifice") return orifice();
  if (name == "full") return full();
  throw InputError("--model " + std::string(name) +
                   ": unknown model (expected orifice: the discharge coefficients K_d, K_c, K_e; "
                   "or full: those and the flow exponent, laminar damping, friction and relief)");
}

void FitModel::set_free(std::string_view key, bool is_free, std::string_view option) {
  const auto index = coefficient_index(key);
  if (!index) {
    throw InputError(std::string(option) + " " + std::string(key) +
                     ": not a fit coefficient (expected one of " + known_keys() + ")");
  }
  if (free[*index] == is_free) return;
  free[*index] = is_free;
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + string.
  name.append(is_free ? "+" : "-").append(key);
}

std::size_t FitModel::free_count() const {
  std::size_t count = 0;
  for (const bool f : free) count += f ? 1 : 0;
  return count;
}

LossSpec LossSpec::parse(std::string_view text) {
  if (text == "none") return {};
  const auto colon = text.find(':');
  const std::string_view name = text.substr(0, colon);
  LossSpec spec;
  if (name == "huber") {
    spec.kind = LossKind::huber;
  } else if (name == "cauchy") {
    spec.kind = LossKind::cauchy;
  } else if (name == "soft_l1") {
    spec.kind = LossKind::soft_l1;
  } else {
    throw InputError("--loss " + std::string(text) +
                     ": unknown loss (expected none, huber:SCALE_N, cauchy:SCALE_N or soft_l1:SCALE_N)");
  }
  if (colon == std::string_view::npos) {
    throw InputError("--loss " + std::string(text) + ": needs a scale in N, e.g. " + std::string(name) +
                     ":2000 (about 3-5 times the bench's force noise)");
  }
  const std::string_view number = text.substr(colon + 1);
  const char* end = number.data() + number.size();
  const auto [ptr, ec] = std::from_chars(number.data(), end, spec.scale_N);
  if (ec != std::errc() || ptr != end || !std::isfinite(spec.scale_N) || !(spec.scale_N > 0.0)) {
    throw InputError("--loss " + std::string(text) + ": the scale \"" + std::string(number) +
                     "\" must be a number > 0 (N)");
  }
  return spec;
}

std::string LossSpec::text() const {
  if (kind == LossKind::none) return "none";
  char scale[32];
  std::snprintf(scale, sizeof scale, "%g", scale_N);
  const char* name = kind == LossKind::huber ? "huber" : kind == LossKind::cauchy ? "cauchy" : "soft_l1";
  return std::string(name) + ":" + scale;
}

}  // namespace hydroride::optimize
