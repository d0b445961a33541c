// The bounds of one run (scenario_limits.hpp).
#include "hydroride/studies/scenario_limits.hpp"

#include <cstdio>

namespace hydroride::studies {

namespace {

std::string text(double value, const char* format = "%g") {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace

void check_run_steps(const TableReader& table, double duration_s, double dt_s) {
  if (dt_s < kMinStep_s)
    table.fail("dt_s", "must be >= " + text(kMinStep_s) +
                           " s (the model's fastest dynamics need no finer step; a finer one only costs time)");
  const double steps = duration_s / dt_s;
  if (steps > kMaxRunSteps)
    table.fail("duration_s", "at dt_s = " + text(dt_s) + " s that is " + text(steps, "%.3g") +
                                 " steps; a run takes at most " + text(kMaxRunSteps) +
                                 " (about 3 minutes of a core per candidate and scenario)");
}

void check_road_samples(const TableReader& table, const std::string& road, double length_m, double dx_m) {
  if (road == "flat") return;
  const double samples = length_m / dx_m;
  if (!(samples > kMaxRoadSamples)) return;
  const std::string why = "the road of " + text(length_m, "%.3g") + " m at road_dx_m = " + text(dx_m) +
                          " m is " + text(samples, "%.3g") + " samples; a run takes at most " +
                          text(kMaxRoadSamples) + " (16 bytes each: 1.6 GB of memory)";
  // The road's resolution is the cause only when the study chose a finer one than the
  // default 0.02 m.
  table.fail(table.has("road_dx_m") && dx_m < 0.02 ? "road_dx_m" : "duration_s", why);
}

double run_steps(const Scenario& scenario) { return scenario.duration_s / scenario.dt_s; }

}  // namespace hydroride::studies
