// The parts most test studies are built from, so that a test's study text shows only what
// is its own: which controllers run (each with the reference truck's settings), short
// ISO 8608 roads, design variables, objectives, constraints and uncertain parameters. The
// text they give is plain TOML, the same a test would write; numbers are passed as the
// text they are written as, so that a test's edits of the text (fixtures::replaced) find
// them.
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

// [design.<name>] over `keys` (one: `key = ...`, more: `keys = [...]`, which move
// together) from `lower` to `upper`, with `scale` when one is given ("log").
inline std::string design(const std::string& name, std::initializer_list<const char*> keys, const std::string& lower,
                          const std::string& upper, const std::string& scale = "") {
  std::string key_line;
  if (keys.size() == 1) {
    key_line = std::string("key = \"") + *keys.begin() + "\"\n";
  } else {
    for (const char* key : keys) key_line += std::string(key_line.empty() ? "keys = [" : ", ") + "\"" + key + "\"";
    key_line += "]\n";
  }
  return "[design." + name + "]\n" + key_line + "lower = " + lower + "\nupper = " + upper + "\n" +
         (scale.empty() ? "" : "scale = \"" + scale + "\"\n");
}

// [objective] whose terms are `metrics`, each unweighted, on every scenario.
inline std::string objective(std::initializer_list<const char*> metrics) {
  std::string terms;
  for (const char* metric : metrics)
    terms += std::string(terms.empty() ? "" : ", ") + "{ metric = \"" + metric + "\" }";
  return "[objective]\nterms = [" + terms + "]\n";
}

// One [[constraint]]: `metric` `op` `value` (plus any other keys of it, e.g. relative).
inline std::string constraint(const std::string& metric, const std::string& op, const std::string& value,
                              const std::string& other_keys = "") {
  return "[[constraint]]\nmetric = \"" + metric + "\"\nop = \"" + op + "\"\nvalue = " + value + "\n" + other_keys;
}

// The head of [optimize]: the controller whose design it searches (the rest of the table
// follows in the test's own text).
inline std::string optimize_head(const std::string& controller) {
  return "[optimize]\ncontroller = \"" + controller + "\"\n";
}

// The uncertain payload (uniform 0.8-1.05 of the rated one) and gas temperature
// (triangular 283-308 K, most likely 293 K) of the uncertainty tests.
inline std::string uncertain_payload_and_gas_temperature() {
  return R"([uncertain.payload]
key = "scenario.payload_fraction"
distribution = "uniform"
lower = 0.8
upper = 1.05
[uncertain.gas_temperature]
key = "scenario.gas_temperature_K"
distribution = "triangular"
lower = 283.0
mode = 293.0
upper = 308.0
)";
}

}  // namespace fixtures
