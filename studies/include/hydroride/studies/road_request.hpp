// A road profile asked for by a user (`hydroride road`, the Python module's road()):
// the request with the command line's defaults, checked where it enters, and the
// profile it gives, with the summary lines the command prints. The options are named
// in messages through `OptionName`, so each front end speaks its own spelling
// ("--length-m" on the command line, "length_m" in Python).
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>

#include "hydroride/road.hpp"

namespace hydroride::studies {

struct RoadRequest {
  std::string road_class = "C";
  std::string level = "mean";
  std::string method = "harmonic";   // or "filtered_noise" (the old "filtered-noise" too)
  std::string profile = "iso8608";   // or "long_slope" (the old "long-slope" too)
  double length_m = 1000.0;
  double dx_m = 0.05;
  double x_start_m = 0.0;
  std::uint64_t seed = 1;
  double track_m = 5.3;
  double coherence_k = 0.5;
  double n_min_cycles_per_m = 0.011;
  double n_max_cycles_per_m = 2.83;
  int harmonics = 0;
  double track_correlation = 0.0;
  double envelope_m = 0.0;
  double blend_m = 0.0;
  double height_m = 0.12;
  double wavelength_m = 4.0;
  double start_m = 20.0;
};

// The front end's name of an option, given the command line's long name without its
// dashes ("road-class", "length-m", "n-min-cycles-per-m", ...: the study file's keys of a
// scenario's road with "-" for "_", where a scenario has the same setting).
using OptionName = std::function<std::string(std::string_view option)>;
// "--" + option: the command line's spelling.
std::string command_line_option(std::string_view option);

// Throws InputError "<option> = <value>: <what was expected>" for the first bad value.
void validate_road_request(const RoadRequest& request, const OptionName& name);
// An option the user gave (`given(option)`) that the chosen profile or method would
// ignore is an error: silently ignoring it would hide a mistake.
void reject_unused_road_options(const RoadRequest& request, const std::function<bool(std::string_view)>& given,
                                const OptionName& name);
// Validates the request, samples the profile, applies the tyre envelope and the blend,
// and writes the command's summary lines (model, grid, expected and sampled RMS).
RoadProfile make_road(const RoadRequest& request, std::ostream& summary, const OptionName& name);

}  // namespace hydroride::studies
