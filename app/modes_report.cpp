#include "modes_report.hpp"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/number_text.hpp"

namespace hydroride::app {

namespace {

using Json = nlohmann::ordered_json;
using studies::number_text;

std::string damper_note(const OperatingPoint& p, int corner) {
  switch (p.truck.damper[corner]) {
    case DamperLinearisation::linear: return "linear strut (exact)";
    case DamperLinearisation::statistical:
      return "orifice damper at opening " + number_text("%g", p.truck.valve_opening[corner]) +
             ", statistical linearisation";
    case DamperLinearisation::ideal_active:
      return "ideal linear (active) counterpart of the " + p.truck.law + " law";
  }
  return "";
}

// The input patterns of the frequency responses: weights per wheel, and whether the rear
// wheels follow the front ones L / u later (a road) or not (a single-wheel shaker).
struct InputPattern {
  const char* name;
  std::array<double, kCorners> weight;
  bool road_delay;
};
constexpr InputPattern kPatterns[] = {
    {"in_phase", {1, 1, 1, 1}, true},
    {"anti_phase", {1, -1, 1, -1}, true},
    {"front_left_only", {1, 0, 0, 0}, false},
};

}  // namespace

std::vector<double> FrequencyGrid::frequencies_Hz() const {
  std::vector<double> f;
  for (int k = 0; k < points; ++k)
    f.push_back(points == 1 ? min_Hz : min_Hz * std::pow(max_Hz / min_Hz, static_cast<double>(k) / (points - 1)));
  return f;
}

void write_modes_json(const std::filesystem::path& file, const std::string& study,
                      const std::vector<OperatingPoint>& points) {
  Json root;
  root["study"] = study;
  root["state_vector"] =
      "x = (q, q'), q = (heave_m, pitch_rad, roll_rad, front_left_wheel_m, front_right_wheel_m, "
      "rear_left_wheel_m, rear_right_wheel_m): deviations from static equilibrium (ISO 8855: "
      "pitch nose down +, roll left side up +)";
  root["share"] = "share of the mode's kinetic energy in each coordinate (M_kk |psi_k|^2, sums to 1)";
  root["linearisation_tolerance"] = kLinearisationTolerance;
  Json list = Json::array();
  for (const auto& p : points) {
    Json op;
    op["scenario"] = p.scenario;
    op["controller"] = p.controller;
    op["law"] = p.truck.law;
    op["load_case"] = p.truck.load_case;
    op["speed_mps"] = p.speed_mps;
    op["road"] = p.road;
    op["iterations"] = p.linear.iterations;
    op["converged"] = p.linear.converged;
    op["last_relative_change"] = p.linear.last_change;
    Json struts = Json::object();
    for (int i = 0; i < kCorners; ++i) {
      struts[corner_name(i)] = {
          {"static_stroke_m", p.truck.static_stroke_m[i]},
          {"spring_rate_Npm", p.truck.spring_rate_Npm[i]},
          {"damper", damper_linearisation_name(p.truck.damper[i])},
          {"damper_note", damper_note(p, i)},
          {"damping_Nspm", p.linear.damper_Nspm[i]},
          {"rms_stroke_velocity_mps", p.linear.rms.travel_rate_mps[i]},
      };
    }
    op["struts"] = std::move(struts);
    Json modes = Json::array();
    for (const auto& m : p.modes) {
      Json share = Json::object();
      for (int k = 0; k < kLinearDof; ++k) share[linear_coordinate_name(k)] = m.share[k];
      modes.push_back({{"name", m.name},
                       {"frequency_Hz", m.frequency_Hz},
                       {"damped_frequency_Hz", m.damped_frequency_Hz},
                       {"damping_ratio", m.damping_ratio},
                       {"real_eigenvalue", m.real},
                       {"share", std::move(share)}});
    }
    op["modes"] = std::move(modes);
    list.push_back(std::move(op));
  }
  root["operating_points"] = std::move(list);
  studies::write_file_atomically(file, root.dump(2) + "\n");
}

std::string modes_markdown(const std::string& study, const std::vector<OperatingPoint>& points) {
  std::ostringstream md;
  md << "# Modes of " << study << "\n\n"
     << "Linearised about static equilibrium (docs/model.md 13). Share: the mode's kinetic energy in\n"
     << "each coordinate, in percent. Real eigenvalues (no oscillation) show zeta = 1.\n";
  for (const auto& p : points) {
    md << "\n## " << p.scenario << " / " << p.controller << " (" << p.truck.load_case << ", "
       << p.road << ", " << number_text("%.4g", p.speed_mps * 3.6) << " km/h)\n\n";
    for (int i = 0; i < kCorners; ++i)
      md << "- " << corner_name(i) << ": k = " << number_text("%.4g", p.truck.spring_rate_Npm[i] / 1e3)
         << " kN/m, c = " << number_text("%.4g", p.linear.damper_Nspm[i] / 1e3) << " kN s/m ("
         << damper_note(p, i) << "), RMS stroke velocity "
         << number_text("%.3g", p.linear.rms.travel_rate_mps[i]) << " m/s\n";
    if (p.linear.iterations > 0)
      md << "- statistical linearisation: " << p.linear.iterations << " iterations to a relative change of "
         << number_text("%.2g", p.linear.last_change) << " (tolerance " << number_text("%.0e", kLinearisationTolerance)
         << ")" << (p.linear.converged ? "" : ", NOT converged") << "\n";
    md << "\n| mode | f (Hz) | zeta | heave | pitch | roll | FL | FR | RL | RR |\n"
       << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& m : p.modes) {
      md << "| " << m.name << " | " << number_text("%.3f", m.frequency_Hz) << " | "
         << number_text("%.3f", m.damping_ratio);
      for (int k = 0; k < kLinearDof; ++k) md << " | " << number_text("%.0f", 100.0 * m.share[k]);
      md << " |\n";
    }
  }
  return md.str();
}

void write_spectral_json(const std::filesystem::path& file, const std::vector<OperatingPoint>& points) {
  Json root = Json::object();
  for (const auto& p : points) {
    Json entry = Json::object();
    for (const auto& [key, value] : spectral_metrics(p.truck, p.linear.rms)) entry[key] = value;
    Json per_corner = Json::object();
    for (int i = 0; i < kCorners; ++i)
      per_corner[corner_name(i)] = {{"rms_travel_m", p.linear.rms.travel_m[i]},
                                    {"rms_stroke_velocity_mps", p.linear.rms.travel_rate_mps[i]},
                                    {"rms_dyn_tyre_load_ratio", p.linear.rms.tyre_load_ratio[i]},
                                    {"damping_Nspm", p.linear.damper_Nspm[i]},
                                    {"damper", damper_note(p, i)}};
    entry["corners"] = std::move(per_corner);
    entry["load_case"] = p.truck.load_case;
    entry["iterations"] = p.linear.iterations;
    entry["converged"] = p.linear.converged;
    root[p.scenario][p.controller] = std::move(entry);
  }
  studies::write_file_atomically(file, root.dump(2) + "\n");
}

void write_frequency_response_csv(const std::filesystem::path& file,
                                  const std::vector<OperatingPoint>& points, const FrequencyGrid& grid) {
  // Built whole, then written whole or not at all (atomic_file.hpp).
  std::ostringstream csv;
  // Every operating point has the same truck points (one study), so one header serves.
  csv << "scenario,controller,input,frequency_Hz,heave_acc_mps2_per_m,pitch_acc_radps2_per_m,"
         "roll_acc_radps2_per_m";
  if (!points.empty()) {
    for (const auto& pt : points.front().truck.points)
      csv << "," << pt.name << "_vertical_acc_mps2_per_m," << pt.name << "_lateral_acc_mps2_per_m,"
          << pt.name << "_longitudinal_acc_mps2_per_m";
  }
  for (int i = 0; i < kCorners; ++i) csv << "," << corner_name(i) << "_travel_m_per_m";
  for (int i = 0; i < kCorners; ++i) csv << "," << corner_name(i) << "_dyn_tyre_load_N_per_m";
  csv << "\n";
  const auto frequencies = grid.frequencies_Hz();
  for (const auto& p : points) {
    const double delay_s = p.truck.wheelbase_m / p.speed_mps;
    std::vector<FrequencyResponse> responses;
    for (const double f : frequencies) responses.push_back(frequency_response(p.truck, p.linear.system, f));
    for (const auto& pattern : kPatterns) {
      for (const auto& r : responses) {
        const double f = r.frequency_Hz;
        auto mag = [&](const WheelResponse& h) {
          const double delay = pattern.road_delay ? delay_s : 0.0;
          return number_text("%.8g", std::abs(pattern_response(h, pattern.weight, delay, f)));
        };
        csv << p.scenario << "," << p.controller << "," << pattern.name << "," << number_text("%.8g", f) << ","
            << mag(r.heave_acc) << "," << mag(r.pitch_acc) << "," << mag(r.roll_acc);
        for (const auto& point : r.point_acc) csv << "," << mag(point[0]) << "," << mag(point[1]) << "," << mag(point[2]);
        for (int i = 0; i < kCorners; ++i) csv << "," << mag(r.travel[i]);
        for (int i = 0; i < kCorners; ++i) csv << "," << mag(r.tyre_load[i]);
        csv << "\n";
      }
    }
  }
  studies::write_file_atomically(file, csv.str());
}

}  // namespace hydroride::app
