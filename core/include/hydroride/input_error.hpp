// InputError: a value that came from a user (study file, CSV, command line) is wrong.
// Its message is one line that names where the value came from, the value, and what
// was expected; the command line prints it and exits non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace hydroride {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hydroride
