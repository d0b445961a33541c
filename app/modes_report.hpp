// What `hydroride modes` writes: the modal table (modes.json, modes.md), the frequency
// responses (frequency_response.csv) and the spectral RMS (spectral.json) of each
// operating point, a (scenario, controller) pair linearised on that scenario's road.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hydroride/linear_model.hpp"
#include "hydroride/scenario.hpp"
#include "hydroride/spectral.hpp"

namespace hydroride::app {

struct OperatingPoint {
  std::string scenario, controller;
  Candidate candidate;  // what was linearised (the design applied, as simulate applies it)
  double speed_mps = 0;
  std::string road;  // "ISO 8608 class C (mean, harmonic)"
  RoadSpectrum spectrum;
  LinearTruck truck;
  EquivalentLinearSystem linear;
  std::vector<Mode> modes;
};

// The log-spaced grid of the frequency responses.
struct FrequencyGrid {
  double min_Hz = 0.1, max_Hz = 50.0;
  int points = 200;
  std::vector<double> frequencies_Hz() const;
};

void write_modes_json(const std::filesystem::path& file, const std::string& study,
                      const std::vector<OperatingPoint>& points);
std::string modes_markdown(const std::string& study, const std::vector<OperatingPoint>& points);
void write_spectral_json(const std::filesystem::path& file, const std::vector<OperatingPoint>& points);
// One row per operating point, input pattern and frequency; magnitudes per metre of road.
void write_frequency_response_csv(const std::filesystem::path& file,
                                  const std::vector<OperatingPoint>& points, const FrequencyGrid& grid);

}  // namespace hydroride::app
