// `hydroride road`: one road profile (ISO 8608 random road or the long-slope bump) as
// CSV x_m,z_left_m,z_right_m in DIR/road.csv, or as an OpenCRG file (--to-opencrg,
// studies/opencrg_file.hpp) for other tools to read, with a summary on stdout comparing the
// sampled profile with the model it came from. Every option is validated where it enters,
// by studies/road_request.hpp (shared with the Python module). The options are named as
// a study's scenario keys (--road long_slope for road = "long_slope"); the older names
// still work, with a deprecation line.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "hydroride/road.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/studies/opencrg_file.hpp"
#include "hydroride/studies/road_csv.hpp"
#include "hydroride/studies/road_request.hpp"

namespace hydroride::app {

namespace {

// The request (studies/road_request.hpp) and the directory to write it to.
struct RoadOptions : studies::RoadRequest {
  std::string out;
  std::string to_opencrg;              // an OpenCRG file to write instead of DIR/road.csv
  std::string opencrg_format = "kdbi";  // or "ldfi"
};

// The OpenCRG data format asked for: KDBI (binary, bit for bit) or LDFI (text).
studies::CrgFormat opencrg_format(const RoadOptions& o) {
  if (o.opencrg_format == "kdbi") return studies::CrgFormat::kdbi;
  if (o.opencrg_format == "ldfi") return studies::CrgFormat::ldfi;
  throw InputError("--opencrg-format = " + o.opencrg_format + ": expected kdbi or ldfi");
}

// The renamed options: old spelling, new spelling.
constexpr std::pair<const char*, const char*> kRenamed[] = {
    {"--profile", "--road"},           {"--class", "--road-class"},
    {"--level", "--road-level"},       {"--method", "--road-method"},
    {"--dx-m", "--road-dx-m"},         {"--track-m", "--road-track-m"},
    {"--n-min", "--n-min-cycles-per-m"}, {"--n-max", "--n-max-cycles-per-m"},
    {"--envelope-m", "--tyre-envelope-m"}, {"--height-m", "--bump-height-m"},
    {"--wavelength-m", "--bump-length-m"}, {"--start-m", "--bump-start-m"}};

// The old values with a hyphen, as the study file's keys spell them now.
void accept_old_value(std::string& value, const char* old_value, const char* new_value, const char* option) {
  if (value != old_value) return;
  warn_deprecated(std::string(option) + " " + old_value, std::string(option) + " " + new_value);
  value = new_value;
}

void run_road(const CLI::App& command, RoadOptions o) {
  accept_old_value(o.profile, "long-slope", "long_slope", "--road");
  accept_old_value(o.method, "filtered-noise", "filtered_noise", "--road-method");
  // Given under its new name or its old one.
  const bool opencrg = command.count("--to-opencrg") > 0;
  const auto given = [&command, opencrg](std::string_view option) {
    // The OpenCRG file places the tracks --road-track-m apart, whatever the road.
    if (opencrg && option == "road-track-m") return false;
    const std::string name = studies::command_line_option(option);
    if (command.count(name) > 0) return true;
    for (const auto& [old_name, new_name] : kRenamed) {
      if (name == new_name && command.count(old_name) > 0) return true;
    }
    return false;
  };
  studies::validate_road_request(o, studies::command_line_option);
  studies::reject_unused_road_options(o, given, studies::command_line_option);
  if (opencrg) {
    if (command.count("--out") > 0) throw InputError("--out and --to-opencrg: give one of them (where to write)");
    if (!(o.track_m > 0.0))
      throw InputError("--road-track-m = " + std::to_string(o.track_m) + ": must be > 0 for --to-opencrg");
  } else if (command.count("--opencrg-format") > 0) {
    throw InputError("--opencrg-format applies to --to-opencrg only");
  }
  const studies::CrgFormat format = opencrg_format(o);
  const RoadProfile profile = studies::make_road(o, std::cout, studies::command_line_option);
  if (opencrg) {
    studies::write_opencrg(o.to_opencrg, profile, o.track_m, format);
    std::cout << "wrote " << o.to_opencrg << " (OpenCRG " << studies::crg_format_name(format) << ", tracks at v = +-"
              << o.track_m / 2 << " m)\n";
    return;
  }
  const std::filesystem::path out = output_directory(o.out, "road", "road");
  std::filesystem::create_directories(out);
  studies::write_road_csv(out / "road.csv", profile);
  std::cout << "wrote " << (out / "road.csv").string() << "\n";
}

}  // namespace

void register_road_command(CLI::App& app, cluster::CellExecutor& /*executor: evaluates nothing*/) {
  auto options = std::make_shared<RoadOptions>();
  CLI::App* road = app.add_subcommand("road", R"(Generate a road profile: an ISO 8608 random road or the long-slope bump.
The profile (docs/model.md 4.1, 4.2) is written as DIR/road.csv, columns x_m, z_left_m,
z_right_m (heights in m, up +), whole or not at all (a temporary file renamed over the
old one); DIR is --out, by default runs/road/road. With --to-opencrg FILE it is written
as an OpenCRG surface instead (docs/model.md 4.4), for road = "opencrg" or other tools
(Chrono, CarMaker, Adams, VTD). The options that a study's scenario also has are named
as its keys (--road-class for road_class).
stdout gives the class, G_d(n0) and each track's expected against its sampled RMS.)");
  road->add_option("--road", options->profile, "iso8608 | long_slope")->capture_default_str();
  road->add_option("--road-class", options->road_class,
                   "ISO 8608 class A..H (A: G_d(n0) = 16e-6 m^3, each class 4x the last)")
      ->capture_default_str();
  road->add_option("--road-level", options->level,
                   "lower | mean | upper: half, geometric mean or double the class G_d(n0)")
      ->capture_default_str();
  road->add_option("--road-method", options->method,
                   "harmonic (superposition, exact left/right coherence) | filtered_noise\n"
                   "(first-order filtered white noise, n00 = 0.011 cycles/m)")
      ->capture_default_str();
  road->add_option("--length-m", options->length_m, "profile length (m)")->capture_default_str();
  road->add_option("--road-dx-m", options->dx_m, "sample spacing (m); harmonic: < 1 / (2 n_max)")
      ->capture_default_str();
  road->add_option("--x-start-m", options->x_start_m, "x of the first sample (m)")
      ->capture_default_str();
  road->add_option("--seed", options->seed, "random seed: the same seed gives the same road")
      ->capture_default_str();
  road->add_option("--road-track-m", options->track_m,
                   "harmonic and --to-opencrg: spacing d of the two wheel tracks\n"
                   "(m; truck.road_track_m in a study)")
      ->capture_default_str();
  road->add_option("--coherence-k", options->coherence_k,
                   "harmonic: k of the left/right coherence gamma(n) = exp(-k d n)")
      ->capture_default_str();
  road->add_option("--n-min-cycles-per-m", options->n_min_cycles_per_m,
                   "harmonic: lowest spatial frequency (cycles/m)")
      ->capture_default_str();
  road->add_option("--n-max-cycles-per-m", options->n_max_cycles_per_m,
                   "harmonic: highest spatial frequency (cycles/m)")
      ->capture_default_str();
  road->add_option("--harmonics", options->harmonics,
                   "harmonic: number of harmonics (0: enough that the road does not repeat)")
      ->capture_default_str();
  road->add_option("--track-correlation", options->track_correlation,
                   "filtered_noise: correlation of the right track with the left, 0..1\n"
                   "(0: independent tracks)")
      ->capture_default_str();
  road->add_option("--tyre-envelope-m", options->envelope_m,
                   "tyre contact length for the enveloping moving average (m; 0: none)")
      ->capture_default_str();
  road->add_option("--blend-m", options->blend_m,
                   "ramp the heights in from zero over this length from the start (m; 0: none)")
      ->capture_default_str();
  road->add_option("--bump-height-m", options->height_m, "long_slope: bump height h (m)")
      ->capture_default_str();
  road->add_option("--bump-length-m", options->wavelength_m, "long_slope: bump length lambda (m)")
      ->capture_default_str();
  road->add_option("--bump-start-m", options->start_m, "long_slope: x where the bump begins (m)")
      ->capture_default_str();
  road->add_option("--out", options->out, "Output directory: DIR/road.csv (default: runs/road/road)");
  road->add_option("--to-opencrg", options->to_opencrg,
                   "write the road as this OpenCRG file instead of DIR/road.csv: two long\n"
                   "sections, right track at v = -d/2, left at +d/2 (d = --road-track-m), u = x");
  road->add_option("--opencrg-format", options->opencrg_format,
                   "kdbi (binary doubles: reads back bit for bit) | ldfi (text, 14 to 17 digits)")
      ->capture_default_str();
  // The old spellings (kRenamed's order), each into its new option's variable.
  add_deprecated_option(road, "--profile", "--road", options->profile);
  add_deprecated_option(road, "--class", "--road-class", options->road_class);
  add_deprecated_option(road, "--level", "--road-level", options->level);
  add_deprecated_option(road, "--method", "--road-method", options->method);
  add_deprecated_option(road, "--dx-m", "--road-dx-m", options->dx_m);
  add_deprecated_option(road, "--track-m", "--road-track-m", options->track_m);
  add_deprecated_option(road, "--n-min", "--n-min-cycles-per-m", options->n_min_cycles_per_m);
  add_deprecated_option(road, "--n-max", "--n-max-cycles-per-m", options->n_max_cycles_per_m);
  add_deprecated_option(road, "--envelope-m", "--tyre-envelope-m", options->envelope_m);
  add_deprecated_option(road, "--height-m", "--bump-height-m", options->height_m);
  add_deprecated_option(road, "--wavelength-m", "--bump-length-m", options->wavelength_m);
  add_deprecated_option(road, "--start-m", "--bump-start-m", options->start_m);
  road->callback([road, options] { run_road(*road, *options); });
}

}  // namespace hydroride::app
