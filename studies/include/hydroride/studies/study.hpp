// A study: the truck, its controllers and its scenarios, read from a study file layered
// over the embedded reference truck. Scenario roads are sampled here, once.
//
//   [controller.<name>]   law = "skyhook" (default: the table's name), gains ...
//   [scenario.<name>]     road = "iso8608" | "long_slope" | "csv" | "flat", speed_kmh, ...
//   [[paper_result]]      a published improvement to print beside ours
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hydroride/controller.hpp"
#include "hydroride/scenario.hpp"
#include "hydroride/studies/study_document.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride::studies {

// A published improvement of one controller over a baseline (MODEL.md 9).
struct PaperResult {
  std::string scenario, controller, baseline, metric;
  double improvement_pct = 0.0;
};

struct Study {
  std::string name;
  TruckParams truck;
  std::vector<ControllerParams> controllers;
  std::vector<Scenario> scenarios;
  std::vector<std::string> scenario_descriptions;  // one line each, for reports
  // Per scenario: the spectrum of its road when that is an ISO 8608 random road (the
  // spectral analysis works from it, not from the samples), else empty.
  std::vector<std::optional<RoadSpectrum>> road_spectra;
  std::vector<PaperResult> paper_results;
};

// The study file (none: just the embedded reference truck) layered over the embedded
// reference truck, with `overrides` ("key=value") applied.
StudyDocument study_document(const std::filesystem::path& path, const std::vector<std::string>& overrides);
// Reads a study file (or the embedded reference truck with no scenarios when `path` is
// empty), applies `overrides` ("key=value"), validates everything and samples roads.
Study load_study(const std::filesystem::path& path, const std::vector<std::string>& overrides);
// The same from a document already layered and overridden. The sections that drive the
// optimisers (`design`, `objective`, `constraint`, `optimize`, `pareto`) are left to
// their own readers.
Study load_study(const StudyDocument& document);

}  // namespace hydroride::studies
