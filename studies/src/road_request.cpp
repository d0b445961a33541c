// Checking a road request and sampling it: the body of `hydroride road`, shared with the
// Python module so both give the same profile from the same request.
#include "hydroride/studies/road_request.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <utility>
#include <vector>

#include "hydroride/input_error.hpp"

namespace hydroride::studies {

namespace {

// A CSV row is about 60 bytes: this keeps a slip of units under a gigabyte of output.
constexpr double kMaxSamples = 1e7;

std::string number_text(double value, const char* format = "%g") {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

bool is_long_slope(const RoadRequest& o) { return o.profile == "long_slope" || o.profile == "long-slope"; }

[[noreturn]] void reject(const std::string& option, const std::string& value, const std::string& expectation) {
  throw InputError(option + " = " + value + ": " + expectation);
}

struct Checker {
  const OptionName& name;

  void positive(const char* option, double value) const {
    if (!(std::isfinite(value) && value > 0.0)) reject(name(option), number_text(value), "must be > 0");
  }
  void non_negative(const char* option, double value) const {
    if (!(std::isfinite(value) && value >= 0.0)) reject(name(option), number_text(value), "must be >= 0");
  }
  void finite(const char* option, double value) const {
    if (!std::isfinite(value)) reject(name(option), number_text(value), "must be a finite number");
  }
  void choice(const char* option, const std::string& text, std::initializer_list<const char*> choices,
              const char* listed) const {
    for (const char* c : choices) {
      if (text == c) return;
    }
    reject(name(option), "\"" + text + "\"", std::string("must be ") + listed);
  }
  char road_class(const std::string& text) const {
    const char c = text.size() == 1 ? static_cast<char>(std::toupper(static_cast<unsigned char>(text[0]))) : '?';
    if (!is_iso8608_class(c))
      reject(name("road-class"), "\"" + text + "\"", "must be one of A, B, C, D, E, F, G, H (ISO 8608)");
    return c;
  }
  RoadLevel level(const std::string& text) const {
    if (const auto named = road_level_named(text)) return *named;
    reject(name("road-level"), "\"" + text + "\"", "must be lower, mean or upper");
  }
};

Iso8608Params iso_params(const RoadRequest& o, const Checker& check) {
  Iso8608Params p;
  p.road_class = check.road_class(o.road_class);
  p.level = check.level(o.level);
  p.track_width_m = o.track_m;
  p.coherence_k = o.coherence_k;
  p.n_min_cycles_per_m = o.n_min_cycles_per_m;
  p.n_max_cycles_per_m = o.n_max_cycles_per_m;
  p.harmonics = o.harmonics;
  p.noise_track_correlation = o.track_correlation;
  return p;
}

double rms_m(const std::vector<double>& z) {
  double sum = 0.0;
  for (const double v : z) sum += v * v;
  return z.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(z.size()));
}

std::string mm(double metres) { return number_text(1e3 * metres, "%.2f") + " mm"; }

RoadProfile generate(const RoadRequest& o, std::ostream& summary, const Checker& check) {
  if (is_long_slope(o)) {
    summary << "long slope: h = " << number_text(o.height_m) << " m, lambda = " << number_text(o.wavelength_m)
            << " m, from x = " << number_text(o.start_m) << " m: peak " << number_text(o.height_m)
            << " m at x = " << number_text(o.start_m + 0.5 * o.wavelength_m) << " m, both tracks\n";
    return long_slope(o.height_m, o.wavelength_m, o.start_m, o.x_start_m, o.length_m, o.dx_m);
  }
  const Iso8608Params p = iso_params(o, check);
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

}  // namespace

std::string command_line_option(std::string_view option) { return "--" + std::string(option); }

void validate_road_request(const RoadRequest& o, const OptionName& name) {
  const Checker check{name};
  // The old spellings with hyphens are still accepted (the command line warns of them).
  check.choice("road", o.profile, {"iso8608", "long_slope", "long-slope"}, "iso8608 or long_slope");
  check.choice("road-method", o.method, {"harmonic", "filtered_noise", "filtered-noise"},
               "harmonic or filtered_noise");
  check.road_class(o.road_class);
  check.level(o.level);
  check.positive("length-m", o.length_m);
  check.positive("road-dx-m", o.dx_m);
  check.finite("x-start-m", o.x_start_m);
  if (o.dx_m > o.length_m)
    reject(name("road-dx-m"), number_text(o.dx_m),
           "must not exceed " + name("length-m") + " = " + number_text(o.length_m));
  if (o.length_m / o.dx_m > kMaxSamples)
    reject(name("length-m") + " / " + name("road-dx-m"), number_text(o.length_m / o.dx_m), "at most 1e7 samples");
  check.non_negative("road-track-m", o.track_m);
  check.non_negative("coherence-k", o.coherence_k);
  check.positive("n-min-cycles-per-m", o.n_min_cycles_per_m);
  if (!(std::isfinite(o.n_max_cycles_per_m) && o.n_max_cycles_per_m > o.n_min_cycles_per_m))
    reject(name("n-max-cycles-per-m"), number_text(o.n_max_cycles_per_m),
           "must be > " + name("n-min-cycles-per-m") + " = " + number_text(o.n_min_cycles_per_m));
  if (o.profile == "iso8608" && o.method == "harmonic" && !(2.0 * o.dx_m * o.n_max_cycles_per_m < 1.0))
    reject(name("road-dx-m"), number_text(o.dx_m),
           "must be < 1 / (2 n_max) = " + number_text(0.5 / o.n_max_cycles_per_m, "%.4g") +
               " m, so the band's shortest wavelength is resolved");
  if (o.harmonics < 0 || o.harmonics > 1000000)
    reject(name("harmonics"), std::to_string(o.harmonics), "must be in [0, 1000000] (0: automatic)");
  if (!(o.track_correlation >= 0.0 && o.track_correlation <= 1.0))
    reject(name("track-correlation"), number_text(o.track_correlation), "must be in [0, 1]");
  check.non_negative("tyre-envelope-m", o.envelope_m);
  check.non_negative("blend-m", o.blend_m);
  check.finite("bump-height-m", o.height_m);
  check.positive("bump-length-m", o.wavelength_m);
  check.finite("bump-start-m", o.start_m);
}

void reject_unused_road_options(const RoadRequest& o, const std::function<bool(std::string_view)>& given,
                                const OptionName& name) {
  const bool iso = o.profile == "iso8608";
  const bool harmonic = iso && o.method == "harmonic";
  const bool noise = iso && !harmonic;
  const std::vector<std::pair<const char*, bool>> applies = {
      {"road-class", iso},           {"road-level", iso},
      {"road-method", iso},          {"seed", iso},
      {"road-track-m", harmonic},    {"coherence-k", harmonic},
      {"n-min-cycles-per-m", harmonic}, {"n-max-cycles-per-m", harmonic},
      {"harmonics", harmonic},       {"track-correlation", noise},
      {"bump-height-m", !iso},       {"bump-length-m", !iso},
      {"bump-start-m", !iso}};
  for (const auto& [option, used] : applies) {
    if (given(option) && !used)
      throw InputError(name(option) + " does not apply to " + name("road") + " " + o.profile +
                       (iso ? " " + name("road-method") + " " + o.method : std::string()));
  }
}

RoadProfile make_road(const RoadRequest& o, std::ostream& summary, const OptionName& name) {
  validate_road_request(o, name);
  RoadProfile profile = generate(o, summary, Checker{name});
  summary << "grid: x = " << number_text(profile.x_start_m) << " .. " << number_text(profile.x_end_m())
          << " m, dx = " << number_text(o.dx_m) << " m, " << profile.z_left_m.size() << " samples\n";
  summary << "sampled RMS: left " << mm(rms_m(profile.z_left_m)) << ", right " << mm(rms_m(profile.z_right_m))
          << "\n";
  if (o.envelope_m > 0.0) {
    apply_tyre_envelope(profile, o.envelope_m);
    summary << "after the " << number_text(o.envelope_m) << " m tyre envelope: left " << mm(rms_m(profile.z_left_m))
            << ", right " << mm(rms_m(profile.z_right_m)) << "\n";
  }
  if (o.blend_m > 0.0) {
    blend_in(profile, o.blend_m);
    summary << "blended in from zero over the first " << number_text(o.blend_m) << " m\n";
  }
  return profile;
}

}  // namespace hydroride::studies
