// Shared fixtures of the simulator tests: the reference truck and scenarios built in code.
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "hydroride/input_error.hpp"
#include "hydroride/road.hpp"
#include "hydroride/scenario.hpp"
#include "hydroride/simulate.hpp"
#include "hydroride/studies/study.hpp"

namespace fixtures {

inline hydroride::TruckParams reference_truck() {
  return hydroride::studies::load_study("", {}).truck;
}

inline hydroride::ControllerParams controller(hydroride::ControlLaw law) {
  hydroride::ControllerParams p;
  p.law = law;
  p.name = hydroride::control_law_name(law);
  return p;
}

inline const hydroride::ControlLaw kAllLaws[] = {
    hydroride::ControlLaw::passive,       hydroride::ControlLaw::skyhook,
    hydroride::ControlLaw::skyhook_onoff, hydroride::ControlLaw::groundhook,
    hydroride::ControlLaw::hybrid,        hydroride::ControlLaw::modal_skyhook,
    hydroride::ControlLaw::compensated_skyhook, hydroride::ControlLaw::add,
    hydroride::ControlLaw::sh_add,        hydroride::ControlLaw::clipped_lq};

inline hydroride::Scenario flat_scenario(double duration_s, double dt_s = 1e-3) {
  hydroride::Scenario s;
  s.name = "flat";
  auto road = std::make_shared<hydroride::RoadProfile>();
  road->x_start_m = -100.0;
  road->dx_m = 1000.0;
  road->z_left_m = {0.0, 0.0, 0.0};
  road->z_right_m = {0.0, 0.0, 0.0};
  s.road = road;
  s.duration_s = duration_s;
  s.dt_s = dt_s;
  s.warmup_s = 0.0;
  return s;
}

// ISO 8608 road from 20 m behind the front axle, blended in over its first 10 m.
inline hydroride::Scenario iso_scenario(char road_class, double speed_mps, double duration_s,
                                        double warmup_s, std::uint64_t seed,
                                        bool identical_tracks = false) {
  hydroride::Iso8608Params p;
  p.road_class = road_class;
  const double x_start = -20.0;
  auto road = std::make_shared<hydroride::RoadProfile>(hydroride::iso8608_harmonic(
      p, x_start, speed_mps * duration_s + 40.0, 0.02, seed));
  hydroride::blend_in(*road, 10.0);
  if (identical_tracks) road->z_right_m = road->z_left_m;
  hydroride::Scenario s;
  s.name = std::string("class_") + road_class;
  s.road = road;
  s.speed_mps = speed_mps;
  s.duration_s = duration_s;
  s.warmup_s = warmup_s;
  return s;
}

// The message with which the reference study refuses the override `set` ("key=value", as
// --set takes it), or "(no error)" when it takes it.
inline std::string reference_study_error(const std::string& set) {
  try {
    hydroride::studies::load_study("", {set});
  } catch (const hydroride::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

inline std::string run_command(const std::string& arguments, int& exit_code) {
  const std::string command = std::string(HYDRORIDE_BINARY) + " " + arguments + " 2>&1";
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return output;
}

}  // namespace fixtures
