// A design file (optimize's best.json: {"design": {"<key>": value, ...}, "controller":
// "<name>"}) read as study overrides, for every command that takes --design.
#pragma once

#include <string>
#include <vector>

#include "hydroride/simulate.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::app {

struct DesignFile {
  std::vector<std::string> overrides;  // "key=value", in the file's order
  std::string controller;              // the designed controller; empty when the file names none
  bool hardware = false;               // it sets a value outside controller.* (struts, truck)
};

// Throws InputError naming the file (and the key) when it cannot be read.
DesignFile read_design_file(const std::string& file);
// The overrides alone, to apply before the command line's --set.
std::vector<std::string> design_overrides(const std::string& file);

// The candidates of `study` (loaded from `study_file` with the command line's
// `overrides`) with the design of `design_file` applied as a design study meant it: the
// designed controller (the file's "controller") gets the design's hardware and gains,
// every other controller keeps the study's truck; and, when the design changes hardware,
// that hardware with the valve held at the passive opening is appended, as a controller
// of its own ("<controller>_failsafe", added to study.controllers too). Without a design
// file: each controller on the study's truck. Throws InputError naming the file.
std::vector<Candidate> design_candidates(studies::Study& study, const std::string& study_file,
                                         const std::string& design_file, const std::vector<std::string>& overrides);

}  // namespace hydroride::app
