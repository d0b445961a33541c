// `hydroride road`: one road profile (ISO 8608 random road or the long-slope bump) as
// CSV x_m,z_left_m,z_right_m, with a summary on stdout comparing the sampled profile with
// the model it came from. Every option is validated here, where it enters.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/road.hpp"
#include "hydroride/studies/road_csv.hpp"

namespace hydroride::app {

namespace {

// A CSV row is about 60 bytes: this keeps a slip of units under a gigabyte of output.
constexpr double kMaxSamples = 1e7;

struct RoadOptions {
  std::string road_class = "C";
  std::string level = "mean";
  std::string method = "harmonic";
  std::string profile = "iso8608";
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
  std::string out;
};

std::string number_text(double value, const char* format = "%g") {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

[[noreturn]] void reject(const std::string& option, const std::string& value,
                         const std::string& expectation) {
  throw InputError(option + " = " + value + ": " + expectation);
}

void require_positive(const char* option, double value) {
  if (!(std::isfinite(value) && value > 0.0)) reject(option, number_text(value), "must be > 0");
}

void require_non_negative(const char* option, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) reject(option, number_text(value), "must be >= 0");
}

void require_finite(const char* option, double value) {
  if (!std::isfinite(value)) reject(option, number_text(value), "must be a finite number");
}

char parse_class(const std::string& text) {
  const char c =
      text.size() == 1 ? static_cast<char>(std::toupper(static_cast<unsigned char>(text[0]))) : '?';
  if (!is_iso8608_class(c)) {
    reject("--class", "\"" + text + "\"", "must be one of A, B, C, D, E, F, G, H (ISO 8608)");
  }
  return c;
}

RoadLevel parse_level(const std::string& text) {
  if (text == "lower") return RoadLevel::lower;
  if (text == "mean") return RoadLevel::mean;
  if (text == "upper") return RoadLevel::upper;
  reject("--level", "\"" + text + "\"", "must be lower, mean or upper");
}

void require_choice(const char* option, const std::string& text,
                    std::initializer_list<const char*> choices, const char* listed) {
  for (const char* choice : choices) {
    if (text == choice) return;
  }
  reject(option, "\"" + text + "\"", std::string("must be ") + listed);
}

// An option given on the command line that the chosen profile or method would ignore is
// an error: silently ignoring it would hide a mistake.
void reject_unused(const CLI::App& command, const RoadOptions& o) {
  const bool iso = o.profile == "iso8608";
  const bool harmonic = iso && o.method == "harmonic";
  const bool noise = iso && o.method == "filtered-noise";
  const std::vector<std::pair<const char*, bool>> applies = {
      {"--class", iso},          {"--level", iso},
      {"--method", iso},         {"--seed", iso},
      {"--track-m", harmonic},   {"--coherence-k", harmonic},
      {"--n-min", harmonic},     {"--n-max", harmonic},
      {"--harmonics", harmonic}, {"--track-correlation", noise},
      {"--height-m", !iso},      {"--wavelength-m", !iso},
      {"--start-m", !iso}};
  for (const auto& [option, used] : applies) {
    if (command.count(option) > 0 && !used) {
      throw InputError(std::string(option) + " does not apply to --profile " + o.profile +
                       (iso ? " --method " + o.method : std::string()));
    }
  }
}

Iso8608Params iso_params(const RoadOptions& o) {
  Iso8608Params p;
  p.road_class = parse_class(o.road_class);
  p.level = parse_level(o.level);
  p.track_width_m = o.track_m;
  p.coherence_k = o.coherence_k;
  p.n_min_cycles_per_m = o.n_min_cycles_per_m;
  p.n_max_cycles_per_m = o.n_max_cycles_per_m;
  p.harmonics = o.harmonics;
  p.noise_track_correlation = o.track_correlation;
  return p;
}

void validate(const RoadOptions& o) {
  require_choice("--profile", o.profile, {"iso8608", "long-slope"}, "iso8608 or long-slope");
  require_choice("--method", o.method, {"harmonic", "filtered-noise"},
                 "harmonic or filtered-noise");
  parse_class(o.road_class);
  parse_level(o.level);
  require_positive("--length-m", o.length_m);
  require_positive("--dx-m", o.dx_m);
  require_finite("--x-start-m", o.x_start_m);
  if (o.dx_m > o.length_m) {
    reject("--dx-m", number_text(o.dx_m),
           "must not exceed --length-m = " + number_text(o.length_m));
  }
  if (o.length_m / o.dx_m > kMaxSamples) {
    reject("--length-m / --dx-m", number_text(o.length_m / o.dx_m), "at most 1e7 samples");
  }
  require_non_negative("--track-m", o.track_m);
  require_non_negative("--coherence-k", o.coherence_k);
  require_positive("--n-min", o.n_min_cycles_per_m);
  if (!(std::isfinite(o.n_max_cycles_per_m) && o.n_max_cycles_per_m > o.n_min_cycles_per_m)) {
    reject("--n-max", number_text(o.n_max_cycles_per_m),
           "must be > --n-min = " + number_text(o.n_min_cycles_per_m));
  }
  if (o.profile == "iso8608" && o.method == "harmonic" &&
      !(2.0 * o.dx_m * o.n_max_cycles_per_m < 1.0)) {
    reject("--dx-m", number_text(o.dx_m),
           "must be < 1 / (2 n_max) = " + number_text(0.5 / o.n_max_cycles_per_m, "%.4g") +
               " m, so the band's shortest wavelength is resolved");
  }
  if (o.harmonics < 0 || o.harmonics > 1000000) {
    reject("--harmonics", std::to_string(o.harmonics), "must be in [0, 1000000] (0: automatic)");
  }
  if (!(o.track_correlation >= 0.0 && o.track_correlation <= 1.0)) {
    reject("--track-correlation", number_text(o.track_correlation), "must be in [0, 1]");
  }
  require_non_negative("--envelope-m", o.envelope_m);
  require_non_negative("--blend-m", o.blend_m);
  require_finite("--height-m", o.height_m);
  require_positive("--wavelength-m", o.wavelength_m);
  require_finite("--start-m", o.start_m);
}

double rms_m(const std::vector<double>& z) {
  double sum = 0.0;
  for (const double v : z) sum += v * v;
  return z.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(z.size()));
}

std::string mm(double metres) { return number_text(1e3 * metres, "%.2f") + " mm"; }

RoadProfile generate(const RoadOptions& o, std::ostream& summary) {
  if (o.profile == "long-slope") {
    summary << "long slope: h = " << number_text(o.height_m)
            << " m, lambda = " << number_text(o.wavelength_m)
            << " m, from x = " << number_text(o.start_m) << " m: peak " << number_text(o.height_m)
            << " m at x = " << number_text(o.start_m + 0.5 * o.wavelength_m) << " m, both tracks\n";
    return long_slope(o.height_m, o.wavelength_m, o.start_m, o.x_start_m, o.length_m, o.dx_m);
  }
  const Iso8608Params p = iso_params(o);
  const double gd_m3 = iso8608_gd_n0_m3(p.road_class, p.level);
  summary << "ISO 8608 class " << p.road_class << " (" << road_level_name(p.level)
          << "): G_d(n0) = " << number_text(gd_m3, "%.4g") << " m^3 at n0 = 0.1 cycles/m, w = 2\n";
  if (o.method == "harmonic") {
    const Iso8608Harmonics h = iso8608_harmonics(p, o.length_m, o.dx_m, o.seed);
    summary << "harmonic superposition, seed " << o.seed << ": " << h.n_cycles_per_m.size()
            << " harmonics, dn = " << number_text(h.dn_cycles_per_m, "%.4g") << " cycles/m over ["
            << number_text(p.n_min_cycles_per_m) << ", " << number_text(p.n_max_cycles_per_m)
            << "] cycles/m; coherence exp(-" << number_text(p.coherence_k) << " * "
            << number_text(p.track_width_m) << " m * n)\n";
    summary << "expected RMS " << mm(std::sqrt(iso8608_band_variance_m2(p)))
            << " (the class PSD integrated over the band)\n";
    return iso8608_harmonic(p, o.x_start_m, o.length_m, o.dx_m, o.seed);
  }
  summary << "filtered white noise, n00 = 0.011 cycles/m, seed " << o.seed << ", track correlation "
          << number_text(p.noise_track_correlation) << "\n";
  summary << "expected RMS " << mm(std::sqrt(filtered_noise_variance_m2(p)))
          << " (stationary: pi n0^2 G_d(n0) / (2 n00))\n";
  return iso8608_filtered_noise(p, o.x_start_m, o.length_m, o.dx_m, o.seed);
}

void run_road(const CLI::App& command, const RoadOptions& o) {
  validate(o);
  reject_unused(command, o);
  RoadProfile profile = generate(o, std::cout);
  std::cout << "grid: x = " << number_text(profile.x_start_m) << " .. "
            << number_text(profile.x_end_m()) << " m, dx = " << number_text(o.dx_m) << " m, "
            << profile.z_left_m.size() << " samples\n";
  std::cout << "sampled RMS: left " << mm(rms_m(profile.z_left_m)) << ", right "
            << mm(rms_m(profile.z_right_m)) << "\n";
  if (o.envelope_m > 0.0) {
    apply_tyre_envelope(profile, o.envelope_m);
    std::cout << "after the " << number_text(o.envelope_m) << " m tyre envelope: left "
              << mm(rms_m(profile.z_left_m)) << ", right " << mm(rms_m(profile.z_right_m)) << "\n";
  }
  if (o.blend_m > 0.0) {
    blend_in(profile, o.blend_m);
    std::cout << "blended in from zero over the first " << number_text(o.blend_m) << " m\n";
  }
  studies::write_road_csv(o.out, profile);
  std::cout << "wrote " << o.out << "\n";
}

}  // namespace

void register_road_command(CLI::App& app) {
  auto options = std::make_shared<RoadOptions>();
  CLI::App* road = app.add_subcommand(
      "road",
      "Generate a road profile: an ISO 8608 random road (MODEL.md 4.1) or the long-slope\n"
      "bump (4.2), as CSV columns x_m,z_left_m,z_right_m (heights in m, up +), and print\n"
      "the class, G_d(n0) and the expected against the sampled RMS of each track. The CSV is\n"
      "written whole or not at all (a temporary file renamed over the old one).");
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
