#include "modes_compare.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hydroride/input_error.hpp"
#include "hydroride/simulate.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/number_text.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

namespace {

using Json = nlohmann::ordered_json;
using studies::number_text;

// The operating point's truck with linear struts: the gas rate at static and the
// equivalent damping of the converged linearisation, per axle.
TruckParams equivalent_linear_truck(const TruckParams& truck, const OperatingPoint& p) {
  TruckParams linear = truck;
  for (const Axle axle : {Axle::front, Axle::rear}) {
    const int left = axle == Axle::front ? front_left : rear_left;
    StrutParams& s = axle == Axle::front ? linear.strut_front : linear.strut_rear;
    s.type = StrutType::linear;
    s.spring_stiffness_Npm = 0.5 * (p.truck.spring_rate_Npm[left] + p.truck.spring_rate_Npm[left + 1]);
    s.damping_Nspm = 0.5 * (p.linear.damper_Nspm[left] + p.linear.damper_Nspm[left + 1]);
  }
  return linear;
}

struct Samples {
  std::vector<double> values;  // one RMS per seed
};

struct Case {
  const OperatingPoint* point;
  std::string dampers;  // "orifice" or "equivalent_linear"
  std::vector<std::pair<std::string, double>> spectral;
  std::map<std::string, Samples> simulated;
  int runs_with_hits = 0, runs_with_lift = 0, failed = 0;
  std::string failure;
};

}  // namespace

std::string compare_with_simulation(const std::string& study_file, const std::vector<std::string>& overrides,
                                    const std::vector<OperatingPoint>& points, int seeds,
                                    const std::filesystem::path& out) {
  std::vector<Case> cases;
  std::vector<Candidate> orifice_candidates, linear_candidates;
  std::vector<std::string> scenario_names;
  for (const auto& p : points) {
    if (p.truck.law != std::string("passive")) {
      std::cout << "Comparison skips " << p.scenario << " / " << p.controller
                << ": the linear model of a " << p.truck.law
                << " law is its ideal active counterpart, not the semi-active damper the simulator runs.\n";
      continue;
    }
    Case orifice{&p, "orifice", spectral_metrics(p.truck, p.linear.rms), {}, 0, 0, 0, ""};
    // The linear-strut truck's spectral RMS, from its own linear model (exact: no iteration).
    const Candidate linear{equivalent_linear_truck(p.candidate.truck, p), p.candidate.controller};
    const LinearTruck lin = linear_truck(linear, p.truck.load_case);
    const EquivalentLinearSystem e = equivalent_linear_system(lin, p.spectrum, p.speed_mps);
    Case linear_case{&p, "equivalent_linear", spectral_metrics(lin, e.rms), {}, 0, 0, 0, ""};
    cases.push_back(std::move(orifice));
    cases.push_back(std::move(linear_case));
    orifice_candidates.push_back(p.candidate);
    linear_candidates.push_back(linear);
    if (std::find(scenario_names.begin(), scenario_names.end(), p.scenario) == scenario_names.end())
      scenario_names.push_back(p.scenario);
  }
  if (cases.empty()) throw InputError("--compare-seeds: no passive controller to compare with the simulator");

  for (int seed = 1; seed <= seeds; ++seed) {
    std::vector<std::string> seeded = overrides;
    for (const auto& name : scenario_names) seeded.push_back("scenario." + name + ".seed=" + std::to_string(seed));
    const studies::Study study = studies::load_study(study_file, seeded);
    for (std::size_t c = 0; c < cases.size(); c += 2) {
      const Scenario* scenario = nullptr;
      for (const auto& s : study.scenarios)
        if (s.name == cases[c].point->scenario) scenario = &s;
      const auto results = simulate_batch(*scenario, {orifice_candidates[c / 2], linear_candidates[c / 2]});
      for (int k = 0; k < 2; ++k) {
        Case& target = cases[c + k];
        const RunResult& r = results[k];
        if (r.status != RunStatus::ok) {
          ++target.failed;
          target.failure = r.reason;
          continue;
        }
        for (const auto& [key, value] : target.spectral) target.simulated[key].values.push_back(r.metric(key));
        target.runs_with_hits += r.metric("bumpstop_hits") > 0;
        target.runs_with_lift += r.metric("wheel_lift_fraction") > 0;
      }
    }
    std::cout << "seed " << seed << " of " << seeds << " simulated\r" << std::flush;
  }
  std::cout << "\n";

  Json root;
  root["seeds"] = seeds;
  root["interval"] =
      "95% Monte Carlo interval of the mean square over the seeds (mean +- 1.96 standard errors), "
      "as RMS";
  Json rows = Json::array();
  std::ostringstream md;
  md << "# Spectral RMS against the simulator (mean over " << seeds << " road seeds)\n\n"
     << "`simulated` is sqrt(mean over seeds of RMS^2); the interval is the 95% Monte Carlo\n"
     << "interval of that mean square, as RMS. `orifice`: the real dampers against their\n"
     << "statistical linearisation; `equivalent_linear`: linear struts with the same rates and\n"
     << "damping, where the spectral result is exact in expectation.\n\n"
     << "| scenario | controller | dampers | metric | spectral | simulated | 95% interval | difference | inside |\n"
     << "|---|---|---|---|---:|---:|---|---:|---|\n";
  for (const auto& c : cases) {
    for (const auto& [key, spectral] : c.spectral) {
      const auto& v = c.simulated.at(key).values;
      const double n = static_cast<double>(v.size());
      double mean = 0, square = 0;
      for (const double x : v) mean += x * x / n;
      for (const double x : v) square += (x * x - mean) * (x * x - mean);
      const double standard_error = n > 1 ? std::sqrt(square / (n - 1) / n) : 0.0;
      const double rms = std::sqrt(mean);
      const double lo = std::sqrt(std::max(0.0, mean - 1.96 * standard_error)),
                   hi = std::sqrt(mean + 1.96 * standard_error);
      const double difference_pct = 100.0 * (spectral / rms - 1.0);
      const bool inside = spectral >= lo && spectral <= hi;
      rows.push_back({{"scenario", c.point->scenario},
                      {"controller", c.point->controller},
                      {"load_case", c.point->truck.load_case},
                      {"dampers", c.dampers},
                      {"metric", key},
                      {"spectral", spectral},
                      {"simulated_rms", rms},
                      {"interval_low", lo},
                      {"interval_high", hi},
                      {"difference_pct", difference_pct},
                      {"inside_interval", inside},
                      {"runs", v.size()},
                      {"runs_with_bumpstop_hits", c.runs_with_hits},
                      {"runs_with_wheel_lift", c.runs_with_lift},
                      {"runs_failed", c.failed}});
      md << "| " << c.point->scenario << " | " << c.point->controller << " | " << c.dampers << " | `" << key
         << "` | " << number_text("%.4g", spectral) << " | " << number_text("%.4g", rms) << " | "
         << number_text("%.4g", lo) << " - " << number_text("%.4g", hi) << " | "
         << number_text("%+.1f", difference_pct)
         << "% | " << (inside ? "yes" : "no") << " |\n";
    }
    if (c.runs_with_hits || c.runs_with_lift || c.failed)
      md << "\n" << c.point->scenario << " / " << c.dampers << ": " << c.runs_with_hits
         << " runs hit a bump stop, " << c.runs_with_lift << " lifted a wheel, " << c.failed
         << " failed (" << c.failure << ")\n\n";
  }
  root["rows"] = std::move(rows);
  studies::write_file_atomically(out / "time_domain_comparison.json", root.dump(2) + "\n");
  studies::write_file_atomically(out / "time_domain_comparison.md", md.str());
  return md.str();
}

}  // namespace hydroride::app
