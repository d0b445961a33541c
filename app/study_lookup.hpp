// The study positional of simulate, modes and the study drivers: a path to a TOML file,
// or the bare name of a study shipped with an installed hydroride (`hydroride simulate
// paper`), looked up in <prefix>/share/hydroride/studies/, where <prefix> is the directory
// above the one holding the running executable (docs/install.md). A name that is neither
// is an input error naming both places looked at.
#pragma once

#include <CLI/CLI.hpp>

namespace hydroride::app {

// A CLI11 transform: an existing file stays as given; a bare name (no '/') becomes the
// shipped study's path (NAME or NAME.toml in the installed studies).
CLI::Validator study_file();

}  // namespace hydroride::app
