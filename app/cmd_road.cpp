// `hydroride road`: one road profile (ISO 8608 random road or the long-slope bump) as
// CSV x_m,z_left_m,z_right_m, with a summary on stdout comparing the sampled profile with
// the model it came from. Every option is validated where it enters, by
// studies/road_request.hpp (shared with the Python module).
#include <iostream>
#include <memory>
#include <string>
#include <string_view>

#include "commands.hpp"
#include "hydroride/road.hpp"
#include "hydroride/studies/road_csv.hpp"
#include "hydroride/studies/road_request.hpp"

namespace hydroride::app {

namespace {

// The request (studies/road_request.hpp) and the file to write it to.
struct RoadOptions : studies::RoadRequest {
  std::string out;
};

void run_road(const CLI::App& command, const RoadOptions& o) {
  studies::validate_road_request(o, studies::command_line_option);
  studies::reject_unused_road_options(
      o, [&command](std::string_view option) { return command.count(studies::command_line_option(option)) > 0; },
      studies::command_line_option);
  const RoadProfile profile = studies::make_road(o, std::cout, studies::command_line_option);
  studies::write_road_csv(o.out, profile);
  std::cout << "wrote " << o.out << "\n";
}

}  // namespace

void register_road_command(CLI::App& app, cluster::CellExecutor& /*executor: evaluates nothing*/) {
  auto options = std::make_shared<RoadOptions>();
  CLI::App* road = app.add_subcommand("road", R"(Generate a road profile: an ISO 8608 random road or the long-slope bump.
The profile (MODEL.md 4.1, 4.2) is written as CSV columns x_m, z_left_m, z_right_m
(heights in m, up +), whole or not at all (a temporary file renamed over the old one).
stdout gives the class, G_d(n0) and each track's expected against its sampled RMS.)");
  road->add_option("--profile", options->profile, "iso8608 | long-slope")->capture_default_str();
  road->add_option("--class", options->road_class,
                   "ISO 8608 class A..H (A: G_d(n0) = 16e-6 m^3, each class 4x the last)")
      ->capture_default_str();
  road->add_option("--level", options->level,
                   "lower | mean | upper: half, geometric mean or double the class G_d(n0)")
      ->capture_default_str();
  road->add_option("--method", options->method,
                   "harmonic (superposition, exact left/right coherence) | filtered-noise\n"
                   "(first-order filtered white noise, n00 = 0.011 cycles/m)")
      ->capture_default_str();
  road->add_option("--length-m", options->length_m, "profile length (m)")->capture_default_str();
  road->add_option("--dx-m", options->dx_m, "sample spacing (m); harmonic: < 1 / (2 n_max)")
      ->capture_default_str();
  road->add_option("--x-start-m", options->x_start_m, "x of the first sample (m)")
      ->capture_default_str();
  road->add_option("--seed", options->seed, "random seed: the same seed gives the same road")
      ->capture_default_str();
  road->add_option("--track-m", options->track_m, "harmonic: spacing d of the two wheel tracks (m)")
      ->capture_default_str();
  road->add_option("--coherence-k", options->coherence_k,
                   "harmonic: k of the left/right coherence gamma(n) = exp(-k d n)")
      ->capture_default_str();
  road->add_option("--n-min", options->n_min_cycles_per_m,
                   "harmonic: lowest spatial frequency (cycles/m)")
      ->capture_default_str();
  road->add_option("--n-max", options->n_max_cycles_per_m,
                   "harmonic: highest spatial frequency (cycles/m)")
      ->capture_default_str();
  road->add_option("--harmonics", options->harmonics,
                   "harmonic: number of harmonics (0: enough that the road does not repeat)")
      ->capture_default_str();
  road->add_option("--track-correlation", options->track_correlation,
                   "filtered-noise: correlation of the right track with the left, 0..1\n"
                   "(0: independent tracks)")
      ->capture_default_str();
  road->add_option("--envelope-m", options->envelope_m,
                   "tyre contact length for the enveloping moving average (m; 0: none)")
      ->capture_default_str();
  road->add_option("--blend-m", options->blend_m,
                   "ramp the heights in from zero over this length from the start (m; 0: none)")
      ->capture_default_str();
  road->add_option("--height-m", options->height_m, "long-slope: bump height h (m)")
      ->capture_default_str();
  road->add_option("--wavelength-m", options->wavelength_m, "long-slope: bump length lambda (m)")
      ->capture_default_str();
  road->add_option("--start-m", options->start_m, "long-slope: x where the bump begins (m)")
      ->capture_default_str();
  road->add_option("--out", options->out, "CSV file to write (x_m,z_left_m,z_right_m)")->required();
  road->callback([road, options] { run_road(*road, *options); });
}

}  // namespace hydroride::app
