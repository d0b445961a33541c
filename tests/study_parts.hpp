// The parts most test studies are built from, so that a test's study text shows only what
// is its own: which controllers run (each with the reference truck's settings), and short
// ISO 8608 class C roads. The text they give is plain TOML, the same a test would write.
#pragma once

#include <cstdio>
#include <initializer_list>
#include <string>

namespace fixtures {

// "[study]" with `controllers` (then any other [study] keys given), and an empty
// [controller.<name>] table for each: the law is the name's, the gains the defaults.
inline std::string study_of_controllers(std::initializer_list<const char*> controllers,
                                        const std::string& study_keys = "") {
  std::string list, tables;
  for (const char* name : controllers) {
    list += std::string(list.empty() ? "" : ", ") + "\"" + name + "\"";
    tables += std::string("[controller.") + name + "]\n";
  }
  return "\n[study]\ncontrollers = [" + list + "]\n" + study_keys + tables;
}

// A class C road scenario of `duration_s` at `speed_kmh`, the first `warmup_s` not
// measured, plus any other keys of the scenario (a seed, a load case).
inline std::string class_c_road(const std::string& name, int speed_kmh, double duration_s, double warmup_s,
                                const std::string& other_keys = "") {
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, "speed_kmh = %d\nduration_s = %.1f\nwarmup_s = %.1f\n", speed_kmh, duration_s,
                warmup_s);
  return "[scenario." + name + "]\nroad_class = \"C\"\n" + numbers + other_keys;
}

}  // namespace fixtures
