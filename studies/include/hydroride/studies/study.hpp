// A study: the truck, its controllers and its scenarios, read from a study file layered
// over the embedded reference truck. Scenario roads are sampled here, once.
//
//   [controller.<name>]   law = "skyhook" (default: the table's name), gains ...
//   [scenario.<name>]     road = "iso8608" | "long_slope" | "csv" | "flat", speed_kmh, ...
//   [scenario_set.<name>] many scenarios from a template (scenario_set.hpp)
//   [validation]          held-out roads: seeds = "101..116" (every training scenario on a
//                         random road again on these seeds; deterministic roads as they
//                         are), or scenarios = ["<set or scenario>", ...]
//   [[paper_result]]      a published improvement to print beside ours
//
// Every key of these tables, with its default, bounds and an example: docs/study-files.md.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hydroride/controller.hpp"
#include "hydroride/scenario.hpp"
#include "hydroride/studies/run_budget.hpp"
#include "hydroride/studies/study_document.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride::studies {

// A published improvement of one controller over a baseline (docs/model.md 9).
struct PaperResult {
  std::string scenario, controller, baseline, metric;
  double improvement_pct = 0.0;
};

// Where a scenario of the study came from, and what it shares with others.
struct ScenarioInfo {
  std::string group;     // the entry of the study's scenario list: a set's name, or its own
  double weight = 1.0;   // share of operating time in the aggregates (a set's weights)
  std::string identity;  // its table without the road seed: equal for members that differ
                         // only in the realization of their random road
  std::string road;      // its whole table: equal for members that drive the same road
  bool random_road = false;  // an ISO 8608 road, whose figures depend on the seed
};

// Scenarios with what the reports and aggregates need to know of each.
struct ScenarioList {
  std::vector<Scenario> scenarios;
  std::vector<std::string> descriptions;  // one line each, for reports
  std::vector<ScenarioInfo> info;
  std::vector<std::optional<RoadSpectrum>> road_spectra;  // as Study::road_spectra
};

struct Study {
  std::string name;
  TruckParams truck;
  std::vector<ControllerParams> controllers;
  std::vector<Scenario> scenarios;
  std::vector<std::string> scenario_descriptions;  // one line each, for reports
  std::vector<ScenarioInfo> scenario_info;         // one each, parallel to scenarios
  // Per scenario: the spectrum of its road when that is an ISO 8608 random road (the
  // spectral analysis works from it, not from the samples), else empty.
  std::vector<std::optional<RoadSpectrum>> road_spectra;
  std::vector<PaperResult> paper_results;
  // Held-out validation scenarios ([validation]): roads the searches never see; empty
  // when the study has no [validation] table.
  ScenarioList validation;
  std::vector<std::string> warnings;  // to print and report (e.g. validation overlapping training)
};

// The scenarios (indices into `info`) that the names select: a scenario's own name, or a
// group's (a set) for all its members. Throws InputError naming `key` for an unknown name.
std::vector<int> select_scenarios(const std::vector<std::string>& names, const std::vector<Scenario>& scenarios,
                                  const std::vector<ScenarioInfo>& info, const std::string& key);

// The study's passive controller, the reference of designs and of ratios: the one named
// "passive", else the first with the passive law; nullptr when it has none.
const ControllerParams* passive_controller(const Study& study);

// The study file (none: just the embedded reference truck) layered over the embedded
// reference truck, with `overrides` ("key=value") applied.
StudyDocument study_document(const std::filesystem::path& path, const std::vector<std::string>& overrides);
// Reads a study file (or the embedded reference truck with no scenarios when `path` is
// empty), applies `overrides` ("key=value"), validates everything and samples roads.
// The study's scenarios (training and validation) and their roads' memory are held to
// `budget` (run_budget.hpp) before each is expanded or sampled; a study's `name` and its
// controllers' names must be plain (input_limits.hpp: they name output folders and
// files), a file's stem standing for a missing name is made plain.
Study load_study(const std::filesystem::path& path, const std::vector<std::string>& overrides,
                 const RunBudget& budget = {});
// The same from a document already layered and overridden. The sections that drive the
// optimisers (`design`, `objective`, `constraint`, `optimize`, `pareto`) are left to
// their own readers.
Study load_study(const StudyDocument& document, const RunBudget& budget = {});

}  // namespace hydroride::studies
