// Writers of `hydroride fit`'s files (damper_fit_output.hpp).
#include "hydroride/optimize/fit/damper_fit_output.hpp"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "hydroride/input_error.hpp"
#include "hydroride/parameter_tables.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/version.hpp"

namespace hydroride::optimize {

namespace {

using Json = nlohmann::ordered_json;

Json number_or_null(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json coefficients_json(const DamperCoefficients<double>& c) {
  Json out = Json::object();
  for (std::size_t k = 0; k < kCoefficients; ++k) out[std::string(coefficient_info(k).key)] = c[k];
  return out;
}

// The shortest text that reads back as the same double, always a TOML float.
std::string toml_float(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string toml_key(std::string_view key) {
  const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  if (bare) return std::string(key);
  std::ostringstream quoted;
  quoted << toml::toml_formatter(toml::value<std::string>(std::string(key)));
  return quoted.str();
}

// A table as TOML, its values before its sub-tables, floats in their shortest exact form
// (toml++ itself prints 5.3 as 5.2999999999999998); strings and arrays as toml++ does.
void write_toml_table(std::ostream& out, const toml::table& table, const std::string& path) {
  bool header = false;
  for (auto&& [key, node] : table) {
    if (node.is_table()) continue;
    if (!header) out << "[" << path << "]\n";
    header = true;
    out << toml_key(key.str()) << " = ";
    if (const auto* real = node.as_floating_point()) {
      out << toml_float(real->get());
    } else {
      out << toml::toml_formatter(node);
    }
    out << "\n";
  }
  if (header) out << "\n";
  for (auto&& [key, node] : table) {
    if (const auto* sub = node.as_table()) write_toml_table(out, *sub, path + "." + toml_key(key.str()));
  }
}

}  // namespace

void write_fit_json(const std::filesystem::path& file, const DamperFit& fit, const FitProvenance& from) {
  Json root = Json::object();
  root["bench_file"] = from.bench_file;
  root["strut_file"] = from.strut_file;
  root["axle"] = from.axle;
  root["model"] = fit.model_name;
  root["loss"] = fit.loss;
  Json coefficients = Json::object();
  for (std::size_t k = 0; k < fit.coefficients.size(); ++k) {
    const CoefficientEstimate& c = fit.coefficients[k];
    Json entry = Json::object();
    entry["symbol"] = std::string(coefficient_info(k).symbol);
    entry["free"] = c.free;
    entry["initial"] = c.initial;
    entry["value"] = c.value;
    entry["std_error"] = number_or_null(c.std_error);
    entry["ci95"] = std::isfinite(c.ci95_low) ? Json::array({c.ci95_low, c.ci95_high}) : Json(nullptr);
    entry["at_bound"] = c.at_bound;
    coefficients[c.key] = entry;
  }
  root["coefficients"] = coefficients;
  root["rmse_N"] = fit.rmse_N;
  root["rmse_inliers_N"] = fit.rmse_inliers_N;
  root["r2"] = fit.r2;
  root["max_residual_N"] = fit.max_residual_N;
  root["residual_sigma_N"] = fit.residual_sigma_N;
  root["samples_used"] = fit.samples_used;
  root["samples_rejected"] = fit.samples_rejected;
  root["outliers"] = fit.outliers;
  root["termination"] = fit.termination;
  root["converged"] = fit.converged;
  root["solver_report"] = fit.solver_report;
  Json starts = Json::array();
  for (const auto& start : fit.starts) {
    starts.push_back({{"initial", coefficients_json(start.initial)},
                      {"solution", coefficients_json(start.solution)},
                      {"initial_cost", start.initial_cost},
                      {"final_cost", start.final_cost},
                      {"termination", start.termination},
                      {"iterations", start.iterations}});
  }
  root["starts"] = starts;
  root["best_start"] = fit.best_start;
  root["correlation"] = {{"keys", fit.correlation_keys}, {"matrix", fit.correlation}};
  root["warnings"] = fit.warnings;
  root["notes"] = fit.notes;
  root["convention"] = fit.convention;
  root["mirrored"] = {{"r2", number_or_null(fit.r2_mirrored)},
                      {"rmse_N", number_or_null(fit.rmse_mirrored_N)},
                      {"fits_better", fit.mirrored_fits_better}};
  Json files = Json::array();
  for (const auto& bench : from.bench_files)
    files.push_back({{"file", bench.file},
                     {"samples", bench.samples},
                     {"opening", number_or_null(bench.opening)},
                     {"temperature_K", number_or_null(bench.temperature_K)}});
  root["bench_files"] = files;
  studies::write_stamped_json(file, root);
}

std::string strut_toml(const StrutParams& p) {
  // Every key of the strut's kind, in its parameter table's order. The van der Waals
  // constants go as explicit numbers (they override any named set and read back exactly),
  // so the named set itself is not written.
  std::ostringstream out;
  const unsigned kind = strut_kind(p);
  for (const Param<StrutParams>& param : strut_parameters()) {
    if (!param.applies_to(kind)) continue;
    switch (param.type) {
      case ParamType::real: out << param.key << " = " << toml_float(param.real_of(p)) << "\n"; break;
      case ParamType::count: out << param.key << " = " << p.*param.count << "\n"; break;
      case ParamType::choice: out << param.key << " = \"" << param.choices[param.get_choice(p)] << "\"\n"; break;
      case ParamType::preset: break;
    }
  }
  return out.str();
}

void write_fitted_truck_toml(const std::filesystem::path& file, const studies::StudyDocument& document,
                             const TruckParams& truck, const std::vector<std::string>& comment) {
  studies::AtomicFile file_out(file);
  std::ostream& out = file_out.stream();
  for (const auto& line : comment) out << "# " << line << "\n";
  out << "\n";
  if (const auto* truck_table = document.root().get_as<toml::table>("truck"))
    write_toml_table(out, *truck_table, "truck");
  out << "[strut.front]\n" << strut_toml(truck.strut_front) << "\n";
  out << "[strut.rear]\n" << strut_toml(truck.strut_rear);
  file_out.commit();
}

void write_fit_samples_csv(const std::filesystem::path& file, const BenchData& data, const DamperFit& fit) {
  studies::AtomicFile file_out(file);
  std::ostream& out = file_out.stream();
  out << "velocity_m_per_s,valve_opening,force_N,model_force_N,residual_N,outlier,bench_file\n";
  char row[192];
  for (std::size_t i = 0; i < data.size(); ++i) {
    const bool outlier = std::abs(fit.residual_N[i]) > 3.0 * fit.residual_sigma_N;
    const std::size_t file = i < data.file_index.size() ? data.file_index[i] : 0;
    std::snprintf(row, sizeof row, "%.10g,%.10g,%.10g,%.10g,%.10g,%d,%zu\n", data.velocity_mps[i], data.opening[i],
                  data.force_N[i], fit.model_force_N[i], fit.residual_N[i], outlier ? 1 : 0, file);
    out << row;
  }
  file_out.commit();
}

void write_fit_curve_csv(const std::filesystem::path& file, const StrutModel& fitted,
                         const std::vector<double>& openings, double velocity_max_mps, int points) {
  studies::AtomicFile file_out(file);
  std::ostream& out = file_out.stream();
  out << "velocity_m_per_s";
  char cell[64];
  for (const double x : openings) {
    std::snprintf(cell, sizeof cell, ",force_N_opening_%g", x);
    out << cell;
  }
  out << "\n";
  for (int i = 0; i < points; ++i) {
    const double v = velocity_max_mps * (2.0 * i / (points - 1) - 1.0);
    std::snprintf(cell, sizeof cell, "%.10g", v);
    out << cell;
    for (const double x : openings) {
      std::snprintf(cell, sizeof cell, ",%.10g", fitted.damper_force_N(v, x));
      out << cell;
    }
    out << "\n";
  }
  file_out.commit();
}

std::vector<double> curve_openings(const BenchData& data) {
  std::vector<double> sorted = data.opening;
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> distinct = sorted;
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  constexpr std::size_t kMaxCurves = 6;
  if (distinct.size() <= kMaxCurves) return distinct;
  // A bench that sweeps the opening continuously: the curves of six quantiles.
  std::vector<double> quantiles;
  for (std::size_t q = 0; q < kMaxCurves; ++q)
    quantiles.push_back(sorted[(sorted.size() - 1) * (2 * q + 1) / (2 * kMaxCurves)]);
  return quantiles;
}

}  // namespace hydroride::optimize
