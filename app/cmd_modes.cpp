// `hydroride modes`: the linear analysis of a study's designs. Each (ISO 8608 scenario,
// controller) pair is an operating point: the truck linearised about its static state
// under the scenario's load case, its orifice dampers statistically linearised on the
// scenario's road. Writes the modes, the frequency responses and the spectral RMS; no
// time simulation.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "design_file.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/run_budget.hpp"
#include "hydroride/studies/study.hpp"
#include "study_lookup.hpp"
#include "modes_compare.hpp"
#include "modes_report.hpp"

namespace hydroride::app {

namespace {

struct ModesOptions {
  std::string study;
  std::string out;  // empty: runs/modes/<study name>
  std::vector<std::string> overrides;
  std::string design;
  std::vector<std::string> scenarios;
  FrequencyGrid grid;
  int compare_seeds = 0;
  double budget = 1.0;
};

std::string road_text(const RoadSpectrum& r) {
  const char* level = road_level_name(r.params.level);
  return std::string("ISO 8608 class ") + r.params.road_class + " (" + level + ", " +
         (r.filtered_noise ? "filtered noise" : "harmonic") + ")";
}

struct ChosenScenario {
  const Scenario* scenario;
  RoadSpectrum road;
};

// The study's scenarios to analyse: those named (each must be an ISO 8608 road), or
// every ISO 8608 scenario of the study.
// Scenarios left out are noted in `notes`, printed once the analysis has succeeded (an
// error stays one line).
std::vector<ChosenScenario> chosen_scenarios(const studies::Study& study, const ModesOptions& options,
                                             std::vector<std::string>& notes) {
  std::vector<ChosenScenario> chosen;
  if (options.scenarios.empty()) {
    for (std::size_t k = 0; k < study.scenarios.size(); ++k) {
      if (study.road_spectra[k]) chosen.push_back({&study.scenarios[k], *study.road_spectra[k]});
      else notes.push_back("Scenario " + study.scenarios[k].name + " skipped: its road is not an ISO 8608 random road.");
    }
    if (chosen.empty())
      throw InputError(options.study + ": no ISO 8608 scenario ([scenario.<name>] road = \"iso8608\") to "
                       "linearise on; the spectral analysis needs a road spectrum");
    return chosen;
  }
  for (const auto& name : options.scenarios) {
    std::size_t k = 0;
    while (k < study.scenarios.size() && study.scenarios[k].name != name) ++k;
    if (k == study.scenarios.size())
      throw InputError("--scenario " + name + ": the study defines no such scenario");
    if (!study.road_spectra[k])
      throw InputError("--scenario " + name + ": its road is not road = \"iso8608\"; the spectral "
                       "analysis needs an ISO 8608 road spectrum");
    chosen.push_back({&study.scenarios[k], *study.road_spectra[k]});
  }
  return chosen;
}

void run_modes(const ModesOptions& options) {
  const FrequencyGrid& grid = options.grid;
  if (!(grid.min_Hz > 0.0 && std::isfinite(grid.min_Hz)))
    throw InputError("--f-min-Hz = " + std::to_string(grid.min_Hz) + ": must be a finite number > 0");
  if (!std::isfinite(grid.max_Hz))
    throw InputError("--f-max-Hz = " + std::to_string(grid.max_Hz) + ": must be a finite number");
  if (!(grid.max_Hz > grid.min_Hz))
    throw InputError("--f-max-Hz = " + std::to_string(grid.max_Hz) + ": must exceed --f-min-Hz = " +
                     std::to_string(grid.min_Hz) + " (the frequency range is empty)");
  // DIR takes four files: a file in its place is a bad --out, said before any work.
  const std::filesystem::path requested(options.out);
  std::error_code ignored;
  if (std::filesystem::exists(requested, ignored) && !std::filesystem::is_directory(requested, ignored))
    throw InputError("--out " + options.out + ": is a file, expected a directory (modes writes four files into it)");
  studies::check_budget_scale(options.budget);
  const studies::RunBudget budget{options.budget};
  studies::Study study = studies::load_study(options.study, options.overrides, budget);
  if (study.controllers.empty())
    throw InputError(options.study + ": the study defines no [controller.<name>] table");
  // --compare-seeds simulates each passive point on that many roads, twice.
  studies::check_work(options.study + ": modes --compare-seeds",
                      studies::estimate_work(study, 2.0 * options.compare_seeds, false), budget);
  // The design applies to its own controller only (and a failsafe column), as in simulate.
  const std::vector<Candidate> candidates =
      design_candidates(study, options.study, options.design, options.overrides);

  std::vector<OperatingPoint> points;
  std::vector<std::string> notes;
  for (const auto& [scenario, road] : chosen_scenarios(study, options, notes)) {
    if (!(scenario->speed_mps > 0.0))
      throw InputError("scenario." + scenario->name + ": speed 0: the road spectrum needs a moving truck");
    for (const Candidate& candidate : candidates) {
      const ControllerParams& controller = candidate.controller;
      if (!has_linear_form(controller.law)) {
        notes.push_back("Controller " + controller.name + " skipped: " + control_law_name(controller.law) +
                        " has no linear form (docs/model.md 13).");
        continue;
      }
      OperatingPoint p;
      p.scenario = scenario->name;
      p.controller = controller.name;
      p.candidate = candidate;
      p.speed_mps = scenario->speed_mps;
      p.road = road_text(road);
      p.spectrum = road;
      p.truck = linear_truck(candidate, scenario->load_case, scenario->gas_temperature_K);
      if (!p.truck.feasible)
        throw InputError("scenario " + scenario->name + ", controller " + controller.name +
                         ": infeasible design (no static state to linearise about): " + p.truck.reason);
      p.linear = equivalent_linear_system(p.truck, road, scenario->speed_mps);
      p.modes = linear_modes(p.linear.system);
      points.push_back(std::move(p));
    }
  }
  if (points.empty()) throw InputError(options.study + ": no controller with a linear form to analyse");

  const std::filesystem::path out = output_directory(
      options.out, "modes", study.name.empty() ? std::filesystem::path(options.study).stem().string() : study.name);
  write_modes_json(out / "modes.json", study.name, points);
  const std::string md = modes_markdown(study.name, points);
  studies::write_file_atomically(out / "modes.md", md);
  write_spectral_json(out / "spectral.json", points);
  write_frequency_response_csv(out / "frequency_response.csv", points, grid);
  std::cout << md << "\n";
  for (const auto& note : notes) std::cout << note << "\n";
  std::cout << "Wrote " << (out / "modes.json").string()
            << ", modes.md, spectral.json and frequency_response.csv (plot: /usr/bin/python3 "
               "scripts/plot_modes.py "
            << out.string() << ").\n";
  if (options.compare_seeds > 0)
    std::cout << "\n" << compare_with_simulation(options.study, options.overrides, points, options.compare_seeds, out);
}

}  // namespace

void register_modes_command(CLI::App& app, cluster::CellExecutor& /*executor: evaluates nothing*/) {
  auto options = std::make_shared<ModesOptions>();
  CLI::App* cmd = app.add_subcommand("modes", R"(Linear and spectral analysis of a study's designs, with no time simulation.
Each ISO 8608 scenario and controller is linearised about the static state of the
scenario's load case (gas spring rates, tyres, the tilted weight's moments); the
orifice dampers at the passive opening get an equivalent damping by statistical
linearisation on the scenario's road, skyhook-type laws enter as their ideal linear
(active) force, linear struts as they are. Writes DIR/modes.json and modes.md (each
mode's frequency, damping ratio and energy shares), DIR/frequency_response.csv
(per metre of road: in phase, left/right anti-phase and the front left wheel alone;
the rear wheels L/u behind on a road) and DIR/spectral.json (the RMS metrics from
the road's two-track spectrum). Plot with scripts/plot_modes.py DIR.)");
  cmd->add_option("study", options->study, "Study file (TOML), or a shipped study's name")->required()->transform(study_file());
  cmd->add_option("--out", options->out, "Output directory (default: runs/modes/<study name>)");
  cmd->add_option("--set", options->overrides,
                  "Override a study value, e.g. --set strut.front.precharge_Pa=3.1e6 (repeatable)");
  cmd->add_option("--design", options->design,
                  "A design file (optimize's best.json) for its controller, applied before the --set overrides, "
                  "as simulate applies it (and <controller>_failsafe when it changes hardware)")
      ->check(existing_file());
  cmd->add_option("--scenario", options->scenarios,
                  "Analyse only this scenario (repeatable; it must be an ISO 8608 road). Default: "
                  "every ISO 8608 scenario of the study");
  cmd->add_option("--f-min-Hz", options->grid.min_Hz, "Lowest frequency of the responses (Hz)")
      ->capture_default_str();
  cmd->add_option("--f-max-Hz", options->grid.max_Hz, "Highest frequency of the responses (Hz)")
      ->capture_default_str();
  cmd->add_option("--points", options->grid.points, "Log-spaced frequencies of the responses")
      ->check(CLI::Range(2, 100000))->capture_default_str();
  cmd->add_option("--compare-seeds", options->compare_seeds,
                  "Also simulate each passive operating point on seeds 1..N of its road (with the "
                  "real dampers, and with equivalent linear struts) and compare the mean with the "
                  "spectral RMS: DIR/time_domain_comparison.json and .md")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--budget", options->budget, "Factor on every limit of the work a run may take (docs/limits.md)")
      ->capture_default_str();
  cmd->callback([options] { run_modes(*options); });
}

}  // namespace hydroride::app
